#include "verify/excerpt.h"

#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

namespace ltlc::verify {

namespace {

// Note [excerpt registry]: SourceFile has no virtual functions, so an excerpt
// cannot be recognised by a dynamic_cast.  Instead each excerpt is registered
// here under its address by make_excerpt, and its shared_ptr deleter removes
// the entry, so the registry only ever holds live excerpts (a few per error).
struct Registry {
  std::mutex mutex;
  std::map<const SourceFile*, std::uint64_t> offsets;
};

Registry& registry() {
  static Registry* r = new Registry();  // leaked: excerpts may die during static destruction
  return *r;
}

}  // namespace

std::shared_ptr<const SourceFile> make_excerpt(const std::string& file_name,
                                               std::uint64_t line_number,
                                               std::string_view line_text, std::size_t max_chars) {
  if (line_text.size() > max_chars) line_text = line_text.substr(0, max_chars);
  // Stop at an embedded newline: an excerpt is one line.
  if (auto nl = line_text.find_first_of("\r\n"); nl != std::string_view::npos) {
    line_text = line_text.substr(0, nl);
  }
  auto* file = new SourceFile(file_name, std::string(line_text));
  {
    std::lock_guard<std::mutex> lock(registry().mutex);
    registry().offsets[file] = line_number == 0 ? 0 : line_number - 1;
  }
  return std::shared_ptr<const SourceFile>(file, [](const SourceFile* f) {
    {
      std::lock_guard<std::mutex> lock(registry().mutex);
      registry().offsets.erase(f);
    }
    delete f;
  });
}

std::uint64_t excerpt_line_offset(const SourceFile& file) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  auto it = registry().offsets.find(&file);
  return it == registry().offsets.end() ? 0 : it->second;
}

Diagnostic excerpt_error(std::string code, const std::string& file_name,
                         std::uint64_t line_number, std::string_view line_text, std::size_t begin,
                         std::size_t end, std::string message) {
  auto file = make_excerpt(file_name, line_number, line_text);
  std::size_t size = file->text().size();
  begin = std::min(begin, size);
  end = std::max(begin, std::min(end, size));
  Diagnostic d;
  d.code = std::move(code);
  d.severity = Severity::Error;
  d.range = SourceRange{file, begin, end};
  d.message = std::move(message);
  return d;
}

namespace {

// Rewrites the line numbers that frontend's renderer printed for an excerpt.
// The renderer's first line is "NAME:LINE:COL: ..."; only that prefix changes.
std::string shift_location(std::string rendered, const SourceRange& r, bool color) {
  if (!r.valid()) return rendered;
  std::uint64_t offset = excerpt_line_offset(*r.file);
  if (offset == 0) return rendered;
  auto pos = r.file->position(r.begin);
  std::string prefix = (color ? std::string("\033[1m") : std::string()) + r.file->name() + ":" +
                       std::to_string(pos.line) + ":";
  if (rendered.compare(0, prefix.size(), prefix) != 0) return rendered;
  std::string fixed = (color ? std::string("\033[1m") : std::string()) + r.file->name() + ":" +
                      std::to_string(pos.line + offset) + ":";
  return fixed + rendered.substr(prefix.size());
}

}  // namespace

std::string render_diagnostics_text(const Diagnostics& ds, bool color) {
  std::string out;
  for (const Diagnostic& d : ds) {
    // Render the main message and each note separately so that each one's
    // location can be shifted by its own excerpt's offset.
    Diagnostic main = d;
    main.notes.clear();
    out += shift_location(ltlc::render_text(main, color), d.range, color);
    for (const Note& n : d.notes) {
      Diagnostic note;
      note.severity = Severity::Note;
      note.range = n.range;
      note.message = n.message;
      out += shift_location(ltlc::render_text(note, color), n.range, color);
    }
  }
  return out;
}

namespace {

// The same fields as frontend's render_json, with excerpt line numbers.
nlohmann::ordered_json location_json(const SourceRange& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (!r.valid()) return j;
  std::uint64_t offset = excerpt_line_offset(*r.file);
  auto b = r.file->position(r.begin);
  auto e = r.file->position(r.end);
  j["file"] = r.file->name();
  j["line"] = b.line + offset;
  j["column"] = b.column;
  j["end_line"] = e.line + offset;
  j["end_column"] = e.column;
  return j;
}

}  // namespace

std::string render_diagnostics_json(const Diagnostics& ds) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const Diagnostic& d : ds) {
    nlohmann::ordered_json j;
    j["code"] = d.code;
    j["severity"] = to_string(d.severity);
    nlohmann::ordered_json loc = location_json(d.range);
    for (auto it = loc.begin(); it != loc.end(); ++it) j[it.key()] = it.value();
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

}  // namespace ltlc::verify
