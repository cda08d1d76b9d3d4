#pragma once
/// \file
/// Diagnostics for inputs too large to hold in memory.
///
/// A SourceFile holds its whole text, but the trace readers stream
/// multi-gigabyte files.  A diagnostic about line N of such a file therefore
/// refers to an *excerpt*: a SourceFile made of the offending line only,
/// carrying the number of the real line.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "frontend/diagnostic.h"

namespace ltlc::verify {

/// A SourceFile named `file_name` whose text is `line_text` (one line, no
/// newline), standing for line `line_number` (1-based) of the real file
/// (SourceFile::first_line), so that frontend's renderers print
/// `trace.csv:N:COL`.  Long lines are cut to `max_chars` bytes (the columns
/// stay right).
std::shared_ptr<const SourceFile> make_excerpt(const std::string& file_name,
                                               std::uint64_t line_number,
                                               std::string_view line_text,
                                               std::size_t max_chars = 4096);

/// Error diagnostic at bytes [begin, end) of an excerpt of line `line_number`.
Diagnostic excerpt_error(std::string code, const std::string& file_name,
                         std::uint64_t line_number, std::string_view line_text,
                         std::size_t begin, std::size_t end, std::string message);

}  // namespace ltlc::verify
