// `ltlc check`: check recorded or simulated traces against a formula, an
// automaton or a spec (its task formula and physical invariants), for CI.
#include <cmath>
#include <iostream>
#include <unistd.h>

#include "automata/hoa.h"
#include "cli/common.h"
#include "cli/load_spec.h"
#include "cli/version.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "synthesis/codegen_pipeline.h"
#include "synthesis/delta_table.h"
#include "verify/check.h"
#include "verify/excerpt.h"
#include "verify/report.h"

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
  std::vector<std::string> sets;
  std::string mode = "game";
  bool no_lookahead = false;
  bool no_delta = false;
  bool no_observers = false;
};

// Δ of the spec's synthesised table (synthesis/delta_table.h), stepped the
// way `ltlc simulate` steps it (cli/closed_loop.cpp): step(s, O, previous
// vector), then the lookahead of errata E6 unless --no-lookahead.  The trace's
// `state` column holds table.state_names[s_k].
class SynthesisDelta final : public verify::DeltaOracle {
 public:
  SynthesisDelta(synthesis::CompiledTask task, std::string global, bool lookahead,
                 std::uint64_t dwell_samples)
      : task_(std::move(task)),
        global_(std::move(global)),
        stepper_(task_.table, lookahead, dwell_samples) {}
  std::vector<std::string> observations() const override { return task_.nb.signature.observation_names; }
  std::vector<std::string> controllers() const override { return task_.nb.signature.controller_names; }
  std::string global() const override { return global_; }
  std::optional<std::string> initial_state(std::span<const bool> obs) override {
    auto s = synthesis::choose_initial(task_.nb, task_.table, obs_bits(obs));
    if (!s) return std::nullopt;
    return task_.table.state_names[*s];
  }
  std::optional<std::vector<bool>> delta(std::string_view state, std::span<const bool> obs,
                                         std::span<const bool> previous) override {
    auto s = state_id(state);
    if (!s) return std::nullopt;
    synthesis::ControllerBits prev = 0;
    for (std::size_t i = 0; i < previous.size(); ++i) prev |= synthesis::ControllerBits{previous[i]} << i;
    last_ = stepper_.step(*s, obs_bits(obs), prev);
    if (last_.status != synthesis::StepStatus::Ok) return std::nullopt;
    synthesis::ControllerBits v = last_.controllers;
    std::vector<bool> out(controllers().size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (v >> i) & 1;
    return out;
  }
  std::optional<std::string> next_state(std::string_view, std::span<const bool>, std::span<const bool>) override {
    // Called right after delta() for the same sample, when the recorded
    // vector matched: the successor is the one Δ's step chose.
    if (last_.status != synthesis::StepStatus::Ok) return std::nullopt;
    return task_.table.state_names[last_.next];
  }

 private:
  static synthesis::ObservationBits obs_bits(std::span<const bool> obs) {
    synthesis::ObservationBits b = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) b |= synthesis::ObservationBits{obs[i]} << i;
    return b;
  }
  std::optional<synthesis::StateId> state_id(std::string_view name) const {
    for (std::size_t i = 0; i < task_.table.state_names.size(); ++i) {
      if (task_.table.state_names[i] == name) return static_cast<synthesis::StateId>(i);
    }
    return std::nullopt;
  }
  synthesis::CompiledTask task_;
  std::string global_;
  synthesis::DeltaStepper stepper_;  // refers to task_.table
  synthesis::StepResult last_;
};

// The spec's observers on recorded coordinates, three-valued: a constraint
// whose value Σ coeff·var + constant is within the rounding margin of 0
// (the trace prints 9 significant digits) or that reads a timer (not in the
// trace) is unknown, and Kleene logic combines the constraints.
class SpecObservers final : public verify::ObserverOracle {
 public:
  explicit SpecObservers(const spec::Spec& spec) : spec_(spec) {}
  std::vector<std::string> observations() const override {
    std::vector<std::string> out;
    for (const spec::Observer& o : spec_.observers) out.push_back(o.predicate);
    return out;
  }
  std::vector<std::string> robots() const override {
    std::vector<std::string> out;
    for (const spec::Robot& r : spec_.robots) out.push_back(r.name);
    return out;
  }
  std::vector<std::string> timer_columns() const override {
    // Indexed like Spec::controllers, as spec::evaluate expects; trace.csv
    // names them timer_<controller> (cli/closed_loop.cpp).
    std::vector<std::string> out;
    for (const spec::ControllerLaw& c : spec_.controllers) out.push_back("timer_" + c.predicate);
    return out;
  }
  std::optional<bool> holds(std::size_t i, std::span<const double> xy,
                            std::span<const double> timers) const override {
    return eval(spec_.observers[i].expr, xy, timers);
  }
  std::string describe(std::size_t i) const override { return spec::to_string(spec_.observers[i].expr); }

 private:
  static std::optional<bool> eval(const spec::ObserverExpr& e, std::span<const double> xy,
                                  std::span<const double> timers) {
    using K = spec::ObserverExpr::Kind;
    switch (e.kind) {
      case K::Constraint: {
        double scale = 1;
        for (const auto& t : e.constraint.terms) {
          if (t.variable.kind == spec::Variable::Kind::Timer &&
              (t.variable.controller_index >= timers.size() ||
               !std::isfinite(timers[t.variable.controller_index])))
            return std::nullopt;  // a timer the trace lacks
          scale += std::abs(t.coefficient);
        }
        const double v = spec::constraint_value(e.constraint, xy, timers);
        if (!std::isfinite(v)) return std::nullopt;
        if (std::abs(v) <= 1e-7 * scale) return std::nullopt;
        return spec::evaluate(e.constraint, xy, timers);
      }
      case K::Not: {
        auto c = eval(e.children.front(), xy, timers);
        if (!c) return std::nullopt;
        return !*c;
      }
      case K::And:
      case K::Or: {
        const bool is_and = e.kind == K::And;
        bool unknown = false;
        for (const auto& c : e.children) {
          auto v = eval(c, xy, timers);
          if (!v) unknown = true;
          else if (*v != is_and) return !is_and;  // a false conjunct / a true disjunct decides
        }
        if (unknown) return std::nullopt;
        return is_and;
      }
    }
    return std::nullopt;
  }
  const spec::Spec& spec_;
};

std::optional<verify::TraceFormat> format_of(const std::string& path, const std::string& forced,
                                             Diagnostics& diags) {
  if (forced == "csv") return verify::TraceFormat::Csv;
  if (forced == "jsonl") return verify::TraceFormat::Jsonl;
  if (forced == "word") return verify::TraceFormat::Word;
  if (path == "-") return verify::TraceFormat::Csv;
  if (auto f = verify::format_from_path(path)) return f;
  diags.error("usage", {}, "cannot tell the format of '" + path +
                               "' from its name (.csv, .jsonl, .word): use --format");
  return std::nullopt;
}

bool parse_goal(const std::string& text, std::string& name, verify::Point2& p) {
  auto eq = text.find('=');
  auto comma = text.find(',', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || comma == std::string::npos || eq == 0) return false;
  name = text.substr(0, eq);
  auto x = verify::parse_number(text.substr(eq + 1, comma - eq - 1));
  auto y = verify::parse_number(text.substr(comma + 1));
  if (!x || !y) return false;
  p = {*x, *y};
  return true;
}

int run(const CheckCommandOptions& o) {
  Diagnostics diags;
  verify::CheckConfig cfg;
  cfg.semantics = o.semantics == "ltlf"   ? verify::Semantics::Ltlf
                  : o.semantics == "ltl3" ? verify::Semantics::Ltl3
                                          : verify::Semantics::Rv;
  cfg.stop_on_violation = o.stop_on_violation;
  cfg.max_states = o.max_states;
  if (o.traces.empty()) diags.error("usage", {}, "no trace given (use TRACE... or - for stdin)");
  if (o.formulas.empty() && o.automata.empty() && o.spec.empty()) {
    diags.error("usage", {}, "nothing to check against: give --formula, --automaton or --spec");
  }
  // ---- temporal properties ----
  std::optional<spec::Spec> spec;
  std::unique_ptr<SynthesisDelta> delta;
  std::unique_ptr<SpecObservers> observers;
  if (!o.spec.empty()) {
    spec = load_spec(o.spec, diags);
    if (spec && !apply_overrides(*spec, o.sets, diags)) spec.reset();
    if (spec) {
      verify::TemporalSpec t;
      t.name = "ltl";
      t.formula = spec->task;
      t.source = ltl::to_string(spec->task);
      for (const spec::Predicate& pr : spec->predicates) {
        if (pr.role == spec::Role::Controller) t.controllers.push_back(pr.name);
        else if (pr.role == spec::Role::Observation) t.observations.push_back(pr.name);
        else t.globals.push_back(pr.name);
      }
      cfg.temporal.push_back(std::move(t));
    }
  }
  for (std::size_t i = 0; i < o.formulas.size(); ++i) {
    auto file = std::make_shared<const SourceFile>(
        o.formulas.size() == 1 ? "<formula>" : "<formula " + std::to_string(i + 1) + ">", o.formulas[i]);
    ltl::ParsedFormula p = ltl::parse_formula(file, diags);
    if (!p.ok()) continue;
    verify::TemporalSpec t;
    bool several = o.formulas.size() + (spec ? 1 : 0) > 1;
    t.name = several ? "ltl[" + std::to_string(i + 1 + (spec ? 1 : 0)) + "]" : "ltl";
    t.formula = p.formula;
    t.source = o.formulas[i];
    cfg.temporal.push_back(std::move(t));
  }
  if (spec && cfg.temporal.size() > 1) cfg.temporal.front().name = "ltl[1]";
  auto dict = std::make_shared<automata::PropDict>();
  std::size_t n_aut = 0;
  for (const std::string& path : o.automata) {
    auto file = read_source(path, diags);
    if (!file) continue;
    for (automata::Automaton& a : automata::parse_hoa(file, dict, diags)) {
      verify::TemporalSpec t;
      t.source = path + (a.name.empty() ? "" : " (" + a.name + ")");
      t.automaton = std::make_shared<const automata::Automaton>(std::move(a));
      t.name = "automaton";
      cfg.temporal.push_back(std::move(t));
      ++n_aut;
    }
  }
  if (n_aut > 1) {
    std::size_t k = 0;
    for (auto& t : cfg.temporal) {
      if (t.automaton) t.name = "automaton[" + std::to_string(++k) + "]";
    }
  }
  // ---- physical invariants ----
  verify::PhysicalConfig& ph = cfg.physical;
  if (spec && !o.no_physical) {
    for (const spec::Robot& r : spec->robots) {
      ph.robots.push_back({r.name, r.radius, verify::Point2{r.goal.x, r.goal.y}});
    }
    ph.collision = true;
    if (spec->workspace.radius > 0) {
      ph.workspace = verify::DiskWorkspace{{spec->workspace.center.x, spec->workspace.center.y},
                                           spec->workspace.radius};
    }
    ph.phi_tolerance = o.phi_tol.value_or(1e-6);
    ph.goal_epsilon = o.goal_eps.value_or(spec->sim.goal_tolerance);
  }
  if (spec && !o.no_observers && !spec->observers.empty()) {
    observers = std::make_unique<SpecObservers>(*spec);
    cfg.observers = observers.get();
  }
  if (spec && !o.no_delta) {
    synthesis::PipelineOptions popt;
    popt.mode = o.mode == "game" ? synthesis::Mode::Game : synthesis::Mode::Paper;
    Diagnostics sdiags;
    synthesis::PipelineResult pr = synthesis::compile_task(*spec, popt, sdiags);
    if (pr.status == synthesis::PipelineStatus::Ok && pr.task) {
      delta = std::make_unique<SynthesisDelta>(
          std::move(*pr.task), spec->global.predicate, !o.no_lookahead,
          synthesis::dwell_samples_for(spec->sim.min_dwell, spec->sim.sampling_period));
      cfg.delta = delta.get();
    } else {
      diags.warning("no-delta-table", {},
                    "the spec has no Δ table (" +
                        std::string(pr.status == synthesis::PipelineStatus::Unrealizable ? "unrealizable"
                                                                                         : "synthesis failed") +
                        "): delta_conformance is not checked");
    }
  }
  if (o.radius) ph.collision = true;
  if (o.workspace.size() == 3) ph.workspace = verify::DiskWorkspace{{o.workspace[0], o.workspace[1]}, o.workspace[2]};
  else if (!o.workspace.empty()) diags.error("usage", {}, "--workspace takes CX,CY,R");
  if (o.phi_tol) ph.phi_tolerance = o.phi_tol;
  if (o.goal_eps) ph.goal_epsilon = o.goal_eps;
  ph.deadline = o.deadline;
  ph.swept = !o.no_swept;
  ph.collision_tolerance = o.collision_tol;
  std::vector<std::pair<std::string, verify::Point2>> goals;
  for (const std::string& g : o.goals) {
    std::string name;
    verify::Point2 p;
    if (!parse_goal(g, name, p)) diags.error("usage", {}, "--goal takes NAME=X,Y, got '" + g + "'");
    else goals.emplace_back(name, p);
  }
  if (!diags.empty()) std::cerr << render_text(diags, ::isatty(STDERR_FILENO));
  if (diags.has_errors()) return kExitError;
  verify::ReaderOptions ropt;
  ropt.max_line_bytes = o.max_line_bytes;
  std::vector<verify::TraceResult> results;
  bool needs_columns = !spec && (o.radius || ph.workspace || !goals.empty());
  for (const std::string& path : o.traces) {
    Diagnostics tdiags;
    auto fmt = format_of(path, o.format, tdiags);
    verify::TraceResult r;
    if (fmt) {
      // Robots come from the spec, or from the trace's x_/y_ columns.
      verify::CheckConfig per = cfg;
      std::unique_ptr<verify::TraceReader> reader = verify::open_trace(path, *fmt, tdiags, ropt);
      if (reader && needs_columns) {
        per.physical.robots.clear();
        for (const std::string& name : verify::robots_in_columns(reader->columns())) {
          verify::RobotGeometry g{name, o.radius.value_or(0), std::nullopt};
          for (const auto& [gn, gp] : goals) {
            if (gn == name) g.goal = gp;
          }
          per.physical.robots.push_back(g);
        }
        for (const auto& [gn, gp] : goals) {
          bool found = false;
          for (const auto& rg : per.physical.robots) found = found || rg.name == gn;
          if (!found) tdiags.error("usage", {}, "--goal names robot '" + gn + "', but '" + path +
                                                    "' has no columns x_" + gn + ", y_" + gn);
        }
      }
      Diagnostics cdiags;
      verify::Checker checker(per, cdiags);
      if (reader && !tdiags.has_errors()) {
        r = checker.check(*reader);
      } else {
        r.trace = path;
        r.format = to_string(*fmt);
        r.semantics = to_string(cfg.semantics);
        r.complete = false;
        for (const std::string& n : checker.property_names(*fmt)) {
          verify::PropertyResult pr;
          pr.property = n;
          pr.verdict = verify::Verdict::Error;
          pr.summary = "the trace cannot be read";
          r.properties.push_back(pr);
        }
      }
      Diagnostics all = cdiags;
      all.append(tdiags);
      all.append(r.diagnostics);
      r.diagnostics = all;
    } else {
      r.trace = path;
      r.complete = false;
      r.diagnostics = tdiags;
    }
    results.push_back(std::move(r));
  }
  verify::ReportOptions ropts;
  ropts.ltlc_version = LTLC_VERSION_STRING;
  ropts.strict = o.strict;
  ropts.color = !o.json && ::isatty(STDOUT_FILENO) && std::getenv("NO_COLOR") == nullptr;
  if (o.json) std::cout << verify::json_report(results, ropts);
  else std::cout << verify::text_report(results, ropts);
  int rc = verify::exit_status(results, o.strict);
  if (!o.junit.empty()) {
    std::string err = write_file_atomic(o.junit, verify::junit_report(results, ropts));
    if (!err.empty()) {
      std::cerr << "ltlc check: error: " << err << "\n";
      rc = kExitError;
    }
  }
  return rc;
}

}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CheckCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "Check traces (CSV, JSON Lines, Spot words) against a formula, automaton or spec");
  sub->add_option("trace", opt->traces, "Trace file(s); '-' reads standard input (CSV unless --format)")
      ->type_name("TRACE");
  sub->add_option("-f,--formula", opt->formulas, "LTL formula over the trace's predicate columns")
      ->type_name("FORMULA");
  sub->add_option("--automaton", opt->automata, "Automaton in HOA v1 (e.g. ltl2tgba -H)")->type_name("FILE");
  sub->add_option("--spec", opt->spec, "Spec: its task formula G global & phi and its physical invariants")
      ->type_name("SPEC");
  sub->add_option("--format", opt->format, "Trace format (default: from the extension)")
      ->check(CLI::IsMember({"auto", "csv", "jsonl", "word"}))
      ->default_str("auto");
  sub->add_option("--semantics", opt->semantics,
                  "Finite-trace semantics: rvltl (default: four-valued RV-LTL), ltl3 or ltlf")
      ->check(CLI::IsMember({"rvltl", "ltl3", "ltlf"}))
      ->default_str("rvltl");
  sub->add_flag("--json", opt->json, "JSON report on standard output");
  sub->add_option("--junit", opt->junit, "Also write a JUnit XML report to FILE")->type_name("FILE");
  sub->add_flag("--strict", opt->strict,
                "Presumably violated and inconclusive verdicts fail (exit 3, JUnit failure)");
  sub->add_flag("--stop-on-violation", opt->stop_on_violation, "Stop reading a trace at its first violation");
  sub->add_option("--radius", opt->radius, "Robot radius: check no_collision between the x_R/y_R robots");
  sub->add_option("--workspace", opt->workspace, "Disk workspace CX,CY,R: check containment")
      ->delimiter(',')
      ->expected(3);
  sub->add_option("--phi-tol", opt->phi_tol, "Check phi_nonincreasing with this tolerance (default 1e-6 with --spec)");
  sub->add_option("--goal", opt->goals, "Goal of a robot NAME=X,Y (for convergence)")->type_name("NAME=X,Y");
  sub->add_option("--goal-eps", opt->goal_eps, "Convergence radius epsilon (default: the spec's goal tolerance)");
  sub->add_option("--deadline", opt->deadline, "Convergence deadline T: not converged at t > T is a violation");
  sub->add_flag("--no-swept", opt->no_swept, "Check collisions at the samples only, not between them");
  sub->add_option("--collision-tol", opt->collision_tol, "Allowed overlap of robot disks")->default_str("0");
  sub->add_flag("--no-physical", opt->no_physical, "With --spec, check only the task formula");
  sub->add_option("--set", opt->sets, "With --spec: parameter override KEY=VALUE (as for ltlc simulate)")
      ->type_name("KEY=VALUE");
  sub->add_option("--mode", opt->mode, "With --spec: synthesis mode of the Δ table (as for ltlc simulate)")
      ->check(CLI::IsMember({"paper", "game"}))
      ->default_str("game");
  sub->add_flag("--no-lookahead", opt->no_lookahead, "With --spec: Δ without the E6 lookahead (as ltlc simulate)");
  sub->add_flag("--no-delta", opt->no_delta, "With --spec: do not check delta_conformance");
  sub->add_flag("--no-observers", opt->no_observers,
                "With --spec: do not check observer_conformance (observation columns against the "
                "spec's observers at the recorded positions)");
  sub->add_option("--max-line-bytes", opt->max_line_bytes, "Longest accepted trace line")->default_str("1048576");
  sub->add_option("--max-states", opt->max_states, "Upper bound on automaton states")->default_str("100000");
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
