// Must not compile for a task whose observers read virtual timers (tests/codegen/
// CMakeLists.txt, codegen_observe_needs_timers): observe(x) without the timers would
// silently read them as 0, so the observation never fires.
#include LTLC_CG_HEADER

int main() {
  std::array<double, LTLC_CG_NS::kDimension> x{};
  return static_cast<int>(LTLC_CG_NS::observe(x));
}
