#include "frontend/diagnostic.h"

#include "frontend/diagnostic_codes.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace ltlc {

namespace {

bool is_continuation_byte(unsigned char c) { return (c & 0xC0) == 0x80; }

std::size_t code_points(std::string_view s) {
  return static_cast<std::size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return !is_continuation_byte(static_cast<unsigned char>(c)); }));
}

}  // namespace

SourceFile::SourceFile(std::string name, std::string text, std::uint64_t first_line)
    : name_(std::move(name)), text_(std::move(text)), first_line_(first_line == 0 ? 1 : first_line) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

SourceFile::Position SourceFile::position(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  std::size_t line_index = static_cast<std::size_t>(it - line_starts_.begin()) - 1;
  std::size_t start = line_starts_[line_index];
  std::string_view before(text_.data() + start, offset - start);
  return {static_cast<std::uint32_t>(line_index + 1),
          static_cast<std::uint32_t>(code_points(before) + 1)};
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  std::size_t start = line_starts_[line - 1];
  std::size_t end = line < line_starts_.size() ? line_starts_[line] : text_.size();
  while (end > start && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) --end;
  return std::string_view(text_).substr(start, end - start);
}

const char* to_string(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

Diagnostic& Diagnostics::error(const DiagnosticCode& code, SourceRange range,
                               std::string message) {
  return error(std::string(code.name()), std::move(range), std::move(message));
}

Diagnostic& Diagnostics::warning(const DiagnosticCode& code, SourceRange range,
                                 std::string message) {
  return warning(std::string(code.name()), std::move(range), std::move(message));
}

Diagnostic& Diagnostics::report(const DiagnosticCode& code, SourceRange range,
                                std::string message) {
  return code.severity() == Severity::Warning ? warning(code, std::move(range), std::move(message))
                                              : error(code, std::move(range), std::move(message));
}

Diagnostic& Diagnostics::error(std::string code, SourceRange range, std::string message) {
  items_.push_back({std::move(code), Severity::Error, std::move(range), std::move(message), {}});
  return items_.back();
}

Diagnostic& Diagnostics::warning(std::string code, SourceRange range, std::string message) {
  items_.push_back({std::move(code), Severity::Warning, std::move(range), std::move(message), {}});
  return items_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

namespace {

const char* color_of(Severity s) {
  switch (s) {
    case Severity::Note: return "\033[1;36m";
    case Severity::Warning: return "\033[1;35m";
    case Severity::Error: return "\033[1;31m";
  }
  return "";
}

// Appends "file:line:col: sev: message" and the caret lines for one range.
void render_one(std::string& out, const SourceRange& range, Severity sev, const std::string& message,
                const std::string& code, bool color) {
  const char* bold = color ? "\033[1m" : "";
  const char* reset = color ? "\033[0m" : "";
  if (range.valid()) {
    auto pos = range.file->position(range.begin);
    out += bold + range.file->name() + ":" + std::to_string(range.file->display_line(pos.line)) + ":" +
           std::to_string(pos.column) + ": " + reset;
  }
  out += std::string(color ? color_of(sev) : "") + to_string(sev) + ":" + reset + " " + bold +
         message + reset;
  if (!code.empty()) out += " [" + code + "]";
  out += "\n";
  if (!range.valid()) return;
  auto pos = range.file->position(range.begin);
  std::string_view line = range.file->line_text(pos.line);
  // Tabs are shown as single spaces so that the caret stays aligned.
  std::string shown(line);
  std::replace(shown.begin(), shown.end(), '\t', ' ');
  out += "  " + shown + "\n  ";
  out += std::string(pos.column - 1, ' ');
  out += color ? "\033[1;32m" : "";
  out += '^';
  auto end_pos = range.file->position(range.end);
  if (end_pos.line == pos.line && end_pos.column > pos.column + 1) {
    out += std::string(end_pos.column - pos.column - 1, '~');
  }
  out += reset;
  out += "\n";
}

}  // namespace

std::string render_text(const Diagnostic& d, bool color) {
  std::string out;
  render_one(out, d.range, d.severity, d.message, d.code, color);
  for (const Note& n : d.notes) render_one(out, n.range, Severity::Note, n.message, "", color);
  return out;
}

std::string render_text(const Diagnostics& ds, bool color) {
  std::string out;
  for (const Diagnostic& d : ds) out += render_text(d, color);
  return out;
}

namespace {

nlohmann::ordered_json location_json(const SourceRange& r) {
  nlohmann::ordered_json j;
  if (!r.valid()) return j;
  auto b = r.file->position(r.begin);
  auto e = r.file->position(r.end);
  j["file"] = r.file->name();
  j["line"] = r.file->display_line(b.line);
  j["column"] = b.column;
  j["end_line"] = r.file->display_line(e.line);
  j["end_column"] = e.column;
  return j;
}

}  // namespace

std::string render_json(const Diagnostics& ds) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const Diagnostic& d : ds) {
    nlohmann::ordered_json j;
    j["code"] = d.code;
    j["severity"] = to_string(d.severity);
    // Keep the location object alive: items() of a temporary would dangle.
    nlohmann::ordered_json loc = location_json(d.range);
    for (auto& [k, v] : loc.items()) j[k] = v;
    j["message"] = d.message;
    nlohmann::ordered_json notes = nlohmann::ordered_json::array();
    for (const Note& n : d.notes) {
      nlohmann::ordered_json nj = location_json(n.range);
      nj["message"] = n.message;
      notes.push_back(nj);
    }
    j["notes"] = notes;
    arr.push_back(j);
  }
  return arr.dump(2, ' ', false, nlohmann::detail::error_handler_t::replace);
}

}  // namespace ltlc
