#include "frontend/spec_parse.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

#include "frontend/formula_print.h"

namespace ltlc::spec {

// Note [line structure]: the spec language is line-oriented.  A declaration
// starts in column 1; a line that starts with a blank continues the
// declaration above it.  The lexer turns each line end into one of two
// tokens, looking ahead past blank and comment-only lines:
//   DeclBreak  the next line starts a new declaration (or the file ends);
//   LineBreak  the next line is indented (a continuation).
// Block declarations (global, controller, simulation) read one property per
// LineBreak-separated line; one-line declarations treat LineBreak as a blank,
// so a long `robot` line may be split.  Error recovery skips to the next
// LineBreak (inside a block) or DeclBreak, never further, so every declaration
// is checked independently.  Within a matrix, LineBreak separates rows.

namespace {

enum class Tok : std::uint8_t {
  End,
  DeclBreak,
  LineBreak,
  Ident,
  Number,
  String,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Comma,
  Semicolon,
  Colon,
  Equals,
  Plus,
  Minus,
  Star,
  Less,
  LessEqual,
  Greater,
  GreaterEqual,
  Amp,
  Pipe,
  Bang,
  Error,
};

const char* describe(Tok t) {
  switch (t) {
    case Tok::End:
      return "end of file";
    case Tok::DeclBreak:
    case Tok::LineBreak:
      return "end of line";
    case Tok::Ident:
      return "identifier";
    case Tok::Number:
      return "number";
    case Tok::String:
      return "string";
    case Tok::LParen:
      return "'('";
    case Tok::RParen:
      return "')'";
    case Tok::LBracket:
      return "'['";
    case Tok::RBracket:
      return "']'";
    case Tok::Comma:
      return "','";
    case Tok::Semicolon:
      return "';'";
    case Tok::Colon:
      return "':'";
    case Tok::Equals:
      return "'='";
    case Tok::Plus:
      return "'+'";
    case Tok::Minus:
      return "'-'";
    case Tok::Star:
      return "'*'";
    case Tok::Less:
      return "'<'";
    case Tok::LessEqual:
      return "'<='";
    case Tok::Greater:
      return "'>'";
    case Tok::GreaterEqual:
      return "'>='";
    case Tok::Amp:
      return "'&'";
    case Tok::Pipe:
      return "'|'";
    case Tok::Bang:
      return "'!'";
    case Tok::Error:
      return "invalid character";
  }
  return "token";
}

struct Token {
  Tok kind = Tok::End;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string_view text;
};

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

class Lexer {
 public:
  explicit Lexer(const std::string& text) : s_(text) {}

  std::size_t position() const { return pos_; }
  /// Continues lexing at `pos`, which must be a line end or a line start.
  void seek(std::size_t pos, bool at_line_start) {
    pos_ = pos;
    at_line_start_ = at_line_start;
  }

  Token next() {
    if (at_line_start_) {
      at_line_start_ = false;
      Token t = line_start(pos_);
      if (t.kind != Tok::DeclBreak || pos_ != 0 || t.end != 0) return t;
    }
    for (;;) {
      while (pos_ < s_.size() && is_blank(s_[pos_])) ++pos_;
      if (pos_ < s_.size() && s_[pos_] == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      }
      if (pos_ >= s_.size()) return make(Tok::End, pos_, pos_);
      if (s_[pos_] == '\n') return line_start(pos_);
      break;
    }
    std::size_t b = pos_;
    char c = s_[pos_];
    if (is_ident_start(c)) {
      while (pos_ < s_.size() && is_ident_char(s_[pos_])) ++pos_;
      return make(Tok::Ident, b, pos_);
    }
    if (is_digit(c) || (c == '.' && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1]))) {
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
      if (pos_ < s_.size() && s_[pos_] == '.') {
        ++pos_;
        while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
      }
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
        std::size_t q = pos_ + 1;
        if (q < s_.size() && (s_[q] == '+' || s_[q] == '-')) ++q;
        if (q < s_.size() && is_digit(s_[q])) {
          pos_ = q;
          while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
        }
      }
      return make(Tok::Number, b, pos_);
    }
    if (c == '"') {
      ++pos_;
      while (pos_ < s_.size() && s_[pos_] != '"' && s_[pos_] != '\n') ++pos_;
      if (pos_ < s_.size() && s_[pos_] == '"') {
        ++pos_;
        return make(Tok::String, b, pos_);
      }
      return make(Tok::Error, b, pos_);  // unterminated string
    }
    auto two = [&](char second) { return pos_ + 1 < s_.size() && s_[pos_ + 1] == second; };
    switch (c) {
      case '(':
        return single(Tok::LParen);
      case ')':
        return single(Tok::RParen);
      case '[':
        return single(Tok::LBracket);
      case ']':
        return single(Tok::RBracket);
      case ',':
        return single(Tok::Comma);
      case ';':
        return single(Tok::Semicolon);
      case ':':
        return single(Tok::Colon);
      case '+':
        return single(Tok::Plus);
      case '-':
        return single(Tok::Minus);
      case '*':
        return single(Tok::Star);
      case '!':
        return single(Tok::Bang);
      case '=':
        if (two('=')) return pair(Tok::Equals);
        return single(Tok::Equals);
      case '<':
        if (two('=')) return pair(Tok::LessEqual);
        return single(Tok::Less);
      case '>':
        if (two('=')) return pair(Tok::GreaterEqual);
        return single(Tok::Greater);
      case '&':
        if (two('&')) return pair(Tok::Amp);
        return single(Tok::Amp);
      case '|':
        if (two('|')) return pair(Tok::Pipe);
        return single(Tok::Pipe);
      default:
        break;
    }
    // UTF-8 spellings of ≤ ≥ ¬ ∧ ∨ and the minus sign.
    static const struct {
      const char* text;
      Tok kind;
    } kUnicode[] = {{"\xE2\x89\xA4", Tok::LessEqual}, {"\xE2\x89\xA5", Tok::GreaterEqual},
                    {"\xC2\xAC", Tok::Bang},          {"\xE2\x88\xA7", Tok::Amp},
                    {"\xE2\x88\xA8", Tok::Pipe},      {"\xE2\x88\x92", Tok::Minus}};
    for (const auto& u : kUnicode) {
      std::size_t n = std::strlen(u.text);
      if (s_.compare(pos_, n, u.text) == 0) {
        pos_ += n;
        return make(u.kind, b, pos_);
      }
    }
    // One (possibly multi-byte, possibly invalid) character.
    std::size_t n = 1;
    unsigned char uc = static_cast<unsigned char>(c);
    if (uc >= 0xF0)
      n = 4;
    else if (uc >= 0xE0)
      n = 3;
    else if (uc >= 0xC0)
      n = 2;
    for (std::size_t i = 1; i < n; ++i) {
      if (pos_ + i >= s_.size() || (static_cast<unsigned char>(s_[pos_ + i]) & 0xC0) != 0x80) {
        n = i;
        break;
      }
    }
    pos_ += n;
    return make(Tok::Error, b, pos_);
  }

 private:
  Token make(Tok k, std::size_t b, std::size_t e) const {
    return {k, b, e, std::string_view(s_).substr(b, e - b)};
  }
  Token single(Tok k) {
    ++pos_;
    return make(k, pos_ - 1, pos_);
  }
  Token pair(Tok k) {
    pos_ += 2;
    return make(k, pos_ - 2, pos_);
  }

  // At a '\n' (or the start of the file): skips blank and comment-only lines
  // and classifies the next line.
  Token line_start(std::size_t nl) {
    std::size_t p = nl;
    if (p < s_.size() && s_[p] == '\n') ++p;
    for (;;) {
      std::size_t q = p;
      while (q < s_.size() && is_blank(s_[q])) ++q;
      if (q >= s_.size()) {
        pos_ = q;
        return make(Tok::DeclBreak, nl, nl);
      }
      if (s_[q] == '\n' || s_[q] == '#') {
        while (q < s_.size() && s_[q] != '\n') ++q;
        if (q >= s_.size()) {
          pos_ = q;
          return make(Tok::DeclBreak, nl, nl);
        }
        p = q + 1;
        continue;
      }
      pos_ = q;
      return make(q > p ? Tok::LineBreak : Tok::DeclBreak, nl, nl);
    }
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  bool at_line_start_ = true;
};

struct LineError {};

const std::vector<std::string>& top_keywords() {
  static const std::vector<std::string> k = {"task",       "workspace",   "robot",      "global",
                                             "controller", "observation", "simulation", "formula"};
  return k;
}

const std::vector<std::string>& global_keywords() {
  static const std::vector<std::string> k = {
      "navigation", "k", "lambda", "h", "saturation_distance", "gain", "eps1", "eps2", "eps3"};
  return k;
}

const std::vector<std::string>& controller_keywords() {
  static const std::vector<std::string> k = {"moves", "gain", "offset_scale", "A", "B"};
  return k;
}

const std::vector<std::string>& simulation_keywords() {
  static const std::vector<std::string> k = {"sampling_period", "horizon", "rtol", "atol",
                                             "goal_tolerance"};
  return k;
}

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string join_quoted(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += i + 1 == words.size() ? " or " : ", ";
    out += quote(words[i]);
  }
  return out;
}

class SpecParser {
 public:
  SpecParser(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
             const SpecParseOptions& opt)
      : file_(file), lex_(file->text()), diags_(diags), opt_(opt) {
    spec_.source = file;
    advance();
  }

  std::optional<Spec> run() {
    while (cur_.kind != Tok::End) {
      if (cur_.kind == Tok::DeclBreak) {
        advance();
        continue;
      }
      in_block_ = false;
      try {
        if (cur_.kind == Tok::LineBreak) {
          advance();
          fail(here(), "unexpected-indentation",
               "expected a declaration in column 1, found an indented line");
        }
        declaration();
      } catch (const LineError&) {
        recover(/*to_line=*/false);
      }
    }
    finish_missing_sections();
    const std::vector<ltl::ApOccurrence>* aps = formula_ok_ ? &aps_ : nullptr;
    Diagnostics semantic;
    check_spec(spec_, aps, semantic, opt_);
    // Declarations with syntax errors were dropped; do not report them again
    // as missing (see suppress()).
    // A dropped robot changes the size of the stacked state: matrix sizes
    // cannot be judged, the robot's own error is the one to report.
    for (const Diagnostic& d : semantic) {
      if (suppressed(d)) continue;
      if (!robot_names_with_errors_.empty() && d.code == "matrix-size") continue;
      diags_.add(d);
    }
    if (diags_.has_errors()) return std::nullopt;
    return std::move(spec_);
  }

 private:
  // A declaration of `name` had a syntax error and was dropped: semantic
  // diagnostics `code` located at `name` would only repeat it.
  void suppress(const char* code, const std::string& name) { suppressed_.emplace(code, name); }

  bool suppressed(const Diagnostic& d) const {
    if (!d.range.valid() || d.range.end > file_->text().size() || d.range.begin > d.range.end) {
      return false;
    }
    std::string_view text =
        std::string_view(file_->text()).substr(d.range.begin, d.range.end - d.range.begin);
    return suppressed_.count({d.code, std::string(text)}) > 0;
  }

  // ---- tokens ----
  void advance() {
    if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      prev_end_ = cur_.end;
    }
    cur_ = lex_.next();
  }

  // In one-line declarations and inside expressions, indented continuation
  // lines are white space.
  void skip_line_breaks() {
    while (cur_.kind == Tok::LineBreak) advance();
  }

  bool at_line_end() const {
    return cur_.kind == Tok::End || cur_.kind == Tok::DeclBreak ||
           (in_block_ && cur_.kind == Tok::LineBreak);
  }

  SourceRange range(const Token& t) const { return {file_, t.begin, t.end}; }
  SourceRange range(std::size_t b, std::size_t e) const { return {file_, b, e}; }
  SourceRange here() const { return range(cur_); }

  std::string found() const {
    switch (cur_.kind) {
      case Tok::Ident:
        return "identifier " + quote(cur_.text);
      case Tok::Number:
        return "number " + quote(cur_.text);
      case Tok::String:
        return "string " + std::string(cur_.text);
      case Tok::Error:
        if (!cur_.text.empty() && cur_.text[0] == '"') return "an unterminated string";
        return "invalid character " + quote(cur_.text);
      default:
        return describe(cur_.kind);
    }
  }

  [[noreturn]] void fail(SourceRange r, const char* code, std::string msg) {
    diags_.error(code, std::move(r), std::move(msg));
    throw LineError{};
  }

  [[noreturn]] void expected(const std::string& what) {
    const char* code = cur_.kind == Tok::Error ? "bad-character" : "unexpected-token";
    fail(here(), code, "expected " + what + ", found " + found());
  }

  void expect(Tok k, const std::string& what) {
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != k) expected(what);
    advance();
  }

  bool is_word(std::string_view w) const { return cur_.kind == Tok::Ident && cur_.text == w; }

  // Skips the rest of the current line (or declaration), balancing brackets.
  void recover(bool to_line) {
    int depth = 0;
    while (cur_.kind != Tok::End && cur_.kind != Tok::DeclBreak) {
      if (to_line && depth <= 0 && cur_.kind == Tok::LineBreak) break;
      if (cur_.kind == Tok::LBracket || cur_.kind == Tok::LParen) ++depth;
      if (cur_.kind == Tok::RBracket || cur_.kind == Tok::RParen) --depth;
      advance();
    }
  }

  // ---- numbers ----
  struct Num {
    double value = 0;
    SourceRange range;
  };

  // An optionally signed number.  `nan`/`inf` and overflowing literals are
  // `non-finite-number`.
  Num number(const std::string& what) {
    if (!in_block_) skip_line_breaks();
    std::size_t b = cur_.begin;
    bool neg = false;
    if (cur_.kind == Tok::Minus || cur_.kind == Tok::Plus) {
      neg = cur_.kind == Tok::Minus;
      advance();
    }
    if (cur_.kind == Tok::Ident) {
      std::string w(cur_.text);
      std::transform(w.begin(), w.end(), w.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      if (w == "nan" || w == "inf" || w == "infinity") {
        fail(range(b, cur_.end), "non-finite-number",
             "expected a finite number for " + what + ", found " + quote(cur_.text));
      }
    }
    if (cur_.kind != Tok::Number) expected("a number for " + what);
    std::string text(cur_.text);
    errno = 0;
    double v = std::strtod(text.c_str(), nullptr);
    SourceRange r = range(b, cur_.end);
    if (!std::isfinite(v)) {
      fail(r, "non-finite-number",
           "number " + quote(text) + " is too large (not a finite double) for " + what);
    }
    advance();
    return {neg ? -v : v, r};
  }

  Point point(const std::string& what, SourceRange& r) {
    if (!in_block_) skip_line_breaks();
    std::size_t b = cur_.begin;
    if (cur_.kind != Tok::LParen) expected("a point '(x, y)' for " + what);
    advance();
    Point p;
    p.x = number("the x coordinate of " + what).value;
    expect(Tok::Comma, "',' between the coordinates of " + what);
    p.y = number("the y coordinate of " + what).value;
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::RParen) expected("')' to close the point");
    r = range(b, cur_.end);
    advance();
    return p;
  }

  struct Name {
    std::string text;
    SourceRange range;
  };

  Name name(const std::string& what) {
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::Ident) expected(what);
    Name n{std::string(cur_.text), here()};
    advance();
    return n;
  }

  void end_of_declaration(const std::string& what) {
    skip_line_breaks();
    if (cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      expected("end of line after " + what);
    }
  }

  // ---- declarations ----
  void declaration() {
    if (cur_.kind != Tok::Ident) expected("a declaration (" + join_quoted(top_keywords()) + ")");
    Token kw = cur_;
    std::string_view w = cur_.text;
    if (w == "task") return task_decl();
    if (w == "workspace") return workspace_decl();
    if (w == "robot") return robot_decl();
    if (w == "global") return global_decl();
    if (w == "controller") return controller_decl();
    if (w == "observation") return observation_decl();
    if (w == "simulation") return simulation_decl();
    if (w == "formula") return formula_decl();
    Diagnostic& d = diags_.error(
        "unknown-keyword", range(kw),
        "unknown declaration " + quote(w) + "; expected " + join_quoted(top_keywords()));
    if (auto m = closest_match(w, top_keywords()))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    advance();
    throw LineError{};
  }

  bool once(SourceRange& first, const Token& kw, const char* what) {
    if (first.valid()) {
      diags_
          .error("duplicate-declaration", range(kw),
                 std::string("second '") + what + "' declaration")
          .notes.push_back({first, "first declared here"});
      return false;
    }
    first = range(kw);
    return true;
  }

  void task_decl() {
    Token kw = cur_;
    bool first = once(task_seen_, kw, "task");
    advance();
    skip_line_breaks();
    std::string n;
    SourceRange r = here();
    if (cur_.kind == Tok::Ident) {
      n = std::string(cur_.text);
    } else if (cur_.kind == Tok::String) {
      n = std::string(cur_.text.substr(1, cur_.text.size() - 2));
      if (n.empty()) fail(here(), "unexpected-token", "the task name must not be empty");
    } else {
      expected("a task name (an identifier or a \"quoted string\")");
    }
    advance();
    end_of_declaration("the task name");
    if (first) {
      spec_.name = n;
      spec_.name_range = r;
    }
  }

  void workspace_decl() {
    Token kw = cur_;
    bool first = once(workspace_seen_, kw, "workspace");
    advance();
    skip_line_breaks();
    if (is_word("disk")) advance();
    Workspace ws;
    ws.range = range(kw);
    SourceRange center_at, radius_at;
    static const std::vector<std::string> attrs = {"center", "radius"};
    for (skip_line_breaks(); cur_.kind == Tok::Ident; skip_line_breaks()) {
      Token a = cur_;
      if (a.text == "center" || a.text == "centre") {
        duplicate_attribute(center_at, a);
        advance();
        SourceRange pr;
        ws.center = point("the workspace centre", pr);
        ws.value_ranges.set("center", pr);
      } else if (a.text == "radius") {
        duplicate_attribute(radius_at, a);
        advance();
        Num n = number("the workspace radius");
        ws.radius = n.value;
        ws.value_ranges.set("radius", n.range);
      } else {
        unknown_attribute(a, "workspace", attrs);
      }
    }
    end_of_declaration("the workspace");
    if (!radius_at.valid()) {
      missing_attribute(kw, "workspace", "radius", "radius 1.5");
    }
    if (!center_at.valid()) ws.center = {0, 0};  // default: centred at the origin
    if (first) spec_.workspace = ws;
  }

  void duplicate_attribute(SourceRange& first, const Token& a) {
    if (first.valid()) {
      diags_.error("duplicate-property", range(a), quote(a.text) + " given twice")
          .notes.push_back({first, "first given here"});
      throw LineError{};
    }
    first = range(a);
  }

  [[noreturn]] void unknown_attribute(const Token& a, const char* decl,
                                      const std::vector<std::string>& attrs) {
    Diagnostic& d = diags_.error(
        "unknown-keyword", range(a),
        "unknown property " + quote(a.text) + " of " + decl + "; expected " + join_quoted(attrs));
    if (auto m = closest_match(a.text, attrs))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    if (std::find(top_keywords().begin(), top_keywords().end(), a.text) != top_keywords().end()) {
      d.notes.push_back({{}, "a declaration starts in column 1; remove the indentation"});
    }
    throw LineError{};
  }

  void missing_attribute(const Token& kw, const char* decl, const char* attr, const char* example) {
    diags_
        .error("missing-property", range(kw),
               std::string(decl) + " declaration has no '" + attr + "'")
        .notes.push_back({{}, std::string("add it, e.g. '") + example + "'"});
  }

  void robot_decl() {
    Token kw = cur_;
    advance();
    Name n = name("a robot name");
    try {
      robot_body(kw, n);
    } catch (const LineError&) {
      suppress("undeclared-robot", n.text);
      robot_names_with_errors_.push_back(n.text);
      throw;
    }
  }

  void robot_body(const Token& kw, const Name& n) {
    Robot r;
    r.name = n.text;
    r.range = n.range;
    SourceRange radius_at, start_at, goal_at;
    static const std::vector<std::string> attrs = {"radius", "start", "goal"};
    for (skip_line_breaks(); cur_.kind == Tok::Ident; skip_line_breaks()) {
      Token a = cur_;
      if (a.text == "radius") {
        duplicate_attribute(radius_at, a);
        advance();
        Num v = number("the radius of robot " + quote(r.name));
        r.radius = v.value;
        r.radius_range = v.range;
      } else if (a.text == "start") {
        duplicate_attribute(start_at, a);
        advance();
        r.start = point("the start of robot " + quote(r.name), r.start_range);
      } else if (a.text == "goal") {
        duplicate_attribute(goal_at, a);
        advance();
        r.goal = point("the goal of robot " + quote(r.name), r.goal_range);
      } else {
        unknown_attribute(a, "robot", attrs);
      }
    }
    end_of_declaration("the robot");
    bool ok = true;
    if (!radius_at.valid()) ok = false, missing_attribute(kw, "robot", "radius", "radius 0.05");
    if (!start_at.valid()) ok = false, missing_attribute(kw, "robot", "start", "start (-1.1, 0.1)");
    if (!goal_at.valid()) ok = false, missing_attribute(kw, "robot", "goal", "goal (0.9, 0.1)");
    if (spec_.robots.size() >= opt_.max_robots) {
      if (!too_many_robots_reported_) {
        diags_.error("too-many-robots", n.range,
                     "more than " + std::to_string(opt_.max_robots) + " robots");
        too_many_robots_reported_ = true;
      }
      return;
    }
    if (ok) {
      spec_.robots.push_back(std::move(r));
    } else {
      suppress("undeclared-robot", n.text);
      robot_names_with_errors_.push_back(n.text);
    }
  }

  void add_predicate(const Name& n, Role role) {
    spec_.predicates.push_back({n.text, role, n.range});
  }

  // Reads the block of indented property lines after a block declaration's
  // header.  `prop` handles one line whose first token is `cur_`.
  template <class Fn>
  void block(Fn prop) {
    skip_to_block_start();
    in_block_ = true;
    while (cur_.kind == Tok::LineBreak) {
      advance();
      try {
        prop();
        if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
          expected("end of line");
        }
      } catch (const LineError&) {
        recover(/*to_line=*/true);
      }
    }
    in_block_ = false;
  }

  // After a block header: the header must end at the line end.
  void skip_to_block_start() {
    if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      try {
        expected("end of line (the properties follow on indented lines)");
      } catch (const LineError&) {
        // Skip the rest of the header line only; the block still follows.
        while (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak &&
               cur_.kind != Tok::End) {
          advance();
        }
      }
    }
  }

  Token property_key(const std::vector<std::string>& keys, const char* decl) {
    if (cur_.kind != Tok::Ident) expected(std::string("a property of ") + decl);
    Token k = cur_;
    if (std::find(keys.begin(), keys.end(), k.text) == keys.end()) unknown_attribute(k, decl, keys);
    advance();
    if (cur_.kind == Tok::Equals) advance();
    return k;
  }

  struct SeenProps {
    std::vector<std::pair<std::string, SourceRange>> seen;
    void mark(SpecParser& p, const Token& k) {
      for (auto& [name, r] : seen) {
        if (name == k.text) {
          p.diags_.error("duplicate-property", p.range(k), quote(k.text) + " given twice")
              .notes.push_back({r, "first given here"});
          throw LineError{};
        }
      }
      seen.emplace_back(std::string(k.text), p.range(k));
    }
  };

  void global_decl() {
    Token kw = cur_;
    advance();
    skip_line_breaks();
    Name n = name("the global predicate's name");
    add_predicate(n, Role::Global);
    bool first = !global_seen_.valid();
    if (first) global_seen_ = n.range;
    GlobalController g;
    g.predicate = n.text;
    g.range = n.range;
    SeenProps seen;
    block([&] {
      Token k = property_key(global_keywords(), "the global controller");
      seen.mark(*this, k);
      std::string what = quote(k.text) + " of the global controller";
      if (k.text == "navigation") {
        Name kind = name("a navigation-function kind ('normalized', 'printed' or 'pairwise')");
        auto nk = navigation_kind_from_string(kind.text);
        if (!nk) {
          static const std::vector<std::string> kinds = {"normalized", "printed", "pairwise"};
          Diagnostic& d = diags_.error("unknown-keyword", kind.range,
                                       "unknown navigation-function kind " + quote(kind.text) +
                                           "; expected " + join_quoted(kinds));
          if (auto m = closest_match(kind.text, kinds)) {
            d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
          }
          throw LineError{};
        }
        g.kind = *nk;
        g.value_ranges.set("navigation", kind.range);
        return;
      }
      Num v = number(what);
      g.value_ranges.set(k.text, v.range);
      if (k.text == "k")
        g.k = v.value;
      else if (k.text == "lambda")
        g.lambda = v.value;
      else if (k.text == "h")
        g.h = v.value;
      else if (k.text == "saturation_distance")
        g.saturation_distance = v.value;
      else if (k.text == "gain")
        g.gain = v.value;
      else if (k.text == "eps1")
        g.eps1 = v.value;
      else if (k.text == "eps2")
        g.eps2 = v.value;
      else if (k.text == "eps3")
        g.eps3 = v.value;
    });
    (void)kw;
    if (first) spec_.global = g;
  }

  void simulation_decl() {
    Token kw = cur_;
    bool first = once(sim_seen_, kw, "simulation");
    advance();
    SimulationSettings s;
    s.range = range(kw);
    SeenProps seen;
    block([&] {
      Token k = property_key(simulation_keywords(), "simulation");
      seen.mark(*this, k);
      Num v = number(quote(k.text) + " of the simulation");
      s.value_ranges.set(k.text, v.range);
      if (k.text == "sampling_period")
        s.sampling_period = v.value;
      else if (k.text == "horizon")
        s.horizon = v.value;
      else if (k.text == "rtol")
        s.rtol = v.value;
      else if (k.text == "atol")
        s.atol = v.value;
      else if (k.text == "goal_tolerance")
        s.goal_tolerance = v.value;
    });
    if (first) spec_.sim = s;
  }

  // A matrix `[ r11 r12 ...; r21 ... ]`; rows are separated by ';' or line ends.
  std::vector<std::vector<double>> matrix(const std::string& what, SourceRange& r,
                                          std::vector<SourceRange>& row_ranges) {
    if (cur_.kind != Tok::LBracket) expected("'[' to start " + what);
    std::size_t b = cur_.begin;
    Token open = cur_;
    advance();
    std::vector<std::vector<double>> rows(1);
    row_ranges.assign(1, SourceRange{});
    for (;;) {
      if (cur_.kind == Tok::RBracket) break;
      if (cur_.kind == Tok::Semicolon || cur_.kind == Tok::LineBreak) {
        if (!rows.back().empty()) {
          rows.emplace_back();
          row_ranges.emplace_back();
        }
        advance();
        continue;
      }
      if (cur_.kind == Tok::Comma) {
        advance();
        continue;
      }
      if (cur_.kind == Tok::DeclBreak || cur_.kind == Tok::End) {
        diags_
            .error("unexpected-token", here(),
                   "expected ']' to close " + what + ", found " + found())
            .notes.push_back({range(open), "'[' opened here"});
        throw LineError{};
      }
      if (cur_.kind != Tok::Number && cur_.kind != Tok::Minus && cur_.kind != Tok::Plus &&
          !(cur_.kind == Tok::Ident && is_non_finite_word())) {
        diags_
            .error(cur_.kind == Tok::Error ? "bad-character" : "unexpected-token", here(),
                   "expected a number or ']' in " + what + ", found " + found())
            .notes.push_back({range(open), "'[' opened here"});
        throw LineError{};
      }
      Num v = number("an entry of " + what);
      rows.back().push_back(v.value);
      SourceRange& rr = row_ranges.back();
      rr = rr.valid() ? range(rr.begin, v.range.end) : v.range;
    }
    r = range(b, cur_.end);
    advance();
    if (rows.back().empty()) {
      rows.pop_back();
      row_ranges.pop_back();
    }
    return rows;
  }

  void controller_decl() {
    advance();
    skip_line_breaks();
    Name n = name("the controller predicate's name");
    add_predicate(n, Role::Controller);
    ControllerLaw law;
    law.predicate = n.text;
    law.range = n.range;
    SeenProps seen;
    bool has_matrix = false;
    SourceRange first_equation;
    bool law_line = false, law_failed = false;
    block([&] {
      law_line = false;
      try {
        controller_line(law, seen, has_matrix, first_equation, law_line);
      } catch (const LineError&) {
        if (law_line) law_failed = true;
        throw;
      }
    });
    if (law_failed) {
      // The law itself had syntax errors: drop it, and do not report it as missing.
      suppress("missing-law", law.predicate);
      return;
    }
    spec_.controllers.push_back(std::move(law));
  }

  void controller_line(ControllerLaw& law, SeenProps& seen, bool& has_matrix,
                       SourceRange& first_equation, bool& law_line) {
    {
      // An equation line starts with a coordinate, a number or a sign.
      bool equation_line = cur_.kind == Tok::Number || cur_.kind == Tok::Minus ||
                           cur_.kind == Tok::Plus ||
                           ((is_word("x") || is_word("y")) && peek_is_lparen());
      if (equation_line) {
        law_line = true;
        Equation e = equation();
        if (has_matrix) {
          fail(e.range, "mixed-law-forms",
               "controller " + quote(law.predicate) +
                   " mixes equations with matrices; give either A and B or equations");
        }
        if (!first_equation.valid()) first_equation = e.range;
        law.equations.push_back(std::move(e));
        law.form = LawForm::Equations;
        return;
      }
      Token k = property_key(controller_keywords(), "a controller");
      seen.mark(*this, k);
      std::string what = quote(k.text) + " of controller " + quote(law.predicate);
      if (k.text == "moves") {
        while (cur_.kind == Tok::Ident || cur_.kind == Tok::Comma) {
          if (cur_.kind == Tok::Ident) law.moves.push_back({std::string(cur_.text), 0, here()});
          advance();
        }
        if (law.moves.empty()) expected("the names of the robots the controller moves");
        law.value_ranges.set("moves", range(k.begin, prev_end_));
      } else if (k.text == "gain") {
        Num v = number(what);
        law.gain = v.value;
        law.value_ranges.set("gain", v.range);
      } else if (k.text == "offset_scale") {
        Num v = number(what);
        law.offset_scale = v.value;
        law.value_ranges.set("offset_scale", v.range);
      } else if (k.text == "A" || k.text == "B") {
        if (first_equation.valid()) {
          diags_
              .error("mixed-law-forms", range(k),
                     "controller " + quote(law.predicate) +
                         " mixes matrices with equations; give either A and B or equations")
              .notes.push_back({first_equation, "first equation here"});
          throw LineError{};
        }
        SourceRange mr;
        std::vector<SourceRange> row_ranges;
        law_line = true;
        auto rows = matrix("matrix " + what, mr, row_ranges);
        has_matrix = true;
        law.form = LawForm::Matrix;
        if (k.text == "A") {
          std::size_t cols = rows.empty() ? 0 : rows[0].size();
          for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].size() != cols) {
              fail(row_ranges[i], "matrix-size",
                   "row " + std::to_string(i + 1) + " of A has " + std::to_string(rows[i].size()) +
                       " entries, row 1 has " + std::to_string(cols));
            }
          }
          law.matrix_rows = rows.size();
          law.matrix_cols = cols;
          law.a.clear();
          for (auto& row : rows) law.a.insert(law.a.end(), row.begin(), row.end());
          law.a_range = mr;
          law.a_row_ranges = row_ranges;
        } else {
          // B is a row or a column vector.
          law.b.clear();
          bool column = std::all_of(rows.begin(), rows.end(),
                                    [](const std::vector<double>& row) { return row.size() == 1; });
          if (rows.size() > 1 && !column) {
            fail(mr, "matrix-size", "B must be a vector (one row, or one entry per row)");
          }
          for (auto& row : rows) law.b.insert(law.b.end(), row.begin(), row.end());
          law.b_range = mr;
        }
      }
    }
  }

  bool peek_is_lparen() {
    // One token of lookahead without consuming: re-lex from the current end.
    Lexer copy = lex_;
    Token t = copy.next();
    return t.kind == Tok::LParen;
  }

  // `x(R)` / `y(R)` at cur_.
  CoordinateRef coordinate() {
    CoordinateRef c;
    c.axis = cur_.text == "x" ? Axis::X : Axis::Y;
    std::size_t b = cur_.begin;
    advance();
    expect(Tok::LParen, "'(' after the coordinate name");
    Name r = name("a robot name");
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::RParen) expected("')' after the robot name");
    c.robot = {r.text, 0, r.range};
    coordinate_end_ = cur_.end;
    coordinate_begin_ = b;
    advance();
    return c;
  }

  // A linear expression over coordinates: ±[number[*]] coord | ±number ...
  template <class Term, class VarFn>
  void linear(std::vector<Term>& terms, double& constant, double sign, VarFn var,
              const std::string& what) {
    bool first = true;
    for (;;) {
      if (!in_block_) skip_line_breaks();
      double s = sign;
      if (cur_.kind == Tok::Plus || cur_.kind == Tok::Minus) {
        if (cur_.kind == Tok::Minus) s = -s;
        advance();
        if (!in_block_) skip_line_breaks();
      } else if (!first) {
        return;
      }
      first = false;
      double coeff = 1;
      bool have_number = false;
      if (cur_.kind == Tok::Number || (cur_.kind == Tok::Ident && is_non_finite_word())) {
        coeff = number("a coefficient").value;
        have_number = true;
        if (!in_block_) skip_line_breaks();
        if (cur_.kind == Tok::Star) {
          advance();
          if (!in_block_) skip_line_breaks();
          if (cur_.kind != Tok::Ident) expected("a coordinate after '*'");
        }
      }
      if (cur_.kind == Tok::Ident) {
        Term t;
        t.coefficient = s * coeff;
        if (!var(t)) expected(what);
        terms.push_back(std::move(t));
      } else if (have_number) {
        constant += s * coeff;
      } else {
        expected(what);
      }
    }
  }

  bool is_non_finite_word() const {
    std::string w(cur_.text);
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    return w == "nan" || w == "inf" || w == "infinity";
  }

  Equation equation() {
    Equation e;
    std::size_t b = cur_.begin;
    auto var = [&](Equation::Term& t) {
      if (!(is_word("x") || is_word("y"))) return false;
      t.coordinate = coordinate();
      return true;
    };
    const std::string what = "a coordinate 'x(R)' or 'y(R)' or a number";
    linear(e.terms, e.constant, 1.0, var, what);
    if (e.terms.empty()) {
      fail(range(b, cur_.begin), "equation-without-coordinate",
           "the left-hand side of an equation must start with the coordinate it drives");
    }
    if (cur_.kind != Tok::Equals) expected("'=' in the equation");
    advance();
    linear(e.terms, e.constant, -1.0, var, what);
    e.driven = 0;
    e.range = range(b, std::max(prev_end_, b + 1));
    return e;
  }

  // ---- observers ----
  struct Depth {
    SpecParser& p;
    explicit Depth(SpecParser& parser, const Token& at) : p(parser) {
      if (++p.depth_ > p.opt_.max_depth) {
        --p.depth_;
        p.fail(p.range(at), "nesting-too-deep",
               "observer expression nested deeper than " + std::to_string(p.opt_.max_depth) +
                   " levels");
      }
    }
    ~Depth() { --p.depth_; }
  };

  void observation_decl() {
    advance();
    skip_line_breaks();
    Name n = name("the observation predicate's name");
    add_predicate(n, Role::Observation);
    skip_line_breaks();
    if (cur_.kind == Tok::DeclBreak || cur_.kind == Tok::End) return;  // no observer: check_spec
    expect(Tok::Colon, "':' and the observer (e.g. 'x(R1) - x(R4) >= 0.3')");
    Observer o;
    o.predicate = n.text;
    o.range = n.range;
    depth_ = 0;
    try {
      o.expr = observer_or();
      end_of_declaration("the observer");
    } catch (const LineError&) {
      suppress("missing-observer", n.text);
      throw;
    }
    spec_.observers.push_back(std::move(o));
  }

  ObserverExpr observer_or() {
    Depth d(*this, cur_);
    std::size_t b = cur_.begin;
    ObserverExpr first = observer_and();
    skip_line_breaks();
    if (cur_.kind != Tok::Pipe) return first;
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::Or;
    e.children.push_back(std::move(first));
    while (cur_.kind == Tok::Pipe) {
      advance();
      e.children.push_back(observer_and());
      skip_line_breaks();
    }
    e.range = range(b, e.children.back().range.end);
    return e;
  }

  ObserverExpr observer_and() {
    std::size_t b = cur_.begin;
    ObserverExpr first = observer_unary();
    skip_line_breaks();
    if (cur_.kind != Tok::Amp) return first;
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::And;
    e.children.push_back(std::move(first));
    while (cur_.kind == Tok::Amp) {
      advance();
      e.children.push_back(observer_unary());
      skip_line_breaks();
    }
    e.range = range(b, e.children.back().range.end);
    return e;
  }

  ObserverExpr observer_unary() {
    skip_line_breaks();
    Token t = cur_;
    if (t.kind == Tok::Bang) {
      Depth d(*this, t);
      advance();
      ObserverExpr e;
      e.kind = ObserverExpr::Kind::Not;
      e.children.push_back(observer_unary());
      e.range = range(t.begin, e.children.back().range.end);
      return e;
    }
    if (t.kind == Tok::LParen) {
      Depth d(*this, t);
      advance();
      ObserverExpr e = observer_or();
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) {
        diags_
            .error(cur_.kind == Tok::Error ? "bad-character" : "unexpected-token", here(),
                   "expected ')' to close the '(', found " + found())
            .notes.push_back({range(t), "'(' opened here"});
        throw LineError{};
      }
      e.range = range(t.begin, cur_.end);
      advance();
      return e;
    }
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::Constraint;
    e.constraint = constraint();
    e.range = e.constraint.range;
    return e;
  }

  Constraint constraint() {
    Constraint c;
    std::size_t b = cur_.begin;
    const std::string what =
        "an observer quantity (x(R), y(R), dist(R, S), dist(R, (x, y)), timer(c)) or a number";
    auto var = [&](Constraint::Term& t) { return variable(t.variable); };
    linear(c.terms, c.constant, 1.0, var, what);
    skip_line_breaks();
    switch (cur_.kind) {
      case Tok::Less:
        c.op = Comparison::Less;
        break;
      case Tok::LessEqual:
        c.op = Comparison::LessEqual;
        break;
      case Tok::Greater:
        c.op = Comparison::Greater;
        break;
      case Tok::GreaterEqual:
        c.op = Comparison::GreaterEqual;
        break;
      case Tok::Equals:
        fail(here(), "unexpected-token",
             "equality is not an observer comparison (it almost never holds for real numbers); "
             "use '<', '<=', '>' or '>='");
      default:
        expected("a comparison ('<', '<=', '>' or '>=')");
    }
    advance();
    linear(c.terms, c.constant, -1.0, var, what);
    std::size_t e = prev_end_;
    c.range = range(b, std::max(e, b + 1));
    if (c.terms.empty()) {
      fail(c.range, "constant-observer",
           "this comparison has no observer quantity (x(R), y(R), dist, timer); it is constant");
    }
    return c;
  }

  bool variable(Variable& v) {
    if (cur_.kind != Tok::Ident) return false;
    std::size_t b = cur_.begin;
    if ((is_word("x") || is_word("y")) && peek_is_lparen()) {
      v.kind = Variable::Kind::Coordinate;
      v.coordinate = coordinate();
      v.range = range(coordinate_begin_, coordinate_end_);
      return true;
    }
    if (is_word("dist") && peek_is_lparen()) {
      advance();
      advance();  // '('
      Name r = name("a robot name");
      v.coordinate.robot = {r.text, 0, r.range};
      expect(Tok::Comma, "',' between the arguments of dist");
      skip_line_breaks();
      if (cur_.kind == Tok::LParen) {
        v.kind = Variable::Kind::PointDistance;
        SourceRange pr;
        v.point = point("the point of dist", pr);
      } else {
        Name o = name("a robot name or a point '(x, y)'");
        v.kind = Variable::Kind::RobotDistance;
        v.other = {o.text, 0, o.range};
      }
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) expected("')' to close dist(...)");
      v.range = range(b, cur_.end);
      advance();
      return true;
    }
    if (is_word("timer") && peek_is_lparen()) {
      advance();
      advance();
      Name c = name("a controller predicate's name");
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) expected("')' to close timer(...)");
      v.kind = Variable::Kind::Timer;
      v.controller = c.text;
      v.range = c.range;
      advance();
      return true;
    }
    static const std::vector<std::string> fns = {"x", "y", "dist", "timer"};
    Diagnostic& d = diags_.error("unknown-keyword", here(),
                                 "unknown observer quantity " + quote(cur_.text) +
                                     "; expected x(R), y(R), dist(R, S), dist(R, (x, y)) or "
                                     "timer(c)");
    if (auto m = closest_match(cur_.text, fns))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    throw LineError{};
  }

  // ---- formula ----
  // The formula is the rest of the declaration (with its indented continuation
  // lines), parsed by ltl::parse_formula over that byte range so that formula
  // diagnostics point into the spec.  Comments inside are blanked in a shadow
  // copy of the text of the same length (so offsets are unchanged).
  void formula_decl() {
    Token kw = cur_;
    bool first = once(formula_seen_, kw, "formula");
    const std::string& s = file_->text();
    std::size_t p = kw.end;
    std::size_t content_end = p;
    std::string shadow;
    bool in_quote = false;
    while (p < s.size()) {
      char c = s[p];
      if (c == '\n') {
        in_quote = false;
        // Continue if the next non-blank, non-comment line is indented.
        std::size_t q = p + 1;
        bool cont = false;
        for (;;) {
          std::size_t r = q;
          while (r < s.size() && is_blank(s[r])) ++r;
          if (r >= s.size()) break;
          if (s[r] == '\n' || s[r] == '#') {
            while (r < s.size() && s[r] != '\n') ++r;
            if (r >= s.size()) break;
            q = r + 1;
            continue;
          }
          cont = r > q;
          break;
        }
        if (!cont) break;
        ++p;
        continue;
      }
      if (c == '"') in_quote = !in_quote;
      if (c == '#' && !in_quote) {
        if (shadow.empty()) shadow = s;
        while (p < s.size() && s[p] != '\n') shadow[p++] = ' ';
        continue;
      }
      if (!is_blank(c)) content_end = p + 1;
      ++p;
    }
    // Continue lexing at the line end that closes the formula.
    std::size_t stop = p;
    lex_.seek(stop, stop == 0);
    advance();
    std::size_t begin = kw.end;
    while (begin < content_end && is_blank(s[begin])) ++begin;
    if (!first) return;
    spec_.formula_range = range(begin, content_end);
    if (begin >= content_end) {
      diags_.error("empty-formula", range(kw), "expected a formula after 'formula'");
      return;
    }
    spec_.formula_text = s.substr(begin, content_end - begin);
    std::shared_ptr<const SourceFile> src = file_;
    if (!shadow.empty()) src = std::make_shared<const SourceFile>(file_->name(), std::move(shadow));
    Diagnostics fd;
    ltl::ParseOptions po;
    po.max_depth = opt_.max_formula_depth;
    ltl::ParsedFormula pf = ltl::parse_formula(src, begin, content_end, fd, po);
    for (Diagnostic d : fd) {
      if (d.range.valid()) d.range.file = file_;
      for (Note& n : d.notes) {
        if (n.range.valid()) n.range.file = file_;
      }
      diags_.add(std::move(d));
    }
    if (!pf.ok()) return;
    spec_.formula = pf.formula;
    aps_ = std::move(pf.aps);
    for (ltl::ApOccurrence& a : aps_) a.range.file = file_;
    formula_ok_ = true;
  }

  void finish_missing_sections() {
    SourceRange start{file_, 0, 0};
    auto missing = [&](const char* what, const char* example) {
      diags_
          .error("missing-section", start,
                 std::string("the spec has no '") + what + "' declaration")
          .notes.push_back({{}, std::string("add one, e.g. '") + example + "'"});
    };
    if (!task_seen_.valid()) missing("task", "task my_task");
    if (!workspace_seen_.valid()) missing("workspace", "workspace center (0, 0) radius 1.5");
    if (spec_.robots.empty() && robot_names_with_errors_.empty()) {
      missing("robot", "robot R1 radius 0.05 start (-1, 0) goal (1, 0)");
    }
    if (!formula_seen_.valid()) missing("formula", "formula G g & (p1 W p2)");
  }

  std::shared_ptr<const SourceFile> file_;
  Lexer lex_;
  Diagnostics& diags_;
  const SpecParseOptions& opt_;
  Token cur_;
  bool in_block_ = false;
  std::uint32_t depth_ = 0;
  std::size_t prev_end_ = 0;
  std::size_t coordinate_begin_ = 0, coordinate_end_ = 0;
  Spec spec_;
  SourceRange task_seen_, workspace_seen_, sim_seen_, formula_seen_, global_seen_;
  std::vector<std::string> robot_names_with_errors_;
  std::set<std::pair<std::string, std::string>> suppressed_;
  bool too_many_robots_reported_ = false;
  std::vector<ltl::ApOccurrence> aps_;
  bool formula_ok_ = false;
};

}  // namespace

std::optional<Spec> parse_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                               const SpecParseOptions& opt) {
  if (!file) throw InvalidArgument("parse_spec: null file");
  SpecParser p(file, diags, opt);
  return p.run();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal-string-alignment distance (Levenshtein plus adjacent
  // transpositions, so "pd41" is one edit from "pd14").  Inputs are
  // identifiers; cap them so that a pathological 1 MB name stays cheap.
  if (a.size() > 64) a = a.substr(0, 64);
  if (b.size() > 64) b = b.substr(0, 64);
  const std::size_t n = b.size();
  std::vector<std::size_t> prev2(n + 1), prev(n + 1), cur(n + 1);
  for (std::size_t j = 0; j <= n; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
    }
    prev2.swap(prev);
    prev.swap(cur);
  }
  return prev[n];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = 0;
  for (const std::string& c : candidates) {
    if (c == word) continue;
    std::size_t d = edit_distance(word, c);
    std::size_t limit = std::max<std::size_t>(1, std::min(word.size(), c.size()) / 3);
    if (d <= limit && d < std::max(word.size(), c.size()) && (!best || d < best_d)) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

// ---- semantic checks ----

namespace {

std::string num(double v) { return format_number(v); }

class Checker {
 public:
  // Note [checker indexes]: names are looked up through maps (first
  // declaration wins) so that the checks stay O(n log n) on inputs with
  // tens of thousands of declarations or references (fuzzers make those).
  Checker(Spec& spec, Diagnostics& diags, const SpecParseOptions& opt)
      : spec_(spec), diags_(diags), opt_(opt) {
    for (std::size_t i = 0; i < spec_.robots.size(); ++i) robots_.emplace(spec_.robots[i].name, i);
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      predicates_.emplace(spec_.predicates[i].name, i);
    }
    for (std::size_t i = 0; i < spec_.controllers.size(); ++i) {
      controllers_.emplace(spec_.controllers[i].predicate, i);
    }
  }

  void run(const std::vector<ltl::ApOccurrence>* aps) {
    check_numbers();
    check_workspace();
    check_robots();
    check_predicates();
    check_global();
    check_controllers();
    check_observers();
    check_simulation();
    if (aps) check_formula(*aps);
  }

 private:
  // Every diagnostic gets a location: an element built without a range (a
  // default, a field missing from JSON) is reported at the start of the file.
  SourceRange located(const SourceRange& r) const {
    if (r.valid()) return r;
    return SourceRange{first_file(), 0, 0};
  }

  Diagnostic& error(const char* code, const SourceRange& r, std::string msg) {
    return diags_.error(code, located(r), std::move(msg));
  }

  void finite(double v, const SourceRange& r, const std::string& what) {
    if (!std::isfinite(v)) {
      error("non-finite-number", r, what + " is " + num(v) + "; expected a finite number");
    }
  }

  // NaN/inf can come from JSON (e.g. 1e999); the text parser rejects them earlier.
  void check_numbers() {
    const Workspace& w = spec_.workspace;
    if (has_workspace()) {
      finite(w.center.x, w.value_ranges.find("center", w.range), "the workspace centre");
      finite(w.center.y, w.value_ranges.find("center", w.range), "the workspace centre");
      finite(w.radius, w.value_ranges.find("radius", w.range), "the workspace radius");
    }
    for (const Robot& r : spec_.robots) {
      finite(r.radius, pick(r.radius_range, r.range), "the radius of robot '" + r.name + "'");
      finite(r.start.x, pick(r.start_range, r.range), "the start of robot '" + r.name + "'");
      finite(r.start.y, pick(r.start_range, r.range), "the start of robot '" + r.name + "'");
      finite(r.goal.x, pick(r.goal_range, r.range), "the goal of robot '" + r.name + "'");
      finite(r.goal.y, pick(r.goal_range, r.range), "the goal of robot '" + r.name + "'");
    }
    for (const ControllerLaw& c : spec_.controllers) {
      for (double v : c.a)
        finite(v, pick(c.a_range, c.range), "an entry of A of '" + c.predicate + "'");
      for (double v : c.b)
        finite(v, pick(c.b_range, c.range), "an entry of B of '" + c.predicate + "'");
      for (const Equation& e : c.equations) {
        finite(e.constant, pick(e.range, c.range), "a constant of an equation");
        for (const Equation::Term& t : e.terms) {
          finite(t.coefficient, pick(e.range, c.range), "a coefficient of an equation");
        }
      }
    }
  }

  static SourceRange pick(const SourceRange& a, const SourceRange& b) { return a.valid() ? a : b; }

  // A workspace without a range was not declared (or its declaration had a
  // syntax error): the reader has reported that already.
  bool has_workspace() const { return spec_.workspace.range.valid(); }

  void check_workspace() {
    const Workspace& w = spec_.workspace;
    if (!has_workspace()) return;
    if (std::isfinite(w.radius) && !(w.radius > 0)) {
      error("invalid-radius", w.value_ranges.find("radius", w.range),
            "the workspace radius is " + num(w.radius) + "; expected a positive number");
    }
  }

  bool usable_number(double v) const { return std::isfinite(v); }

  void check_robots() {
    const Workspace& w = spec_.workspace;
    bool ws_ok = has_workspace() && std::isfinite(w.radius) && w.radius > 0 &&
                 std::isfinite(w.center.x) && std::isfinite(w.center.y);
    for (std::size_t i = 0; i < spec_.robots.size(); ++i) {
      const Robot& r = spec_.robots[i];
      if (std::size_t j = robots_.at(r.name); j != i) {
        error("duplicate-robot", r.range, "robot '" + r.name + "' is declared twice")
            .notes.push_back({spec_.robots[j].range, "first declared here"});
      }
      if (std::isfinite(r.radius) && !(r.radius > 0)) {
        error(
            "invalid-radius", pick(r.radius_range, r.range),
            "robot '" + r.name + "' has radius " + num(r.radius) + "; expected a positive number");
      }
      if (!ws_ok || !std::isfinite(r.radius) || !(r.radius > 0)) continue;
      inside(r, r.start, r.start_range, "starts");
      inside(r, r.goal, r.goal_range, "has its goal");
    }
    overlaps(true);
    overlaps(false);
  }

  void inside(const Robot& r, Point p, const SourceRange& at, const char* verb) {
    const Workspace& w = spec_.workspace;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    double d = std::hypot(p.x - w.center.x, p.y - w.center.y);
    if (d + r.radius > w.radius) {
      error("outside-workspace", pick(at, r.range),
            "robot '" + r.name + "' " + verb + " outside the workspace: |(" + num(p.x) + ", " +
                num(p.y) + ") - (" + num(w.center.x) + ", " + num(w.center.y) + ")| + " +
                num(r.radius) + " = " + num(d + r.radius) + " > " + num(w.radius))
          .notes.push_back({w.value_ranges.find("radius", w.range), "workspace radius given here"});
    }
  }

  // Each robot is reported with the first earlier robot it overlaps, so the
  // number of diagnostics is at most the number of robots.
  void overlaps(bool start) {
    const auto& rs = spec_.robots;
    for (std::size_t j = 1; j < rs.size(); ++j) {
      const Robot& b = rs[j];
      Point pb = start ? b.start : b.goal;
      if (!std::isfinite(b.radius) || b.radius <= 0) continue;
      for (std::size_t i = 0; i < j; ++i) {
        const Robot& a = rs[i];
        if (!std::isfinite(a.radius) || a.radius <= 0 || a.name == b.name) continue;
        Point pa = start ? a.start : a.goal;
        double d = std::hypot(pa.x - pb.x, pa.y - pb.y);
        if (std::isfinite(d) && d < a.radius + b.radius) {
          error("robots-overlap", pick(start ? b.start_range : b.goal_range, b.range),
                "robots '" + a.name + "' and '" + b.name + "' overlap at their " +
                    (start ? "start" : "goal") + " positions: centre distance " + num(d) + " < " +
                    num(a.radius) + " + " + num(b.radius))
              .notes.push_back(
                  {pick(start ? a.start_range : a.goal_range, a.range),
                   "'" + a.name + "' " + (start ? "starts" : "has its goal") + " here"});
          break;
        }
      }
    }
  }

  void check_predicates() {
    std::vector<const Predicate*> globals;
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      const Predicate& p = spec_.predicates[i];
      if (std::size_t j = predicates_.at(p.name); j != i) {
        error("duplicate-predicate", p.range,
              "predicate '" + p.name + "' is declared twice (as " + to_string(p.role) +
                  ", first as " + to_string(spec_.predicates[j].role) + ")")
            .notes.push_back({spec_.predicates[j].range, "first declared here"});
        continue;
      }
      if (!ltl::is_plain_ap_name(p.name)) {
        Diagnostic& d = error("bad-predicate-name", p.range,
                              "'" + p.name +
                                  "' cannot be used as a predicate name: in a formula "
                                  "it reads as an operator or constant");
        d.notes.push_back({{},
                           "LTL reserves true, false, xor, X F G U W R M V, and splits names "
                           "like 'Gp' into 'G p'; choose another name"});
      }
      if (p.role == Role::Global) globals.push_back(&p);
    }
    if (globals.empty()) {
      error("missing-global", SourceRange{first_file(), 0, 0},
            "the spec declares no global predicate")
          .notes.push_back({{},
                            "add a global controller, e.g. 'global g' (paper Sec. II: every "
                            "task is □G ∧ φ)"});
    }
    for (std::size_t i = 1; i < globals.size(); ++i) {
      error("multiple-globals", globals[i]->range,
            "a second global predicate '" + globals[i]->name + "'; exactly one is allowed")
          .notes.push_back({globals[0]->range,
                            "the global predicate '" + globals[0]->name + "' is declared here"});
    }
  }

  std::shared_ptr<const SourceFile> first_file() const {
    if (spec_.source) return spec_.source;
    if (spec_.name_range.valid()) return spec_.name_range.file;
    if (spec_.workspace.range.valid()) return spec_.workspace.range.file;
    if (spec_.formula_range.valid()) return spec_.formula_range.file;
    for (const Predicate& p : spec_.predicates) {
      if (p.range.valid()) return p.range.file;
    }
    for (const Robot& r : spec_.robots) {
      if (r.range.valid()) return r.range.file;
    }
    return nullptr;
  }

  void positive(double v, const ParameterRanges& pr, const char* name, const SourceRange& fb,
                const std::string& owner) {
    if (!std::isfinite(v)) {
      error("non-finite-number", pr.find(name, fb),
            std::string("'") + name + "' of " + owner + " is " + num(v) +
                "; expected a finite number");
    } else if (!(v > 0)) {
      error("invalid-parameter", pr.find(name, fb),
            std::string("'") + name + "' of " + owner + " is " + num(v) +
                "; expected a positive number");
    }
  }

  void check_global() {
    GlobalController& g = spec_.global;
    if (g.predicate.empty()) return;  // missing-global reported
    const auto& pr = g.value_ranges;
    const std::string owner = "the global controller";
    positive(g.k, pr, "k", g.range, owner);
    if (std::isfinite(g.k) && g.k > 0 && g.k < 1) {
      error("invalid-parameter", pr.find("k", g.range),
            "'k' of the global controller is " + num(g.k) +
                "; the navigation-function exponent "
                "must be at least 1");
    }
    positive(g.lambda, pr, "lambda", g.range, owner);
    positive(g.h, pr, "h", g.range, owner);
    positive(g.saturation_distance, pr, "saturation_distance", g.range, owner);
    positive(g.gain, pr, "gain", g.range, owner);
    positive(g.eps1, pr, "eps1", g.range, owner);
    positive(g.eps2, pr, "eps2", g.range, owner);
    positive(g.eps3, pr, "eps3", g.range, owner);
    if (g.kind == NavigationKind::Normalized && std::isfinite(g.saturation_distance) &&
        g.saturation_distance > 0) {
      // β_s,ij = d_s² − (r_i + r_j)² must be positive (mrnf.md §5.2).
      for (std::size_t i = 0; i < spec_.robots.size(); ++i) {
        for (std::size_t j = i + 1; j < spec_.robots.size(); ++j) {
          double rr = spec_.robots[i].radius + spec_.robots[j].radius;
          if (std::isfinite(rr) && g.saturation_distance <= rr) {
            bool given = pr.find("saturation_distance", SourceRange{}).valid();
            error("invalid-parameter", pr.find("saturation_distance", g.range),
                  std::string(given ? "" : "the default ") + "'saturation_distance' " +
                      num(g.saturation_distance) + " must exceed the sum of the radii of robots '" +
                      spec_.robots[i].name + "' and '" + spec_.robots[j].name + "' (" + num(rr) +
                      ")")
                .notes.push_back({{},
                                  std::string("the saturated proximity divides by d_s² - "
                                              "(r_i + r_j)² (mrnf.md §5)") +
                                      (given ? ""
                                             : "; set 'saturation_distance' in the "
                                               "global block")});
            return;
          }
        }
      }
    }
  }

  bool resolve_robot(RobotRef& r, const char* context) {
    if (auto it = robots_.find(r.name); it != robots_.end()) {
      r.index = it->second;
      return true;
    }
    Diagnostic& d =
        error("undeclared-robot", r.range, "unknown robot '" + r.name + "' in " + context);
    std::vector<std::string> names;
    for (const auto& [name, i] : robots_) names.push_back(name);
    if (auto m = suggest(r.name, names)) {
      d.notes.push_back({spec_.robots[robots_.at(*m)].range, "did you mean '" + *m + "'?"});
    }
    return false;
  }

  void check_controllers() {
    const std::size_t n = spec_.dimension();
    // Every controller predicate has exactly one law entry.
    for (const Predicate& p : spec_.predicates) {
      if (p.role != Role::Controller) continue;
      if (!controllers_.count(p.name)) {
        error("missing-law", p.range, "controller '" + p.name + "' has no control law");
      }
    }
    for (ControllerLaw& c : spec_.controllers) {
      const std::string ctx = "controller '" + c.predicate + "'";
      c.row_coordinates.clear();
      c.rows_a.clear();
      c.rows_b.clear();
      positive(c.gain, c.value_ranges, "gain", c.range, ctx);
      finite(c.offset_scale, c.value_ranges.find("offset_scale", c.range),
             "'offset_scale' of " + ctx);
      bool moves_ok = !c.moves.empty();
      if (c.moves.empty()) {
        error("missing-property", c.range, ctx + " does not say which robots it moves")
            .notes.push_back({{}, "add an indented line such as 'moves R1 R2'"});
      }
      std::vector<bool> moved(spec_.robots.size(), false);
      for (std::size_t i = 0; i < c.moves.size(); ++i) {
        RobotRef& r = c.moves[i];
        bool dup = false;
        for (std::size_t j = 0; j < i; ++j) {
          if (c.moves[j].name == r.name) dup = true;
        }
        if (dup) {
          error("duplicate-robot", r.range, "robot '" + r.name + "' is listed twice in 'moves'");
          moves_ok = false;
          continue;
        }
        if (!resolve_robot(r, ("the 'moves' of " + ctx).c_str())) {
          moves_ok = false;
          continue;
        }
        moved[r.index] = true;
      }
      switch (c.form) {
        case LawForm::None:
          error("missing-law", c.range, ctx + " has no control law")
              .notes.push_back({{},
                                "give 'A [...]' and 'B [...]' over the stacked state (x1 y1 "
                                "x2 y2 ...), or equations such as 'x(R1) - x(R2) = 0.1'"});
          break;
        case LawForm::Matrix:
          if (moves_ok) matrix_law(c, moved, n);
          break;
        case LawForm::Equations:
          equation_law(c, moved, n, moves_ok);
          break;
      }
    }
  }

  void matrix_law(ControllerLaw& c, const std::vector<bool>& moved, std::size_t n) {
    const std::string ctx = "controller '" + c.predicate + "'";
    const std::size_t restricted = 2 * c.moves.size();
    if (c.a.empty() && c.matrix_rows == 0) {
      error("missing-law", c.range, ctx + " gives B but no matrix A");
      return;
    }
    if (c.b.empty()) {
      error("missing-law", c.range, ctx + " gives A but no offset vector B")
          .notes.push_back({{}, "add 'B [...]' (use zeros for no offset)"});
      return;
    }
    bool ok = true;
    if (c.matrix_cols != n) {
      error("matrix-size", pick(c.a_range, c.range),
            "A of " + ctx + " has " + std::to_string(c.matrix_cols) + " columns; expected " +
                std::to_string(n) + " (2 per robot: the stacked state x1 y1 ... of " +
                std::to_string(spec_.robots.size()) +
                (spec_.robots.size() == 1 ? " robot)" : " robots)"));
      ok = false;
    }
    if (c.matrix_rows != n && c.matrix_rows != restricted) {
      Diagnostic& d = error("matrix-size", pick(c.a_range, c.range),
                            "A of " + ctx + " has " + std::to_string(c.matrix_rows) +
                                " rows; expected " + std::to_string(n) +
                                " (the whole stacked state) or " + std::to_string(restricted) +
                                " (the rows of the " + std::to_string(c.moves.size()) +
                                (c.moves.size() == 1 ? " robot it moves)" : " robots it moves)"));
      d.notes.push_back(
          {c.value_ranges.find("moves", c.range), "the moved robots are listed here"});
      ok = false;
    }
    if (c.b.size() != c.matrix_rows) {
      error("matrix-size", pick(c.b_range, c.range),
            "B of " + ctx + " has " + std::to_string(c.b.size()) + " entries; expected " +
                std::to_string(c.matrix_rows) + " (one per row of A)");
      ok = false;
    }
    if (!ok || c.a.size() != c.matrix_rows * c.matrix_cols) return;
    std::vector<std::size_t> coords;
    if (c.matrix_rows == n && n != restricted) {
      // Whole state: rows of robots it does not move must be zero.
      for (std::size_t row = 0; row < n; ++row) {
        bool zero = c.b[row] == 0;
        for (std::size_t col = 0; col < n; ++col) zero = zero && c.a[row * n + col] == 0;
        if (moved[row / 2]) {
          coords.push_back(row);
        } else if (!zero) {
          SourceRange at = row < c.a_row_ranges.size() ? c.a_row_ranges[row] : SourceRange{};
          error("law-moves-unlisted-robot", pick(at, pick(c.a_range, c.range)),
                "row " + std::to_string(row + 1) + " of A/B of " + ctx + " drives " +
                    (row % 2 ? "y(" : "x(") + spec_.robots[row / 2].name +
                    "), but the controller does not move robot '" + spec_.robots[row / 2].name +
                    "'")
              .notes.push_back({c.value_ranges.find("moves", c.range),
                                "add it to 'moves' or make the row zero"});
          return;
        }
      }
      for (std::size_t row : coords) {
        c.row_coordinates.push_back(row);
        c.rows_a.insert(c.rows_a.end(), c.a.begin() + static_cast<std::ptrdiff_t>(row * n),
                        c.a.begin() + static_cast<std::ptrdiff_t>((row + 1) * n));
        c.rows_b.push_back(c.b[row]);
      }
    } else {
      // Rows of the moved robots, in the order of 'moves' (errata E18).
      for (std::size_t i = 0; i < c.moves.size(); ++i) {
        for (std::size_t axis = 0; axis < 2; ++axis) {
          std::size_t r = 2 * i + axis;
          c.row_coordinates.push_back(2 * c.moves[i].index + axis);
          c.rows_a.insert(c.rows_a.end(), c.a.begin() + static_cast<std::ptrdiff_t>(r * n),
                          c.a.begin() + static_cast<std::ptrdiff_t>((r + 1) * n));
          c.rows_b.push_back(c.b[r]);
        }
      }
    }
    diagonal_warnings(c);
  }

  void equation_law(ControllerLaw& c, const std::vector<bool>& moved, std::size_t n,
                    bool moves_ok) {
    const std::string ctx = "controller '" + c.predicate + "'";
    bool ok = true;
    std::vector<std::pair<std::size_t, SourceRange>> driven;
    for (Equation& e : c.equations) {
      bool eq_ok = true;
      for (Equation::Term& t : e.terms) {
        if (!resolve_robot(t.coordinate.robot, ("an equation of " + ctx).c_str())) eq_ok = false;
      }
      if (!eq_ok || e.terms.empty()) {
        ok = false;
        continue;
      }
      const CoordinateRef& d = e.terms[e.driven].coordinate;
      if (moves_ok && !moved[d.robot.index]) {
        error("law-moves-unlisted-robot", d.robot.range,
              "this equation drives " + std::string(d.axis == Axis::X ? "x(" : "y(") +
                  d.robot.name + "), but " + ctx + " does not move robot '" + d.robot.name + "'")
            .notes.push_back({{},
                              "the first coordinate of an equation is the one it drives; add '" +
                                  d.robot.name + "' to 'moves' or reorder the terms"});
        ok = false;
        continue;
      }
      std::size_t idx = d.stacked_index();
      bool dup = false;
      for (auto& [i, r] : driven) {
        if (i == idx) {
          error("duplicate-equation", e.range,
                "a second equation drives " + std::string(d.axis == Axis::X ? "x(" : "y(") +
                    d.robot.name + ")")
              .notes.push_back({r, "first equation for it here"});
          dup = true;
        }
      }
      if (dup) {
        ok = false;
        continue;
      }
      driven.emplace_back(idx, e.range);
    }
    if (!ok || !moves_ok) return;
    for (const Equation& e : c.equations) {
      c.row_coordinates.push_back(e.terms[e.driven].coordinate.stacked_index());
      std::size_t base = c.rows_a.size();
      c.rows_a.resize(base + n, 0.0);
      for (const Equation::Term& t : e.terms) {
        c.rows_a[base + t.coordinate.stacked_index()] += t.coefficient;
      }
      c.rows_b.push_back(e.constant);
    }
    diagonal_warnings(c);
  }

  // Paper Sec. IV: "the main diagonal of matrix A has non-negative elements".
  void diagonal_warnings(const ControllerLaw& c) {
    const std::size_t n = spec_.dimension();
    for (std::size_t r = 0; r < c.row_coordinates.size(); ++r) {
      double d = c.rows_a[r * n + c.row_coordinates[r]];
      if (d < 0) {
        std::size_t coord = c.row_coordinates[r];
        SourceRange at = c.form == LawForm::Equations && r < c.equations.size()
                             ? c.equations[r].range
                             : pick(c.a_range, c.range);
        diags_
            .warning("negative-diagonal", located(at),
                     "the row of controller '" + c.predicate + "' that drives " +
                         (coord % 2 ? "y(" : "x(") + spec_.robots[coord / 2].name +
                         ") has diagonal element " + num(d) +
                         "; it pushes the robot away from the zero set")
            .notes.push_back({{}, "the paper requires a non-negative diagonal (Sec. IV)"});
      }
    }
  }

  void resolve_variable(Variable& v, const std::string& ctx, bool& ok) {
    switch (v.kind) {
      case Variable::Kind::Coordinate:
      case Variable::Kind::PointDistance:
        if (!resolve_robot(v.coordinate.robot, ctx.c_str())) ok = false;
        break;
      case Variable::Kind::RobotDistance: {
        bool a = resolve_robot(v.coordinate.robot, ctx.c_str());
        bool b = resolve_robot(v.other, ctx.c_str());
        if (a && b && v.coordinate.robot.index == v.other.index) {
          error("degenerate-distance", v.range,
                "dist(" + v.coordinate.robot.name + ", " + v.other.name + ") is always 0");
          ok = false;
        }
        if (!a || !b) ok = false;
        break;
      }
      case Variable::Kind::Timer: {
        auto it = controllers_.find(v.controller);
        if (it != controllers_.end()) v.controller_index = it->second;
        if (it == controllers_.end()) {
          const Predicate* p = predicate(v.controller);
          if (p && p->role == Role::Controller) {
            // A controller predicate whose law is missing: reported as missing-law.
          } else if (p) {
            error("timer-not-controller", v.range,
                  "timer(" + v.controller + "): '" + v.controller + "' is " +
                      (p->role == Role::Observation ? "an observation" : "the global") +
                      " predicate; a timer counts the time a controller predicate is active")
                .notes.push_back({p->range, "declared here"});
          } else {
            Diagnostic& d =
                error("undeclared-predicate", v.range,
                      "timer(" + v.controller + "): no controller '" + v.controller + "'");
            if (auto m = suggest(v.controller, spec_.controller_predicates())) {
              d.notes.push_back({predicate(*m)->range, "did you mean '" + *m + "'?"});
            }
          }
          ok = false;
        }
        break;
      }
    }
  }

  void resolve_expr(ObserverExpr& e, const std::string& ctx, bool& ok, std::uint32_t depth) {
    if (depth > opt_.max_depth) {
      error("nesting-too-deep", e.range,
            "observer expression nested deeper than " + std::to_string(opt_.max_depth) + " levels");
      ok = false;
      return;
    }
    if (e.kind == ObserverExpr::Kind::Constraint) {
      if (e.constraint.terms.empty()) {
        error("constant-observer", e.range, "this comparison has no observer quantity");
        ok = false;
      }
      for (Constraint::Term& t : e.constraint.terms) {
        resolve_variable(t.variable, ctx, ok);
        if (!std::isfinite(t.coefficient)) finite(t.coefficient, e.range, "a coefficient");
      }
      finite(e.constraint.constant, e.range, "a constant of the observer");
      return;
    }
    bool arity_ok =
        e.kind == ObserverExpr::Kind::Not ? e.children.size() == 1 : e.children.size() >= 2;
    if (!arity_ok) {
      error("invalid-observer", e.range,
            "malformed observer expression (wrong number of operands)");
      ok = false;
      return;
    }
    for (ObserverExpr& c : e.children) resolve_expr(c, ctx, ok, depth + 1);
  }

  void check_observers() {
    std::set<std::string> observed;
    for (const Observer& o : spec_.observers) observed.insert(o.predicate);
    for (const Predicate& p : spec_.predicates) {
      if (p.role != Role::Observation) continue;
      if (!observed.count(p.name)) {
        error("missing-observer", p.range, "observation '" + p.name + "' has no observer")
            .notes.push_back(
                {{},
                 "write it after a ':', e.g. 'observation " + p.name + ": x(R1) - x(R2) >= 0.3'"});
      }
    }
    for (Observer& o : spec_.observers) {
      bool ok = true;
      resolve_expr(o.expr, "the observer of '" + o.predicate + "'", ok, 0);
    }
  }

  void check_simulation() {
    SimulationSettings& s = spec_.sim;
    const auto& pr = s.value_ranges;
    SourceRange fb = s.range.valid() ? s.range : SourceRange{first_file(), 0, 0};
    const std::string owner = "the simulation";
    positive(s.sampling_period, pr, "sampling_period", fb, owner);
    positive(s.horizon, pr, "horizon", fb, owner);
    positive(s.rtol, pr, "rtol", fb, owner);
    positive(s.atol, pr, "atol", fb, owner);
    positive(s.goal_tolerance, pr, "goal_tolerance", fb, owner);
    if (std::isfinite(s.horizon) && std::isfinite(s.sampling_period) && s.sampling_period > 0 &&
        s.horizon > 0 && s.horizon < s.sampling_period) {
      error("invalid-parameter", pr.find("horizon", fb),
            "the horizon " + num(s.horizon) + " is shorter than one sampling period (" +
                num(s.sampling_period) + ")");
    }
  }

  // True if `name` occurs with negative polarity in f.
  static bool occurs_negated(const ltl::Formula& f, const std::string& name) {
    ltl::Formula nnf = ltl::to_nnf(f);
    // Iterative walk (formulas are DAGs; depth is bounded by the parser, but
    // be safe for formulas built in code).
    std::vector<ltl::Formula> stack{nnf};
    std::set<std::size_t> seen;
    while (!stack.empty()) {
      ltl::Formula g = stack.back();
      stack.pop_back();
      if (!seen.insert(g.id()).second) continue;
      if (g.is(ltl::Op::Not) && g[0].is(ltl::Op::Ap) && g[0].ap_name() == name) return true;
      for (const ltl::Formula& c : g.children()) stack.push_back(c);
    }
    return false;
  }

  void check_formula(const std::vector<ltl::ApOccurrence>& aps) {
    std::set<std::string> reported;
    std::vector<std::string> declared;
    for (const auto& [name, i] : predicates_) declared.push_back(name);
    for (const ltl::ApOccurrence& a : aps) {
      if (predicates_.count(a.name)) continue;
      if (!reported.insert(a.name).second) continue;
      Diagnostic& d = error("undeclared-predicate", a.range,
                            "predicate '" + a.name + "' is used in the formula but not declared");
      if (auto r = robots_.find(a.name); r != robots_.end()) {
        d.notes.push_back({spec_.robots[r->second].range, "'" + a.name + "' is a robot, not a predicate"});
      } else if (auto m = suggest(a.name, declared)) {
        d.notes.push_back({predicate(*m)->range, "did you mean '" + *m + "'?"});
      } else {
        d.notes.push_back({{},
                           "declare it with a role: 'observation " + a.name +
                               ": ...', 'controller " + a.name + "' or 'global " + a.name + "'"});
      }
    }
    std::vector<std::string> used_list = spec_.formula.atomic_propositions();
    std::set<std::string> used(used_list.begin(), used_list.end());
    for (std::size_t i = 0; i < spec_.predicates.size(); ++i) {
      const Predicate& p = spec_.predicates[i];
      if (p.role == Role::Global) continue;  // □global is implied
      if (!used.count(p.name) && predicates_.at(p.name) == i) {
        diags_.warning("unused-predicate", located(p.range),
                       std::string(to_string(p.role)) + " predicate '" + p.name +
                           "' is declared but not used in the formula");
      }
    }
    const std::string& g = spec_.global.predicate;
    if (!g.empty() && occurs_negated(spec_.formula, g)) {
      SourceRange at = spec_.formula_range;
      for (const ltl::ApOccurrence& a : aps) {
        if (a.name == g && preceded_by_negation(a.range)) {
          at = a.range;
          break;
        }
      }
      error("negated-global", at,
            "the global predicate '" + g + "' occurs negated; it is always true (□" + g +
                " is implied), so this part of the formula can never hold")
          .notes.push_back({spec_.global.range, "declared global here"});
    }
    if (!g.empty())
      spec_.task = ltl::Formula::And({ltl::Formula::G(ltl::Formula::ap(g)), spec_.formula});
    else
      spec_.task = spec_.formula;
  }

  static bool preceded_by_negation(const SourceRange& r) {
    if (!r.valid()) return false;
    const std::string& s = r.file->text();
    std::size_t p = std::min(r.begin, s.size());
    while (p > 0 && (s[p - 1] == ' ' || s[p - 1] == '\t' || s[p - 1] == '(')) --p;
    if (p >= 1 && (s[p - 1] == '!' || s[p - 1] == '~')) return true;
    return p >= 2 && s.compare(p - 2, 2, "\xC2\xAC") == 0;
  }

  const Predicate* predicate(const std::string& name) const {
    auto it = predicates_.find(name);
    return it == predicates_.end() ? nullptr : &spec_.predicates[it->second];
  }

  // "Did you mean" suggestions cost an edit distance per candidate: give at
  // most kMaxSuggestions of them, over at most kMaxCandidates candidates.
  std::optional<std::string> suggest(const std::string& word,
                                     const std::vector<std::string>& candidates) {
    static constexpr std::size_t kMaxSuggestions = 100, kMaxCandidates = 2000;
    if (suggestions_ >= kMaxSuggestions || candidates.size() > kMaxCandidates) return std::nullopt;
    ++suggestions_;
    return closest_match(word, candidates);
  }

  Spec& spec_;
  Diagnostics& diags_;
  const SpecParseOptions& opt_;
  std::map<std::string, std::size_t> robots_, predicates_, controllers_;
  std::size_t suggestions_ = 0;
};

}  // namespace

bool check_spec(Spec& spec, const std::vector<ltl::ApOccurrence>* aps, Diagnostics& diags,
                const SpecParseOptions& opt) {
  std::size_t before = diags.error_count();
  Checker c(spec, diags, opt);
  c.run(aps);
  return diags.error_count() == before;
}

}  // namespace ltlc::spec
