// HOA v1 tokens (automata/hoa_lexer.h).
#include "automata/hoa_lexer.h"

#include <string_view>
#include <utility>

namespace ltlc::automata::hoa_detail {

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_ident_char(char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

Token Lexer::next() {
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

void Lexer::skip_space_and_comments() {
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

Token Lexer::lex_string() {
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

Token Lexer::error_token(std::size_t end, std::string message) {
  std::size_t begin = pos_;
  pos_ = end;
  return error_range(begin, end, std::move(message));
}
Token Lexer::error_range(std::size_t begin, std::size_t end, std::string message) {
  Token t;
  t.kind = Tok::Error;
  t.begin = begin;
  t.end = end;
  t.text = std::move(message);
  return t;
}

}  // namespace ltlc::automata::hoa_detail
