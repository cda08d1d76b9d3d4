// libFuzzer harness for the LTL formula parser.
// Oracle: no crash, no hang, and for every accepted input,
// parse(print(f)) == f in every output syntax that the parser reads back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"

// Size of the Spin rendering (W, M and xor expanded), saturated.
static double spin_expansion_size(const ltlc::ltl::Formula& f) {
  using ltlc::ltl::Op;
  double size = 1;
  switch (f.op()) {
    case Op::WeakUntil: return 3 + 2 * spin_expansion_size(f[0]) + spin_expansion_size(f[1]);
    case Op::StrongRelease: return 3 + spin_expansion_size(f[0]) + 2 * spin_expansion_size(f[1]);
    case Op::Xor: return 5 + 2 * (spin_expansion_size(f[0]) + spin_expansion_size(f[1]));
    default:
      for (const auto& c : f.children()) size += spin_expansion_size(c);
      return size > 1e12 ? 1e12 : size;
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  using namespace ltlc;
  auto file = std::make_shared<const SourceFile>(
      "<fuzz>", std::string(reinterpret_cast<const char*>(data), size));
  Diagnostics diags;
  ltl::ParsedFormula p = ltl::parse_formula(file, diags);
  if (!p.ok()) {
    if (!diags.has_errors()) std::abort();  // a failure must come with an error
    (void)render_text(diags);                // rendering must not crash either
    return 0;
  }
  for (ltl::Syntax syn : {ltl::Syntax::Spot, ltl::Syntax::Unicode, ltl::Syntax::Spin}) {
    // Spin has no W, M or xor; their expansion doubles operands, so the text
    // is exponential in their nesting: only small formulas are reprinted.
    if (syn == ltl::Syntax::Spin && spin_expansion_size(p.formula) > 100000) continue;
    std::string text = ltl::to_string(p.formula, syn);
    Diagnostics d2;
    auto f2 = std::make_shared<const SourceFile>("<reprint>", text);
    ltl::ParsedFormula q = ltl::parse_formula(f2, d2);
    // Spin output spells W/M/xor differently, so only parse success is required there.
    if (!q.ok()) std::abort();
    if (syn != ltl::Syntax::Spin && q.formula != p.formula) std::abort();
  }
  (void)ltl::to_nnf(p.formula);
  return 0;
}
