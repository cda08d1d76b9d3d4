// The environment's assumptions as monitors (synthesis/assumptions.h):
// one deterministic automaton per conjunct, located diagnostics otherwise.
#include <gtest/gtest.h>

#include <stdexcept>

#include "frontend/formula_parse.h"
#include "synthesis/assumptions.h"
#include "synthesis/codegen_pipeline.h"

namespace ltlc::synthesis {
namespace {

std::shared_ptr<automata::PropDict> dict() {
  auto d = std::make_shared<automata::PropDict>();
  d->intern("as_o", automata::ApRole::Observation);
  d->intern("as_p", automata::ApRole::Observation);
  d->intern("as_c", automata::ApRole::Controller);
  d->intern("as_g", automata::ApRole::Global);
  return d;
}

// "assume TEXT" as a spec would hold it: the formula parsed in place, with
// its subformulas' ranges.
Assumption assume(const std::string& text) {
  auto file = std::make_shared<const SourceFile>("spec.ltlc", "assume " + text);
  Diagnostics d;
  ltl::ParsedFormula pf = ltl::parse_formula(file, 7, file->text().size(), d);
  if (!pf.ok()) throw std::runtime_error(render_text(d));
  return {pf.formula, SourceRange{file, 7, 7 + text.size()}, std::move(pf.spans)};
}

TEST(Assumptions, EveryConjunctBecomesADeterministicMonitor) {
  Diagnostics d;
  auto ms = assumption_monitors(
      {assume("G F as_o & G (as_c -> F as_p)"), assume("G (as_o -> X !as_p) & (as_c W as_o)")},
      dict(), d);
  ASSERT_FALSE(d.has_errors()) << render_text(d);
  ASSERT_EQ(ms.size(), 4u);
  for (const automata::Automaton& m : ms) {
    EXPECT_TRUE(m.is_deterministic()) << m.name;
    EXPECT_EQ(m.initial_states().size(), 1u);
  }
  // Recurrence conjuncts carry the environment's justice, safety ones none.
  EXPECT_EQ(ms[0].num_acc_sets(), 1u) << ms[0].name;
  EXPECT_EQ(ms[1].num_acc_sets(), 1u) << ms[1].name;
  EXPECT_EQ(ms[2].num_acc_sets(), 0u) << ms[2].name;
  EXPECT_EQ(ms[0].name, "G F as_o");
}

TEST(Assumptions, BadAssumptionsAreLocatedErrors) {
  // `at`: where the error points ("line:column:"), the conjunct at fault
  // where the assumption has several.
  struct Case {
    const char* text;
    const char* code;
    const char* at;
  } cases[] = {
      {"F G as_o", "assume-no-deterministic-automaton", "spec.ltlc:1:8:"},
      {"G F as_o & F G as_p", "assume-no-deterministic-automaton", "spec.ltlc:1:19:"},
      {"(F G as_p) & G F as_o", "assume-no-deterministic-automaton", "spec.ltlc:1:8:"},
      {"G as_g", "assume-global", "spec.ltlc:1:8:"},
      {"G F nobody", "assume-unknown-predicate", "spec.ltlc:1:8:"},
  };
  for (const Case& c : cases) {
    Diagnostics d;
    auto ms = assumption_monitors({assume(c.text)}, dict(), d);
    EXPECT_TRUE(ms.empty()) << c.text;
    ASSERT_TRUE(d.has_errors()) << c.text;
    EXPECT_EQ(d.items().front().code, c.code) << c.text;
    EXPECT_NE(render_text(d).find(c.at), std::string::npos) << render_text(d);
  }
  Diagnostics d;
  assumption_monitors({assume("F G as_o")}, dict(), d);
  EXPECT_NE(render_text(d).find("'F G as_o'"), std::string::npos) << render_text(d);
}

}  // namespace
}  // namespace ltlc::synthesis
