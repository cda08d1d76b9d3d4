#include "synthesis/codegen_writer.h"

#include <charconv>
#include <cmath>

#include "frontend/diagnostic.h"

namespace ltlc::synthesis::codegen {

void Writer::line(std::string_view s) {
  if (!s.empty()) out_.append(2 * indent_, ' ');
  out_ += s;
  out_ += '\n';
}

void Writer::open(std::string_view s) {
  line(s);
  ++indent_;
}

void Writer::close(std::string_view s) {
  if (indent_ > 0) --indent_;
  line(s);
}

void Writer::mid(std::string_view s) {
  if (indent_ > 0) --indent_;
  line(s);
  ++indent_;
}

void Writer::comment(std::string_view text) {
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    line(l.empty() ? std::string("//") : "// " + std::string(l));
    start = end + 1;
  }
}

void Writer::table(const Table& t) {
  if (!t.doc.empty()) comment(t.doc);
  const std::size_t n = t.rows.empty() ? 1 : t.rows.size();
  open("inline constexpr std::array<" + t.element + ", " + std::to_string(n) + "> " + t.name +
       "{{");
  if (t.rows.empty()) {
    // std::array cannot have 0 elements here (the tables are indexed by constants), so an
    // empty table holds one value-initialised row: `{}` also suits rows with enum members.
    std::string pad;
    for (std::size_t i = 0; i < t.padding_fields; ++i) pad += i ? ", 0" : "0";
    line((t.scalar_rows ? pad : std::string("{}")) + ",  // padding: the table is empty");
  }
  for (const TableRow& r : t.rows) {
    std::string s;
    for (std::size_t i = 0; i < r.fields.size(); ++i) s += (i ? ", " : "") + r.fields[i];
    if (!t.scalar_rows) s = "{" + s + "}";
    s += ",";
    if (!r.comment.empty()) s += "  // " + comment_text(r.comment);
    line(s);
  }
  close("}};");
}

void Writer::verbatim(std::string_view text) {
  out_ += text;
  if (!text.empty() && text.back() != '\n') out_ += '\n';
}

std::string number(double v) {
  if (std::isnan(v)) throw InvalidArgument("codegen: NaN constant");
  if (std::isinf(v)) {
    return v > 0 ? "std::numeric_limits<double>::infinity()"
                 : "-std::numeric_limits<double>::infinity()";
  }
  if (v == 0) return std::signbit(v) ? "-0.0" : "0.0";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string unsigned_literal(std::uint64_t v) { return std::to_string(v) + "u"; }

std::string bits_literal(std::uint64_t v, unsigned width) {
  if (width == 0) width = 1;
  std::string s = "0b";
  for (unsigned i = width; i-- > 0;) s += (v >> i & 1u) ? '1' : '0';
  return s + "u";
}

std::string bits_literal(const runtime::Bits& v, unsigned width) {
  if (width <= 64) return bits_literal(v.w[0], width);
  static const char* kHex = "0123456789abcdef";
  std::string s = "Bits::from_words(";
  for (unsigned k = 0; k < (width + 63) / 64 && k < runtime::Bits::kWords; ++k) {
    if (k) s += ", ";
    s += "0x";
    for (int d = 15; d >= 0; --d) s += kHex[(v.w[k] >> (4 * d)) & 15u];
    s += "u";
  }
  return s + ")";
}

std::string string_literal(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      static const char* kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      out += "\"\"";  // end the hex escape
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string comment_text(std::string_view s) {
  std::string out;
  for (unsigned char c : s) out += (c < 0x20 || c == 0x7f) ? ' ' : static_cast<char>(c);
  // A trailing backslash would continue the comment onto the next line.
  while (!out.empty() && out.back() == '\\') out.back() = ' ';
  return out;
}

std::string index_type(std::uint64_t max) {
  if (max <= 0xff) return "std::uint8_t";
  if (max <= 0xffff) return "std::uint16_t";
  return "std::uint32_t";
}

}  // namespace ltlc::synthesis::codegen
