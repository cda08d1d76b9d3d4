// Unit tests of the spec language parser and data model (frontend/spec*.h).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "frontend/spec.h"
#include "frontend/spec_parse.h"
#include "frontend/spec_suggest.h"
#include "tests/support/files.h"

namespace ltlc::spec {
namespace {

using ltlc::test::read_file;

std::shared_ptr<const SourceFile> source(std::string text, std::string name = "test.ltlc") {
  return std::make_shared<const SourceFile>(std::move(name), std::move(text));
}

Spec parse_ok(const std::string& text) {
  Diagnostics d;
  auto s = parse_spec(source(text), d);
  EXPECT_TRUE(s.has_value()) << render_text(d);
  EXPECT_FALSE(d.has_errors()) << render_text(d);
  return s ? *s : Spec{};
}

std::multiset<std::string> error_codes(const std::string& text) {
  Diagnostics d;
  auto s = parse_spec(source(text), d);
  EXPECT_FALSE(s.has_value());
  std::multiset<std::string> codes;
  for (const Diagnostic& x : d) {
    if (x.severity == Severity::Error) codes.insert(x.code);
  }
  return codes;
}

Spec paper() {
  Diagnostics d;
  auto s =
      parse_spec(source(read_file(LTLC_SOURCE_DIR "/specs/loizou2004.ltlc"), "loizou2004.ltlc"), d);
  EXPECT_TRUE(s.has_value()) << render_text(d);
  EXPECT_TRUE(d.empty()) << render_text(d);
  return s ? *s : Spec{};
}

// The matrices exactly as printed in the paper (Sec. IV).
const std::vector<double> kPrintedA1 = {1,  0,  -1, 0,  0,  0,  0, 0,  //
                                        0,  1,  0,  -1, 0,  0,  0, 0,  //
                                        0,  0,  1,  0,  -1, 0,  0, 0,  //
                                        0,  0,  0,  1,  0,  -1, 0, 0,  //
                                        -1, 0,  0,  0,  1,  0,  0, 0,  //
                                        0,  -1, 0,  0,  0,  1,  0, 0,  //
                                        0,  0,  0,  0,  0,  0,  1, 0,  //
                                        0,  0,  0,  0,  0,  0,  0, 1};
const std::vector<double> kPrintedB1 = {-1, 1, 0, -2, 1, 1, 0, 0};
const std::vector<double> kPrintedA2 = {1,  0,  -1, 0,  0, 0, 0,  0,   //
                                        0,  1,  0,  -1, 0, 0, 0,  0,   //
                                        0,  0,  1,  0,  0, 0, -1, 0,   //
                                        0,  0,  0,  1,  0, 0, 0,  -1,  //
                                        0,  0,  0,  0,  1, 0, -1, 0,   //
                                        0,  0,  0,  0,  0, 1, 0,  -1,  //
                                        -1, 0,  0,  0,  0, 0, 1,  0,   //
                                        0,  -1, 0,  0,  0, 0, 0,  1};
const std::vector<double> kPrintedB2 = {1, -1, 1, 1, 1, -1, -2, 0};

TEST(SpecPaper, RobotsWorkspaceAndParameters) {
  Spec s = paper();
  EXPECT_EQ(s.name, "loizou2004");
  EXPECT_EQ(s.workspace.center, (Point{0, 0}));
  EXPECT_EQ(s.workspace.radius, 1.5);
  ASSERT_EQ(s.robots.size(), 4u);
  EXPECT_EQ(s.start_state(), (std::vector<double>{-1.1, 0.1, -0.9, 0.1, -1.1, -0.1, -0.9, -0.1}));
  EXPECT_EQ(s.goal_state(), (std::vector<double>{0.9, 0.1, 1.1, 0.1, 0.9, -0.1, 1.1, -0.1}));
  for (const Robot& r : s.robots) EXPECT_EQ(r.radius, 0.05);
  EXPECT_EQ(s.robots[3].name, "R4");
  const GlobalController& g = s.global;
  EXPECT_EQ(g.predicate, "g");
  EXPECT_EQ(g.kind, NavigationKind::Normalized);
  EXPECT_EQ(g.k, 4);
  EXPECT_EQ(g.lambda, 1);
  EXPECT_EQ(g.h, 0.5);
  EXPECT_EQ(g.saturation_distance, 0.15);
  EXPECT_EQ(g.gain, 2);
  EXPECT_EQ(g.eps1, 0.01);
  EXPECT_EQ(g.eps2, 1e-3);
  EXPECT_EQ(g.eps3, 0.5);
  EXPECT_EQ(s.sim.sampling_period, 0.01);
  EXPECT_EQ(s.sim.horizon, 30);
  EXPECT_EQ(s.controller_predicates(), (std::vector<std::string>{"pf1", "pst4", "pf2"}));
  EXPECT_EQ(s.observation_predicates(), (std::vector<std::string>{"pd14"}));
  EXPECT_EQ(s.role_of("g"), Role::Global);
  EXPECT_EQ(s.role_of("pf2"), Role::Controller);
  EXPECT_EQ(s.role_of("pd14"), Role::Observation);
  EXPECT_FALSE(s.role_of("nope").has_value());
}

TEST(SpecPaper, MatricesAreThePrintedOnes) {
  Spec s = paper();
  for (const char* name : {"pf1", "pst4", "pf2"}) {
    const ControllerLaw* c = s.find_controller(name);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->gain, 6);
    EXPECT_EQ(c->offset_scale, 0.1);
    EXPECT_EQ(c->form, LawForm::Matrix);
  }
  // pf1 is rows 1-6 of the printed pf1 ∧ pst4 matrix, pst4 rows 7-8 (docs/errata.md E18).
  const ControllerLaw* pf1 = s.find_controller("pf1");
  EXPECT_EQ(pf1->row_coordinates, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(pf1->rows_a, std::vector<double>(kPrintedA1.begin(), kPrintedA1.begin() + 48));
  EXPECT_EQ(pf1->rows_b, std::vector<double>(kPrintedB1.begin(), kPrintedB1.begin() + 6));
  const ControllerLaw* pst4 = s.find_controller("pst4");
  EXPECT_EQ(pst4->row_coordinates, (std::vector<std::size_t>{6, 7}));
  EXPECT_EQ(pst4->rows_a, std::vector<double>(kPrintedA1.begin() + 48, kPrintedA1.end()));
  // The sum of the two laws is the printed (A, B) of pf1 ∧ pst4, B scaled by s_B = 0.1.
  LinearLaw both = combined_law(s, {"pf1", "pst4"});
  for (std::size_t i = 0; i < 64; ++i) EXPECT_EQ(both.a[i], 6 * kPrintedA1[i]) << i;
  for (std::size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(both.b[i], 6 * 0.1 * kPrintedB1[i]) << i;
  LinearLaw f2 = controller_matrix(s, "pf2");
  EXPECT_EQ(f2.a, kPrintedA2);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(f2.b[i], 0.1 * kPrintedB2[i]);
  EXPECT_EQ(f2.gain, 6);
  EXPECT_THROW(controller_matrix(s, "pd14"), InvalidArgument);
}

TEST(SpecPaper, ZeroSetsAreTheFormationsOfErrataE14) {
  // Second opinion on the matrix semantics: at the triangle / diamond of
  // docs/errata.md E14 (offsets scaled by 0.1), u = -k(Ax + s_B B) vanishes.
  Spec s = paper();
  const double x1 = 0.3, y1 = -0.2;
  std::vector<double> tri = {x1, y1, x1 - 0.1, y1 + 0.1, x1 - 0.1, y1 - 0.1, 0, 0};
  for (double u : apply_law(combined_law(s, {"pf1", "pst4"}), tri)) EXPECT_NEAR(u, 0, 1e-12);
  std::vector<double> dia = {x1, y1, x1 + 0.1, y1 - 0.1, x1 + 0.1, y1 + 0.1, x1 + 0.2, y1};
  for (double u : apply_law(controller_matrix(s, "pf2"), dia)) EXPECT_NEAR(u, 0, 1e-12);
  // Away from the zero set the law pulls back: u = -k(Ax + B) row by row.
  std::vector<double> x = s.start_state();
  std::vector<double> u = apply_law(controller_matrix(s, "pf2"), x);
  for (std::size_t r = 0; r < 8; ++r) {
    double expect = 0.1 * kPrintedB2[r];
    for (std::size_t c = 0; c < 8; ++c) expect += kPrintedA2[r * 8 + c] * x[c];
    EXPECT_DOUBLE_EQ(u[r], -6 * expect);
  }
}

TEST(SpecPaper, ObserverAndFormula) {
  Spec s = paper();
  ASSERT_EQ(s.observers.size(), 1u);
  const ObserverExpr& e = s.observers[0].expr;
  ASSERT_EQ(e.kind, ObserverExpr::Kind::Constraint);
  const Constraint& c = e.constraint;
  EXPECT_EQ(c.op, Comparison::GreaterEqual);
  EXPECT_EQ(c.constant, -0.3);
  ASSERT_EQ(c.terms.size(), 2u);
  EXPECT_EQ(c.terms[0].coefficient, 1);
  EXPECT_EQ(c.terms[0].variable.coordinate.stacked_index(), 0u);  // X1 = x(R1)
  EXPECT_EQ(c.terms[1].coefficient, -1);
  EXPECT_EQ(c.terms[1].variable.coordinate.stacked_index(),
            6u);  // X7 = x(R4) (docs/errata.md E16 (a))
  std::vector<double> x = s.start_state();
  EXPECT_FALSE(evaluate(e, x, {}));  // x1 - x4 = -0.2
  x[0] = 0.2;
  x[6] = -0.1;
  EXPECT_TRUE(evaluate(e, x, {}));  // 0.3 >= 0.3
  x[0] = 0.1999;
  EXPECT_FALSE(evaluate(e, x, {}));
  ltl::Formula eq8 = ltl::parse_formula_or_throw("G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  EXPECT_EQ(s.formula, eq8);
  EXPECT_EQ(s.task, eq8);  // G g is already there; hash-consing makes G g & G g = G g
  EXPECT_EQ(s.formula_text, "G g & ((pf1 & pst4) W (pd14 & X G pf2))");
  EXPECT_TRUE(s.task.is_syntactic_safety());
}

TEST(SpecLaw, EquationsEqualMatrices) {
  const std::string head =
      "task t\nworkspace center (0, 0) radius 1.5\n"
      "robot R1 radius 0.05 start (-1.1, 0.1) goal (0.9, 0.1)\n"
      "robot R2 radius 0.05 start (-0.9, 0.1) goal (1.1, 0.1)\n"
      "robot R3 radius 0.05 start (-1.1, -0.1) goal (0.9, -0.1)\n"
      "robot R4 radius 0.05 start (-0.9, -0.1) goal (1.1, -0.1)\n"
      "global g\nformula G g & f\n";
  Spec m = parse_ok(head +
                    "controller f\n  moves R1 R2 R3\n  gain 6\n  offset_scale 0.1\n"
                    "  A [ 1 0 -1 0 0 0 0 0; 0 1 0 -1 0 0 0 0; 0 0 1 0 -1 0 0 0\n"
                    "      0 0 0 1 0 -1 0 0; -1 0 0 0 1 0 0 0; 0 -1 0 0 0 1 0 0 ]\n"
                    "  B [ -1 1 0 -2 1 1 ]\n");
  Spec e = parse_ok(head +
                    "controller f\n  moves R1 R2 R3\n  gain 6\n  offset_scale 0.1\n"
                    "  x(R1) - x(R2) = 1\n  y(R1) - y(R2) = -1\n  x(R2) - x(R3) = 0\n"
                    "  y(R2) - 1*y(R3) = 2\n  x(R3) - x(R1) = -1\n  y(R3) = y(R1) - 1\n");
  const ControllerLaw& a = m.controllers[0];
  const ControllerLaw& b = e.controllers[0];
  EXPECT_EQ(b.form, LawForm::Equations);
  EXPECT_EQ(a.row_coordinates, b.row_coordinates);
  EXPECT_EQ(a.rows_a, b.rows_a);
  EXPECT_EQ(a.rows_b, b.rows_b);
  LinearLaw la = controller_matrix(m, "f"), lb = controller_matrix(e, "f");
  EXPECT_EQ(la.a, lb.a);
  EXPECT_EQ(la.b, lb.b);
  // The whole-state form (8 rows, zero rows for R4) gives the same law too.
  Spec full = parse_ok(head +
                       "controller f\n  moves R1 R2 R3\n  gain 6\n  offset_scale 0.1\n"
                       "  A [ 1 0 -1 0 0 0 0 0; 0 1 0 -1 0 0 0 0; 0 0 1 0 -1 0 0 0\n"
                       "      0 0 0 1 0 -1 0 0; -1 0 0 0 1 0 0 0; 0 -1 0 0 0 1 0 0\n"
                       "      0 0 0 0 0 0 0 0; 0 0 0 0 0 0 0 0 ]\n"
                       "  B [ -1 1 0 -2 1 1 0 0 ]\n");
  LinearLaw lf = controller_matrix(full, "f");
  EXPECT_EQ(la.a, lf.a);
  EXPECT_EQ(la.b, lf.b);
}

TEST(SpecLaw, RestrictedRowsFollowTheOrderOfMoves) {
  Spec s = parse_ok(
      "task t\nworkspace center (0, 0) radius 2\n"
      "robot A radius 0.05 start (0, 0) goal (1, 0)\n"
      "robot B radius 0.05 start (0, 1) goal (1, 1)\n"
      "global g\n"
      "controller c\n  moves B A\n  A [ 0 0 1 0 ; 0 0 0 1 ; 1 0 0 0 ; 0 1 0 0 ]\n"
      "  B [ 1 2 3 4 ]\n"
      "formula G g & c\n");
  const ControllerLaw& c = s.controllers[0];
  EXPECT_EQ(c.row_coordinates, (std::vector<std::size_t>{2, 3, 0, 1}));
  LinearLaw l = controller_matrix(s, "c");
  EXPECT_EQ(l.a, (std::vector<double>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
  EXPECT_EQ(l.b, (std::vector<double>{3, 4, 1, 2}));
}

TEST(SpecObserver, EvaluatesLikeADirectComputation) {
  Spec s = parse_ok(
      "task t\nworkspace center (0, 0) radius 3\n"
      "robot A radius 0.05 start (-1, 0) goal (1, 0)\n"
      "robot B radius 0.05 start (0, 1) goal (0, -1)\n"
      "global g\ncontroller c\n  moves A\n  x(A) = 0\n"
      "observation o: !(dist(A, B) < 0.5) & (2*x(A) - y(B) + 1 >= 0.25 | timer(c) > 1.5)\n"
      "  | dist(B, (0.5, -0.5)) <= 0.3\n"
      "formula G g & (c W o)\n");
  const ObserverExpr& e = s.observers[0].expr;
  EXPECT_EQ(timed_controllers(s), (std::vector<std::string>{"c"}));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-2, 2), t(0, 3);
  for (int i = 0; i < 2000; ++i) {
    std::vector<double> x = {u(rng), u(rng), u(rng), u(rng)};
    std::vector<double> timers = {t(rng)};
    double dab = std::hypot(x[0] - x[2], x[1] - x[3]);
    double dbp = std::hypot(x[2] - 0.5, x[3] + 0.5);
    bool expect = (!(dab < 0.5) && (2 * x[0] - x[3] + 1 >= 0.25 || timers[0] > 1.5)) || dbp <= 0.3;
    ASSERT_EQ(evaluate(e, x, timers), expect) << i;
  }
  EXPECT_EQ(to_string(e),
            "(!(dist(A, B) < 0.5) & (2 x(A) - y(B) >= -0.75 | timer(c) > 1.5)) | "
            "dist(B, (0.5, -0.5)) <= 0.3");
}

TEST(SpecDiagnostics, EachMistakeHasItsCode) {
  const std::string ok_head =
      "task t\nworkspace center (0, 0) radius 1.5\n"
      "robot R1 radius 0.05 start (-1, 0.1) goal (1, 0.1)\n"
      "robot R2 radius 0.05 start (-1, -0.1) goal (1, -0.1)\n"
      "global g\n";
  const std::string law = "controller c\n  moves R1\n  x(R1) - x(R2) = 0.2\n";
  const std::string obs = "observation o: x(R1) - x(R2) >= 0.3\n";
  const std::string f = "formula G g & (c W o)\n";
  using Codes = std::multiset<std::string>;
  EXPECT_EQ(error_codes(ok_head + law + obs + "formula G g & (c W p)\n"),
            Codes{"undeclared-predicate"});
  EXPECT_EQ(error_codes(ok_head + "controller c\n  moves R1\n" + obs + f), Codes{"missing-law"});
  EXPECT_EQ(error_codes(ok_head +
                        "controller c\n  moves R1\n  A [1 0 0 0; 0 1 0 0; 0 0 1 0]\n"
                        "  B [0 0 0]\n" +
                        obs + f),
            Codes{"matrix-size"});
  EXPECT_EQ(error_codes(ok_head + law + "observation o: x(R9) >= 0\n" + f),
            Codes{"undeclared-robot"});
  EXPECT_EQ(
      error_codes(ok_head + law + obs + f + "robot R3 radius 0.05 start (-1, 0.12) goal (0, 0)\n"),
      Codes{"robots-overlap"});
  EXPECT_EQ(
      error_codes(ok_head + law + obs + f + "robot R3 radius 0.05 start (0, 1.46) goal (0, 0)\n"),
      Codes{"outside-workspace"});
  EXPECT_EQ(error_codes(ok_head + law + obs + f + "robot R3 radius inf start (0, 1) goal (0, 0)\n"),
            Codes{"non-finite-number"});
  EXPECT_EQ(error_codes(ok_head + law + obs + "formula\n"), Codes{"empty-formula"});
  EXPECT_EQ(error_codes(ok_head + law + obs + "formula G g & (c W o) & X !g\n"),
            Codes{"negated-global"});
  EXPECT_EQ(error_codes(ok_head + law + obs + f + "global h\n"), Codes{"multiple-globals"});
  EXPECT_EQ(
      error_codes(ok_head + law + obs + f + "robot R1 radius 0.05 start (0, 1) goal (0, 0)\n"),
      Codes{"duplicate-robot"});
  EXPECT_EQ(error_codes(ok_head + law + obs + f + "observation c: y(R1) >= 0\n"),
            Codes{"duplicate-predicate"});
  EXPECT_EQ(error_codes(ok_head + law + obs + f + "controler d\n"), Codes{"unknown-keyword"});
  Codes missing = error_codes(law + obs + f);
  EXPECT_EQ(missing.count("missing-section"), 3u);  // task, workspace, robot
  EXPECT_EQ(missing.count("missing-global"), 1u);
}

TEST(SpecDiagnostics, AllIndependentErrorsAreReported) {
  Diagnostics d;
  auto s = parse_spec(source("task t\n"
                             "workspace center (0, 0) radius 1.5 extra\n"  // 2
                             "robot R1 radius 0.05 start (0, 0) goal (1, 0)\n"
                             "robot R2 radius 0.05 start (0.5, 0) goal (1 0.5)\n"  // 4
                             "global g\n  k 4\n  gian 2\n"                         // 7
                             "controller c\n  moves R1\n  x(R1) = = 0\n"           // 10
                             "observation o: x(R1) >= 0.5\n"
                             "formula G g & (c W o))\n"),  // 12
                      d);
  EXPECT_FALSE(s.has_value());
  std::vector<std::uint32_t> lines;
  for (const Diagnostic& x : d) {
    ASSERT_TRUE(x.range.valid()) << render_text(x);
    lines.push_back(x.range.file->position(x.range.begin).line);
  }
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{2, 4, 7, 10, 12})) << render_text(d);
}

TEST(SpecDiagnostics, DidYouMean) {
  EXPECT_EQ(edit_distance("robto", "robot"), 1u);  // one transposition
  EXPECT_EQ(edit_distance("rbt", "robot"), 2u);
  EXPECT_EQ(edit_distance("abc", "abc"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_match("raduis", {"radius", "start", "goal"}), "radius");
  EXPECT_EQ(closest_match("pd41", {"pd14", "pf1"}), "pd14");
  EXPECT_FALSE(closest_match("xyz", {"radius", "start"}).has_value());
  EXPECT_FALSE(closest_match("a", {"b"}).has_value());
}

TEST(SpecDiagnostics, FormulaErrorsPointIntoTheSpec) {
  Diagnostics d;
  auto file = source(
      "task t\nworkspace center (0, 0) radius 1\n"
      "robot R radius 0.1 start (0, 0) goal (0.5, 0)\nglobal g\n"
      "formula G g &   # comment\n    (g U\n");
  EXPECT_FALSE(parse_spec(file, d).has_value());
  ASSERT_EQ(d.size(), 1u) << render_text(d);
  EXPECT_EQ(d.items()[0].code, "missing-operand");
  EXPECT_EQ(d.items()[0].range.file, file);
  auto pos = file->position(d.items()[0].range.begin);
  EXPECT_EQ(pos.line, 6u);
  // The rendered source line is the real one (comments were blanked only for the parser).
  EXPECT_NE(render_text(d).find("(g U"), std::string::npos);
}

TEST(SpecSyntax, OneLineDeclarationsMayContinueOnIndentedLines) {
  Spec s = parse_ok(
      "task t   # comment\n\n# a comment line\n"
      "workspace disk center (1, 1)\n   radius 2\n"
      "robot R1 radius 0.05\n  start (1, 1)\n  goal (2, 1)\n"
      "global g\n  navigation pairwise\n  k = 2\n"
      "observation o: x(R1) >= 1.5 &\n   y(R1) <= 1.2\n"
      "formula G g &\n  F o\n");
  EXPECT_EQ(s.workspace.center, (Point{1, 1}));
  EXPECT_EQ(s.workspace.radius, 2);
  EXPECT_EQ(s.robots[0].goal, (Point{2, 1}));
  EXPECT_EQ(s.global.kind, NavigationKind::Pairwise);
  EXPECT_EQ(s.global.k, 2);
  EXPECT_EQ(s.observers[0].expr.kind, ObserverExpr::Kind::And);
  EXPECT_EQ(s.task, ltl::parse_formula_or_throw("G g & F o"));
}

TEST(SpecSyntax, UnicodeOperators) {
  Spec s = parse_ok(
      "task \"unicode task\"\nworkspace center (0, 0) radius 1\n"
      "robot R radius 0.1 start (0, 0) goal (0.5, 0)\nglobal g\n"
      "observation o: ¬(x(R) ≥ 0.2) ∧ y(R) ≤ −0.1\n"
      "formula □g ∧ ◇o\n");
  EXPECT_EQ(s.name, "unicode task");
  EXPECT_EQ(s.task, ltl::parse_formula_or_throw("G g & F o"));
  EXPECT_EQ(to_string(s.observers[0].expr), "!(x(R) >= 0.2) & y(R) <= -0.1");
}

TEST(SpecSyntax, DeepNestingIsAnErrorNotACrash) {
  std::string deep =
      "task t\nworkspace center (0, 0) radius 1\n"
      "robot R radius 0.1 start (0, 0) goal (0.5, 0)\nglobal g\n"
      "observation o: " +
      std::string(200000, '(') + "x(R) > 0" + std::string(200000, ')') + "\nformula G g & " +
      std::string(200000, '!') + "o\n";
  std::multiset<std::string> codes = error_codes(deep);
  EXPECT_EQ(codes, (std::multiset<std::string>{"nesting-too-deep", "nesting-too-deep"}));
}

TEST(SpecSyntax, TooManyRobots) {
  std::string text = "task t\nworkspace center (0, 0) radius 100000\nglobal g\nformula G g\n";
  for (int i = 0; i < 20; ++i) {
    text += "robot R" + std::to_string(i) + " radius 0.05 start (" + std::to_string(i) +
            ", 0) goal (" + std::to_string(i) + ", 5)\n";
  }
  SpecParseOptions opt;
  opt.max_robots = 10;
  Diagnostics d;
  EXPECT_FALSE(parse_spec(source(text), d, opt).has_value());
  EXPECT_EQ(d.error_count(), 1u) << render_text(d);
  EXPECT_EQ(d.items()[0].code, "too-many-robots");
}

TEST(SpecData, SpecsInTheRepositoryAreValid) {
  for (const char* name : {"loizou2004", "swap2", "cell_transport", "timer3", "refine_needed"}) {
    std::string path = std::string(LTLC_SOURCE_DIR) + "/specs/" + name + ".ltlc";
    Diagnostics d;
    auto s = parse_spec(source(read_file(path), path), d);
    ASSERT_TRUE(s.has_value()) << name << "\n" << render_text(d);
    EXPECT_TRUE(d.empty()) << name << "\n" << render_text(d);
    EXPECT_EQ(s->name, name);
  }
}

}  // namespace
}  // namespace ltlc::spec
