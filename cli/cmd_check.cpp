// `ltlc check`: check recorded or simulated traces against a formula, an
// automaton or a spec (its task formula and physical invariants), for CI.
#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/stage_output.h"
#include "pipeline/check.h"

namespace ltlc::cli {

namespace {

struct CheckCommandOptions {
  std::vector<std::string> traces;
  std::vector<std::string> formulas;
  std::vector<std::string> automata;
  std::string spec;
  std::string format = "auto";
  std::string semantics = "rvltl";
  bool json = false;
  std::string junit;
  bool strict = false;
  bool stop_on_violation = false;
  // physical invariants
  std::optional<double> radius;
  std::vector<double> workspace;  // cx, cy, R
  std::optional<double> phi_tol;
  std::vector<std::string> goals;  // NAME=x,y
  std::optional<double> goal_eps;
  std::optional<double> deadline;
  bool no_swept = false;
  double collision_tol = 0;
  bool no_physical = false;
  std::size_t max_line_bytes = 1 << 20;
  std::size_t max_states = 100000;
  // Delta conformance (with --spec)
  StageOptions stage;
  bool no_delta = false;
  bool no_observers = false;
};

int run(const CheckCommandOptions& o) {
  Diagnostics diags;
  std::optional<spec::Spec> spec;
  if (!o.spec.empty()) {
    spec = load_stage_spec(o.spec, o.stage.sets, diags, false);
    if (!spec) return kExitError;
  }
  pipeline::CheckOptions c;
  for (const std::string& t : o.traces) c.traces.push_back({t, std::nullopt});
  c.formulas = o.formulas;
  c.automata = o.automata;
  c.format = o.format;
  c.semantics = o.semantics == "ltlf"   ? verify::Semantics::Ltlf
                : o.semantics == "ltl3" ? verify::Semantics::Ltl3
                                        : verify::Semantics::Rv;
  c.stop_on_violation = o.stop_on_violation;
  c.max_line_bytes = o.max_line_bytes;
  c.max_states = o.max_states;
  c.radius = o.radius;
  c.workspace = o.workspace;
  c.phi_tolerance = o.phi_tol;
  c.goals = o.goals;
  c.goal_epsilon = o.goal_eps;
  c.deadline = o.deadline;
  c.swept = !o.no_swept;
  c.collision_tolerance = o.collision_tol;
  c.physical = !o.no_physical;
  c.compile = compile_options(o.stage);
  c.lookahead = !o.stage.no_lookahead;
  c.delta = !o.no_delta;
  c.observers = !o.no_observers;
  c.report = report_options(o.strict, o.json);
  pipeline::CheckReport report = pipeline::check(c, spec ? &*spec : nullptr, nullptr);
  // Problems of loading the spec come first, as they were found first.
  diags.append(report.diagnostics);
  report.diagnostics = std::move(diags);
  return emit_check(report, o.json, o.junit);
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CheckCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "Check traces (CSV, JSON Lines, Spot words) against a formula, automaton or spec");
  sub->add_option("trace", opt->traces,
                  "Trace file(s); '-' reads standard input (CSV unless --format)")
      ->type_name("TRACE");
  sub->add_option("-f,--formula", opt->formulas, "LTL formula over the trace's predicate columns")
      ->type_name("FORMULA");
  sub->add_option("--automaton", opt->automata, "Automaton in HOA v1 (e.g. ltl2tgba -H)")
      ->type_name("FILE");
  sub->add_option("--spec", opt->spec,
                  "Spec: its task formula G global & phi and its physical invariants")
      ->type_name("SPEC");
  sub->add_option("--format", opt->format, "Trace format (default: from the extension)")
      ->check(CLI::IsMember({"auto", "csv", "jsonl", "word"}))
      ->default_str("auto");
  sub->add_option("--semantics", opt->semantics,
                  "Finite-trace semantics: rvltl (default: four-valued RV-LTL), ltl3 or ltlf")
      ->check(CLI::IsMember({"rvltl", "ltl3", "ltlf"}))
      ->default_str("rvltl");
  sub->add_flag("--json", opt->json, "JSON report on standard output");
  sub->add_option("--junit", opt->junit, "Also write a JUnit XML report to FILE")
      ->type_name("FILE");
  sub->add_flag("--strict", opt->strict,
                "Presumably violated and inconclusive verdicts fail (exit 3, JUnit failure)");
  sub->add_flag("--stop-on-violation", opt->stop_on_violation,
                "Stop reading a trace at its first violation");
  sub->add_option("--radius", opt->radius,
                  "Robot radius: check no_collision between the x_R/y_R robots");
  sub->add_option("--workspace", opt->workspace, "Disk workspace CX,CY,R: check containment")
      ->delimiter(',')
      ->expected(3);
  sub->add_option("--phi-tol", opt->phi_tol,
                  "Check phi_nonincreasing with this tolerance (default 1e-6 with --spec)");
  sub->add_option("--goal", opt->goals, "Goal of a robot NAME=X,Y (for convergence)")
      ->type_name("NAME=X,Y");
  sub->add_option("--goal-eps", opt->goal_eps,
                  "Convergence radius epsilon (default: the spec's goal tolerance)");
  sub->add_option("--deadline", opt->deadline,
                  "Convergence deadline T: not converged at t > T is a violation");
  sub->add_flag("--no-swept", opt->no_swept,
                "Check collisions at the samples only, not between them");
  sub->add_option("--collision-tol", opt->collision_tol, "Allowed overlap of robot disks")
      ->default_str("0");
  sub->add_flag("--no-physical", opt->no_physical, "With --spec, check only the task formula");
  add_stage_options(sub, opt->stage, true, "With --spec: ");
  sub->add_flag("--no-delta", opt->no_delta, "With --spec: do not check delta_conformance");
  sub->add_flag("--no-observers", opt->no_observers,
                "With --spec: do not check observer_conformance (observation columns against the "
                "spec's observers at the recorded positions)");
  sub->add_option("--max-line-bytes", opt->max_line_bytes, "Longest accepted trace line")
      ->default_str("1048576");
  sub->add_option("--max-states", opt->max_states, "Upper bound on automaton states")
      ->default_str("100000");
  sub->footer(
      "Verdicts (docs/check.md, RV-LTL): violated at step i (sticky), satisfied (no continuation\n"
      "can fail, or the exact verdict of a lasso word), presumably satisfied / presumably\n"
      "violated (undecided; the finite trace satisfies it / an eventuality is pending),\n"
      "inconclusive (--semantics ltl3; pending obligations listed).\n"
      "Exit status: 0 every property passes (presumably violated and inconclusive count as a\n"
      "pass unless --strict), 1 some property is violated, 2 an error (bad trace, bad formula,\n"
      "usage), 3 with --strict: no violation but some property is presumably violated or\n"
      "inconclusive.");
  sub->callback([opt, &exit_code] { exit_code = run(*opt); });
}

}  // namespace ltlc::cli
