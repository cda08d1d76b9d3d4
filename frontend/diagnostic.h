#pragma once
/// \file
/// Diagnostics as values: the library reports problems in user input as
/// Diagnostic records; only the command-line front end renders them.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ltlc {

/// A source text with a display name ("specs/x.ltlc", "<formula>", "<stdin>").
/// Line starts are indexed once so that offsets map to line:column quickly.
class SourceFile {
 public:
  /// `first_line` is the number printed for line 1 of `text`: 1 for a whole
  /// file, N for an excerpt that holds line N of a file too large to keep in
  /// memory (verify/excerpt.h).  Positions stay relative to `text`.
  SourceFile(std::string name, std::string text, std::uint64_t first_line = 1);
  const std::string& name() const { return name_; }
  std::uint64_t first_line() const { return first_line_; }
  /// The line number to print for relative line `line` (first_line() + line - 1).
  std::uint64_t display_line(std::uint32_t line) const { return first_line_ + line - 1; }
  const std::string& text() const { return text_; }
  /// 1-based line and column (columns count Unicode code points, not bytes).
  struct Position {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
  };
  Position position(std::size_t offset) const;
  /// The text of 1-based line `line`, without its newline.
  std::string_view line_text(std::uint32_t line) const;
  std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }

 private:
  std::string name_;
  std::string text_;
  std::uint64_t first_line_ = 1;
  std::vector<std::size_t> line_starts_;
};

/// A byte range [begin, end) inside a SourceFile. A null file means "no location".
struct SourceRange {
  std::shared_ptr<const SourceFile> file;
  std::size_t begin = 0;
  std::size_t end = 0;
  bool valid() const { return file != nullptr; }
};

enum class Severity : std::uint8_t { Note, Warning, Error };
const char* to_string(Severity s);

struct Note {
  SourceRange range;  ///< may be invalid
  std::string message;
};

class DiagnosticCode;  // frontend/diagnostic_codes.h

/// One problem found in the input. `code` is a stable kebab-case identifier
/// ("unexpected-token", "undeclared-predicate", ...): the name of an entry of
/// the catalog (frontend/diagnostic_codes.h), documented in docs/cli.md.
struct Diagnostic {
  std::string code;
  Severity severity = Severity::Error;
  SourceRange range;  ///< may be invalid for whole-input problems
  std::string message;
  std::vector<Note> notes;
};

/// An ordered collection of diagnostics.
class Diagnostics {
 public:
  /// A diagnostic with code `code` (a catalog entry, `diag::...`).
  Diagnostic& error(const DiagnosticCode& code, SourceRange range, std::string message);
  Diagnostic& warning(const DiagnosticCode& code, SourceRange range, std::string message);
  /// With the severity the catalog gives `code`.
  Diagnostic& report(const DiagnosticCode& code, SourceRange range, std::string message);
  Diagnostic& error(std::string code, SourceRange range, std::string message);
  Diagnostic& warning(std::string code, SourceRange range, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void append(const Diagnostics& other);
  bool has_errors() const;
  std::size_t error_count() const;
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }

 private:
  std::vector<Diagnostic> items_;
};

/// Renders `file:line:col: error: message [code]`, the source line, and a
/// caret with a `~` underline under the range (Clang style).
std::string render_text(const Diagnostic& d, bool color = false);
std::string render_text(const Diagnostics& ds, bool color = false);
/// JSON array of {code, severity, file, line, column, end_line, end_column, message, notes}.
std::string render_json(const Diagnostics& ds);

/// Thrown by library entry points that cannot return a diagnostics list
/// (API misuse, not user input).
class InvalidArgument : public std::exception {
 public:
  explicit InvalidArgument(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

}  // namespace ltlc
