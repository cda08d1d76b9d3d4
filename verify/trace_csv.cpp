// CSV traces: a header row, then one row per sample (docs/check.md, "Trace
// formats").  Only the bound columns are decoded.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <map>

#include "verify/excerpt.h"
#include "verify/trace_source.h"

namespace ltlc::verify::detail {

namespace {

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
      std::size_t stop =
          c ? static_cast<std::size_t>(static_cast<const char*>(c) - line.data()) : n;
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
        if (!diags.has_errors())
          diags.error("csv-header", {}, "'" + name_ + "' is empty: a CSV trace needs a header row");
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
              "no column '" + fields[i].name + "' in the header (columns: " + list_names(columns_) +
                  ")");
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

  bool present(std::size_t field) const override {
    return field < present_.size() && present_[field];
  }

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
      const char* q =
          static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
      const char* stop = q ? q : end;
      if (col >= ncols) {
        return fail(diags, line, static_cast<std::size_t>(p - line.data()), line.size(),
                    "csv-field-count",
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
  bool fail(Diagnostics& diags, std::string_view line, std::size_t b, std::size_t e,
            const char* code, std::string msg) {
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
                    "time column '" + time_column_ + "' must be a number, found '" +
                        std::string(raw) + "'");
      }
      s.time = *t;
    }
    const Slot& slot = of_column_[col];
    if (slot.index == kNoSlot) return true;
    switch (slot.kind) {
      case FieldKind::Boolean: {
        std::optional<bool> b = raw.size() == 1 ? parse_bool(raw) : parse_bool(trim(raw));
        if (!b) {
          return fail(diags, line, offset, offset + std::max<std::size_t>(raw.size(), 1),
                      "csv-value",
                      "column '" + columns_[col] + "' must be 0, 1, true or false, found '" +
                          std::string(raw) + "'");
        }
        s.bools[slot.index] = *b;
        return true;
      }
      case FieldKind::Number: {
        auto v = parse_number(trim(raw));
        if (!v) {
          return fail(diags, line, offset, offset + std::max<std::size_t>(raw.size(), 1),
                      "csv-value",
                      "column '" + columns_[col] + "' must be a finite number, found '" +
                          std::string(raw) + "'");
        }
        s.numbers[slot.index] = *v;
        return true;
      }
      case FieldKind::Text:
        s.texts[slot.index].assign(trim(raw));
        return true;
    }
    return true;
  }

  bool slow_row(std::string_view line, Sample& s, Diagnostics& diags) {
    std::size_t bad = 0;
    if (!split_csv(line, ranges_, bad)) {
      return fail(diags, line, bad, bad + 1, "csv-syntax", "unterminated double quote");
    }
    if (ranges_.size() != columns_.size()) {
      return fail(diags, line,
                  ranges_.size() > columns_.size() ? ranges_[columns_.size()].begin : line.size(),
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

}  // namespace

std::unique_ptr<TraceReader> make_csv_reader(std::string name, std::unique_ptr<LineSource> src,
                                             Diagnostics& diags) {
  auto r = std::make_unique<CsvReader>(std::move(name), std::move(src));
  if (!r->read_header(diags)) return nullptr;
  return r;
}

}  // namespace ltlc::verify::detail
