#include "frontend/formula_parse.h"

#include <cstring>
#include <optional>

namespace ltlc::ltl {

namespace {

enum class Tok : std::uint8_t {
  End,
  LParen,
  RParen,
  Not,
  And,
  Star,  // `*`: a conjunction that binds tighter than `&` (Wring's syntax)
  Or,
  Xor,
  Implies,
  Equiv,
  Next,
  Eventually,
  Always,
  NextRep,        // `X[`: bounded forms, followed by bracket tokens
  EventuallyRep,  // `F[`
  AlwaysRep,      // `G[`
  Until,
  WeakUntil,
  Release,
  StrongRelease,
  PostNeg,  // `=0` (or a combining overline) after an atomic proposition
  PostPos,  // `=1`
  True,
  False,
  Ap,
  // Inside the brackets of X[..], F[..], G[..].
  Number,
  Sep,          // `..` `:` `,` `to`
  Unbounded,    // `$` `inf`
  Close,        // `]`
  StrongClose,  // `!]`
  Psl,          // a SERE/PSL operator: not supported
  Error,
};

const char* describe(Tok t) {
  switch (t) {
    case Tok::End:
      return "end of formula";
    case Tok::LParen:
      return "'('";
    case Tok::RParen:
      return "')'";
    case Tok::Not:
      return "'!'";
    case Tok::And:
      return "'&'";
    case Tok::Star:
      return "'*'";
    case Tok::Or:
      return "'|'";
    case Tok::Xor:
      return "'xor'";
    case Tok::Implies:
      return "'->'";
    case Tok::Equiv:
      return "'<->'";
    case Tok::Next:
      return "'X'";
    case Tok::Eventually:
      return "'F'";
    case Tok::Always:
      return "'G'";
    case Tok::NextRep:
      return "'X['";
    case Tok::EventuallyRep:
      return "'F['";
    case Tok::AlwaysRep:
      return "'G['";
    case Tok::Until:
      return "'U'";
    case Tok::WeakUntil:
      return "'W'";
    case Tok::Release:
      return "'R'";
    case Tok::StrongRelease:
      return "'M'";
    case Tok::PostNeg:
      return "'=0'";
    case Tok::PostPos:
      return "'=1'";
    case Tok::True:
      return "'true'";
    case Tok::False:
      return "'false'";
    case Tok::Ap:
      return "atomic proposition";
    case Tok::Number:
      return "number";
    case Tok::Sep:
      return "'..'";
    case Tok::Unbounded:
      return "'$'";
    case Tok::Close:
      return "']'";
    case Tok::StrongClose:
      return "'!]'";
    case Tok::Psl:
      return "SERE/PSL operator";
    case Tok::Error:
      return "invalid character";
  }
  return "token";
}

struct Token {
  Tok kind = Tok::End;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string text;          // AP name (unquoted), operator spelling or error detail
  std::uint64_t number = 0;  // Tok::Number (saturated)
};

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
bool equals_ci(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != b[i]) return false;
  return true;
}

// Note [lexical rules]:
// The tokens are Spot's (docs/automata.md, "Formula syntax"; Spot's manual
// "Spot's Temporal Logic Formulas", sections on constants, atomic
// propositions and operators):
//  * A word is a maximal run of [A-Za-z0-9_.].  `true`/`false` in any case,
//    `1` and `0` are the constants; `xor` and the single letters U W R V M
//    are operators; any other word that does not start with F, G or X is an
//    atomic proposition (`b.c`, `_x`, `.5a` included).
//  * A word that starts with F, G or X followed by a digit (`X0`, `F100ZX`)
//    is an atomic proposition; otherwise its first letter is a prefix
//    operator and lexing resumes right after it: `GFa` is G F a,
//    `FINISHED` is F INISHED, `Ftrue` is F true, `XFALSE` is X false.
//  * Right after an operand (an atomic proposition, `)` or `=0`/`=1`), a word
//    that starts with one of F G X M R U V W is cut after its first letter,
//    which is then an operator: `a Ub` is a U b, and Wring's `p=0Uq=1` is
//    (!p) U q.  Anywhere else `Ub` is an atomic proposition.
//  * `X[`, `F[`, `G[` (blanks allowed before `[`) open bounded operators,
//    except `X[]`, `F[]`, `G[]`, which are the operator followed by `[]` (G).
//  * `/* ... */` comments nest.
class Lexer {
 public:
  Lexer(const std::string& text, std::size_t begin, std::size_t end)
      : s_(text), pos_(begin), end_(end) {}

  // `in_brackets` selects the tokens of X[..], F[..], G[..].
  Token next(bool in_brackets) {
    if (auto err = skip_blanks_and_comments()) return *err;
    Token t;
    t.begin = pos_;
    if (pos_ >= end_) {
      t.kind = Tok::End;
      t.end = pos_;
      return t;
    }
    if (in_brackets) return bracket_token();
    Token r = token();
    after_operand_ = r.kind == Tok::Ap || r.kind == Tok::RParen ||
                     ((r.kind == Tok::PostNeg || r.kind == Tok::PostPos) && after_operand_);
    return r;
  }

 private:
  std::optional<Token> skip_blanks_and_comments() {
    for (;;) {
      while (pos_ < end_ &&
             (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
        ++pos_;
      if (!starts("/*")) return std::nullopt;
      std::size_t open = pos_;
      unsigned level = 0;
      while (pos_ < end_) {
        if (starts("/*")) {
          ++level;
          pos_ += 2;
        } else if (starts("*/")) {
          pos_ += 2;
          if (--level == 0) break;
        } else {
          ++pos_;
        }
      }
      if (level != 0) {
        Token t;
        t.kind = Tok::Error;
        t.begin = open;
        t.end = open + 2;
        t.text = "unclosed comment";
        return t;
      }
    }
  }

  bool starts(const char* lit) const {
    std::size_t n = std::strlen(lit);
    return end_ - pos_ >= n && s_.compare(pos_, n, lit) == 0;
  }

  Token make(Tok kind, std::size_t len) {
    Token t;
    t.kind = kind;
    t.begin = pos_;
    pos_ += len;
    t.end = pos_;
    t.text = s_.substr(t.begin, len);
    return t;
  }

  Token token() {
    // Operators spelled with symbols, longest first where one is a prefix of
    // another.  The SERE/PSL ones are recognised only to be rejected clearly.
    struct Spelling {
      const char* text;
      Tok kind;
    };
    static const Spelling kSpellings[] = {
        // SERE/PSL (Spot reads them; ltlc does not support them).
        {"[]->", Tok::Psl},
        {"[]=>", Tok::Psl},
        {"<>->", Tok::Psl},
        {"<>=>", Tok::Psl},
        {"|->", Tok::Psl},
        {"|=>", Tok::Psl},
        {"[*", Tok::Psl},
        {"[+]", Tok::Psl},
        {"[:*", Tok::Psl},
        {"[:+]", Tok::Psl},
        {"[=", Tok::Psl},
        {"[->", Tok::Psl},
        {"##", Tok::Psl},
        {"\xE2\x86\xA6", Tok::Psl} /* ↦ */,
        {"\xE2\xA4\x87", Tok::Psl} /* ⤇ */,
        // LTL.
        {"<-->", Tok::Equiv},
        {"-->", Tok::Implies},
        {"<->", Tok::Equiv},
        {"<=>", Tok::Equiv},
        {"->", Tok::Implies},
        {"=>", Tok::Implies},
        {"&&", Tok::And},
        {"||", Tok::Or},
        {"/\\", Tok::And},
        {"\\/", Tok::Or},
        {"[]", Tok::Always},
        {"<>", Tok::Eventually},
        {"()", Tok::Next},
        {"=0", Tok::PostNeg},
        {"=1", Tok::PostPos},
        {"!", Tok::Not},
        {"~", Tok::Not},
        {"&", Tok::And},
        {"*", Tok::Star},
        {"|", Tok::Or},
        {"+", Tok::Or},
        {"^", Tok::Xor},
        {"(", Tok::LParen},
        {")", Tok::RParen},
        // Unicode (UTF-8).
        {"\xC2\xAC", Tok::Not},                // ¬
        {"\xE2\x88\xA7", Tok::And},            // ∧
        {"\xE2\x88\xA9", Tok::And},            // ∩
        {"\xE2\x88\xA8", Tok::Or},             // ∨
        {"\xE2\x88\xAA", Tok::Or},             // ∪
        {"\xE2\x8A\x95", Tok::Xor},            // ⊕
        {"\xE2\x86\x92", Tok::Implies},        // →
        {"\xE2\x9F\xB6", Tok::Implies},        // ⟶
        {"\xE2\x87\x92", Tok::Implies},        // ⇒
        {"\xE2\x9F\xB9", Tok::Implies},        // ⟹
        {"\xE2\x86\x94", Tok::Equiv},          // ↔
        {"\xE2\x87\x94", Tok::Equiv},          // ⇔
        {"\xE2\x96\xA1", Tok::Always},         // □
        {"\xE2\xAC\x9C", Tok::Always},         // ⬜
        {"\xE2\x97\xBB", Tok::Always},         // ◻
        {"\xE2\x97\x87", Tok::Eventually},     // ◇
        {"\xE2\x8B\x84", Tok::Eventually},     // ⋄
        {"\xE2\x99\xA2", Tok::Eventually},     // ♢
        {"\xE2\x97\x8A", Tok::Eventually},     // ◊
        {"\xE2\x97\x8B", Tok::Next},           // ○
        {"\xE2\x97\xAF", Tok::Next},           // ◯
        {"\xE2\x93\x8D", Tok::Next},           // Ⓧ (strong next: X on infinite words)
        {"\xF0\x9D\x92\xB0", Tok::WeakUntil},  // 𝒰 (the paper's "unless")
        {"\xE2\x8A\xA4", Tok::True},           // ⊤
        {"\xE2\x8A\xA5", Tok::False},          // ⊥
        {"\xCC\x85", Tok::PostNeg},            // combining overline
        {"\xCC\x84", Tok::PostNeg},            // combining macron
    };
    for (const Spelling& sp : kSpellings) {
      if (starts(sp.text)) return make(sp.kind, std::strlen(sp.text));
    }
    char c = s_[pos_];
    if (c == '"') return quoted();
    if (c == '0' || c == '1') return make(c == '1' ? Tok::True : Tok::False, 1);
    if (c == '{' || c == '}' || c == ';' || c == ':') return make(Tok::Psl, 1);
    if (is_word_char(c) && !is_digit(c)) return word();
    // An unknown character (one UTF-8 sequence).
    std::size_t n = 1;
    unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0xF0)
      n = 4;
    else if (u >= 0xE0)
      n = 3;
    else if (u >= 0xC0)
      n = 2;
    n = std::min(n, end_ - pos_);
    return make(Tok::Error, n);
  }

  Token word() {
    std::size_t wend = pos_;
    while (wend < end_ && is_word_char(s_[wend])) ++wend;
    std::string_view w(s_.data() + pos_, wend - pos_);
    const char c = w[0];
    // `[fF][aA][lL][sS][eE]` is matched before the operator F and wins by
    // length even when more letters follow (`Falsely` is `false` `ly`).
    if ((c == 'F' || c == 'f') && w.size() >= 5 && equals_ci(w.substr(0, 5), "false") &&
        (c == 'F' || w.size() == 5))
      return make(Tok::False, 5);
    const bool unary = c == 'F' || c == 'G' || c == 'X';
    const bool binary = c == 'U' || c == 'W' || c == 'R' || c == 'V' || c == 'M';
    if (unary && !(w.size() > 1 && is_digit(w[1]) && !after_operand_)) return operator_letter();
    if (binary && (w.size() == 1 || after_operand_)) return operator_letter();
    if (equals_ci(w, "true")) return make(Tok::True, w.size());
    if (equals_ci(w, "false")) return make(Tok::False, w.size());
    if (w == "xor") return make(Tok::Xor, 3);
    Token t = make(Tok::Ap, w.size());
    return t;
  }

  // One operator letter; F, G and X followed by `[` are bounded operators.
  Token operator_letter() {
    const char c = s_[pos_];
    Tok kind = c == 'F'   ? Tok::Eventually
               : c == 'G' ? Tok::Always
               : c == 'X' ? Tok::Next
               : c == 'U' ? Tok::Until
               : c == 'W' ? Tok::WeakUntil
               : c == 'M' ? Tok::StrongRelease
                          : Tok::Release;  // R, V
    if (kind == Tok::Eventually || kind == Tok::Always || kind == Tok::Next) {
      std::size_t q = pos_ + 1;
      while (q < end_ && (s_[q] == ' ' || s_[q] == '\t' || s_[q] == '\n' || s_[q] == '\r')) ++q;
      const bool bracket = q < end_ && s_[q] == '[';
      const bool box = q + 1 < end_ && s_[q + 1] == ']';
      if (bracket && !box) {
        Token t;
        t.kind = kind == Tok::Eventually ? Tok::EventuallyRep
                 : kind == Tok::Always   ? Tok::AlwaysRep
                                         : Tok::NextRep;
        t.begin = pos_;
        pos_ = q + 1;
        t.end = pos_;
        t.text = std::string(1, c) + "[";
        return t;
      }
    }
    return make(kind, 1);
  }

  Token bracket_token() {
    char c = s_[pos_];
    if (c == ']') return make(Tok::Close, 1);
    if (starts("!]")) return make(Tok::StrongClose, 2);
    if (starts("..")) return make(Tok::Sep, 2);
    if (c == ':' || c == ',') return make(Tok::Sep, 1);
    if (c == '$') return make(Tok::Unbounded, 1);
    if (is_digit(c)) {
      std::size_t q = pos_;
      std::uint64_t v = 0;
      while (q < end_ && is_digit(s_[q])) {
        v = v > (std::uint64_t{1} << 40) ? v : v * 10 + static_cast<unsigned>(s_[q] - '0');
        ++q;
      }
      Token t = make(Tok::Number, q - pos_);
      t.number = v;
      return t;
    }
    if (is_word_char(c)) {
      std::size_t q = pos_;
      while (q < end_ && is_word_char(s_[q])) ++q;
      std::string_view w(s_.data() + pos_, q - pos_);
      if (w == "to") return make(Tok::Sep, 2);
      if (w == "inf") return make(Tok::Unbounded, 3);
      return make(Tok::Error, q - pos_);
    }
    std::size_t n = 1;
    unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0xF0)
      n = 4;
    else if (u >= 0xE0)
      n = 3;
    else if (u >= 0xC0)
      n = 2;
    return make(Tok::Error, std::min(n, end_ - pos_));
  }

  // Double-quoted names: a backslash takes the next character literally;
  // the name may span lines.
  Token quoted() {
    Token t;
    t.begin = pos_;
    ++pos_;
    std::string name;
    while (pos_ < end_ && s_[pos_] != '"') {
      if (s_[pos_] == '\\' && pos_ + 1 < end_) ++pos_;
      name += s_[pos_++];
    }
    if (pos_ >= end_) {
      t.kind = Tok::Error;
      t.text = "unterminated quoted atomic proposition";
      t.end = pos_;
      return t;
    }
    ++pos_;
    t.end = pos_;
    if (name.empty()) {
      t.kind = Tok::Error;
      t.text = "empty quoted atomic proposition";
      return t;
    }
    t.kind = Tok::Ap;
    t.text = std::move(name);
    return t;
  }

  const std::string& s_;
  std::size_t pos_;
  std::size_t end_;
  bool after_operand_ = false;
};

struct ParseError {};

// Bounds of the bounded operators.  Spot stores them in 8 bits; larger
// counts would build formulas no translator can handle anyway.
constexpr std::uint64_t kMaxRepetition = 254;
// The expanded formula (F[0..n] copies its operand n + 1 times) may not
// exceed this many nodes as a tree: printing and the tree-recursive
// algorithms are linear in it.
constexpr std::size_t kMaxTreeSize = std::size_t{1} << 20;

class Parser {
 public:
  Parser(const std::shared_ptr<const SourceFile>& file, std::size_t begin, std::size_t end,
         Diagnostics& diags, const ParseOptions& opt, std::vector<ApOccurrence>& aps,
         std::vector<FormulaSpan>& spans)
      : file_(file),
        lex_(file->text(), begin, end),
        diags_(diags),
        opt_(opt),
        aps_(aps),
        spans_(spans) {
    advance();
  }

  Formula parse_all() {
    if (cur_.kind == Tok::End) {
      fail(range(cur_), "empty-formula", "expected a formula");
    }
    Formula f = parse_binary(0);
    if (cur_.kind != Tok::End) {
      if (cur_.kind == Tok::RParen) {
        fail(range(cur_), "unbalanced-paren", "unmatched ')'");
      }
      fail(range(cur_), "unexpected-token",
           std::string("expected an operator or end of formula, found ") + found(cur_));
    }
    return f;
  }

 private:
  SourceRange range(const Token& t) const { return {file_, t.begin, t.end}; }
  SourceRange range(std::size_t b, std::size_t e) const { return {file_, b, e}; }

  std::string found(const Token& t) const {
    if (t.kind == Tok::Ap) return "atomic proposition '" + t.text + "'";
    if (t.kind == Tok::Error || t.kind == Tok::Number) return "'" + t.text + "'";
    return describe(t.kind);
  }

  [[noreturn]] void fail(SourceRange r, const char* code, std::string msg) {
    diags_.error(code, std::move(r), std::move(msg));
    throw ParseError{};
  }

  void advance(bool in_brackets = false) {
    prev_end_ = cur_.end;
    cur_ = lex_.next(in_brackets);
    if (cur_.kind == Tok::Psl) {
      fail(range(cur_), "bad-token",
           "unexpected character" + std::string(cur_.text.size() > 1 ? "s" : "") + " '" +
               cur_.text + "' (SERE/PSL operators are not supported)");
    }
    if (cur_.kind == Tok::Error && in_brackets) {
      fail(range(cur_), "bad-bound",
           "expected a number, a separator ('..', ':', ',', 'to'), '$' or ']' inside the "
           "brackets, found '" +
               cur_.text + "'");
    }
    if (cur_.kind == Tok::Error) {
      if (cur_.text.rfind("unterminated", 0) == 0 || cur_.text.rfind("empty", 0) == 0 ||
          cur_.text.rfind("unclosed", 0) == 0) {
        fail(range(cur_), "bad-token", cur_.text);
      }
      std::string what = "unexpected character '" + cur_.text + "'";
      if (cur_.text == "[") what += " (SERE/PSL operators are not supported)";
      fail(range(cur_), "bad-token", what);
    }
  }

  // Binding strength of binary operators (0 = loosest), as in Spot's parser:
  // -> <-> | xor & * then U W R M; prefix operators bind tighter than all.
  static int binary_level(Tok t) {
    switch (t) {
      case Tok::Implies:
      case Tok::Equiv:
        return 1;
      case Tok::Or:
        return 2;
      case Tok::Xor:
        return 3;
      case Tok::And:
        return 4;
      case Tok::Star:
        return 5;
      case Tok::Until:
      case Tok::WeakUntil:
      case Tok::Release:
      case Tok::StrongRelease:
        return 6;
      default:
        return -1;
    }
  }
  static bool right_assoc(int level) { return level == 1 || level == 6; }

  static Op binary_op(Tok t) {
    switch (t) {
      case Tok::Implies:
        return Op::Implies;
      case Tok::Equiv:
        return Op::Equiv;
      case Tok::Or:
        return Op::Or;
      case Tok::Xor:
        return Op::Xor;
      case Tok::And:
      case Tok::Star:
        return Op::And;
      case Tok::Until:
        return Op::Until;
      case Tok::WeakUntil:
        return Op::WeakUntil;
      case Tok::Release:
        return Op::Release;
      default:
        return Op::StrongRelease;
    }
  }

  void enter(const Token& at) {
    if (++depth_ > opt_.max_depth) {
      fail(range(at), "nesting-too-deep",
           "formula nested deeper than " + std::to_string(opt_.max_depth) + " levels");
    }
  }

  bool starts_operand(Tok t) const {
    return t != Tok::End && t != Tok::RParen && binary_level(t) < 0 && t != Tok::PostNeg &&
           t != Tok::PostPos;
  }

  void expect_operand_after(Tok op_tok) {
    if (!starts_operand(cur_.kind)) {
      fail(range(cur_), "missing-operand",
           std::string("expected a formula after ") + describe(op_tok) + ", found " + found(cur_));
    }
  }

  // Precedence climbing over binary operators of level > min_level.
  Formula parse_binary(int min_level) {
    Token start = cur_;
    enter(start);
    Formula lhs = parse_unary();
    spans_.push_back({lhs, {file_, start.begin, prev_end_}});
    for (;;) {
      int level = binary_level(cur_.kind);
      if (level < 0 || level < min_level) break;
      Tok op_tok = cur_.kind;
      advance();
      expect_operand_after(op_tok);
      Formula rhs = parse_binary(right_assoc(level) ? level : level + 1);
      if (op_tok == Tok::And || op_tok == Tok::Or || op_tok == Tok::Star) {
        // Collect a whole chain "a & b & c ..." before building the n-ary
        // node once: folding pairwise would cost quadratic time.
        std::vector<Formula> operands{std::move(lhs), std::move(rhs)};
        while (binary_level(cur_.kind) == level) {
          Tok t = cur_.kind;
          advance();
          expect_operand_after(t);
          operands.push_back(parse_binary(level + 1));
        }
        lhs = Formula::multop(binary_op(op_tok), std::move(operands));
        continue;
      }
      lhs = Formula::binop(binary_op(op_tok), std::move(lhs), std::move(rhs));
    }
    --depth_;
    if (spans_.back().formula != lhs) spans_.push_back({lhs, {file_, start.begin, prev_end_}});
    return lhs;
  }

  // Note [bounded operators]:
  // Spot's syntactic sugar, expanded while parsing (so the rest of ltlc
  // never sees it):  X[n] f = X...X f (n times);  F[n..m] f =
  // X[n](f | X(f | ... X f)) with m - n nested X;  G[n..m] f the same with &;
  // F[n..] f = X[n] F f;  G[n..] f = X[n] G f.  The separator can be `..`,
  // `:`, `,` or `to`, an open upper bound `$`, `inf` or nothing.  The strong
  // forms X[!], X[n!], F[n..m!], G[n..m!] use the strong next, which equals X
  // on infinite words.  Unlike Spot, F[m..n] with m > n is an error rather
  // than read as F[n..m].
  Formula bounded(const Token& op) {
    const Op unit = op.kind == Tok::NextRep         ? Op::Next
                    : op.kind == Tok::EventuallyRep ? Op::Or
                                                    : Op::And;
    const char* name = op.kind == Tok::NextRep ? "X" : op.kind == Tok::EventuallyRep ? "F" : "G";
    advance(true);
    auto number = [&]() -> std::uint64_t {
      if (cur_.kind != Tok::Number) {
        fail(range(cur_), "bad-bound",
             std::string("expected a number in ") + name + "[...], found " + found(cur_));
      }
      if (cur_.number > kMaxRepetition) {
        fail(range(cur_), "bound-too-large",
             "the bound " + cur_.text + " exceeds the largest supported repetition (" +
                 std::to_string(kMaxRepetition) + ")");
      }
      std::uint64_t n = cur_.number;
      advance(true);
      return n;
    };
    std::uint64_t lo = 0, hi = 0;
    bool unbounded = false;
    if (op.kind == Tok::NextRep) {
      lo = hi = cur_.kind == Tok::StrongClose ? 1 : number();
      if (cur_.kind == Tok::Sep)
        fail(range(cur_), "bad-bound", "X[n] takes one bound (use F[n..m] or G[n..m] for a range)");
    } else {
      Token first = cur_;
      lo = number();
      if (cur_.kind != Tok::Sep) {
        fail(range(op.begin, cur_.end), "bad-bound",
             std::string(name) + "[n..m] takes two bounds, found " + found(cur_) +
                 " after the first (" + name + "[n..] for no upper bound)");
      }
      advance(true);
      if (cur_.kind == Tok::Unbounded) {
        unbounded = true;
        advance(true);
      } else if (cur_.kind == Tok::Close || cur_.kind == Tok::StrongClose) {
        unbounded = true;
      } else {
        hi = number();
        if (hi < lo) {
          fail(range(first.begin, cur_.begin), "bad-bound",
               std::string(name) + "[" + std::to_string(lo) + ".." + std::to_string(hi) +
                   "]: the lower bound exceeds the upper bound");
        }
      }
    }
    if (cur_.kind != Tok::Close && cur_.kind != Tok::StrongClose) {
      fail(range(cur_), "bad-bound",
           std::string("expected ']' to close ") + name + "[, found " + found(cur_));
    }
    const std::size_t close_end = cur_.end;
    advance();
    Token op_tok = op;
    op_tok.end = close_end;
    if (!starts_operand(cur_.kind)) {
      fail(range(cur_), "missing-operand",
           std::string("expected a formula after ") + name + "[...], found " + found(cur_));
    }
    Formula f = parse_unary();
    Formula res = f;
    if (op.kind != Tok::NextRep) {
      if (unbounded) {
        res = Formula::unop(unit == Op::Or ? Op::Eventually : Op::Always, f);
      } else {
        for (std::uint64_t i = lo; i < hi; ++i) {
          res = Formula::multop(unit, {f, Formula::X(res)});
          check_size(res, op_tok);
        }
      }
    }
    for (std::uint64_t i = 0; i < lo; ++i) res = Formula::X(res);
    check_size(res, op_tok);
    return res;
  }

  void check_size(const Formula& f, const Token& op) {
    if (f.tree_size() > kMaxTreeSize) {
      fail(range(op), "formula-too-large",
           "expanding this bounded operator gives a formula of more than " +
               std::to_string(kMaxTreeSize) + " nodes");
    }
    if (f.depth() > opt_.max_depth) {
      fail(range(op), "nesting-too-deep",
           "expanding this bounded operator nests the formula deeper than " +
               std::to_string(opt_.max_depth) + " levels");
    }
  }

  Formula parse_unary() {
    Token t = cur_;
    switch (t.kind) {
      case Tok::Not:
      case Tok::Next:
      case Tok::Eventually:
      case Tok::Always: {
        enter(t);
        advance();
        expect_operand_after(t.kind);
        Formula sub = parse_unary();
        --depth_;
        Op op = t.kind == Tok::Not          ? Op::Not
                : t.kind == Tok::Next       ? Op::Next
                : t.kind == Tok::Eventually ? Op::Eventually
                                            : Op::Always;
        return Formula::unop(op, std::move(sub));
      }
      case Tok::NextRep:
      case Tok::EventuallyRep:
      case Tok::AlwaysRep: {
        enter(t);
        Formula f = bounded(t);
        --depth_;
        return f;
      }
      case Tok::LParen: {
        advance();
        if (cur_.kind == Tok::RParen) {
          fail(SourceRange{file_, t.begin, cur_.end}, "missing-operand",
               "empty parentheses: expected a formula");
        }
        Formula f = parse_binary(0);
        if (cur_.kind != Tok::RParen) {
          diags_
              .error("unbalanced-paren", range(cur_),
                     std::string("expected ')' to close the '(' here, found ") + found(cur_))
              .notes.push_back({range(t), "'(' opened here"});
          throw ParseError{};
        }
        advance();
        return f;
      }
      case Tok::True:
        advance();
        return Formula::tt();
      case Tok::False:
        advance();
        return Formula::ff();
      case Tok::Ap: {
        aps_.push_back({t.text, range(t)});
        advance();
        Formula a = Formula::ap(t.text);
        // Wring's `a=0` (!a) and `a=1` (a), only directly after a proposition.
        if (cur_.kind == Tok::PostNeg) {
          advance();
          return Formula::Not(a);
        }
        if (cur_.kind == Tok::PostPos) advance();
        return a;
      }
      case Tok::End:
        fail(range(t), "missing-operand", "expected a formula, found end of formula");
      case Tok::RParen:
        fail(range(t), "unbalanced-paren", "unmatched ')'");
      default:
        fail(range(t), "missing-operand", std::string("expected a formula, found ") + found(t));
    }
  }

  std::shared_ptr<const SourceFile> file_;
  Lexer lex_;
  Diagnostics& diags_;
  const ParseOptions& opt_;
  std::vector<ApOccurrence>& aps_;
  std::vector<FormulaSpan>& spans_;
  Token cur_;
  std::size_t prev_end_ = 0;  ///< end of the last token consumed
  std::uint32_t depth_ = 0;
};

}  // namespace

ParsedFormula parse_formula(const std::shared_ptr<const SourceFile>& file, std::size_t begin,
                            std::size_t end, Diagnostics& diags, const ParseOptions& opt) {
  ParsedFormula out;
  try {
    Parser p(file, begin, std::min(end, file->text().size()), diags, opt, out.aps, out.spans);
    out.formula = p.parse_all();
    out.ok_ = true;
  } catch (const ParseError&) {
    out.formula = Formula::ff();
    out.ok_ = false;
  }
  return out;
}

SourceRange ParsedFormula::range_of(const Formula& f, const SourceRange& fallback) const {
  const FormulaSpan* best = nullptr;
  for (const FormulaSpan& s : spans) {
    if (s.formula == f && (!best || s.range.begin < best->range.begin)) best = &s;
  }
  return best ? best->range : fallback;
}

ParsedFormula parse_formula(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                            const ParseOptions& opt) {
  return parse_formula(file, 0, file->text().size(), diags, opt);
}

Formula parse_formula_or_throw(std::string_view text) {
  auto file = std::make_shared<const SourceFile>("<formula>", std::string(text));
  Diagnostics diags;
  ParsedFormula p = parse_formula(file, diags);
  if (!p.ok()) throw InvalidArgument(render_text(diags));
  return p.formula;
}

}  // namespace ltlc::ltl
