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
  Or,
  Xor,
  Implies,
  Equiv,
  Next,
  Eventually,
  Always,
  Until,
  WeakUntil,
  Release,
  StrongRelease,
  True,
  False,
  Ap,
  Error,
};

const char* describe(Tok t) {
  switch (t) {
    case Tok::End: return "end of formula";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::Not: return "'!'";
    case Tok::And: return "'&'";
    case Tok::Or: return "'|'";
    case Tok::Xor: return "'xor'";
    case Tok::Implies: return "'->'";
    case Tok::Equiv: return "'<->'";
    case Tok::Next: return "'X'";
    case Tok::Eventually: return "'F'";
    case Tok::Always: return "'G'";
    case Tok::Until: return "'U'";
    case Tok::WeakUntil: return "'W'";
    case Tok::Release: return "'R'";
    case Tok::StrongRelease: return "'M'";
    case Tok::True: return "'true'";
    case Tok::False: return "'false'";
    case Tok::Ap: return "atomic proposition";
    case Tok::Error: return "invalid character";
  }
  return "token";
}

struct Token {
  Tok kind = Tok::End;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string text;  // AP name (unquoted) or error detail
};

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }

class Lexer {
 public:
  Lexer(const std::string& text, std::size_t begin, std::size_t end)
      : s_(text), pos_(begin), end_(end) {}

  Token next() {
    if (!pending_.empty()) {
      Token t = pending_.front();
      pending_.erase(pending_.begin());
      return t;
    }
    skip_space();
    Token t;
    t.begin = pos_;
    if (pos_ >= end_) {
      t.kind = Tok::End;
      t.end = pos_;
      return t;
    }
    // Multi-character ASCII and UTF-8 operators, longest first.
    struct Spelling {
      const char* text;
      Tok kind;
    };
    static const Spelling kSpellings[] = {
        {"<-->", Tok::Equiv}, {"-->", Tok::Implies}, {"<->", Tok::Equiv}, {"<=>", Tok::Equiv},
        {"->", Tok::Implies}, {"=>", Tok::Implies},  {"&&", Tok::And},    {"||", Tok::Or},
        {"/\\", Tok::And},    {"\\/", Tok::Or},      {"[]", Tok::Always}, {"<>", Tok::Eventually},
        {"()", Tok::Next},    {"!", Tok::Not},       {"~", Tok::Not},     {"&", Tok::And},
        {"|", Tok::Or},       {"^", Tok::Xor},       {"(", Tok::LParen},  {")", Tok::RParen},
        // Unicode (UTF-8).
        {"\xC2\xAC", Tok::Not},                  // ¬
        {"\xE2\x88\xA7", Tok::And},              // ∧
        {"\xE2\x88\xA8", Tok::Or},               // ∨
        {"\xE2\x8A\x95", Tok::Xor},              // ⊕
        {"\xE2\x86\x92", Tok::Implies},          // →
        {"\xE2\x87\x92", Tok::Implies},          // ⇒
        {"\xE2\x86\x94", Tok::Equiv},            // ↔
        {"\xE2\x87\x94", Tok::Equiv},            // ⇔
        {"\xE2\x96\xA1", Tok::Always},           // □
        {"\xE2\x97\xBB", Tok::Always},           // ◻
        {"\xE2\x97\x87", Tok::Eventually},       // ◇
        {"\xE2\x97\x8A", Tok::Eventually},       // ◊
        {"\xE2\x97\x8B", Tok::Next},             // ○
        {"\xE2\x97\xAF", Tok::Next},             // ◯
        {"\xF0\x9D\x92\xB0", Tok::WeakUntil},    // 𝒰 (the paper's "unless")
        {"\xE2\x8A\xA4", Tok::True},             // ⊤
        {"\xE2\x8A\xA5", Tok::False},            // ⊥
    };
    for (const Spelling& sp : kSpellings) {
      std::size_t n = std::strlen(sp.text);
      if (end_ - pos_ >= n && s_.compare(pos_, n, sp.text) == 0) {
        pos_ += n;
        t.kind = sp.kind;
        t.end = pos_;
        return t;
      }
    }
    char c = s_[pos_];
    if (c == '"') return quoted();
    if (c == '0' || c == '1') {
      if (pos_ + 1 >= end_ || !is_ident_char(s_[pos_ + 1])) {
        ++pos_;
        t.kind = c == '1' ? Tok::True : Tok::False;
        t.end = pos_;
        return t;
      }
    }
    if (is_ident_start(c)) return identifier();
    // An unknown character (one UTF-8 sequence).
    std::size_t n = 1;
    unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0xF0) n = 4;
    else if (u >= 0xE0) n = 3;
    else if (u >= 0xC0) n = 2;
    n = std::min(n, end_ - pos_);
    t.kind = Tok::Error;
    t.text = s_.substr(pos_, n);
    pos_ += n;
    t.end = pos_;
    return t;
  }

 private:
  void skip_space() {
    while (pos_ < end_ && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' ||
                           s_[pos_] == '\r')) {
      ++pos_;
    }
  }

  Token quoted() {
    Token t;
    t.begin = pos_;
    ++pos_;
    std::string name;
    while (pos_ < end_ && s_[pos_] != '"') {
      if (s_[pos_] == '\\' && pos_ + 1 < end_ && (s_[pos_ + 1] == '"' || s_[pos_ + 1] == '\\')) {
        ++pos_;
      }
      if (s_[pos_] == '\n') break;
      name += s_[pos_++];
    }
    if (pos_ >= end_ || s_[pos_] != '"') {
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

  Token identifier() {
    std::size_t start = pos_;
    while (pos_ < end_ && is_ident_char(s_[pos_])) ++pos_;
    std::string word = s_.substr(start, pos_ - start);
    Token t;
    t.begin = start;
    t.end = pos_;
    static const struct {
      const char* word;
      Tok kind;
    } kWords[] = {{"true", Tok::True},   {"false", Tok::False},        {"xor", Tok::Xor},
                  {"X", Tok::Next},      {"F", Tok::Eventually},       {"G", Tok::Always},
                  {"U", Tok::Until},     {"W", Tok::WeakUntil},        {"R", Tok::Release},
                  {"V", Tok::Release},   {"M", Tok::StrongRelease}};
    for (const auto& w : kWords) {
      if (word == w.word) {
        t.kind = w.kind;
        return t;
      }
    }
    // Spot's convention: a run of F/G/X letters, alone or glued to a name
    // that starts in lowercase, is a chain of prefix operators ("GFp0" is
    // "G F p0", "XF(a)" is "X F (a)").
    std::size_t k = 0;
    while (k < word.size() && (word[k] == 'F' || word[k] == 'G' || word[k] == 'X')) ++k;
    if (k > 0 && (k == word.size() || (word[k] >= 'a' && word[k] <= 'z') || word[k] == '_')) {
      for (std::size_t i = 1; i < k; ++i) {
        Token op;
        op.kind = word[i] == 'F' ? Tok::Eventually : word[i] == 'G' ? Tok::Always : Tok::Next;
        op.begin = start + i;
        op.end = start + i + 1;
        pending_.push_back(op);
      }
      if (k < word.size()) {
        Token ap;
        ap.kind = Tok::Ap;
        ap.begin = start + k;
        ap.end = pos_;
        ap.text = word.substr(k);
        pending_.push_back(ap);
      }
      t.kind = word[0] == 'F' ? Tok::Eventually : word[0] == 'G' ? Tok::Always : Tok::Next;
      t.end = start + 1;
      return t;
    }
    t.kind = Tok::Ap;
    t.text = std::move(word);
    return t;
  }

  const std::string& s_;
  std::size_t pos_;
  std::size_t end_;
  std::vector<Token> pending_;
};

struct ParseError {};

class Parser {
 public:
  Parser(const std::shared_ptr<const SourceFile>& file, std::size_t begin, std::size_t end,
         Diagnostics& diags, const ParseOptions& opt, std::vector<ApOccurrence>& aps)
      : file_(file), lex_(file->text(), begin, end), diags_(diags), opt_(opt), aps_(aps) {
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

  std::string found(const Token& t) const {
    if (t.kind == Tok::Ap) return "atomic proposition '" + t.text + "'";
    if (t.kind == Tok::Error) return "'" + t.text + "'";
    return describe(t.kind);
  }

  [[noreturn]] void fail(SourceRange r, const char* code, std::string msg) {
    diags_.error(code, std::move(r), std::move(msg));
    throw ParseError{};
  }

  void advance() {
    cur_ = lex_.next();
    if (cur_.kind == Tok::Error) {
      if (cur_.text.size() > 1 && (cur_.text[0] == 'u' || cur_.text[0] == 'e')) {
        fail(range(cur_), "bad-token", cur_.text);
      }
      std::string what = "unexpected character '" + cur_.text + "'";
      if (cur_.text == "{" || cur_.text == "[" || cur_.text == ";" || cur_.text == "*") {
        what += " (SERE/PSL operators are not supported)";
      }
      fail(range(cur_), "bad-token", what);
    }
  }

  // Binding strength of binary operators (0 = loosest).
  static int binary_level(Tok t) {
    switch (t) {
      case Tok::Implies:
      case Tok::Equiv: return 1;
      case Tok::Or: return 2;
      case Tok::Xor: return 3;
      case Tok::And: return 4;
      case Tok::Until:
      case Tok::WeakUntil:
      case Tok::Release:
      case Tok::StrongRelease: return 5;
      default: return -1;
    }
  }
  static bool right_assoc(int level) { return level == 1 || level == 5; }

  static Op binary_op(Tok t) {
    switch (t) {
      case Tok::Implies: return Op::Implies;
      case Tok::Equiv: return Op::Equiv;
      case Tok::Or: return Op::Or;
      case Tok::Xor: return Op::Xor;
      case Tok::And: return Op::And;
      case Tok::Until: return Op::Until;
      case Tok::WeakUntil: return Op::WeakUntil;
      case Tok::Release: return Op::Release;
      default: return Op::StrongRelease;
    }
  }

  void enter(const Token& at) {
    if (++depth_ > opt_.max_depth) {
      fail(range(at), "nesting-too-deep",
           "formula nested deeper than " + std::to_string(opt_.max_depth) + " levels");
    }
  }

  // Precedence climbing over binary operators of level > min_level.
  Formula parse_binary(int min_level) {
    Token start = cur_;
    enter(start);
    Formula lhs = parse_unary();
    for (;;) {
      int level = binary_level(cur_.kind);
      if (level < 0 || level < min_level) break;
      Tok op_tok = cur_.kind;
      advance();
      if (cur_.kind == Tok::End || cur_.kind == Tok::RParen || binary_level(cur_.kind) >= 0) {
        fail(range(cur_), "missing-operand",
             std::string("expected a formula after ") + describe(op_tok) + ", found " +
                 found(cur_));
      }
      Formula rhs = parse_binary(right_assoc(level) ? level : level + 1);
      if (op_tok == Tok::And || op_tok == Tok::Or) {
        // Collect a whole chain "a & b & c ..." before building the n-ary
        // node once: folding pairwise would cost quadratic time.
        std::vector<Formula> operands{std::move(lhs), std::move(rhs)};
        while (cur_.kind == op_tok) {
          advance();
          if (cur_.kind == Tok::End || cur_.kind == Tok::RParen || binary_level(cur_.kind) >= 0) {
            fail(range(cur_), "missing-operand",
                 std::string("expected a formula after ") + describe(op_tok) + ", found " +
                     found(cur_));
          }
          operands.push_back(parse_binary(level + 1));
        }
        lhs = Formula::multop(binary_op(op_tok), std::move(operands));
        continue;
      }
      lhs = Formula::binop(binary_op(op_tok), std::move(lhs), std::move(rhs));
    }
    --depth_;
    return lhs;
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
        if (cur_.kind == Tok::End || cur_.kind == Tok::RParen || binary_level(cur_.kind) >= 0) {
          fail(range(cur_), "missing-operand",
               std::string("expected a formula after ") + describe(t.kind) + ", found " +
                   found(cur_));
        }
        Formula sub = parse_unary();
        --depth_;
        Op op = t.kind == Tok::Not          ? Op::Not
                : t.kind == Tok::Next       ? Op::Next
                : t.kind == Tok::Eventually ? Op::Eventually
                                            : Op::Always;
        return Formula::unop(op, std::move(sub));
      }
      case Tok::LParen: {
        advance();
        if (cur_.kind == Tok::RParen) {
          fail(SourceRange{file_, t.begin, cur_.end}, "missing-operand",
               "empty parentheses: expected a formula");
        }
        Formula f = parse_binary(0);
        if (cur_.kind != Tok::RParen) {
          diags_.error("unbalanced-paren", range(cur_),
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
        return Formula::ap(t.text);
      }
      case Tok::End:
        fail(range(t), "missing-operand", "expected a formula, found end of formula");
      case Tok::RParen:
        fail(range(t), "unbalanced-paren", "unmatched ')'");
      default:
        fail(range(t), "missing-operand",
             std::string("expected a formula, found ") + found(t));
    }
  }

  std::shared_ptr<const SourceFile> file_;
  Lexer lex_;
  Diagnostics& diags_;
  const ParseOptions& opt_;
  std::vector<ApOccurrence>& aps_;
  Token cur_;
  std::uint32_t depth_ = 0;
};

}  // namespace

ParsedFormula parse_formula(const std::shared_ptr<const SourceFile>& file, std::size_t begin,
                            std::size_t end, Diagnostics& diags, const ParseOptions& opt) {
  ParsedFormula out;
  try {
    Parser p(file, begin, std::min(end, file->text().size()), diags, opt, out.aps);
    out.formula = p.parse_all();
    out.ok_ = true;
  } catch (const ParseError&) {
    out.formula = Formula::ff();
    out.ok_ = false;
  }
  return out;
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
