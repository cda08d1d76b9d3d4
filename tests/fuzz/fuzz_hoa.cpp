// libFuzzer harness for the HOA v1 reader.
// Oracle: no crash or hang; for every automaton read, write -> read -> write
// gives the same bytes (HOA write/read is the identity on automata).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "automata/hoa.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  using namespace ltlc;
  auto file = std::make_shared<const SourceFile>(
      "<fuzz>", std::string(reinterpret_cast<const char*>(data), size));
  Diagnostics diags;
  auto dict = std::make_shared<automata::PropDict>();
  std::vector<automata::Automaton> auts;
  try {
    auts = automata::parse_hoa(file, dict, diags);
  } catch (const automata::BddError&) {
    return 0;  // out of BDD nodes on a huge label: a reported limit, not a crash
  }
  (void)render_text(diags);
  for (const automata::Automaton& a : auts) {
    if (a.num_states() > 2000) continue;
    std::string once = automata::to_hoa(a);
    Diagnostics d2;
    auto f2 = std::make_shared<const SourceFile>("<rt>", once);
    std::vector<automata::Automaton> back = automata::parse_hoa(f2, dict, d2);
    if (back.size() != 1 || automata::to_hoa(back[0]) != once) std::abort();
  }
  return 0;
}
