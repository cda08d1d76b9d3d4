// HOA v1 reader (automata/hoa.h): the parser proper; tokens are in
// hoa_lexer.h, the acceptance conversion in hoa_acceptance.h.
#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <set>

#include "automata/hoa.h"
#include "automata/hoa_acceptance.h"
#include "automata/hoa_lexer.h"

namespace ltlc::automata {

namespace {

using namespace hoa_detail;

// Label expressions are parsed into a small tree first, because `Alias:`
// lines may precede `AP:` and are only interpreted when the header is done.
struct LabelNode {
  enum Kind : std::uint8_t { True, False, Ap, Not, And, Or } kind = True;
  std::uint64_t ap = 0;
  int lhs = -1, rhs = -1;
  std::size_t begin = 0, end = 0;
};

struct Failure {};  // an error was reported; skip to the end of the automaton
struct Aborted {};  // --ABORT-- was read

struct RawEdge {
  std::optional<int> label;  // LabelNode index
  std::uint64_t dst = 0;
  AccMarks acc = 0;
  bool has_acc_sig = false;
  std::size_t begin = 0, end = 0;
};

struct RawState {
  bool defined = false;
  std::optional<int> label;
  std::string name;
  AccMarks acc = 0;
  bool has_acc_sig = false;
  std::vector<RawEdge> edges;
  std::size_t begin = 0, end = 0;
};

class Parser {
 public:
  Parser(const std::shared_ptr<const SourceFile>& file, std::shared_ptr<PropDict> dict,
         Diagnostics& diags)
      : lex_(file, diags), file_(file), dict_(std::move(dict)), diags_(diags) {
    advance();
  }

  std::vector<Automaton> parse_stream() {
    std::vector<Automaton> result;
    if (tok_.kind == Tok::Eof) {
      diags_.error("hoa-syntax", range(tok_), "no automaton in input (expected 'HOA:')");
      return result;
    }
    while (tok_.kind != Tok::Eof) {
      std::size_t errors_before = diags_.error_count();
      std::size_t start = tok_.begin;
      try {
        std::optional<Automaton> a = parse_automaton();
        if (a && diags_.error_count() == errors_before) result.push_back(std::move(*a));
      } catch (const Failure&) {
        skip_to_end();
        if (tok_.begin == start && tok_.kind != Tok::Eof) advance();  // ensure progress
      } catch (const Aborted&) {
        diags_.warning("hoa-aborted", range(tok_), "automaton aborted by --ABORT--; it is ignored");
        advance();
      }
    }
    return result;
  }

 private:
  // ---- token helpers ----
  void advance() {
    tok_ = lex_.next();
    if (tok_.kind == Tok::Error) {
      diags_.error("hoa-syntax", range(tok_), tok_.text);
      throw_later_ = true;
    }
  }
  // Checks for --ABORT-- and lexer errors before the parser looks at tok_.
  void check() {
    if (throw_later_) {
      throw_later_ = false;
      throw Failure{};
    }
    if (tok_.kind == Tok::Abort) throw Aborted{};
  }
  SourceRange range(const Token& t) const { return {file_, t.begin, t.end}; }
  SourceRange range(std::size_t b, std::size_t e) const { return {file_, b, e}; }

  [[noreturn]] void fail(const std::string& code, SourceRange r, const std::string& message) {
    diags_.error(code, std::move(r), message);
    throw Failure{};
  }
  [[noreturn]] void unexpected(const std::string& expected) {
    std::string found;
    switch (tok_.kind) {
      case Tok::Eof:
        found = "end of input";
        break;
      case Tok::HeaderName:
        found = "'" + tok_.text + ":'";
        break;
      case Tok::String:
        found = "a string";
        break;
      default:
        found = "'" + file_->text().substr(tok_.begin, tok_.end - tok_.begin) + "'";
    }
    fail("hoa-syntax", range(tok_), "expected " + expected + ", found " + found);
  }
  std::uint64_t expect_int(const std::string& what) {
    check();
    if (tok_.kind != Tok::Int) unexpected(what);
    std::uint64_t v = tok_.value;
    advance();
    return v;
  }

  // Reads the "& INT & INT ..." rest of a state conjunction, if any; returns
  // true (and the end offset) when there was one.
  bool state_conj_tail(std::size_t& end) {
    bool any = false;
    while (true) {
      check();
      if (tok_.kind != Tok::And) return any;
      advance();
      check();
      end = tok_.end;
      (void)expect_int("a state number after '&'");
      any = true;
    }
  }

  void skip_to_end() {
    // Resume after the next --END-- / --ABORT--, or at the next 'HOA:'.
    while (true) {
      throw_later_ = false;
      if (tok_.kind == Tok::Eof) return;
      if (tok_.kind == Tok::End || tok_.kind == Tok::Abort) {
        advance();
        return;
      }
      if (tok_.kind == Tok::HeaderName && tok_.text == "HOA") return;
      advance();
    }
  }

  // ---- label expressions: or := and ('|' and)*; and := not ('&' not)* ----
  int label_or() {
    int lhs = label_and();
    while (true) {
      check();
      if (tok_.kind != Tok::Or) return lhs;
      advance();
      int rhs = label_and();
      lhs = add_label({LabelNode::Or, 0, lhs, rhs, labels_[lhs].begin, labels_[rhs].end});
    }
  }
  int label_and() {
    int lhs = label_not();
    while (true) {
      check();
      if (tok_.kind != Tok::And) return lhs;
      advance();
      int rhs = label_not();
      lhs = add_label({LabelNode::And, 0, lhs, rhs, labels_[lhs].begin, labels_[rhs].end});
    }
  }
  int label_not() {
    check();
    Token t = tok_;
    switch (t.kind) {
      case Tok::Not: {
        advance();
        int c = label_not();
        return add_label({LabelNode::Not, 0, c, -1, t.begin, labels_[c].end});
      }
      case Tok::LParen: {
        advance();
        int c = label_or();
        check();
        if (tok_.kind != Tok::RParen) unexpected("')'");
        advance();
        return c;
      }
      case Tok::Boolean:
        advance();
        return add_label(
            {t.text == "t" ? LabelNode::True : LabelNode::False, 0, -1, -1, t.begin, t.end});
      case Tok::Int:
        advance();
        return add_label({LabelNode::Ap, t.value, -1, -1, t.begin, t.end});
      case Tok::AliasName: {
        auto it = aliases_.find(t.text);
        if (it == aliases_.end())
          fail("hoa-bad-alias", range(t), "alias '@" + t.text + "' is not defined (yet)");
        advance();
        return it->second;
      }
      default:
        unexpected("a label expression (t, f, an AP number, @alias, '!' or '(')");
    }
  }
  int add_label(LabelNode n) {
    labels_.push_back(n);
    return static_cast<int>(labels_.size() - 1);
  }
  bdd label_bdd(int i) {
    const LabelNode& n = labels_[static_cast<std::size_t>(i)];
    switch (n.kind) {
      case LabelNode::True:
        return bddtrue;
      case LabelNode::False:
        return bddfalse;
      case LabelNode::Ap:
        if (n.ap >= ap_literals_.size())
          fail("hoa-bad-ap", range(n.begin, n.end),
               "atomic proposition " + std::to_string(n.ap) + " is not declared (AP: has " +
                   std::to_string(ap_literals_.size()) + ")");
        return ap_literals_[n.ap];
      case LabelNode::Not:
        return !label_bdd(n.lhs);
      case LabelNode::And:
        return label_bdd(n.lhs) & label_bdd(n.rhs);
      case LabelNode::Or:
        return label_bdd(n.lhs) | label_bdd(n.rhs);
    }
    return bddfalse;
  }

  // ---- acceptance conditions ----
  int acc_or() {
    int lhs = acc_and();
    while (true) {
      check();
      if (tok_.kind != Tok::Or) return lhs;
      advance();
      int rhs = acc_and();
      lhs = add_acc({AccNode::Or, 0, false, lhs, rhs, accs_[lhs].begin, accs_[rhs].end});
    }
  }
  int acc_and() {
    int lhs = acc_atom();
    while (true) {
      check();
      if (tok_.kind != Tok::And) return lhs;
      advance();
      int rhs = acc_atom();
      lhs = add_acc({AccNode::And, 0, false, lhs, rhs, accs_[lhs].begin, accs_[rhs].end});
    }
  }
  int acc_atom() {
    check();
    Token t = tok_;
    if (t.kind == Tok::Boolean) {
      advance();
      return add_acc(
          {t.text == "t" ? AccNode::True : AccNode::False, 0, false, -1, -1, t.begin, t.end});
    }
    if (t.kind == Tok::LParen) {
      advance();
      int c = acc_or();
      check();
      if (tok_.kind != Tok::RParen) unexpected("')'");
      advance();
      return c;
    }
    if (t.kind == Tok::Identifier && (t.text == "Inf" || t.text == "Fin")) {
      advance();
      check();
      if (tok_.kind != Tok::LParen) unexpected("'('");
      advance();
      check();
      bool neg = false;
      if (tok_.kind == Tok::Not) {
        neg = true;
        advance();
      }
      Token set = tok_;
      std::uint64_t v = expect_int("an acceptance set number");
      check();
      if (tok_.kind != Tok::RParen) unexpected("')'");
      std::size_t end = tok_.end;
      advance();
      if (v >= acc_count_)
        fail("hoa-bad-acc-set", range(set),
             "acceptance set " + std::to_string(v) + " is not declared (Acceptance: declares " +
                 std::to_string(acc_count_) + ")");
      return add_acc({t.text == "Inf" ? AccNode::Inf : AccNode::Fin, v, neg, -1, -1, t.begin, end});
    }
    if (t.kind == Tok::Identifier)
      fail("hoa-syntax", range(t),
           "unknown acceptance primitive '" + t.text + "' (HOA v1 has Inf and Fin)");
    unexpected("an acceptance condition (t, f, Inf(n), Fin(n) or '(')");
  }
  int add_acc(AccNode n) {
    accs_.push_back(n);
    return static_cast<int>(accs_.size() - 1);
  }

  // ---- one automaton ----
  // The header items the body and the construction need.
  struct Header {
    std::optional<std::uint64_t> num_states;
    std::vector<std::pair<std::uint64_t, Token>> starts;
    std::vector<std::string> ap_names;
    std::optional<int> acceptance;  // AccNode index
    Token acceptance_tok;
    std::vector<std::string> acc_name;
    Token acc_name_tok;
    std::string name;
    std::set<std::string> properties;
    std::vector<std::pair<std::uint64_t, Token>> controllable;
    Token body_tok;  // --BODY--, where whole-automaton warnings point
  };

  std::optional<Automaton> parse_automaton() {
    labels_.clear();
    accs_.clear();
    aliases_.clear();
    ap_literals_.clear();
    acc_count_ = 0;
    any_state_acc_ = any_edge_acc_ = false;
    Header h = parse_header();
    Automaton aut(dict_);
    register_aps(h, aut);
    advance();  // --BODY--
    std::vector<RawState> states = parse_body(h);
    advance();  // --END--
    build_states(h, states, aut);
    convert_acceptance(h, aut);
    check_properties(h, aut);
    return aut;
  }

  // `HOA: v1` and the header items, up to --BODY-- (not consumed).
  Header parse_header() {
    check();
    if (tok_.kind != Tok::HeaderName || tok_.text != "HOA") unexpected("'HOA:'");
    advance();
    check();
    if (tok_.kind != Tok::Identifier) unexpected("a format version such as v1");
    if (tok_.text != "v1" && tok_.text.rfind("v1.", 0) != 0)
      fail("hoa-bad-version", range(tok_),
           "unsupported HOA version '" + tok_.text + "' (ltlc reads v1)");
    advance();
    Header hd;
    std::set<std::string> seen;
    while (true) {
      check();
      if (tok_.kind == Tok::Body) break;
      if (tok_.kind != Tok::HeaderName) unexpected("a header item or --BODY--");
      Token h = tok_;
      const std::string& hn = h.text;
      if (hn == "HOA")
        fail("hoa-syntax", range(h), "'HOA:' inside a header (missing --BODY-- and --END--?)");
      if (hn != "Start" && hn != "Alias" && hn != "properties" && !seen.insert(hn).second)
        fail("hoa-duplicate-header", range(h), "header '" + hn + ":' given twice");
      advance();
      header_item(h, hd);
    }
    hd.body_tok = tok_;
    if (!hd.acceptance)
      fail("hoa-missing-acceptance", range(hd.body_tok), "the header has no 'Acceptance:' item");
    return hd;
  }

  // The value of one header item `h` (its name already consumed).
  void header_item(const Token& h, Header& hd) {
    const std::string& hn = h.text;
    if (hn == "States") {
      hd.num_states = expect_int("a number of states");
    } else if (hn == "Start") {
      check();
      Token s = tok_;
      std::uint64_t v = expect_int("an initial state number");
      std::size_t conj_end = 0;
      if (state_conj_tail(conj_end))
        fail("unsupported-alternation", range(s.begin, conj_end),
             "alternation not supported: initial conjunction of states");
      hd.starts.push_back({v, s});
    } else if (hn == "AP") {
      std::uint64_t n = expect_int("the number of atomic propositions");
      while (true) {
        check();
        if (tok_.kind != Tok::String) break;
        if (std::find(hd.ap_names.begin(), hd.ap_names.end(), tok_.text) != hd.ap_names.end())
          fail("hoa-bad-ap", range(tok_),
               "atomic proposition \"" + tok_.text + "\" is declared twice");
        hd.ap_names.push_back(tok_.text);
        advance();
      }
      if (hd.ap_names.size() != n)
        fail("hoa-bad-ap", range(h.begin, tok_.begin),
             "AP: announces " + std::to_string(n) + " propositions but lists " +
                 std::to_string(hd.ap_names.size()));
    } else if (hn == "Alias") {
      check();
      if (tok_.kind != Tok::AliasName) unexpected("an alias name (@name)");
      Token a = tok_;
      if (aliases_.count(a.text))
        fail("hoa-bad-alias", range(a), "alias '@" + a.text + "' is defined twice");
      advance();
      int e = label_or();
      aliases_[a.text] = e;
    } else if (hn == "Acceptance") {
      hd.acceptance_tok = h;
      acc_count_ = expect_int("the number of acceptance sets");
      if (acc_count_ > kMaxAccSets)
        fail("unsupported-acceptance", range(h),
             "too many acceptance sets (" + std::to_string(acc_count_) + ")");
      hd.acceptance = acc_or();
    } else if (hn == "acc-name") {
      hd.acc_name_tok = h;
      while (true) {
        check();
        if (tok_.kind != Tok::Identifier && tok_.kind != Tok::Int && tok_.kind != Tok::Boolean)
          break;
        hd.acc_name.push_back(tok_.text);
        advance();
      }
    } else if (hn == "name") {
      check();
      if (tok_.kind != Tok::String) unexpected("a quoted name");
      hd.name = tok_.text;
      advance();
    } else if (hn == "tool") {
      check();
      if (tok_.kind != Tok::String) unexpected("a quoted tool name");
      advance();
      check();
      if (tok_.kind == Tok::String) advance();
    } else if (hn == "properties") {
      while (true) {
        check();
        if (tok_.kind == Tok::Not) {  // HOA v1.1 negated properties
          advance();
          check();
          if (tok_.kind != Tok::Identifier) unexpected("a property name");
          hd.properties.insert("!" + tok_.text);
          advance();
          continue;
        }
        if (tok_.kind != Tok::Identifier) break;
        hd.properties.insert(tok_.text);
        advance();
      }
    } else if (hn == "controllable-AP") {
      while (true) {
        check();
        if (tok_.kind != Tok::Int) break;
        hd.controllable.push_back({tok_.value, tok_});
        advance();
      }
    } else {
      bool lower = !hn.empty() && hn[0] >= 'a' && hn[0] <= 'z';
      if (!lower)
        fail("hoa-unknown-header", range(h),
             "unsupported header '" + hn +
                 ":' (headers starting with an upper-case letter change the meaning of the "
                 "automaton)");
      while (true) {
        check();
        if (tok_.kind != Tok::Identifier && tok_.kind != Tok::Int && tok_.kind != Tok::Boolean &&
            tok_.kind != Tok::String)
          break;
        advance();
      }
    }
  }

  // Interns the propositions (controllable ones with role Controller) and
  // checks the aliases, which may have preceded `AP:`.
  void register_aps(const Header& hd, Automaton& aut) {
    for (auto& [ap, t] : hd.controllable)
      if (ap >= hd.ap_names.size())
        fail("hoa-bad-ap", range(t),
             "controllable-AP: proposition " + std::to_string(ap) + " is not declared");
    std::vector<bool> is_controllable(hd.ap_names.size(), false);
    for (auto& [ap, t] : hd.controllable) is_controllable[ap] = true;
    for (std::size_t i = 0; i < hd.ap_names.size(); ++i) {
      std::size_t idx = dict_->intern(
          hd.ap_names[i], is_controllable[i] ? ApRole::Controller : ApRole::Unspecified);
      aut.add_ap(idx);
      ap_literals_.push_back(dict_->literal(idx));
    }
    // An unused bad alias is still an error.
    for (auto& [an, node] : aliases_) (void)label_bdd(node);
  }

  // A state number, checked against `States:` and a sanity bound; `states`
  // grows to hold it.
  std::uint64_t state_slot(const Header& hd, std::vector<RawState>& states, std::uint64_t s,
                           const Token& t) {
    if (hd.num_states && s >= *hd.num_states)
      fail("hoa-bad-state", range(t),
           "state " + std::to_string(s) +
               " is out of range (States: " + std::to_string(*hd.num_states) + ")");
    if (s >= (std::uint64_t{1} << 26))
      fail("hoa-bad-state", range(t), "state number " + std::to_string(s) + " is too large");
    if (states.size() <= s) states.resize(s + 1);
    return s;
  }

  // `{0 1 ...}` (the '{' is the current token).
  AccMarks acc_signature() {
    AccMarks m = 0;
    advance();  // '{'
    while (true) {
      check();
      if (tok_.kind == Tok::RBrace) break;
      Token t = tok_;
      std::uint64_t v = expect_int("an acceptance set number or '}'");
      if (v >= acc_count_)
        fail("hoa-bad-acc-set", range(t),
             "acceptance set " + std::to_string(v) + " is not declared (Acceptance: declares " +
                 std::to_string(acc_count_) + ")");
      if (v >= kMaxAccSets)
        fail("unsupported-acceptance", range(t),
             "acceptance set numbers above 31 are not supported");
      m |= AccMarks{1} << v;
    }
    advance();  // '}'
    return m;
  }

  // `State:` blocks up to --END-- (not consumed).
  std::vector<RawState> parse_body(const Header& hd) {
    std::vector<RawState> states;
    while (true) {
      check();
      if (tok_.kind == Tok::End) break;
      if (tok_.kind != Tok::HeaderName || tok_.text != "State") unexpected("'State:' or --END--");
      Token st = tok_;
      advance();
      check();
      std::optional<int> state_label;
      if (tok_.kind == Tok::LBracket) {
        advance();
        state_label = label_or();
        check();
        if (tok_.kind != Tok::RBracket) unexpected("']'");
        advance();
      }
      check();
      Token num = tok_;
      std::uint64_t s = state_slot(hd, states, expect_int("a state number"), num);
      RawState& rs = states[s];
      if (rs.defined)
        fail("hoa-duplicate-state", range(num),
             "state " + std::to_string(s) + " is described twice");
      rs.defined = true;
      rs.label = state_label;
      rs.begin = st.begin;
      rs.end = num.end;
      check();
      if (tok_.kind == Tok::String) {
        rs.name = tok_.text;
        advance();
      }
      check();
      if (tok_.kind == Tok::LBrace) {
        AccMarks m = acc_signature();
        states[s].acc = m;
        states[s].has_acc_sig = true;
      }
      parse_edges(hd, states, s);
    }
    return states;
  }

  // The edges of state `s`.
  void parse_edges(const Header& hd, std::vector<RawState>& states, std::uint64_t s) {
    while (true) {
      check();
      if (tok_.kind != Tok::LBracket && tok_.kind != Tok::Int) break;
      RawEdge e;
      e.begin = tok_.begin;
      if (tok_.kind == Tok::LBracket) {
        advance();
        e.label = label_or();
        check();
        if (tok_.kind != Tok::RBracket) unexpected("']'");
        advance();
      }
      check();
      Token d = tok_;
      e.dst = expect_int("a destination state");
      std::size_t conj_end = 0;
      if (state_conj_tail(conj_end))
        fail("unsupported-alternation", range(d.begin, conj_end),
             "alternation not supported: universal branching to a conjunction of states");
      e.end = d.end;
      // Validate the destination now; states are resized lazily (which
      // may move `states`, so it is indexed again below).
      (void)state_slot(hd, states, e.dst, d);
      check();
      if (tok_.kind == Tok::LBrace) {
        e.acc = acc_signature();
        e.has_acc_sig = true;
      }
      states[s].edges.push_back(std::move(e));
    }
  }

  // States, names, initial states and edges with their guards; edge marks
  // are still the file's sets (convert_acceptance maps them).
  void build_states(const Header& hd, std::vector<RawState>& states, Automaton& aut) {
    for (auto& [s, t] : hd.starts) (void)state_slot(hd, states, s, t);
    std::size_t n = hd.num_states ? static_cast<std::size_t>(*hd.num_states) : states.size();
    states.resize(n);
    aut.new_states(n);
    aut.name = hd.name;
    bool any_name = false;
    for (const RawState& rs : states) any_name |= !rs.name.empty();
    if (any_name)
      for (const RawState& rs : states) aut.state_names.push_back(rs.name);
    for (auto& [s, t] : hd.starts) aut.add_initial(static_cast<StateId>(s));
    const std::size_t nap = hd.ap_names.size();
    for (StateId s = 0; s < n; ++s) {
      RawState& rs = states[s];
      any_state_acc_ |= rs.has_acc_sig;
      bool labelled = !rs.edges.empty() && rs.edges.front().label.has_value();
      for (const RawEdge& e : rs.edges) {
        any_edge_acc_ |= e.has_acc_sig;
        if (rs.label && e.label)
          fail("hoa-mixed-labels", range(e.begin, e.end),
               "edge has a label although its state " + std::to_string(s) + " has one");
        if (e.label.has_value() != labelled)
          fail("hoa-mixed-labels", range(e.begin, e.end),
               "state " + std::to_string(s) + " mixes labelled and unlabelled edges");
      }
      bool implicit = !rs.label && !labelled && !rs.edges.empty();
      if (implicit && (nap >= 20 || rs.edges.size() != (std::size_t{1} << nap)))
        fail("hoa-implicit-labels", range(rs.begin, rs.end),
             "state " + std::to_string(s) + " has " + std::to_string(rs.edges.size()) +
                 " unlabelled edges; implicit labels need exactly 2^" + std::to_string(nap) +
                 " = " +
                 (nap >= 20 ? std::string("too many") : std::to_string(std::size_t{1} << nap)));
      bdd state_guard = rs.label ? label_bdd(*rs.label) : bddtrue;
      for (std::size_t i = 0; i < rs.edges.size(); ++i) {
        const RawEdge& e = rs.edges[i];
        bdd g;
        if (implicit) {
          // The i-th edge reads the letter whose bit j is AP j (HOA spec,
          // "Body of the Automaton", as in ltl2dstar).
          g = bddtrue;
          for (std::size_t j = 0; j < nap; ++j)
            g &= ((i >> j) & 1) ? ap_literals_[j] : !ap_literals_[j];
        } else if (e.label) {
          g = label_bdd(*e.label);
        } else {
          g = state_guard;
        }
        aut.new_edge(s, static_cast<StateId>(e.dst), g, e.acc | rs.acc);
      }
    }
  }

  // The file's condition as generalized Büchi sets (hoa_acceptance.h); the
  // edge marks become clause marks.
  void convert_acceptance(const Header& hd, Automaton& aut) {
    AccMarks used = 0, all_in = ~AccMarks{0};
    for (const Edge& e : aut.edges()) {
      used |= e.acc;
      all_in &= e.acc;
    }
    if (aut.num_edges() == 0) all_in = ~AccMarks{0};
    Cnf cnf;
    try {
      cnf = to_generalized_buchi(accs_, *hd.acceptance, used, all_in, file_->text());
    } catch (const AccConversionError& e) {
      fail(e.code, range(e.begin, e.end), e.message);
    }
    if (cnf.size() > kMaxAccSets)
      fail("unsupported-acceptance", range(hd.acceptance_tok),
           "acceptance condition needs more than 32 generalized Büchi sets");
    aut.set_num_acc_sets(static_cast<unsigned>(cnf.size()));
    for (EdgeId id = 0; id < aut.num_edges(); ++id)
      aut.edge(id).acc = clause_marks(cnf, aut.edge(id).acc);
    check_acc_name(hd.acc_name, hd.acc_name_tok, cnf, *hd.acceptance);
  }

  // Warnings for header claims that do not hold; remembers state-based
  // acceptance so that printing the automaton again looks alike.
  void check_properties(const Header& hd, Automaton& aut) {
    const auto& props = hd.properties;
    aut.prefer_state_acc =
        props.count("state-acc") || (any_state_acc_ && !any_edge_acc_ && !props.count("trans-acc"));
    if (props.count("deterministic") && !aut.is_deterministic())
      diags_.warning("hoa-property-mismatch", range(hd.body_tok),
                     "the header claims 'deterministic' but the automaton is not");
    if (props.count("complete") && !aut.is_complete())
      diags_.warning("hoa-property-mismatch", range(hd.body_tok),
                     "the header claims 'complete' but the automaton is not");
  }

  void check_acc_name(const std::vector<std::string>& acc_name, const Token& tok, const Cnf& cnf,
                      int acceptance) {
    if (acc_name.empty()) return;
    const std::string& n = acc_name[0];
    auto mismatch = [&](const std::string& expected) {
      diags_.warning("hoa-acc-name-mismatch", range(tok),
                     "acc-name '" + n + "' does not match 'Acceptance: " + expected + "'");
    };
    auto is_plain_inf_conj = [&](std::size_t k) { return is_plain_inf_conjunction(cnf, k); };
    const AccNode& root = accs_[static_cast<std::size_t>(acceptance)];
    if (n == "Buchi") {
      if (!is_plain_inf_conj(1) || acc_count_ != 1) mismatch("1 Inf(0)");
    } else if (n == "generalized-Buchi" && acc_name.size() == 2) {
      // acc-name arguments are free tokens: a non-number is a mismatch, not a crash.
      const std::string& arg = acc_name[1];
      std::size_t k = 0;
      auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), k);
      if (ec != std::errc{} || end != arg.data() + arg.size()) {
        diags_.warning(
            "hoa-acc-name-mismatch", range(tok),
            "acc-name 'generalized-Buchi' needs a number of acceptance sets, found '" + arg + "'");
      } else if (!is_plain_inf_conj(k) || acc_count_ != k) {
        mismatch(std::to_string(k) + " Inf(0)&...");
      }
    } else if (n == "all") {
      if (root.kind != AccNode::True) mismatch("0 t");
    } else if (n == "none") {
      if (root.kind != AccNode::False) mismatch("0 f");
    }
  }

  Lexer lex_;
  std::shared_ptr<const SourceFile> file_;
  std::shared_ptr<PropDict> dict_;
  Diagnostics& diags_;
  Token tok_;
  bool throw_later_ = false;
  std::vector<LabelNode> labels_;
  std::vector<AccNode> accs_;
  std::map<std::string, int> aliases_;
  std::vector<bdd> ap_literals_;
  std::uint64_t acc_count_ = 0;
  bool any_state_acc_ = false, any_edge_acc_ = false;  // marks seen on states / on edges
};

}  // namespace

std::vector<Automaton> parse_hoa(const std::shared_ptr<const SourceFile>& file,
                                 const std::shared_ptr<PropDict>& dict, Diagnostics& diags) {
  if (!file || !dict) throw InvalidArgument("parse_hoa: null file or dictionary");
  Parser p(file, dict, diags);
  return p.parse_stream();
}

Automaton parse_hoa_or_throw(const std::string& text, const std::shared_ptr<PropDict>& dict) {
  auto file = std::make_shared<const SourceFile>("<hoa>", text);
  Diagnostics diags;
  std::vector<Automaton> auts = parse_hoa(file, dict, diags);
  if (diags.has_errors()) throw InvalidArgument(render_text(diags));
  if (auts.size() != 1)
    throw InvalidArgument("parse_hoa_or_throw: expected one automaton, got " +
                          std::to_string(auts.size()));
  return std::move(auts.front());
}

}  // namespace ltlc::automata
