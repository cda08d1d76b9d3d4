#include "frontend/spec_lexer.h"

#include <cstring>

namespace ltlc::spec::detail {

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

Token Lexer::next() {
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

Token Lexer::line_start(std::size_t nl) {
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

}  // namespace ltlc::spec::detail
