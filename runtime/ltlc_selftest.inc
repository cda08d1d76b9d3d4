// ---- The self test's program (docs/codegen.md): the same for every task ----
// `ltlc codegen --selftest` copies this verbatim after the expected answers kCases and
// kInit, which ltlc computed with its own synthesis::step, apply_lookahead and
// choose_initial; namespace g is the generated header's.

int run_selftest() {
  unsigned failures = 0;
  for (const Case& c : kCases) {
    const g::StepResult r = g::step(static_cast<g::State>(c.state), c.observations, c.current);
    const g::Bits applied =
        g::kLookahead ? g::apply_lookahead(r, c.observations) : r.controllers;
    const bool same = static_cast<std::uint32_t>(r.next) == c.next &&
                      r.controllers == c.controllers && r.free == c.free && r.edge == c.edge &&
                      static_cast<std::uint32_t>(r.status) == c.status && applied == c.applied;
    if (!same && ++failures <= 20) {
      std::printf(
          "mismatch: state %u obs %llu current %llu: got next %u ctl %llu status %u, want next %u "
          "ctl %llu status %u\n",
          static_cast<unsigned>(c.state), static_cast<unsigned long long>(c.observations),
          static_cast<unsigned long long>(c.current), static_cast<unsigned>(r.next),
          static_cast<unsigned long long>(r.controllers), static_cast<unsigned>(r.status),
          static_cast<unsigned>(c.next), static_cast<unsigned long long>(c.controllers),
          static_cast<unsigned>(c.status));
    }
  }
  for (const Init& i : kInit) {
    const g::InitialState s = g::choose_initial(i.observations);
    if ((s.found ? 1u : 0u) != i.found ||
        (s.found && static_cast<std::uint32_t>(s.state) != i.state)) {
      if (++failures <= 20) {
        std::printf("initial-state mismatch for observations %llu\n",
                    static_cast<unsigned long long>(i.observations));
      }
    }
  }
  std::printf("%s: %zu step cases, %zu initial cases, %u mismatches\n", g::kTaskName,
              sizeof(kCases) / sizeof(kCases[0]), sizeof(kInit) / sizeof(kInit[0]), failures);
  return failures == 0 ? 0 : 1;
}
