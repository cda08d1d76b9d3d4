#pragma once
/// \file
/// Internal to the trace readers (trace_csv.cpp, trace_jsonl.cpp,
/// trace_word.cpp): the block-reading line source they stream from, the
/// binding of requested fields to Sample slots, and the reader factories
/// that trace.cpp's open_trace dispatches to.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.h"
#include "verify/trace.h"

namespace ltlc::verify::detail {

inline constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline bool is_blank(std::string_view s) { return trim(s).empty(); }

/// Lines of a file descriptor (read in large blocks, returned in place) or
/// of a text in memory.  Memory: one block plus the longest line.
class LineSource {
 public:
  LineSource(int fd, bool owned, const ReaderOptions& opt);
  LineSource(std::string text, const ReaderOptions& opt);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  /// 1-based number of the line returned last.
  std::uint64_t line_number() const { return line_; }

  /// Next line without its terminator (and without a final '\r').  False at
  /// the end, or with an error (`line-too-long`, `io-error`) appended.
  bool next(std::string_view& line, Diagnostics& diags, const std::string& name);

  /// The complete unread lines in the buffer, [begin, end), refilled when
  /// none is left; `end[-1]` is always '\n' (a last line without one gets it
  /// appended), so a scanner needs no bounds checks inside a line.  False at
  /// the end of the input, after a read error (appended to `diags`), or when
  /// the next line is longer than the limit (next() then reports it).
  /// At least 8 readable bytes follow `end`.  For the CSV fast path, which
  /// scans rows in place and reports how far it got with consume().
  bool window(const char*& begin, const char*& end, Diagnostics& diags, const std::string& name);
  /// The caller has read `lines` whole lines of the last window, up to
  /// `upto` (the start of the next unread line).
  void consume(const char* upto, std::uint64_t lines) {
    pos_ = static_cast<std::size_t>(upto - buf_.data());
    line_ += lines;
  }

 private:
  /// Compacts the buffer and reads one more block (keeping kPad spare bytes).
  bool fill(Diagnostics& diags, const std::string& name);

  /// Bytes kept beyond the data: one for the '\n' window() may append, the
  /// rest so that a scanner may load a word starting inside a line.
  static constexpr std::size_t kPad = 16;

  int fd_;
  bool owned_;
  std::size_t max_line_;
  bool eof_ = false;
  std::vector<char> buf_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t line_ = 0;
};

/// Where a bound field's value goes in a Sample.
struct Slot {
  FieldKind kind = FieldKind::Boolean;
  std::size_t index = kNoSlot;  ///< index in Sample::bools / numbers / texts
};

/// The slot of each field (numbered per kind) and the count of each kind.
std::vector<Slot> slots_of(std::span<const Field> fields, std::size_t counts[3]);
void size_sample(Sample& s, const std::size_t counts[3]);

/// "a, b, c", or "(none)".
std::string list_names(const std::vector<std::string>& names);
/// "t", "time" or "step" if one is among `cols` (in that preference), else "".
std::string pick_time_column(const std::vector<std::string>& cols);
/// "a 0/1 predicate value", "a number", ... for diagnostics.
const char* kind_name(FieldKind k);

/// Readers over a line source; nullptr after a diagnostic about the header
/// (CSV) or the first record (JSON Lines).
std::unique_ptr<TraceReader> make_csv_reader(std::string name, std::unique_ptr<LineSource> src,
                                             Diagnostics& diags, bool fast_path = true);
std::unique_ptr<TraceReader> make_jsonl_reader(std::string name, std::unique_ptr<LineSource> src,
                                               Diagnostics& diags);
/// A reader over a word held in memory; nullptr after the word's diagnostics.
std::unique_ptr<TraceReader> make_word_reader(std::string name, std::string text,
                                              Diagnostics& diags);

}  // namespace ltlc::verify::detail
