#include "verify/trace.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "verify/trace_source.h"

namespace ltlc::verify {

const char* to_string(TraceFormat f) {
  switch (f) {
    case TraceFormat::Csv:
      return "csv";
    case TraceFormat::Jsonl:
      return "jsonl";
    case TraceFormat::Word:
      return "word";
  }
  return "csv";
}

std::optional<TraceFormat> format_from_path(std::string_view path) {
  auto ends = [&](std::string_view suffix) {
    return path.size() >= suffix.size() && path.substr(path.size() - suffix.size()) == suffix;
  };
  if (ends(".csv")) return TraceFormat::Csv;
  if (ends(".jsonl") || ends(".ndjson") || ends(".json")) return TraceFormat::Jsonl;
  if (ends(".word") || ends(".lasso")) return TraceFormat::Word;
  return std::nullopt;
}

std::optional<bool> parse_bool(std::string_view s) {
  if (s.size() == 1) {
    if (s[0] == '1') return true;
    if (s[0] == '0') return false;
    return std::nullopt;
  }
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::optional<double> parse_number(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

namespace {

std::unique_ptr<TraceReader> make_line_reader(std::string name,
                                              std::unique_ptr<detail::LineSource> src,
                                              TraceFormat format, Diagnostics& diags,
                                              const ReaderOptions& opt) {
  if (format == TraceFormat::Csv)
    return detail::make_csv_reader(std::move(name), std::move(src), diags, opt.csv_fast_path);
  return detail::make_jsonl_reader(std::move(name), std::move(src), diags);
}

}  // namespace

std::unique_ptr<TraceReader> open_trace(const std::string& path, TraceFormat format,
                                        Diagnostics& diags, const ReaderOptions& opt) {
  std::string name = path == "-" ? "<stdin>" : path;
  int fd = path == "-" ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    diags.error("io-error", {}, "cannot read '" + path + "': " + std::strerror(errno));
    return nullptr;
  }
  if (format == TraceFormat::Word) {
    // Words are small by nature (one letter per position of the lasso).
    std::string text;
    char buf[65536];
    for (;;) {
      ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        diags.error("io-error", {}, "cannot read '" + path + "': " + std::strerror(errno));
        if (path != "-") ::close(fd);
        return nullptr;
      }
      if (n == 0) break;
      text.append(buf, static_cast<std::size_t>(n));
    }
    if (path != "-") ::close(fd);
    return detail::make_word_reader(name, std::move(text), diags);
  }
#ifdef POSIX_FADV_SEQUENTIAL
  if (path != "-") ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
  auto src = std::make_unique<detail::LineSource>(fd, path != "-", opt);
  return make_line_reader(std::move(name), std::move(src), format, diags, opt);
}

std::unique_ptr<TraceReader> open_trace_text(std::string name, std::string text, TraceFormat format,
                                             Diagnostics& diags, const ReaderOptions& opt) {
  if (format == TraceFormat::Word)
    return detail::make_word_reader(std::move(name), std::move(text), diags);
  auto src = std::make_unique<detail::LineSource>(std::move(text), opt);
  return make_line_reader(std::move(name), std::move(src), format, diags, opt);
}

}  // namespace ltlc::verify
