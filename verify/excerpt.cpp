#include "verify/excerpt.h"

namespace ltlc::verify {

std::shared_ptr<const SourceFile> make_excerpt(const std::string& file_name,
                                               std::uint64_t line_number,
                                               std::string_view line_text, std::size_t max_chars) {
  if (line_text.size() > max_chars) line_text = line_text.substr(0, max_chars);
  // Stop at an embedded newline: an excerpt is one line.
  if (auto nl = line_text.find_first_of("\r\n"); nl != std::string_view::npos) {
    line_text = line_text.substr(0, nl);
  }
  return std::make_shared<const SourceFile>(file_name, std::string(line_text),
                                            line_number == 0 ? 1 : line_number);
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

}  // namespace ltlc::verify
