// JSON Lines traces: one object per line, sparse records hold the last
// value (docs/check.md, "Trace formats").
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "verify/excerpt.h"
#include "verify/trace_source.h"

namespace ltlc::verify::detail {

namespace {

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
        diags.add(
            excerpt_error("missing-column", name_, first_line_, first_text_, 0, first_text_.size(),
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

  bool present(std::size_t field) const override {
    return field < present_.size() && present_[field];
  }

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
          if (v->is_boolean())
            b = v->get<bool>();
          else if (v->is_number_integer() || v->is_number_unsigned()) {
            auto n = v->get<std::int64_t>();
            if (n == 0 || n == 1) b = n == 1;
          } else if (v->is_string())
            b = parse_bool(v->get<std::string>());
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
                                it == rec.end()
                                    ? "record has no time key '" + time_column_ +
                                          "' (the first record has one, so every record must)"
                                    : "time key '" + time_column_ + "' must be a number"));
        return false;
      }
      s.time = it->get<double>();
      if (s.step > 0 && s.time < last_time_) {
        auto [b, e] = find_key(line, time_column_);
        diags.add(excerpt_error(
            "time-not-monotonic", name_, pending_line_, line, b, e,
            "time goes backwards: " + it->dump() + " after " +
                Json(last_time_).dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace)));
        return false;
      }
      last_time_ = s.time;
    }
    return true;
  }

 private:
  bool type_error(Diagnostics& diags, std::string_view line, const Field& f, const Json& v) {
    auto [b, e] = find_key(line, f.name);
    diags.add(
        excerpt_error("jsonl-value", name_, pending_line_, line, b, e,
                      "'" + f.name + "' must be " + kind_name(f.kind) + ", found " +
                          v.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace)));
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

}  // namespace

std::unique_ptr<TraceReader> make_jsonl_reader(std::string name, std::unique_ptr<LineSource> src,
                                               Diagnostics& diags) {
  auto r = std::make_unique<JsonlReader>(std::move(name), std::move(src));
  if (!r->read_first(diags)) return nullptr;
  return r;
}

}  // namespace ltlc::verify::detail
