#pragma once
/// \file
/// The tokens of the spec language (docs/spec-language.md) and the lexer
/// that produces them.  Internal to the spec parser (frontend/spec_parse.cpp);
/// not an API of its own.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ltlc::spec::detail {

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

/// How a token kind is named in "expected ..., found ..." messages.
const char* describe(Tok t);

struct Token {
  Tok kind = Tok::End;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string_view text;
};

inline bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
inline bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Splits a spec text into tokens, one at a time.  It is cheap to copy, which
/// is how the parser looks one token ahead.
class Lexer {
 public:
  explicit Lexer(const std::string& text) : s_(text) {}

  std::size_t position() const { return pos_; }
  /// Continues lexing at `pos`, which must be a line end or a line start.
  void seek(std::size_t pos, bool at_line_start) {
    pos_ = pos;
    at_line_start_ = at_line_start;
  }

  Token next();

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
  Token line_start(std::size_t nl);

  const std::string& s_;
  std::size_t pos_ = 0;
  bool at_line_start_ = true;
};

}  // namespace ltlc::spec::detail
