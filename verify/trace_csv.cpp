// CSV traces: a header row, then one row per sample (docs/check.md, "Trace
// formats").  Only the bound columns are decoded.
#include <algorithm>
#include <bit>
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
  CsvReader(std::string name, std::unique_ptr<LineSource> src, bool fast_path)
      : TraceReader(std::move(name)), src_(std::move(src)), fast_path_(fast_path) {}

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
    std::vector<Action> cols;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const Slot& slot = of_column_[c];
      Action a{Act::Skip, {slot.index}};
      if (c == time_index_)
        a.kind = slot.index == kNoSlot || slot.kind == FieldKind::Number ? Act::Time : Act::General;
      else if (slot.index != kNoSlot)
        a.kind = slot.kind == FieldKind::Boolean  ? Act::Bool
                 : slot.kind == FieldKind::Number ? Act::Number
                                                  : Act::Text;
      cols.push_back(a);
    }
    // Four predicate columns in a row, not the last of the row, become one
    // Bool4 action (read as one 8-byte word "d,d,d,d,").
    actions_.clear();
    for (std::size_t c = 0; c < cols.size();) {
      if (std::endian::native == std::endian::little && c + 4 < cols.size() &&
          cols[c].kind == Act::Bool && cols[c + 1].kind == Act::Bool &&
          cols[c + 2].kind == Act::Bool && cols[c + 3].kind == Act::Bool) {
        actions_.push_back(
            {Act::Bool4,
             {cols[c].slot[0], cols[c + 1].slot[0], cols[c + 2].slot[0], cols[c + 3].slot[0]}});
        c += 4;
      } else {
        actions_.push_back(cols[c++]);
      }
    }
    return ok;
  }

  bool present(std::size_t field) const override {
    return field < present_.size() && present_[field];
  }

  // Note [csv fast path]: three ways to read a row, tried in order.
  //  1. The row layout of the previous row (Note [csv row layout]): a few
  //     word compares and loads at known offsets.
  //  2. The scanner (scan_row): the row scanned once in place in the line
  //     source's buffer (LineSource::window: complete lines, the last one
  //     ending in '\n'), with a per-column action decided at bind(): skip
  //     the field, read a 0/1 (four at once for four predicate columns in a
  //     row), or read a plain decimal number (eight digits at once).
  //  3. The general path (read_line): anything else — a blank or comment
  //     line, quotes, blanks around a value, `true`/`false`, exponents, a bad
  //     value, a wrong field count, time going backwards.  It accepts the
  //     same rows with the same values as 1 and 2 and reports every error
  //     with its location, so 1 and 2 change the speed, never the result
  //     (tests: Csv.*PathAndGeneralPathAgree).
  // Only path 1 is inline in next(); the rest is in next_general, so that
  // the common case needs few registers.
  bool next(Sample& s, Diagnostics& diags) override {
    if (has_window_ && layout_.valid && s.bools.size() == counts_[0] &&
        s.numbers.size() == counts_[1] && layout_row(s)) [[likely]] {
      if (cur_ == lim_) [[unlikely]]
        end_window();
      return true;
    }
    return next_general(s, diags);
  }

 private:
  enum class Act : std::uint8_t { Skip, Bool, Bool4, Number, Text, Time, General };
  struct Action {
    Act kind = Act::Skip;
    std::size_t slot[4] = {kNoSlot, kNoSlot, kNoSlot, kNoSlot};  ///< [0] unless Bool4
  };

  // 10^k, exact in a double for k <= 22.
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  static bool is_end(char c) { return c == ',' || c == '\n' || c == '\r'; }
  static bool is_digit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

  // Reads the run of decimal digits at q into m (m = m * 10^n + digits),
  // eight at a time: the bytes xor '0' are the digit values, the first byte
  // above 9 ends the run, and three multiplications combine the digits
  // (Lemire, "Fast number parsing", 2018).  The buffer is padded, so the
  // 8-byte load never leaves it.  False past 18 digits in all.
  [[gnu::always_inline]] static bool read_digits(const char*& q, std::uint64_t& m, int& digits) {
    static constexpr std::uint64_t kScale[9] = {1,      10,      100,      1000,     10000,
                                                100000, 1000000, 10000000, 100000000};
    for (;;) {
      std::uint64_t w;
      std::memcpy(&w, q, sizeof w);
      const std::uint64_t t = w ^ 0x3030303030303030u;
      const std::uint64_t stop =
          (((t & 0x7F7F7F7F7F7F7F7Fu) + 0x7676767676767676u) | t) & 0x8080808080808080u;
      const int n = stop ? std::countr_zero(stop) >> 3 : 8;
      if (n == 0) return true;
      digits += n;
      if (digits > 18) return false;
      std::uint64_t v = t << (8 * (8 - n));  // n digits, leading zeros before them
      v = (v * 2561) >> 8;
      v = ((v & 0x00FF00FF00FF00FFu) * 6553601) >> 16;
      v = ((v & 0x0000FFFF0000FFFFu) * 42949672960001u) >> 32;
      m = m * kScale[n] + v;
      q += n;
      if (n < 8) return true;
    }
  }

  // A plain decimal [+-]digits[.digits] with at most 18 digits whose
  // mantissa is at most 2^53: mantissa / 10^fraction is then the correctly
  // rounded value (both operands are exact doubles and IEEE division rounds
  // correctly; Clinger, PLDI 1990), i.e. what std::from_chars returns.
  [[gnu::always_inline]] static bool fast_number(const char*& p, double& v) {
    const char* q = p;
    bool neg = false;
    if (*q == '-' || *q == '+') {
      neg = *q == '-';
      ++q;
    }
    std::uint64_t m = 0;
    int digits = 0;
    if (!read_digits(q, m, digits) || digits == 0) return false;
    int frac = 0;
    if (*q == '.') {
      ++q;
      const int before = digits;
      if (!read_digits(q, m, digits)) return false;
      frac = digits - before;
      if (frac == 0) return false;
    }
    if (!is_end(*q) || m > (std::uint64_t{1} << 53) || frac > 22) return false;
    double x = static_cast<double>(m);
    if (frac) x /= kPow10[frac];
    v = neg ? -x : x;
    p = q;
    return true;
  }

  // Everything the loop touches is in locals: stores through the uint8_t
  // predicate slots may alias any object, so members would be reloaded.
  bool fast_row(Sample& s) {
    const char* const row = cur_;
    if (!scan_row(s)) return false;
    learn_layout(row, cur_);
    return true;
  }

  bool scan_row(Sample& s) {
    const char* p = cur_;
    const char c0 = *p;
    if (c0 == '\n' || c0 == '\r' || c0 == '#' || c0 == ' ' || c0 == '\t') return false;
    double time = static_cast<double>(step_);
    const Action* a = actions_.data();
    const Action* const last = a + actions_.size() - 1;
    std::uint8_t* const bools = s.bools.data();
    double* const numbers = s.numbers.data();
    for (;; ++a) {
      switch (a->kind) {
        case Act::Skip:
          for (char c = *p; !is_end(c); c = *++p)
            if (c == '"') return false;
          break;
        case Act::Bool: {
          const char c = *p;
          if ((c != '0' && c != '1') || !is_end(p[1])) return false;
          bools[a->slot[0]] = static_cast<std::uint8_t>(c - '0');
          ++p;
          break;
        }
        case Act::Bool4: {
          // Bytes 0, 2, 4, 6 are '0' or '1' (0x30/0x31), bytes 1, 3, 5, 7
          // commas; the buffer is padded, so the load never leaves it.
          std::uint64_t w;
          std::memcpy(&w, p, sizeof w);
          if ((w & 0xFF00FF00FF00FF00u) != 0x2C002C002C002C00u ||
              (w & 0x00FE00FE00FE00FEu) != 0x0030003000300030u)
            return false;
          bools[a->slot[0]] = static_cast<std::uint8_t>(w & 1);
          bools[a->slot[1]] = static_cast<std::uint8_t>((w >> 16) & 1);
          bools[a->slot[2]] = static_cast<std::uint8_t>((w >> 32) & 1);
          bools[a->slot[3]] = static_cast<std::uint8_t>((w >> 48) & 1);
          p += 7;  // at the fourth comma
          break;
        }
        case Act::Number:
          if (!fast_number(p, numbers[a->slot[0]])) return false;
          break;
        case Act::Time:
          if (!fast_number(p, time)) return false;
          if (a->slot[0] != kNoSlot) numbers[a->slot[0]] = time;
          break;
        case Act::Text: {
          const char* b = p;
          if (*p == '"' || *p == ' ' || *p == '\t') return false;
          for (char c = *p; !is_end(c); c = *++p)
            if (c == '"') return false;
          const char* e = p;
          while (e > b && (e[-1] == ' ' || e[-1] == '\t')) --e;
          s.texts[a->slot[0]].assign(b, e);
          break;
        }
        case Act::General:
          return false;
      }
      if (a == last) break;
      if (*p != ',') return false;
      ++p;
    }
    if (*p == '\r') ++p;
    if (*p != '\n') return false;
    if (time_index_ != kNoSlot) {
      if (step_ > 0 && time < last_time_) return false;
      last_time_ = time;
    }
    s.time = time;
    s.step = step_++;
    s.line = line_base_ + ++pending_;
    cur_ = p + 1;
    return true;
  }

  // Note [csv row layout]: traces of fixed-width rows (0/1 predicates, a
  // step or time column of constant width) repeat one byte layout for many
  // rows.  After a row the scanner accepted, its layout is kept: length,
  // where the delimiters are, where each bound predicate's character is,
  // where the time field and its '.' are (only for rows of Skip/Bool/Time
  // columns, at most 64 bytes, ending in a bare '\n').  A later row of the
  // same length whose bytes equal to ',', '\n' or '"' are exactly the
  // layout's delimiters has the same fields at the same places, so it is
  // read without a scan: 8 bytes at a time for the delimiters, then the
  // predicate characters (each must be '0' or '1') and the time digits
  // (each must be a digit) at their offsets.  Any mismatch falls back to
  // the scanner, so the layout changes the speed, never the result.
  // Checked per 8-byte word: the delimiters and the predicate characters
  // (up to their low bit) by one mask and compare; the bytes of unbound
  // fields, which may hold anything but a delimiter or a quote, only when
  // the word has some.
  struct RowLayout {
    bool valid = false;
    std::uint32_t length = 0;  ///< bytes, the final '\n' included
    std::uint32_t words = 0;
    std::uint64_t fixed_mask[8] = {};   ///< 0xFF at delimiters, 0xFE at predicate characters
    std::uint64_t fixed_value[8] = {};  ///< ',' / '\n' there, '0' at predicate characters
    std::uint64_t skip[8] = {};         ///< 0x80 at the bytes of unbound fields
    std::uint32_t nbools = 0;
    std::uint16_t bool_at[64] = {};
    std::uint32_t bool_slot[64] = {};
    bool has_time = false;
    std::uint16_t time_at = 0, int_len = 0, frac_len = 0;  ///< "int.frac" or "int"
    std::size_t time_slot = kNoSlot;
  };

  // 0x80 at each byte of x equal to c (exact: no carry crosses a byte).
  static std::uint64_t bytes_equal(std::uint64_t x, char c) {
    const std::uint64_t z = x ^ (0x0101010101010101u * static_cast<unsigned char>(c));
    return ~(((z & 0x7F7F7F7F7F7F7F7Fu) + 0x7F7F7F7F7F7F7F7Fu) | z) & 0x8080808080808080u;
  }

  // The value of the n <= 8 digits at q, or false if one is not a digit.
  [[gnu::always_inline]] static bool digits_at(const char* q, unsigned n, std::uint64_t& v) {
    std::uint64_t w;
    std::memcpy(&w, q, sizeof w);
    std::uint64_t t = (w ^ 0x3030303030303030u) << (8 * (8 - n));  // the n digits, at the top
    const std::uint64_t bad =
        (((t & 0x7F7F7F7F7F7F7F7Fu) + 0x7676767676767676u) | t) & 0x8080808080808080u;
    if (bad) return false;
    t = (t * 2561) >> 8;
    t = ((t & 0x00FF00FF00FF00FFu) * 6553601) >> 16;
    v = ((t & 0x0000FFFF0000FFFFu) * 42949672960001u) >> 32;
    return true;
  }

  void learn_layout(const char* row, const char* next) {
    layout_.valid = false;
    const std::size_t len = static_cast<std::size_t>(next - row);
    if (len > 64 || len < 2 || row[len - 2] == '\r') return;
    RowLayout l;
    l.length = static_cast<std::uint32_t>(len);
    l.words = static_cast<std::uint32_t>((len + 7) / 8);
    std::size_t col = 0, start = 0;
    auto field = [&](std::size_t b, std::size_t e) {  // column `col` is row[b, e)
      const Slot& slot = of_column_[col];
      if (col == time_index_) {
        if (slot.index != kNoSlot && slot.kind != FieldKind::Number) return false;
        std::size_t dot = e;
        for (std::size_t k = b; k < e; ++k)
          if (row[k] == '.') dot = k;
        const std::size_t ni = dot - b, nf = dot == e ? 0 : e - dot - 1;
        if (ni == 0 || ni > 8 || nf > 8 || (dot != e && nf == 0)) return false;
        if (dot != e) {
          l.fixed_mask[dot / 8] |= std::uint64_t{0xFF} << (8 * (dot % 8));
          l.fixed_value[dot / 8] |= std::uint64_t{'.'} << (8 * (dot % 8));
        }
        l.has_time = true;
        l.time_at = static_cast<std::uint16_t>(b);
        l.int_len = static_cast<std::uint16_t>(ni);
        l.frac_len = static_cast<std::uint16_t>(nf);
        l.time_slot = slot.index;
        return true;
      }
      if (slot.index == kNoSlot) {
        for (std::size_t k = b; k < e; ++k) l.skip[k / 8] |= std::uint64_t{0x80} << (8 * (k % 8));
        return true;
      }
      if (slot.kind != FieldKind::Boolean || e != b + 1) return false;
      l.fixed_mask[b / 8] |= std::uint64_t{0xFE} << (8 * (b % 8));
      l.fixed_value[b / 8] |= std::uint64_t{'0'} << (8 * (b % 8));
      l.bool_at[l.nbools] = static_cast<std::uint16_t>(b);
      l.bool_slot[l.nbools++] = static_cast<std::uint32_t>(slot.index);
      return true;
    };
    for (std::size_t k = 0; k < len; ++k) {
      if (row[k] != ',' && row[k] != '\n') continue;
      l.fixed_mask[k / 8] |= std::uint64_t{0xFF} << (8 * (k % 8));
      l.fixed_value[k / 8] |= std::uint64_t{static_cast<unsigned char>(row[k])} << (8 * (k % 8));
      if (!field(start, k)) return;
      ++col;
      start = k + 1;
    }
    if (col != columns_.size()) return;
    l.valid = true;
    layout_ = l;
  }

  [[gnu::always_inline]] bool layout_row(Sample& s) {
    const RowLayout& l = layout_;
    const char* const p = cur_;
    if (static_cast<std::size_t>(lim_ - p) < l.length || p[0] == '#') return false;
    for (std::uint32_t w = 0; w < l.words; ++w) {
      std::uint64_t x;
      std::memcpy(&x, p + 8 * w, sizeof x);
      if ((x & l.fixed_mask[w]) != l.fixed_value[w]) return false;
      if (l.skip[w] &&
          ((bytes_equal(x, ',') | bytes_equal(x, '\n') | bytes_equal(x, '"')) & l.skip[w]))
        return false;
    }
    // Locals: the byte stores may alias the layout.
    std::uint8_t* const bools = s.bools.data();
    const std::uint16_t* const at = l.bool_at;
    const std::uint32_t* const slot = l.bool_slot;
    for (std::uint32_t k = 0, n = l.nbools; k < n; ++k)
      bools[slot[k]] = static_cast<std::uint8_t>(p[at[k]] & 1);
    double time = static_cast<double>(step_);
    if (l.has_time) {
      std::uint64_t ip = 0, fp = 0;
      if (!digits_at(p + l.time_at, l.int_len, ip)) return false;
      if (l.frac_len) {
        if (!digits_at(p + l.time_at + l.int_len + 1, l.frac_len, fp)) return false;
        static constexpr std::uint64_t kScale[9] = {1,      10,      100,      1000,     10000,
                                                    100000, 1000000, 10000000, 100000000};
        // At most 16 digits: the mantissa stays below 2^53 (Clinger's exact case).
        time = static_cast<double>(ip * kScale[l.frac_len] + fp) / kPow10[l.frac_len];
      } else {
        time = static_cast<double>(ip);
      }
      if (step_ > 0 && time < last_time_) return false;
      last_time_ = time;
      if (l.time_slot != kNoSlot) s.numbers[l.time_slot] = time;
    }
    s.time = time;
    s.step = step_++;
    s.line = line_base_ + ++pending_;
    cur_ = p + l.length;
    return true;
  }

  void end_window() {
    src_->consume(cur_, pending_);
    pending_ = 0;
    has_window_ = false;
  }

  // Sizes the sample, gets a window, and reads the row there or (without a
  // window, or for a row the fast path does not take) by the general path.
  [[gnu::noinline]] bool next_general(Sample& s, Diagnostics& diags) {
    if (s.bools.size() != counts_[0] || s.numbers.size() != counts_[1] ||
        s.texts.size() != counts_[2])
      size_sample(s, counts_);
    if (!fast_path_) return read_line(s, diags);
    if (!has_window_) {
      has_window_ = src_->window(cur_, lim_, diags, name_);
      if (!has_window_) return !diags.has_errors() && read_line(s, diags);
      line_base_ = src_->line_number();
    }
    if (fast_row(s)) {
      if (cur_ == lim_) end_window();
      return true;
    }
    end_window();
    return read_line(s, diags);
  }

  // The general path: one line from the line source (blank and comment
  // lines skipped), every field decoded with full diagnostics.
  bool read_line(Sample& s, Diagnostics& diags) {
    std::string_view line;
    for (;;) {
      if (!src_->next(line, diags, name_)) return false;
      if (line.empty() || line.front() == '#' || is_blank(line)) continue;
      break;
    }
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
  std::vector<Action> actions_;
  bool fast_path_ = true;
  bool has_window_ = false;
  const char* cur_ = nullptr;    ///< next unread row in the window
  const char* lim_ = nullptr;    ///< end of the window
  std::uint64_t pending_ = 0;    ///< rows read by the fast path, not yet consumed
  std::uint64_t line_base_ = 0;  ///< the line source's line number when the window was taken
  RowLayout layout_;
};

}  // namespace

std::unique_ptr<TraceReader> make_csv_reader(std::string name, std::unique_ptr<LineSource> src,
                                             Diagnostics& diags, bool fast_path) {
  auto r = std::make_unique<CsvReader>(std::move(name), std::move(src), fast_path);
  if (!r->read_header(diags)) return nullptr;
  return r;
}

}  // namespace ltlc::verify::detail
