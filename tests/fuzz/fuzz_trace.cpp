// libFuzzer harness for the trace readers (CSV, JSON Lines, Spot words).
// Oracle: no crash or hang; every rejected trace comes with an error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "verify/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  using namespace ltlc;
  std::string text(reinterpret_cast<const char*>(data), size);
  for (verify::TraceFormat fmt :
       {verify::TraceFormat::Csv, verify::TraceFormat::Jsonl, verify::TraceFormat::Word}) {
    Diagnostics diags;
    verify::ReaderOptions opt;
    opt.max_line_bytes = 4096;
    opt.block_bytes = 64;  // exercise the block boundaries
    auto reader = verify::open_trace_text("<fuzz>", text, fmt, diags, opt);
    if (!reader) {
      if (!diags.has_errors()) std::abort();
      continue;
    }
    // Bind whatever columns the trace has: the first as Boolean, the rest as
    // numbers, optional so that sparse records are allowed.
    std::vector<verify::Field> fields;
    std::vector<std::string> cols = reader->columns();
    for (std::size_t i = 0; i < cols.size() && i < 8; ++i)
      fields.push_back({cols[i], i == 0 ? verify::FieldKind::Boolean : verify::FieldKind::Number,
                        false});
    if (!reader->bind(fields, diags)) continue;
    verify::Sample s;
    std::size_t n = 0;
    while (reader->next(s, diags) && ++n < 100000) {
    }
    (void)render_text(diags);
  }
  return 0;
}
