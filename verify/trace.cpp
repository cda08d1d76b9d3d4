#include "verify/trace.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "frontend/formula_parse.h"
#include "frontend/word.h"
#include "verify/excerpt.h"

namespace ltlc::verify {

const char* to_string(TraceFormat f) {
  switch (f) {
    case TraceFormat::Csv: return "csv";
    case TraceFormat::Jsonl: return "jsonl";
    case TraceFormat::Word: return "word";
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

constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

// ---------------------------------------------------------------------------
// Line source: big reads, lines returned in place.

class LineSource {
 public:
  LineSource(int fd, bool owned, const ReaderOptions& opt)
      : fd_(fd), owned_(owned), max_line_(opt.max_line_bytes) {
    buf_.resize(opt.max_line_bytes + std::max<std::size_t>(opt.block_bytes, 4096) + 1);
  }
  explicit LineSource(std::string text, const ReaderOptions& opt)
      : fd_(-1), owned_(false), max_line_(opt.max_line_bytes), eof_(true) {
    buf_.assign(text.begin(), text.end());
    end_ = buf_.size();
  }
  ~LineSource() {
    if (owned_ && fd_ >= 0) ::close(fd_);
  }
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  std::uint64_t line_number() const { return line_; }

  // Next line without its terminator.  False at the end, or with an error
  // appended to diags.
  bool next(std::string_view& line, Diagnostics& diags, const std::string& name) {
    for (;;) {
      const char* base = buf_.data();
      const void* nl = pos_ < end_ ? std::memchr(base + pos_, '\n', end_ - pos_) : nullptr;
      std::size_t stop = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - base) : end_;
      if (stop - pos_ > max_line_) {
        ++line_;
        std::string_view head(base + pos_, std::min<std::size_t>(stop - pos_, 120));
        diags.add(excerpt_error("line-too-long", name, line_, head, 0, head.size(),
                                "line longer than " + std::to_string(max_line_) +
                                    " bytes (the limit of the trace reader)"));
        return false;
      }
      if (nl || (eof_ && pos_ < end_)) {
        line = std::string_view(base + pos_, stop - pos_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = nl ? stop + 1 : end_;
        ++line_;
        return true;
      }
      if (eof_) return false;
      // Compact and refill.
      if (pos_ > 0) {
        std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
        end_ -= pos_;
        pos_ = 0;
      }
      ssize_t n;
      do {
        n = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
      } while (n < 0 && errno == EINTR);
      if (n < 0) {
        diags.error("io-error", {}, "cannot read '" + name + "': " + std::strerror(errno));
        return false;
      }
      if (n == 0) eof_ = true;
      end_ += static_cast<std::size_t>(n);
    }
  }

 private:
  int fd_;
  bool owned_;
  std::size_t max_line_;
  bool eof_ = false;
  std::vector<char> buf_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t line_ = 0;
};

struct Slot {
  FieldKind kind = FieldKind::Boolean;
  std::size_t index = kNoSlot;  // index in Sample::bools / numbers / texts
};

// Sizes the sample vectors for the bound fields and returns the slot of each.
std::vector<Slot> slots_of(std::span<const Field> fields, std::size_t counts[3]) {
  std::vector<Slot> slots;
  counts[0] = counts[1] = counts[2] = 0;
  for (const Field& f : fields) {
    std::size_t k = static_cast<std::size_t>(f.kind);
    slots.push_back({f.kind, counts[k]++});
  }
  return slots;
}

void size_sample(Sample& s, const std::size_t counts[3]) {
  s.bools.resize(counts[0]);
  s.numbers.resize(counts[1]);
  s.texts.resize(counts[2]);
}

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out.empty() ? "(none)" : out;
}

std::string pick_time_column(const std::vector<std::string>& cols) {
  for (const char* c : {"t", "time", "step"}) {
    if (std::find(cols.begin(), cols.end(), c) != cols.end()) return c;
  }
  return {};
}

const char* kind_name(FieldKind k) {
  switch (k) {
    case FieldKind::Boolean: return "a 0/1 predicate value";
    case FieldKind::Number: return "a number";
    case FieldKind::Text: return "a value";
  }
  return "a value";
}

// ---------------------------------------------------------------------------
// CSV

// Splits one CSV line into fields (byte ranges); double quotes group a field
// and `""` inside quotes is a literal quote.  Returns false on an unterminated
// quote (the offset of the opening quote in `bad`).
struct FieldRange {
  std::size_t begin, end;  // of the field's content (inside the quotes)
};

bool split_csv(std::string_view line, std::vector<FieldRange>& out, std::size_t& bad) {
  out.clear();
  std::size_t i = 0, n = line.size();
  for (;;) {
    std::size_t start = i;
    while (start < n && line[start] == ' ') ++start;
    if (start < n && line[start] == '"') {
      std::size_t j = start + 1;
      for (;;) {
        if (j >= n) {
          bad = start;
          return false;
        }
        if (line[j] == '"') {
          if (j + 1 < n && line[j + 1] == '"') {
            j += 2;
            continue;
          }
          break;
        }
        ++j;
      }
      out.push_back({start + 1, j});
      std::size_t k = j + 1;
      while (k < n && line[k] != ',') ++k;
      if (k >= n) return true;
      i = k + 1;
    } else {
      const void* c = i < n ? std::memchr(line.data() + i, ',', n - i) : nullptr;
      std::size_t stop = c ? static_cast<std::size_t>(static_cast<const char*>(c) - line.data()) : n;
      out.push_back({i, stop});
      if (!c) return true;
      i = stop + 1;
    }
  }
}

class CsvReader final : public TraceReader {
 public:
  CsvReader(std::string name, std::unique_ptr<LineSource> src)
      : TraceReader(std::move(name)), src_(std::move(src)) {}

  bool read_header(Diagnostics& diags) {
    std::string_view line;
    for (;;) {
      if (!src_->next(line, diags, name_)) {
        if (!diags.has_errors()) diags.error("csv-header", {}, "'" + name_ + "' is empty: a CSV trace needs a header row");
        return false;
      }
      if (is_blank(line) || line.front() == '#') continue;
      break;
    }
    header_line_ = src_->line_number();
    header_text_ = std::string(line);
    std::vector<FieldRange> ranges;
    std::size_t bad = 0;
    if (!split_csv(line, ranges, bad)) {
      diags.add(excerpt_error("csv-syntax", name_, header_line_, line, bad, bad + 1,
                              "unterminated double quote"));
      return false;
    }
    std::map<std::string, std::size_t> seen;
    for (const FieldRange& r : ranges) {
      std::string col(trim(line.substr(r.begin, r.end - r.begin)));
      if (col.empty()) {
        diags.add(excerpt_error("csv-header", name_, header_line_, line, r.begin, r.end + 1,
                                "empty column name in the header row"));
        return false;
      }
      if (seen.count(col)) {
        diags.add(excerpt_error("csv-header", name_, header_line_, line, r.begin, r.end,
                                "duplicate column '" + col + "'"));
        return false;
      }
      seen[col] = columns_.size();
      columns_.push_back(col);
      column_ranges_.push_back(r);
    }
    time_column_ = pick_time_column(columns_);
    if (!time_column_.empty()) time_index_ = seen[time_column_];
    return true;
  }

  TraceFormat format() const override { return TraceFormat::Csv; }
  std::vector<std::string> columns() const override { return columns_; }
  std::string time_column() const override { return time_column_; }

  bool bind(std::span<const Field> fields, Diagnostics& diags) override {
    slots_ = slots_of(fields, counts_);
    of_column_.assign(columns_.size(), Slot{});
    present_.assign(fields.size(), false);
    bool ok = true;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      auto it = std::find(columns_.begin(), columns_.end(), fields[i].name);
      if (it == columns_.end()) {
        if (fields[i].required) {
          Diagnostic d = excerpt_error(
              "missing-column", name_, header_line_, header_text_, 0, header_text_.size(),
              "no column '" + fields[i].name + "' in the header (columns: " + list_names(columns_) + ")");
          diags.add(std::move(d));
          ok = false;
        }
        continue;
      }
      present_[i] = true;
      of_column_[static_cast<std::size_t>(it - columns_.begin())] = slots_[i];
    }
    return ok;
  }

  bool present(std::size_t field) const override { return field < present_.size() && present_[field]; }

  bool next(Sample& s, Diagnostics& diags) override {
    std::string_view line;
    for (;;) {
      if (!src_->next(line, diags, name_)) return false;
      if (line.empty() || line.front() == '#' || is_blank(line)) continue;
      break;
    }
    size_sample(s, counts_);
    s.step = step_++;
    s.line = src_->line_number();
    s.time = static_cast<double>(s.step);
    // Fast path: unquoted fields separated by commas, scanned once.
    const char* p = line.data();
    const char* end = p + line.size();
    std::size_t col = 0;
    const std::size_t ncols = columns_.size();
    for (;;) {
      if (p < end && (*p == '"' || *p == ' ')) return slow_row(line, s, diags);
      const char* q = static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
      const char* stop = q ? q : end;
      if (col >= ncols) {
        return fail(diags, line, static_cast<std::size_t>(p - line.data()), line.size(), "csv-field-count",
                    "too many fields: the header has " + std::to_string(ncols) + " columns");
      }
      if (!decode(col, std::string_view(p, static_cast<std::size_t>(stop - p)), s, diags, line,
                  static_cast<std::size_t>(p - line.data()))) {
        return false;
      }
      ++col;
      if (!q) break;
      p = q + 1;
    }
    if (col != ncols) {
      return fail(diags, line, line.size(), line.size() + 1, "csv-field-count",
                  "expected " + std::to_string(ncols) + " fields, found " + std::to_string(col));
    }
    return check_time(s, diags, line);
  }

 private:
  bool fail(Diagnostics& diags, std::string_view line, std::size_t b, std::size_t e, const char* code,
            std::string msg) {
    diags.add(excerpt_error(code, name_, src_->line_number(), line, b, e, std::move(msg)));
    return false;
  }

  bool decode(std::size_t col, std::string_view raw, Sample& s, Diagnostics& diags,
              std::string_view line, std::size_t offset) {
    if (col == time_index_) {
      std::string_view v = trim(raw);
      auto t = parse_number(v);
      if (!t) {
        return fail(diags, line, offset, offset + raw.size(), "csv-value",
                    "time column '" + time_column_ + "' must be a number, found '" + std::string(raw) + "'");
      }
      s.time = *t;
    }
    const Slot& slot = of_column_[col];
    if (slot.index == kNoSlot) return true;
    switch (slot.kind) {
      case FieldKind::Boolean: {
        std::optional<bool> b = raw.size() == 1 ? parse_bool(raw) : parse_bool(trim(raw));
        if (!b) {
          return fail(diags, line, offset, offset + std::max<std::size_t>(raw.size(), 1), "csv-value",
                      "column '" + columns_[col] + "' must be 0, 1, true or false, found '" +
                          std::string(raw) + "'");
        }
        s.bools[slot.index] = *b;
        return true;
      }
      case FieldKind::Number: {
        auto v = parse_number(trim(raw));
        if (!v) {
          return fail(diags, line, offset, offset + std::max<std::size_t>(raw.size(), 1), "csv-value",
                      "column '" + columns_[col] + "' must be a finite number, found '" +
                          std::string(raw) + "'");
        }
        s.numbers[slot.index] = *v;
        return true;
      }
      case FieldKind::Text: s.texts[slot.index].assign(trim(raw)); return true;
    }
    return true;
  }

  bool slow_row(std::string_view line, Sample& s, Diagnostics& diags) {
    std::size_t bad = 0;
    if (!split_csv(line, ranges_, bad)) {
      return fail(diags, line, bad, bad + 1, "csv-syntax", "unterminated double quote");
    }
    if (ranges_.size() != columns_.size()) {
      return fail(diags, line, ranges_.size() > columns_.size() ? ranges_[columns_.size()].begin : line.size(),
                  line.size() + 1, "csv-field-count",
                  "expected " + std::to_string(columns_.size()) + " fields, found " +
                      std::to_string(ranges_.size()));
    }
    for (std::size_t c = 0; c < ranges_.size(); ++c) {
      std::string_view raw = line.substr(ranges_[c].begin, ranges_[c].end - ranges_[c].begin);
      if (!decode(c, raw, s, diags, line, ranges_[c].begin)) return false;
    }
    return check_time(s, diags, line);
  }

  bool check_time(Sample& s, Diagnostics& diags, std::string_view line) {
    if (time_index_ == kNoSlot) return true;
    if (s.step > 0 && s.time < last_time_) {
      FieldRange r = locate(line, time_index_);
      return fail(diags, line, r.begin, r.end, "time-not-monotonic",
                  "time goes backwards: " + std::string(line.substr(r.begin, r.end - r.begin)) +
                      " after " + format_time(last_time_));
    }
    last_time_ = s.time;
    return true;
  }

  FieldRange locate(std::string_view line, std::size_t col) {
    std::size_t bad = 0;
    if (split_csv(line, ranges_, bad) && col < ranges_.size()) return ranges_[col];
    return {0, line.size()};
  }

  static std::string format_time(double t) {
    char buf[64];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, t);
    (void)ec;
    return std::string(buf, p);
  }

  std::unique_ptr<LineSource> src_;
  std::vector<std::string> columns_;
  std::vector<FieldRange> column_ranges_;
  std::string header_text_;
  std::uint64_t header_line_ = 0;
  std::string time_column_;
  std::size_t time_index_ = kNoSlot;
  std::vector<Slot> slots_;
  std::vector<Slot> of_column_;
  std::vector<bool> present_;
  std::size_t counts_[3] = {0, 0, 0};
  std::vector<FieldRange> ranges_;
  std::uint64_t step_ = 0;
  double last_time_ = 0;
};

// ---------------------------------------------------------------------------
// JSON Lines

using Json = nlohmann::json;

// Byte range of `"key"` in the line, for diagnostics about a key's value.
std::pair<std::size_t, std::size_t> find_key(std::string_view line, const std::string& key) {
  std::string quoted = "\"" + key + "\"";
  std::size_t at = line.find(quoted);
  if (at == std::string_view::npos) return {0, line.size()};
  return {at, at + quoted.size()};
}

class JsonlReader final : public TraceReader {
 public:
  JsonlReader(std::string name, std::unique_ptr<LineSource> src)
      : TraceReader(std::move(name)), src_(std::move(src)) {}

  bool read_first(Diagnostics& diags) {
    if (!read_record(diags)) {
      if (!diags.has_errors()) diags.error("jsonl-empty", {}, "'" + name_ + "' has no records");
      return false;
    }
    have_pending_ = true;
    for (auto& [k, v] : pending_.items()) {
      if (k == "ap" && v.is_object()) {
        for (auto& [ak, av] : v.items()) {
          (void)av;
          columns_.push_back(ak);
        }
      } else {
        columns_.push_back(k);
      }
    }
    time_column_ = pick_time_column(columns_);
    first_line_ = pending_line_;
    first_text_ = pending_text_;
    return true;
  }

  TraceFormat format() const override { return TraceFormat::Jsonl; }
  std::vector<std::string> columns() const override { return columns_; }
  std::string time_column() const override { return time_column_; }

  bool bind(std::span<const Field> fields, Diagnostics& diags) override {
    fields_.assign(fields.begin(), fields.end());
    slots_ = slots_of(fields, counts_);
    present_.assign(fields.size(), false);
    bool ok = true;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      bool found = std::find(columns_.begin(), columns_.end(), fields[i].name) != columns_.end();
      present_[i] = found;
      if (!found && fields[i].required) {
        diags.add(excerpt_error("missing-column", name_, first_line_, first_text_, 0, first_text_.size(),
                                "the first record has no key '" + fields[i].name +
                                    "' (records may omit keys later, never in the first one; keys: " +
                                    list_names(columns_) + ")"));
        ok = false;
      }
    }
    held_.bools.assign(counts_[0], 0);
    held_.numbers.assign(counts_[1], 0.0);
    held_.texts.assign(counts_[2], std::string());
    return ok;
  }

  bool present(std::size_t field) const override { return field < present_.size() && present_[field]; }

  bool next(Sample& s, Diagnostics& diags) override {
    if (!have_pending_ && !read_record(diags)) return false;
    have_pending_ = false;
    const Json& rec = pending_;
    std::string_view line = pending_text_;
    // Hold-last: start from the previous values, overwrite what the record has.
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if (!present_[i]) continue;
      const Field& f = fields_[i];
      const Json* v = nullptr;
      if (auto ap = rec.find("ap"); ap != rec.end() && ap->is_object()) {
        if (auto it = ap->find(f.name); it != ap->end()) v = &*it;
      }
      if (!v) {
        if (auto it = rec.find(f.name); it != rec.end() && f.name != "ap") v = &*it;
      }
      if (!v) continue;
      const Slot& slot = slots_[i];
      switch (f.kind) {
        case FieldKind::Boolean: {
          std::optional<bool> b;
          if (v->is_boolean()) b = v->get<bool>();
          else if (v->is_number_integer() || v->is_number_unsigned()) {
            auto n = v->get<std::int64_t>();
            if (n == 0 || n == 1) b = n == 1;
          } else if (v->is_string()) b = parse_bool(v->get<std::string>());
          if (!b) return type_error(diags, line, f, *v);
          held_.bools[slot.index] = *b;
          break;
        }
        case FieldKind::Number:
          if (!v->is_number()) return type_error(diags, line, f, *v);
          held_.numbers[slot.index] = v->get<double>();
          if (!std::isfinite(held_.numbers[slot.index])) return type_error(diags, line, f, *v);
          break;
        case FieldKind::Text:
          held_.texts[slot.index] = v->is_string() ? v->get<std::string>() : v->dump();
          break;
      }
    }
    s.bools = held_.bools;
    s.numbers = held_.numbers;
    s.texts = held_.texts;
    s.step = step_++;
    s.line = pending_line_;
    s.time = static_cast<double>(s.step);
    if (!time_column_.empty()) {
      auto it = rec.find(time_column_);
      if (it == rec.end() || !it->is_number()) {
        diags.add(excerpt_error("jsonl-time", name_, pending_line_, line, 0, line.size(),
                                it == rec.end() ? "record has no time key '" + time_column_ +
                                                      "' (the first record has one, so every record must)"
                                                : "time key '" + time_column_ + "' must be a number"));
        return false;
      }
      s.time = it->get<double>();
      if (s.step > 0 && s.time < last_time_) {
        auto [b, e] = find_key(line, time_column_);
        diags.add(excerpt_error("time-not-monotonic", name_, pending_line_, line, b, e,
                                "time goes backwards: " + it->dump() + " after " + Json(last_time_).dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace)));
        return false;
      }
      last_time_ = s.time;
    }
    return true;
  }

 private:
  bool type_error(Diagnostics& diags, std::string_view line, const Field& f, const Json& v) {
    auto [b, e] = find_key(line, f.name);
    diags.add(excerpt_error("jsonl-value", name_, pending_line_, line, b, e,
                            "'" + f.name + "' must be " + kind_name(f.kind) + ", found " + v.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace)));
    return false;
  }

  // Reads the next non-blank record into pending_; metadata records
  // ({"ltlc": {...}} alone) are skipped.
  bool read_record(Diagnostics& diags) {
    std::string_view line;
    for (;;) {
      if (!src_->next(line, diags, name_)) return false;
      if (is_blank(line)) continue;
      try {
        pending_ = Json::parse(line.begin(), line.end());
      } catch (const Json::parse_error& e) {
        std::size_t at = e.byte == 0 ? 0 : e.byte - 1;
        std::string what = e.what();
        if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
        diags.add(excerpt_error("jsonl-syntax", name_, src_->line_number(), line, at, at + 1,
                                "invalid JSON: " + what));
        return false;
      } catch (const Json::exception& e) {
        // e.g. out_of_range 406: a number literal beyond double's range.
        std::string what = e.what();
        if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
        diags.add(excerpt_error("jsonl-syntax", name_, src_->line_number(), line, 0, line.size(),
                                "invalid JSON: " + what));
        return false;
      }
      if (!pending_.is_object()) {
        diags.add(excerpt_error("jsonl-syntax", name_, src_->line_number(), line, 0, line.size(),
                                "each line must be a JSON object"));
        return false;
      }
      if (pending_.size() == 1 && pending_.contains("ltlc")) continue;
      pending_text_.assign(line);
      pending_line_ = src_->line_number();
      return true;
    }
  }

  std::unique_ptr<LineSource> src_;
  Json pending_;
  std::string pending_text_;
  std::uint64_t pending_line_ = 0;
  bool have_pending_ = false;
  std::uint64_t first_line_ = 0;
  std::string first_text_;
  std::vector<std::string> columns_;
  std::string time_column_;
  std::vector<Field> fields_;
  std::vector<Slot> slots_;
  std::vector<bool> present_;
  std::size_t counts_[3] = {0, 0, 0};
  Sample held_;
  std::uint64_t step_ = 0;
  double last_time_ = 0;
};

// ---------------------------------------------------------------------------
// Lasso words

class WordReader final : public TraceReader {
 public:
  WordReader(std::string name, Word w) : TraceReader(std::move(name)), word_(std::move(w)) {}
  TraceFormat format() const override { return TraceFormat::Word; }
  std::vector<std::string> columns() const override { return word_.lasso.aps; }
  std::string time_column() const override { return {}; }
  std::optional<std::uint64_t> loop_start() const override {
    if (!word_.has_cycle) return std::nullopt;
    return word_.lasso.prefix.size();
  }
  bool bind(std::span<const Field> fields, Diagnostics& diags) override {
    slots_ = slots_of(fields, counts_);
    index_.assign(fields.size(), kNoSlot);
    bool ok = true;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::size_t k = word_.lasso.index_of(fields[i].name);
      if (k < word_.lasso.aps.size() && fields[i].kind != FieldKind::Number) {
        index_[i] = k;
        continue;
      }
      if (fields[i].required) {
        diags.error("missing-column", {},
                    "'" + name_ + "': the word never mentions '" + fields[i].name + "'" +
                        (fields[i].kind == FieldKind::Number ? " (words carry predicates only)" : "") +
                        " (propositions: " + list_names(word_.lasso.aps) + ")");
        ok = false;
      }
    }
    return ok;
  }
  bool present(std::size_t field) const override {
    return field < index_.size() && index_[field] != kNoSlot;
  }
  bool next(Sample& s, Diagnostics&) override {
    if (pos_ >= word_.lasso.size()) return false;
    size_sample(s, counts_);
    const ltl::Valuation& v = word_.lasso.at(pos_);
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      if (index_[i] == kNoSlot) continue;
      if (slots_[i].kind == FieldKind::Boolean) s.bools[slots_[i].index] = v[index_[i]];
      else if (slots_[i].kind == FieldKind::Text) s.texts[slots_[i].index] = v[index_[i]] ? "1" : "0";
    }
    s.step = pos_;
    s.line = 0;
    s.time = static_cast<double>(pos_);
    ++pos_;
    return true;
  }

 private:
  Word word_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> index_;
  std::size_t counts_[3] = {0, 0, 0};
  std::size_t pos_ = 0;
};

std::unique_ptr<TraceReader> make_reader(std::string name, std::unique_ptr<LineSource> src,
                                         TraceFormat format, Diagnostics& diags) {
  if (format == TraceFormat::Csv) {
    auto r = std::make_unique<CsvReader>(std::move(name), std::move(src));
    if (!r->read_header(diags)) return nullptr;
    return r;
  }
  auto r = std::make_unique<JsonlReader>(std::move(name), std::move(src));
  if (!r->read_first(diags)) return nullptr;
  return r;
}

std::unique_ptr<TraceReader> make_word_reader(std::string name, std::string text, Diagnostics& diags) {
  auto file = std::make_shared<const SourceFile>(name, std::move(text));
  std::optional<Word> w = parse_word(file, diags);
  if (!w) return nullptr;
  return std::make_unique<WordReader>(std::move(name), std::move(*w));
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
    return make_word_reader(name, std::move(text), diags);
  }
#ifdef POSIX_FADV_SEQUENTIAL
  if (path != "-") ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
  auto src = std::make_unique<LineSource>(fd, path != "-", opt);
  return make_reader(std::move(name), std::move(src), format, diags);
}

std::unique_ptr<TraceReader> open_trace_text(std::string name, std::string text, TraceFormat format,
                                             Diagnostics& diags, const ReaderOptions& opt) {
  if (format == TraceFormat::Word) return make_word_reader(std::move(name), std::move(text), diags);
  auto src = std::make_unique<LineSource>(std::move(text), opt);
  return make_reader(std::move(name), std::move(src), format, diags);
}

// ---------------------------------------------------------------------------
// Word parser

// A word without cycle{} (a finite trace), scanned here.
std::optional<Word> parse_finite_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags);

namespace {

// Collects the literals of a cube; false if `f` is not a conjunction of literals.
bool cube_literals(const ltl::Formula& f, std::vector<std::pair<std::string, bool>>& lits) {
  switch (f.op()) {
    case ltl::Op::True: return true;
    case ltl::Op::Ap: lits.emplace_back(f.ap_name(), true); return true;
    case ltl::Op::Not:
      if (!f[0].is(ltl::Op::Ap)) return false;
      lits.emplace_back(f[0].ap_name(), false);
      return true;
    case ltl::Op::And:
      for (const ltl::Formula& c : f.children()) {
        if (!cube_literals(c, lits)) return false;
      }
      return true;
    default: return false;
  }
}

}  // namespace

namespace {

// Turns parsed letters into concrete valuations (each must be a cube).
std::optional<Word> concrete_word(const std::shared_ptr<const SourceFile>& file,
                                  const std::vector<ltl::Formula>& prefix,
                                  const std::vector<ltl::Formula>& cycle,
                                  const std::vector<SourceRange>& ranges, Diagnostics& diags) {
  Word w;
  w.has_cycle = !cycle.empty();
  std::size_t errors_before = diags.error_count();
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::pair<std::string, bool>>> letters;
  std::vector<ltl::Formula> all(prefix);
  all.insert(all.end(), cycle.begin(), cycle.end());
  for (std::size_t k = 0; k < all.size(); ++k) {
    SourceRange r = k < ranges.size() ? ranges[k] : SourceRange{file, 0, 0};
    std::vector<std::pair<std::string, bool>> lits;
    if (!cube_literals(all[k], lits)) {
      bool f = all[k].is_false();
      diags.error(f ? "word-contradiction" : "word-letter-not-concrete", r,
                  f ? "this letter is unsatisfiable (false, or a proposition both set and negated)"
                    : "a trace letter must be a conjunction of literals (a concrete valuation)");
      letters.emplace_back();
      continue;
    }
    std::sort(lits.begin(), lits.end());
    bool contradiction = false;
    for (std::size_t i = 1; i < lits.size(); ++i) {
      if (lits[i].first == lits[i - 1].first && lits[i].second != lits[i - 1].second) contradiction = true;
    }
    if (contradiction) {
      diags.error("word-contradiction", r, "a proposition is both set and negated in this letter");
    }
    for (const std::string& name : all[k].atomic_propositions()) {
      if (!index.count(name)) {
        index[name] = w.lasso.aps.size();
        w.lasso.aps.push_back(name);
      }
    }
    letters.push_back(std::move(lits));
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  for (std::size_t k = 0; k < all.size(); ++k) {
    ltl::Valuation v(w.lasso.aps.size(), false);
    for (const auto& [name, value] : letters[k]) v[index[name]] = value;
    (k < prefix.size() ? w.lasso.prefix : w.lasso.cycle).push_back(std::move(v));
  }
  w.letter_ranges = ranges;
  return w;
}

}  // namespace

std::optional<Word> parse_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags) {
  // Words with a cycle use Spot's syntax through frontend/word.h (the same
  // parser as `ltlc automaton --accept-word`); a word without `cycle{}` is
  // a finite trace, split here with the same letter syntax.
  const std::string& t = file->text();
  bool has_cycle = false;
  for (std::size_t at = t.find("cycle"); at != std::string::npos && !has_cycle; at = t.find("cycle", at + 1)) {
    std::size_t j = at + 5;
    while (j < t.size() && (t[j] == ' ' || t[j] == '\t')) ++j;
    has_cycle = j < t.size() && t[j] == '{';
  }
  if (has_cycle) {
    ltl::ParsedWord pw = ltl::parse_word(file, diags);
    if (!pw.ok) return std::nullopt;
    return concrete_word(file, pw.word.prefix, pw.word.cycle, pw.letter_ranges, diags);
  }
  return parse_finite_word(file, diags);
}

std::optional<Word> parse_finite_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags) {
  const std::string& text = file->text();
  std::size_t errors_before = diags.error_count();
  struct Piece {
    std::size_t begin, end;
    bool in_cycle;
  };
  std::vector<Piece> pieces;
  bool has_cycle = false;
  std::size_t i = 0, n = text.size();
  auto skip_ws = [&] {
    while (i < n && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    // Comment lines start with '#'.
    if (i < n && text[i] == '#') {
      while (i < n && text[i] != '\n') ++i;
    }
  };
  auto err = [&](std::size_t b, std::size_t e, const std::string& msg, const char* code = "word-syntax") {
    diags.error(code, SourceRange{file, b, std::min(std::max(e, b + 1), n)}, msg);
  };
  // Scans one letter up to ';', '}' or the end, honouring quoted names.
  auto scan_letter = [&](bool in_cycle) -> bool {
    skip_ws();
    std::size_t b = i;
    while (i < n && text[i] != ';' && text[i] != '}' && text[i] != '{') {
      if (text[i] == '"') {
        ++i;
        while (i < n && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      }
      if (i < n) ++i;
    }
    std::size_t e = i;
    while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\n' || text[e - 1] == '\r')) --e;
    if (e == b) {
      err(b, b + 1, "expected a letter (a Boolean formula such as 'a & !b', or '1')");
      return false;
    }
    pieces.push_back({b, e, in_cycle});
    return true;
  };
  skip_ws();
  while (i < n) {
    skip_ws();
    if (i >= n) break;
    if (text.compare(i, 5, "cycle") == 0) {
      std::size_t kw = i;
      std::size_t j = i + 5;
      while (j < n && (text[j] == ' ' || text[j] == '\t')) ++j;
      if (j < n && text[j] == '{') {
        i = j + 1;
        skip_ws();
        if (i < n && text[i] == '}') {
          err(kw, i + 1, "cycle{} must contain at least one letter", "word-empty-cycle");
          return std::nullopt;
        }
        for (;;) {
          if (!scan_letter(true)) return std::nullopt;
          if (i < n && text[i] == ';') {
            ++i;
            continue;
          }
          if (i < n && text[i] == '}') break;
          err(i, i + 1, "expected ';' or '}' in cycle{...}");
          return std::nullopt;
        }
        ++i;
        has_cycle = true;
        skip_ws();
        if (i < n) {
          err(i, n, "unexpected text after cycle{...} (the cycle ends the word)");
          return std::nullopt;
        }
        break;
      }
    }
    if (!scan_letter(false)) return std::nullopt;
    if (i < n && text[i] == ';') {
      ++i;
      continue;
    }
    if (i < n) {
      err(i, i + 1, std::string("unexpected '") + text[i] + "'");
      return std::nullopt;
    }
  }
  if (pieces.empty()) {
    err(0, 1, "empty word: give letters separated by ';', optionally ending with cycle{...}");
    return std::nullopt;
  }
  Word w;
  w.has_cycle = has_cycle;
  std::vector<std::vector<std::pair<std::string, bool>>> letters;
  std::map<std::string, std::size_t> index;
  for (const Piece& p : pieces) {
    ltl::ParsedFormula pf = ltl::parse_formula(file, p.begin, p.end, diags);
    if (!pf.ok()) continue;
    std::vector<std::pair<std::string, bool>> lits;
    if (!cube_literals(pf.formula, lits)) {
      err(p.begin, p.end,
          pf.formula.is_false()
              ? "this letter is unsatisfiable (false, or a proposition both set and negated)"
              : "a trace letter must be a conjunction of literals (a concrete valuation), found '" +
                    text.substr(p.begin, p.end - p.begin) + "'",
          pf.formula.is_false() ? "word-contradiction" : "word-letter-not-concrete");
      continue;
    }
    std::sort(lits.begin(), lits.end());
    bool contradiction = false;
    for (std::size_t k = 1; k < lits.size(); ++k) {
      if (lits[k].first == lits[k - 1].first && lits[k].second != lits[k - 1].second) contradiction = true;
    }
    if (contradiction) {
      err(p.begin, p.end, "a proposition is both set and negated in this letter", "word-contradiction");
      continue;
    }
    // Order of first occurrence in the text (by source order of the AP list).
    for (const ltl::ApOccurrence& occ : pf.aps) {
      if (!index.count(occ.name)) {
        index[occ.name] = w.lasso.aps.size();
        w.lasso.aps.push_back(occ.name);
      }
    }
    letters.push_back(std::move(lits));
    w.letter_ranges.push_back(SourceRange{file, p.begin, p.end});
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ltl::Valuation v(w.lasso.aps.size(), false);
    for (const auto& [name, value] : letters[k]) v[index[name]] = value;
    (pieces[k].in_cycle ? w.lasso.cycle : w.lasso.prefix).push_back(std::move(v));
  }
  return w;
}

}  // namespace ltlc::verify
