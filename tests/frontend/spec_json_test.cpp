// The JSON form of specs: round trips and diagnostics (frontend/spec_json.h).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "frontend/formula_print.h"
#include "frontend/spec_json.h"
#include "frontend/spec_parse.h"
#include "tests/support/files.h"

namespace ltlc::spec {
namespace {

using ltlc::test::read_file;

std::shared_ptr<const SourceFile> source(std::string text, std::string name = "t.json") {
  return std::make_shared<const SourceFile>(std::move(name), std::move(text));
}

class SpecJsonRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(SpecJsonRoundTrip, SpecToJsonToSpecGivesIdenticalJson) {
  std::string path = std::string(LTLC_SOURCE_DIR) + "/specs/" + GetParam() + ".ltlc";
  Diagnostics d;
  auto s = parse_spec(source(read_file(path), path), d);
  ASSERT_TRUE(s.has_value()) << render_text(d);
  std::string j1 = spec_to_json(*s);
  auto back = spec_from_json(source(j1), d);
  ASSERT_TRUE(back.has_value()) << render_text(d);
  EXPECT_TRUE(d.empty()) << render_text(d);
  EXPECT_EQ(spec_to_json(*back), j1);
  // And the data model agrees field by field where it matters downstream.
  EXPECT_EQ(back->start_state(), s->start_state());
  EXPECT_EQ(back->goal_state(), s->goal_state());
  EXPECT_EQ(back->formula, s->formula);
  EXPECT_EQ(back->task, s->task);
  for (const std::string& c : s->controller_predicates()) {
    LinearLaw a = controller_matrix(*s, c), b = controller_matrix(*back, c);
    EXPECT_EQ(a.a, b.a) << c;
    EXPECT_EQ(a.b, b.b) << c;
    EXPECT_EQ(a.gain, b.gain) << c;
  }
  std::vector<double> x = s->start_state(), timers(s->controllers.size(), 1.0);
  for (std::size_t i = 0; i < s->observers.size(); ++i) {
    EXPECT_EQ(evaluate(back->observers[i].expr, x, timers),
              evaluate(s->observers[i].expr, x, timers));
    EXPECT_EQ(to_string(back->observers[i].expr), to_string(s->observers[i].expr));
  }
}

INSTANTIATE_TEST_SUITE_P(Specs, SpecJsonRoundTrip,
                         ::testing::Values("loizou2004", "swap2", "cell_transport", "timer3",
                                           "refine_needed", "patrol_regions",
                                           "loizou2004_unicycle"));

TEST(SpecJson, UnicycleFieldsRoundTripAndDefaultTheOffset) {
  const std::string text =
      "task t\nworkspace center (0, 0) radius 1.5\n"
      "robot R1 radius 0.06 start (-1, 0) goal (1, 0) dynamics unicycle heading 1.5 "
      "max_speed 0.4 max_turn_rate 3\n"
      "robot R2 radius 0.05 start (-1, 0.5) goal (1, 0.5)\nglobal g\nformula G g\n";
  Diagnostics d;
  auto s = parse_spec(source(text, "t.ltlc"), d);
  ASSERT_TRUE(s.has_value()) << render_text(d);
  const Robot& r = s->robots[0];
  ASSERT_TRUE(r.is_unicycle());
  EXPECT_EQ(r.unicycle.heading, 1.5);
  EXPECT_EQ(r.unicycle.offset, 0.03);  // r/2 when not written
  EXPECT_EQ(r.unicycle.max_speed, 0.4);
  EXPECT_EQ(r.unicycle.max_turn_rate, 3.0);
  EXPECT_EQ(r.control_radius(), 0.06 + 0.03);
  EXPECT_FALSE(s->robots[1].is_unicycle());
  const std::string j = spec_to_json(*s);
  EXPECT_NE(j.find("\"dynamics\": \"unicycle\""), std::string::npos) << j;
  auto back = spec_from_json(source(j), d);
  ASSERT_TRUE(back.has_value()) << render_text(d);
  EXPECT_EQ(spec_to_json(*back), j);
  EXPECT_EQ(back->robots[0].unicycle.offset, 0.03);
  EXPECT_EQ(back->robots[0].unicycle.max_turn_rate, 3.0);
  EXPECT_FALSE(back->robots[1].is_unicycle());
  // Unicycle fields on a holonomic robot are a schema error in JSON too.
  std::string bad = j;
  const std::string uni = "\"dynamics\": \"unicycle\"";
  ASSERT_NE(bad.find(uni), std::string::npos);
  bad.replace(bad.find(uni), uni.size(), "\"dynamics\": \"holonomic\"");
  Diagnostics d2;
  EXPECT_FALSE(spec_from_json(source(bad), d2).has_value());
  EXPECT_NE(render_text(d2).find("need \"dynamics\": \"unicycle\""), std::string::npos)
      << render_text(d2);
}

TEST(SpecJson, SyntaxErrorHasALocation) {
  Diagnostics d;
  auto file = source("{\"format\": \"ltlc-spec\",\n \"version\": 1 \"name\": 3}");
  EXPECT_FALSE(spec_from_json(file, d).has_value());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].code, "json-syntax");
  EXPECT_EQ(file->position(d.items()[0].range.begin).line, 2u);
}

TEST(SpecJson, SchemaAndSemanticErrorsPointAtTheValue) {
  const std::string text = R"({
  "format": "ltlc-spec", "version": 1, "name": "t",
  "workspace": {"center": [0, 0], "radius": 1.5},
  "robots": [{"name": "R1", "radius": "small", "start": [-1, 0], "goal": [1, 0]},
             {"name": "R2", "radius": 0.05, "start": [-1, 0.5], "goal": [1.7, 0.5]}],
  "predicates": [{"name": "g", "role": "global"}],
  "formula": "G g & q"
})";
  Diagnostics d;
  auto file = source(text);
  EXPECT_FALSE(spec_from_json(file, d).has_value());
  std::vector<std::pair<std::string, std::uint32_t>> got;
  for (const Diagnostic& x : d) got.emplace_back(x.code, file->position(x.range.begin).line);
  EXPECT_EQ(got, (std::vector<std::pair<std::string, std::uint32_t>>{{"json-schema", 4},
                                                                     {"invalid-radius", 4},
                                                                     {"outside-workspace", 5},
                                                                     {"undeclared-predicate", 7}}))
      << render_text(d);
}

TEST(SpecJson, DeeplyNestedInputDoesNotOverflow) {
  std::string deep = std::string(100000, '[') + std::string(100000, ']');
  Diagnostics d;
  EXPECT_FALSE(spec_from_json(source(deep), d).has_value());
  EXPECT_TRUE(d.has_errors());
  std::string obs =
      "{\"format\": \"ltlc-spec\", \"version\": 1, \"observers\": [{\"predicate\": "
      "\"o\", \"expr\": ";
  for (int i = 0; i < 5000; ++i) obs += "{\"not\": ";
  obs += "{}" + std::string(5000, '}') + "}]}";
  Diagnostics d2;
  EXPECT_FALSE(spec_from_json(source(obs), d2).has_value());
  bool nesting = false;
  for (const Diagnostic& x : d2) nesting = nesting || x.code == "nesting-too-deep";
  EXPECT_TRUE(nesting) << render_text(d2);
}

}  // namespace
}  // namespace ltlc::spec
