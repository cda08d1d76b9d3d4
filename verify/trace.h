#pragma once
/// \file
/// Streaming trace readers: CSV with a header row (trace_csv.cpp), JSON
/// Lines (trace_jsonl.cpp), and Spot lasso words or finite words
/// (trace_word.cpp) (docs/check.md, "Trace formats" and "Trace schema").
///
/// A reader is opened on a file (or standard input), told which fields the
/// properties need (bind), then yields one Sample per step.  Memory stays
/// constant: the file is read in large blocks and each line is parsed in
/// place; only the bound fields are decoded.  Every malformed input gives a
/// Diagnostic at file:line:column (see verify/excerpt.h for how a diagnostic
/// names a line of a file that is never held whole).

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/lasso.h"

namespace ltlc::verify {

enum class TraceFormat : std::uint8_t { Csv, Jsonl, Word };
const char* to_string(TraceFormat f);
/// Format from the file name: `.csv` → Csv, `.jsonl`/`.ndjson`/`.json` → Jsonl,
/// `.word`/`.lasso` → Word; nullopt otherwise.
std::optional<TraceFormat> format_from_path(std::string_view path);

/// What a property needs from each sample.
enum class FieldKind : std::uint8_t {
  Boolean,  ///< a predicate: 0/1/true/false
  Number,   ///< a real number (coordinates, phi, ...)
  Text,     ///< any value, kept as text (the automaton `state` column)
};

struct Field {
  std::string name;
  FieldKind kind = FieldKind::Boolean;
  bool required = true;  ///< a missing required field is an error; a missing optional one is absent
};

/// One step of a trace.  Vectors are indexed like the bound fields (by kind:
/// `bools[i]` is the i-th bound Boolean field, and so on).
struct Sample {
  std::uint64_t step = 0;  ///< 0-based index of the sample
  std::uint64_t line = 0;  ///< 1-based line of the file (0 when not line-based)
  double time = 0;         ///< the time column, or the step index when there is none
  std::vector<std::uint8_t> bools;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

/// Limits and options of the readers.
struct ReaderOptions {
  std::size_t max_line_bytes = 1 << 20;  ///< a longer line is a `line-too-long` error
  std::size_t block_bytes = 1 << 20;     ///< read size
  /// CSV: scan plain rows in place (verify/trace_csv.cpp, Note [csv fast
  /// path]).  Off, every row takes the general path; the results are the
  /// same (tested), only slower.
  bool csv_fast_path = true;
};

/// A streaming reader.  Usage: open → bind → next() until false.
class TraceReader {
 public:
  virtual ~TraceReader() = default;
  /// Display name ("trace.csv", "<stdin>").
  const std::string& name() const { return name_; }
  virtual TraceFormat format() const = 0;
  /// Columns/keys seen so far (the CSV header, the keys of the first record).
  virtual std::vector<std::string> columns() const = 0;
  /// Name of the time column ("t", "time" or "step"), empty if there is none.
  virtual std::string time_column() const = 0;
  /// Binds the fields; reports missing required fields (`missing-column`).
  /// Must be called once, before next().
  virtual bool bind(std::span<const Field> fields, Diagnostics& diags) = 0;
  /// Whether bound field `i` (index into the span given to bind) exists.
  virtual bool present(std::size_t field) const = 0;
  /// Reads the next sample.  Returns false at the end of the input, or after
  /// appending an error to `diags` (check diags.has_errors()).
  virtual bool next(Sample& s, Diagnostics& diags) = 0;
  /// For lasso words: the index of the first sample of the cycle.  The
  /// samples are the prefix followed by one copy of the cycle.
  virtual std::optional<std::uint64_t> loop_start() const { return std::nullopt; }

 protected:
  explicit TraceReader(std::string name) : name_(std::move(name)) {}
  std::string name_;
};

/// Opens `path` ("-" for standard input) in the given format.  The header
/// (CSV) or first record (JSONL) is read at once, so columns() is known.
/// Returns nullptr after appending a diagnostic (`io-error`, `csv-header`, ...).
std::unique_ptr<TraceReader> open_trace(const std::string& path, TraceFormat format,
                                        Diagnostics& diags, const ReaderOptions& opt = {});
/// A reader over text already in memory (tests, small inputs); `name` is
/// used in diagnostics.
std::unique_ptr<TraceReader> open_trace_text(std::string name, std::string text, TraceFormat format,
                                             Diagnostics& diags, const ReaderOptions& opt = {});

/// A parsed lasso word (Spot syntax `a&!b;b;cycle{a;!a}`): each letter must be
/// a conjunction of literals (or `1`/`true`); propositions a letter does not
/// mention are false.  A word without `cycle{...}` is a finite trace.
struct Word {
  ltl::Lasso lasso;  ///< aps in order of first occurrence; cycle empty for a finite word
  bool has_cycle = false;
  /// Source range of each letter (prefix then cycle), for diagnostics.
  std::vector<SourceRange> letter_ranges;
};
/// Parses a word; returns nullopt after appending diagnostics (`word-syntax`,
/// `word-letter-not-concrete`, `word-empty-cycle`, `word-contradiction`).
std::optional<Word> parse_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags);

/// Parses "0", "1", "true", "false" (also "True"/"TRUE"/"False"/"FALSE").
std::optional<bool> parse_bool(std::string_view s);
/// Parses a decimal floating-point number (std::from_chars syntax, plus an
/// optional leading '+'); "nan"/"inf" are rejected.
std::optional<double> parse_number(std::string_view s);

}  // namespace ltlc::verify
