#include "automata/hoa.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

namespace ltlc::automata {

// ===========================================================================
// Writer
// ===========================================================================

namespace {

struct Literal {
  std::size_t ap;  // position in aut.aps()
  bool positive;
};
using Cube = std::vector<Literal>;

// Note [canonical labels]: HOA labels are printed as an irredundant sum of
// products computed by the Minato–Morreale algorithm (S. Minato, "Fast
// generation of prime-irredundant covers from binary decision diagrams",
// IEICE Trans. Fundamentals, 1993), branching on the automaton's APs in
// AP-position order rather than in BDD variable order.  The cover therefore
// depends only on the Boolean function and the AP order, not on which BDD
// variables a PropDict happened to allocate: an automaton read back from
// its own HOA output (with fresh variables) prints the same labels.
bdd isop(const bdd& lower, const bdd& upper, std::size_t k, const std::vector<bdd>& vars,
         Cube& prefix, std::vector<Cube>& out) {
  if (lower == bddfalse) return bddfalse;
  if (upper == bddtrue) {
    out.push_back(prefix);
    return bddtrue;
  }
  // Next AP position the bounds depend on.
  while (k < vars.size()) {
    const bdd& x = vars[k];
    if (bdd_restrict(lower, x) != bdd_restrict(lower, !x) ||
        bdd_restrict(upper, x) != bdd_restrict(upper, !x))
      break;
    ++k;
  }
  if (k == vars.size()) {
    // lower != false and both are constants over the APs: upper == true.
    out.push_back(prefix);
    return bddtrue;
  }
  const bdd& x = vars[k];
  bdd l0 = bdd_restrict(lower, !x), l1 = bdd_restrict(lower, x);
  bdd u0 = bdd_restrict(upper, !x), u1 = bdd_restrict(upper, x);
  prefix.push_back({k, false});
  bdd f0 = isop(l0 & !u1, u0, k + 1, vars, prefix, out);
  prefix.back().positive = true;
  bdd f1 = isop(l1 & !u0, u1, k + 1, vars, prefix, out);
  prefix.pop_back();
  bdd lstar = (l0 & !f0) | (l1 & !f1);
  bdd fs = isop(lstar, u0 & u1, k + 1, vars, prefix, out);
  return (bdd_not(x) & f0) | (x & f1) | fs;
}

std::vector<bdd> ap_literals(const Automaton& aut) {
  std::vector<bdd> vars;
  vars.reserve(aut.aps().size());
  for (std::size_t ap : aut.aps()) vars.push_back(aut.props().literal(ap));
  return vars;
}

std::string label_of(const bdd& guard, const std::vector<bdd>& vars, const bdd& ap_set) {
  if (guard == bddtrue) return "t";
  if (guard == bddfalse) return "f";
  bdd rest = bdd_exist(guard, ap_set);
  if (rest != bddtrue && rest != bddfalse)
    throw InvalidArgument(
        "to_hoa: a guard uses a proposition that is not in the automaton's AP list");
  std::vector<Cube> cubes;
  Cube prefix;
  isop(guard, guard, 0, vars, prefix, cubes);
  std::string out;
  for (std::size_t c = 0; c < cubes.size(); ++c) {
    if (c) out += " | ";
    if (cubes[c].empty()) out += "t";
    for (std::size_t i = 0; i < cubes[c].size(); ++i) {
      if (i) out += "&";
      if (!cubes[c][i].positive) out += "!";
      out += std::to_string(cubes[c][i].ap);
    }
  }
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

std::string marks_to_string(AccMarks m) {
  std::string out = "{";
  bool first = true;
  for (unsigned i = 0; i < kMaxAccSets; ++i) {
    if (!(m & (AccMarks{1} << i))) continue;
    if (!first) out += ' ';
    out += std::to_string(i);
    first = false;
  }
  return out + "}";
}

}  // namespace

std::string hoa_label(const Automaton& aut, const bdd& guard) {
  return label_of(guard, ap_literals(aut), aut.ap_varset());
}

std::string to_hoa(const Automaton& aut, const HoaOptions& opt) {
  std::ostringstream out;
  const unsigned nacc = aut.num_acc_sets();
  const bool state_acc =
      nacc == 0 || (opt.allow_state_acc && aut.prefer_state_acc && aut.is_state_based());
  out << "HOA: v1\n";
  if (!opt.tool.empty()) out << "tool: " << quote(opt.tool) << "\n";
  if (!aut.name.empty()) out << "name: " << quote(aut.name) << "\n";
  out << "States: " << aut.num_states() << "\n";
  for (StateId s : aut.initial_states()) out << "Start: " << s << "\n";
  out << "AP: " << aut.aps().size();
  for (std::size_t ap : aut.aps()) out << " " << quote(aut.props().name(ap));
  out << "\n";
  std::vector<std::size_t> controllable;
  for (std::size_t i = 0; i < aut.aps().size(); ++i)
    if (aut.props().role(aut.aps()[i]) == ApRole::Controller) controllable.push_back(i);
  if (!controllable.empty()) {
    out << "controllable-AP:";
    for (std::size_t i : controllable) out << " " << i;
    out << "\n";
  }
  if (nacc == 0) {
    out << "acc-name: all\nAcceptance: 0 t\n";
  } else {
    if (nacc == 1)
      out << "acc-name: Buchi\n";
    else
      out << "acc-name: generalized-Buchi " << nacc << "\n";
    out << "Acceptance: " << nacc << " ";
    for (unsigned i = 0; i < nacc; ++i) out << (i ? "&" : "") << "Inf(" << i << ")";
    out << "\n";
  }
  out << "properties: trans-labels explicit-labels " << (state_acc ? "state-acc" : "trans-acc");
  if (aut.is_complete()) out << " complete";
  if (aut.is_deterministic()) out << " deterministic";
  out << "\n--BODY--\n";
  const std::vector<bdd> vars = ap_literals(aut);
  const bdd ap_set = aut.ap_varset();
  for (StateId s = 0; s < aut.num_states(); ++s) {
    out << "State: " << s;
    if (s < aut.state_names.size() && !aut.state_names[s].empty())
      out << " " << quote(aut.state_names[s]);
    auto edges = aut.out(s);
    if (state_acc && nacc > 0 && !edges.empty()) {
      AccMarks m = aut.edge(edges.front()).acc & aut.all_acc();
      if (m) out << " " << marks_to_string(m);
    }
    out << "\n";
    for (EdgeId e : edges) {
      const Edge& ed = aut.edge(e);
      out << "[" << label_of(ed.cond, vars, ap_set) << "] " << ed.dst;
      AccMarks m = ed.acc & aut.all_acc();
      if (!state_acc && m) out << " " << marks_to_string(m);
      out << "\n";
    }
  }
  out << "--END--\n";
  return out.str();
}

// ===========================================================================
// Reader
// ===========================================================================

namespace {

enum class Tok : std::uint8_t {
  Eof,
  HeaderName,  // text without the colon
  Identifier,
  Boolean,  // "t" or "f"
  Int,
  String,     // unescaped text
  AliasName,  // text without '@'
  LBracket,
  RBracket,
  LBrace,
  RBrace,
  LParen,
  RParen,
  Not,
  And,
  Or,
  Body,
  End,
  Abort,
  Error,
};

struct Token {
  Tok kind = Tok::Eof;
  std::string text;
  std::uint64_t value = 0;
  std::size_t begin = 0, end = 0;
};

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
 public:
  Lexer(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags)
      : file_(file), text_(file->text()), diags_(diags) {}

  Token next() {
    skip_space_and_comments();
    Token t;
    t.begin = pos_;
    if (pos_ >= text_.size()) {
      t.kind = Tok::Eof;
      t.end = pos_;
      return t;
    }
    char c = text_[pos_];
    auto single = [&](Tok k) {
      ++pos_;
      t.kind = k;
      t.end = pos_;
      return t;
    };
    switch (c) {
      case '[':
        return single(Tok::LBracket);
      case ']':
        return single(Tok::RBracket);
      case '{':
        return single(Tok::LBrace);
      case '}':
        return single(Tok::RBrace);
      case '(':
        return single(Tok::LParen);
      case ')':
        return single(Tok::RParen);
      case '!':
        return single(Tok::Not);
      case '&':
        return single(Tok::And);
      case '|':
        return single(Tok::Or);
      default:
        break;
    }
    if (c == '"') return lex_string();
    if (c == '@') {
      std::size_t p = pos_ + 1;
      while (p < text_.size() && (is_ident_char(text_[p]) && text_[p] != '.')) ++p;
      if (p == pos_ + 1) return error_token(pos_ + 1, "expected an alias name after '@'");
      t.kind = Tok::AliasName;
      t.text = text_.substr(pos_ + 1, p - pos_ - 1);
      pos_ = p;
      t.end = p;
      return t;
    }
    if (is_digit(c)) {
      std::size_t p = pos_;
      while (p < text_.size() && is_digit(text_[p])) ++p;
      std::string digits = text_.substr(pos_, p - pos_);
      pos_ = p;
      t.end = p;
      if (digits.size() > 1 && digits[0] == '0')
        return error_range(t.begin, p, "integers must not have leading zeros");
      if (digits.size() > 10 || std::stoull(digits) >= (std::uint64_t{1} << 31))
        return error_range(t.begin, p, "integer out of range (HOA integers are below 2^31)");
      t.kind = Tok::Int;
      t.value = std::stoull(digits);
      t.text = digits;
      return t;
    }
    if (c == '-') {
      for (auto [word, kind] : {std::pair{"--BODY--", Tok::Body}, std::pair{"--END--", Tok::End},
                                std::pair{"--ABORT--", Tok::Abort}}) {
        std::string_view w(word);
        if (text_.compare(pos_, w.size(), w) == 0) {
          pos_ += w.size();
          t.kind = kind;
          t.end = pos_;
          return t;
        }
      }
      return error_token(pos_ + 1, "unexpected '-' (expected --BODY--, --END-- or --ABORT--)");
    }
    if (is_ident_start(c)) {
      std::size_t p = pos_;
      while (p < text_.size() && is_ident_char(text_[p])) ++p;
      t.text = text_.substr(pos_, p - pos_);
      pos_ = p;
      if (pos_ < text_.size() && text_[pos_] == ':') {
        ++pos_;
        t.kind = Tok::HeaderName;
      } else if (t.text == "t" || t.text == "f") {
        t.kind = Tok::Boolean;
      } else {
        t.kind = Tok::Identifier;
      }
      t.end = pos_;
      return t;
    }
    // One UTF-8 code point.
    std::size_t p = pos_ + 1;
    while (p < text_.size() && (static_cast<unsigned char>(text_[p]) & 0xC0) == 0x80) ++p;
    return error_token(p, "unexpected character '" + text_.substr(pos_, p - pos_) + "'");
  }

  const std::shared_ptr<const SourceFile>& file() const { return file_; }

 private:
  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        std::size_t start = pos_;
        int depth = 0;
        while (pos_ < text_.size()) {
          if (text_.compare(pos_, 2, "/*") == 0) {
            ++depth;
            pos_ += 2;
          } else if (text_.compare(pos_, 2, "*/") == 0) {
            pos_ += 2;
            if (--depth == 0) break;
          } else {
            ++pos_;
          }
        }
        if (depth > 0) {
          diags_.error("hoa-syntax", {file_, start, start + 2}, "unterminated comment");
          pos_ = text_.size();
        }
      } else {
        break;
      }
    }
  }

  Token lex_string() {
    Token t;
    t.begin = pos_;
    std::size_t p = pos_ + 1;
    std::string value;
    while (p < text_.size() && text_[p] != '"') {
      if (text_[p] == '\\' && p + 1 < text_.size()) {
        value += text_[p + 1];
        p += 2;
      } else {
        value += text_[p++];
      }
    }
    if (p >= text_.size()) {
      pos_ = text_.size();
      return error_range(t.begin, t.begin + 1, "unterminated string");
    }
    pos_ = p + 1;
    t.kind = Tok::String;
    t.text = std::move(value);
    t.end = pos_;
    return t;
  }

  Token error_token(std::size_t end, std::string message) {
    std::size_t begin = pos_;
    pos_ = end;
    return error_range(begin, end, std::move(message));
  }
  Token error_range(std::size_t begin, std::size_t end, std::string message) {
    Token t;
    t.kind = Tok::Error;
    t.begin = begin;
    t.end = end;
    t.text = std::move(message);
    return t;
  }

  std::shared_ptr<const SourceFile> file_;
  const std::string& text_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
};

// Label expressions are parsed into a small tree first, because `Alias:`
// lines may precede `AP:` and are only interpreted when the header is done.
struct LabelNode {
  enum Kind : std::uint8_t { True, False, Ap, Not, And, Or } kind = True;
  std::uint64_t ap = 0;
  int lhs = -1, rhs = -1;
  std::size_t begin = 0, end = 0;
};

// Acceptance conditions, likewise.
struct AccNode {
  enum Kind : std::uint8_t { True, False, Inf, Fin, And, Or } kind = True;
  std::uint64_t set = 0;
  bool complemented = false;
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

  // Note [generalized Büchi acceptance]: an acceptance condition is a
  // positive Boolean formula over Inf(x), Inf(!x), Fin(x), Fin(!x).  We
  // accept every condition that is equivalent, on the given automaton, to
  // a conjunction of Inf atoms:
  //  * Fin(x) is `t` when no edge is in x, Fin(!x) is `t` when every edge
  //    is in x; any other Fin makes the condition unsupported;
  //  * the rest is put in conjunctive normal form; a clause
  //    Inf(a) | Inf(!b) | ... holds iff the run visits infinitely often an
  //    edge of the union "a ∪ complement(b) ∪ ...", so each clause becomes
  //    one acceptance set of the result, and `f` (an empty clause) becomes
  //    a set that no edge belongs to.
  // So `Inf(0)&Inf(1)`, `Inf(0)|Inf(1)`, `Inf(!0)` and Spot's
  // `(Inf(0)|Inf(1)) & Inf(2)` are all read exactly.
  struct AccLit {
    std::uint64_t set;
    bool complemented;
    bool operator<(const AccLit& o) const {
      return std::tie(set, complemented) < std::tie(o.set, o.complemented);
    }
    bool operator==(const AccLit& o) const {
      return set == o.set && complemented == o.complemented;
    }
  };
  using Clause = std::vector<AccLit>;
  using Cnf = std::vector<Clause>;  // empty = true; contains an empty clause = false

  static Cnf cnf_or(const Cnf& a, const Cnf& b) {
    Cnf out;
    for (const Clause& ca : a) {
      for (const Clause& cb : b) {
        Clause c = ca;
        for (const AccLit& l : cb)
          if (std::find(c.begin(), c.end(), l) == c.end()) c.push_back(l);
        out.push_back(std::move(c));
      }
    }
    return out;
  }

  Cnf to_cnf(int i, AccMarks used, AccMarks all_edges_in) {
    const AccNode& n = accs_[static_cast<std::size_t>(i)];
    const std::size_t kMaxClauses = 4096;
    switch (n.kind) {
      case AccNode::True:
        return {};
      case AccNode::False:
        return {Clause{}};
      case AccNode::Inf:
        return {Clause{{n.set, n.complemented}}};
      case AccNode::Fin: {
        AccMarks bit = AccMarks{1} << n.set;
        bool trivially_true = n.complemented ? (all_edges_in & bit) != 0 : (used & bit) == 0;
        if (trivially_true) return {};
        fail("unsupported-acceptance", range(n.begin, n.end),
             "acceptance condition is not generalized Büchi: " +
                 file_->text().substr(n.begin, n.end - n.begin) +
                 " constrains a set that the automaton uses (only Inf conditions, t and f are "
                 "supported; convert with e.g. `autfilt --gba`)");
      }
      case AccNode::And: {
        Cnf a = to_cnf(n.lhs, used, all_edges_in);
        Cnf b = to_cnf(n.rhs, used, all_edges_in);
        a.insert(a.end(), b.begin(), b.end());
        return a;
      }
      case AccNode::Or: {
        Cnf out = cnf_or(to_cnf(n.lhs, used, all_edges_in), to_cnf(n.rhs, used, all_edges_in));
        if (out.size() > kMaxClauses)
          fail("unsupported-acceptance", range(n.begin, n.end),
               "acceptance condition is too large to convert to generalized Büchi");
        return out;
      }
    }
    return {};
  }

  // ---- one automaton ----
  std::optional<Automaton> parse_automaton() {
    labels_.clear();
    accs_.clear();
    aliases_.clear();
    ap_literals_.clear();
    acc_count_ = 0;
    check();
    if (tok_.kind != Tok::HeaderName || tok_.text != "HOA") unexpected("'HOA:'");
    advance();
    check();
    if (tok_.kind != Tok::Identifier) unexpected("a format version such as v1");
    if (tok_.text != "v1" && tok_.text.rfind("v1.", 0) != 0)
      fail("hoa-bad-version", range(tok_),
           "unsupported HOA version '" + tok_.text + "' (ltlc reads v1)");
    advance();

    std::optional<std::uint64_t> num_states;
    std::vector<std::pair<std::uint64_t, Token>> starts;
    std::vector<std::string> ap_names;
    std::optional<int> acceptance;
    Token acceptance_tok;
    std::vector<std::string> acc_name;
    Token acc_name_tok;
    std::string name;
    std::set<std::string> properties;
    std::vector<std::pair<std::uint64_t, Token>> controllable;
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
      if (hn == "States") {
        num_states = expect_int("a number of states");
      } else if (hn == "Start") {
        check();
        Token s = tok_;
        std::uint64_t v = expect_int("an initial state number");
        std::size_t conj_end = 0;
        if (state_conj_tail(conj_end))
          fail("unsupported-alternation", range(s.begin, conj_end),
               "alternation not supported: initial conjunction of states");
        starts.push_back({v, s});
      } else if (hn == "AP") {
        std::uint64_t n = expect_int("the number of atomic propositions");
        while (true) {
          check();
          if (tok_.kind != Tok::String) break;
          if (std::find(ap_names.begin(), ap_names.end(), tok_.text) != ap_names.end())
            fail("hoa-bad-ap", range(tok_),
                 "atomic proposition \"" + tok_.text + "\" is declared twice");
          ap_names.push_back(tok_.text);
          advance();
        }
        if (ap_names.size() != n)
          fail("hoa-bad-ap", range(h.begin, tok_.begin),
               "AP: announces " + std::to_string(n) + " propositions but lists " +
                   std::to_string(ap_names.size()));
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
        acceptance_tok = h;
        acc_count_ = expect_int("the number of acceptance sets");
        if (acc_count_ > kMaxAccSets)
          fail("unsupported-acceptance", range(h),
               "too many acceptance sets (" + std::to_string(acc_count_) + ")");
        acceptance = acc_or();
      } else if (hn == "acc-name") {
        acc_name_tok = h;
        while (true) {
          check();
          if (tok_.kind != Tok::Identifier && tok_.kind != Tok::Int && tok_.kind != Tok::Boolean)
            break;
          acc_name.push_back(tok_.text);
          advance();
        }
      } else if (hn == "name") {
        check();
        if (tok_.kind != Tok::String) unexpected("a quoted name");
        name = tok_.text;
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
            properties.insert("!" + tok_.text);
            advance();
            continue;
          }
          if (tok_.kind != Tok::Identifier) break;
          properties.insert(tok_.text);
          advance();
        }
      } else if (hn == "controllable-AP") {
        while (true) {
          check();
          if (tok_.kind != Tok::Int) break;
          controllable.push_back({tok_.value, tok_});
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
    Token body_tok = tok_;
    if (!acceptance)
      fail("hoa-missing-acceptance", range(body_tok), "the header has no 'Acceptance:' item");
    for (const std::string& n : ap_names) {
      ap_literals_.push_back(bdd());
      (void)n;
    }
    for (auto& [ap, t] : controllable)
      if (ap >= ap_names.size())
        fail("hoa-bad-ap", range(t),
             "controllable-AP: proposition " + std::to_string(ap) + " is not declared");
    // Register the propositions.
    Automaton aut(dict_);
    std::vector<bool> is_controllable(ap_names.size(), false);
    for (auto& [ap, t] : controllable) is_controllable[ap] = true;
    for (std::size_t i = 0; i < ap_names.size(); ++i) {
      std::size_t idx =
          dict_->intern(ap_names[i], is_controllable[i] ? ApRole::Controller : ApRole::Unspecified);
      aut.add_ap(idx);
      ap_literals_[i] = dict_->literal(idx);
    }
    // Aliases are checked now that AP: is known (an unused bad alias is
    // still an error).
    for (auto& [an, node] : aliases_) (void)label_bdd(node);
    advance();  // --BODY--

    // ---- body ----
    std::vector<RawState> states;
    auto state_slot = [&](std::uint64_t s, const Token& t) -> std::uint64_t {
      if (num_states && s >= *num_states)
        fail("hoa-bad-state", range(t),
             "state " + std::to_string(s) +
                 " is out of range (States: " + std::to_string(*num_states) + ")");
      if (s >= (std::uint64_t{1} << 26))
        fail("hoa-bad-state", range(t), "state number " + std::to_string(s) + " is too large");
      if (states.size() <= s) states.resize(s + 1);
      return s;
    };
    auto acc_sig = [&]() -> AccMarks {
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
        if (v < kMaxAccSets)
          m |= AccMarks{1} << v;
        else
          fail("unsupported-acceptance", range(t),
               "acceptance set numbers above 31 are not supported");
      }
      advance();  // '}'
      return m;
    };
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
      std::uint64_t s = state_slot(expect_int("a state number"), num);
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
        rs.acc = acc_sig();
        rs.has_acc_sig = true;
      }
      // Edges.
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
        // Validate the destination now; states are resized lazily.
        (void)state_slot(e.dst, d);
        check();
        if (tok_.kind == Tok::LBrace) {
          e.acc = acc_sig();
          e.has_acc_sig = true;
        }
        states[s].edges.push_back(std::move(e));
      }
    }
    advance();  // --END--

    // ---- build ----
    for (auto& [s, t] : starts) (void)state_slot(s, t);
    std::size_t n = num_states ? static_cast<std::size_t>(*num_states) : states.size();
    states.resize(n);
    aut.new_states(n);
    aut.name = name;
    bool any_name = false;
    for (const RawState& rs : states) any_name |= !rs.name.empty();
    if (any_name)
      for (const RawState& rs : states) aut.state_names.push_back(rs.name);
    for (auto& [s, t] : starts) aut.add_initial(static_cast<StateId>(s));
    const std::size_t nap = ap_names.size();
    bool any_state_acc = false, any_edge_acc = false;
    for (StateId s = 0; s < n; ++s) {
      RawState& rs = states[s];
      any_state_acc |= rs.has_acc_sig;
      bool labelled = !rs.edges.empty() && rs.edges.front().label.has_value();
      for (const RawEdge& e : rs.edges) {
        any_edge_acc |= e.has_acc_sig;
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
    // Acceptance.
    AccMarks used = 0, all_in = ~AccMarks{0};
    for (const Edge& e : aut.edges()) {
      used |= e.acc;
      all_in &= e.acc;
    }
    if (aut.num_edges() == 0) all_in = ~AccMarks{0};
    Cnf cnf = to_cnf(*acceptance, used, all_in);
    // Drop duplicate clauses (keeping the first), sort literals in clauses.
    for (Clause& c : cnf) std::sort(c.begin(), c.end());
    Cnf unique;
    for (Clause& c : cnf)
      if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
    if (unique.size() > kMaxAccSets)
      fail("unsupported-acceptance", range(acceptance_tok),
           "acceptance condition needs more than 32 generalized Büchi sets");
    aut.set_num_acc_sets(static_cast<unsigned>(unique.size()));
    for (EdgeId id = 0; id < aut.num_edges(); ++id) {
      Edge& e = aut.edge(id);
      AccMarks m = 0;
      for (std::size_t k = 0; k < unique.size(); ++k) {
        for (const AccLit& l : unique[k]) {
          bool in = (e.acc >> l.set) & 1;
          if (in != l.complemented) {
            m |= AccMarks{1} << k;
            break;
          }
        }
      }
      e.acc = m;
    }
    // Remember the file's habit so that printing it again looks alike.
    aut.prefer_state_acc = properties.count("state-acc") ||
                           (any_state_acc && !any_edge_acc && !properties.count("trans-acc"));
    check_acc_name(acc_name, acc_name_tok, unique, *acceptance);
    if (properties.count("deterministic") && !aut.is_deterministic())
      diags_.warning("hoa-property-mismatch", range(body_tok),
                     "the header claims 'deterministic' but the automaton is not");
    if (properties.count("complete") && !aut.is_complete())
      diags_.warning("hoa-property-mismatch", range(body_tok),
                     "the header claims 'complete' but the automaton is not");
    return aut;
  }

  void check_acc_name(const std::vector<std::string>& acc_name, const Token& tok, const Cnf& cnf,
                      int acceptance) {
    if (acc_name.empty()) return;
    const std::string& n = acc_name[0];
    auto mismatch = [&](const std::string& expected) {
      diags_.warning("hoa-acc-name-mismatch", range(tok),
                     "acc-name '" + n + "' does not match 'Acceptance: " + expected + "'");
    };
    auto is_plain_inf_conj = [&](std::size_t k) {
      if (cnf.size() != k) return false;
      for (std::size_t i = 0; i < k; ++i)
        if (cnf[i].size() != 1 || cnf[i][0].set != i || cnf[i][0].complemented) return false;
      return true;
    };
    const AccNode& root = accs_[static_cast<std::size_t>(acceptance)];
    if (n == "Buchi") {
      if (!is_plain_inf_conj(1) || acc_count_ != 1) mismatch("1 Inf(0)");
    } else if (n == "generalized-Buchi" && acc_name.size() == 2) {
      // acc-name arguments are free tokens: a non-number is a mismatch, not a crash.
      const std::string& arg = acc_name[1];
      std::size_t k = 0;
      auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), k);
      if (ec != std::errc{} || end != arg.data() + arg.size()) {
        diags_.warning("hoa-acc-name-mismatch", range(tok),
                       "acc-name 'generalized-Buchi' needs a number of acceptance sets, found '" +
                           arg + "'");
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
