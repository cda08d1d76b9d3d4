// libFuzzer harness for the spec language and its JSON form.
// Oracle: no crash or hang; a failed parse comes with an error; an accepted
// spec survives spec -> JSON -> spec with identical JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  using namespace ltlc;
  std::string text(reinterpret_cast<const char*>(data), size);
  auto file = std::make_shared<const SourceFile>("<fuzz>", text);
  Diagnostics diags;
  std::optional<spec::Spec> sp = spec::parse_spec(file, diags);
  (void)render_text(diags);
  (void)render_json(diags);
  if (!sp) {
    if (!diags.has_errors()) std::abort();
  } else {
    std::string json = spec::spec_to_json(*sp);
    Diagnostics d2;
    auto jf = std::make_shared<const SourceFile>("<json>", json);
    std::optional<spec::Spec> back = spec::spec_from_json(jf, d2);
    if (!back || spec::spec_to_json(*back) != json) std::abort();
  }
  // The same bytes as a JSON spec.
  Diagnostics d3;
  std::optional<spec::Spec> js = spec::spec_from_json(file, d3);
  if (!js && !d3.has_errors()) std::abort();
  return 0;
}
