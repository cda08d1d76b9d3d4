#pragma once
/// \file
/// The tokens of HOA v1 (internal to the HOA reader, automata/hoa_reader.cpp).

#include <cstdint>
#include <memory>
#include <string>

#include "frontend/diagnostic.h"

namespace ltlc::automata::hoa_detail {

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

/// Splits a HOA stream into tokens; skips blanks and (nested) comments.  A
/// lexical error comes back as a Tok::Error token whose text is the message;
/// an unterminated comment is reported to `diags` directly.
class Lexer {
 public:
  Lexer(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags)
      : file_(file), text_(file->text()), diags_(diags) {}

  Token next();
  const std::shared_ptr<const SourceFile>& file() const { return file_; }

 private:
  void skip_space_and_comments();
  Token lex_string();
  Token error_token(std::size_t end, std::string message);
  Token error_range(std::size_t begin, std::size_t end, std::string message);

  std::shared_ptr<const SourceFile> file_;
  const std::string& text_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
};

}  // namespace ltlc::automata::hoa_detail
