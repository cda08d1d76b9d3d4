#pragma once
/// \file
/// The small code IR of the emitter (internal to synthesis/codegen*.cpp):
/// tables with one comment per row, and a writer that handles indentation,
/// comment wrapping and number formatting.  Rendering never changes values:
/// doubles are printed as their shortest round-trip decimal form.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/ltlc_runtime.h"

namespace ltlc::synthesis::codegen {

/// One initialiser row of a table: fields in order, and a comment (may be empty).
struct TableRow {
  std::vector<std::string> fields;
  std::string comment;
};

/// `inline constexpr std::array<element, N> name{{ {..}, // comment ... }};`
/// Empty tables get one all-zero padding row (no zero-length arrays).
struct Table {
  std::string doc;      ///< comment above the table
  std::string element;  ///< element type
  std::string name;
  std::vector<TableRow> rows;
  std::size_t padding_fields = 1;  ///< fields of the padding row of an empty table
  bool scalar_rows = false;        ///< rows are single values, printed without braces
};

class Writer {
 public:
  void line(std::string_view s = {});
  /// `s` then an indented block.
  void open(std::string_view s);
  /// Ends a block with `s` (e.g. "}", "};").
  void close(std::string_view s = "}");
  /// Ends a block and opens the next at the same level ("} else {").
  void mid(std::string_view s);
  /// A `//` comment block, one per line of `text`.
  void comment(std::string_view text);
  void table(const Table& t);
  /// `text` as it is (checked-in code copied into the output), ending with a newline.
  void verbatim(std::string_view text);
  const std::string& str() const { return out_; }

 private:
  std::string out_;
  unsigned indent_ = 0;
};

/// Shortest round-trip decimal form with a '.' or exponent ("1.0", "0.05", "1e-09").
std::string number(double v);
/// Integer literal with a 'u' suffix.
std::string unsigned_literal(std::uint64_t v);
/// Binary literal of `width` bits: 0b0110u (width ≥ 1).
std::string bits_literal(std::uint64_t v, unsigned width);
/// The same for a wide vector: a binary literal up to 64 bits, beyond it
/// `Bits::from_words(0x…u, …)` with the ⌈width/64⌉ words lowest first (the generated
/// header's Bits is then runtime::WideBits).
std::string bits_literal(const runtime::Bits& v, unsigned width);
/// A string literal with escapes.
std::string string_literal(std::string_view s);
/// `s` on one line, safe inside a `//` comment (no newlines or control characters).
std::string comment_text(std::string_view s);
/// The smallest of std::uint8_t / std::uint16_t / std::uint32_t holding `max`.
std::string index_type(std::uint64_t max);

}  // namespace ltlc::synthesis::codegen
