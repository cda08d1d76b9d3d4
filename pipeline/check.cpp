#include "pipeline/check.h"

#include <cmath>
#include <memory>

#include "automata/hoa.h"
#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"
#include "pipeline/compile.h"
#include "pipeline/source.h"
#include "synthesis/delta_table.h"

namespace ltlc::pipeline {

namespace {

runtime::Bits bits_of(std::span<const bool> v) {
  runtime::Bits b = 0;
  for (std::size_t i = 0; i < v.size(); ++i) b |= runtime::Bits{v[i]} << i;
  return b;
}

// Δ of the task, stepped the way the closed loop steps it (pipeline/closed_loop.cpp):
// step(s, O, previous vector), then the lookahead of docs/errata.md E6 unless disabled,
// with the task's minimum dwell (runtime::step_dwell; delta() is called once per sample,
// in order, so the dwell counter follows the trace).  The trace's `state` column holds
// the state names.
class TaskDelta final : public verify::DeltaOracle {
 public:
  TaskDelta(const Task& task, bool lookahead) : task_(task), lookahead_(lookahead) {}
  std::vector<std::string> observations() const override { return task_.delta.observation_names; }
  std::vector<std::string> controllers() const override { return task_.delta.controller_names; }
  std::string global() const override { return task_.global_predicate; }
  std::optional<std::string> initial_state(std::span<const bool> obs) override {
    const runtime::InitialChoice c = runtime::choose_initial(task_.delta.tables(), bits_of(obs));
    if (!c.found) return std::nullopt;
    return task_.delta.state_names[c.state];
  }
  std::optional<std::vector<bool>> delta(std::string_view state, std::span<const bool> obs,
                                         std::span<const bool> previous) override {
    const auto s = task_.delta.state_id(state);
    if (!s) return std::nullopt;
    const DeltaData::Tables t = task_.delta.tables();
    last_ = runtime::step_dwell(t, task_.delta.dwell(), held_, *s, bits_of(obs), bits_of(previous),
                                lookahead_);
    if (last_.status != runtime::StepStatus::Ok) return std::nullopt;
    const runtime::Bits v = last_.controllers;
    std::vector<bool> out(task_.delta.controller_names.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = v.test(i);
    return out;
  }
  std::optional<std::string> next_state(std::string_view, std::span<const bool>,
                                        std::span<const bool>) override {
    // Called right after delta() for the same sample, when the recorded vector matched:
    // the successor is the one Δ's step chose.
    if (last_.status != runtime::StepStatus::Ok) return std::nullopt;
    return task_.delta.state_names[last_.next];
  }

 private:
  const Task& task_;
  bool lookahead_;
  runtime::DwellState held_;
  runtime::StepResult last_{0, 0, 0, 0, runtime::StepStatus::InvalidState};
};

// The spec's observers on recorded coordinates, three-valued (the runtime's Kleene
// evaluation): a constraint whose value Σ coeff·var + constant is within the rounding
// margin of 0 (the trace prints 9 significant digits), or that reads a timer the trace
// lacks, is unknown.
class TaskObservers final : public verify::ObserverOracle {
 public:
  TaskObservers(const spec::Spec& spec, const synthesis::LawData& law) : law_(law) {
    for (const spec::Robot& r : spec.robots) robots_.push_back(r.name);
  }
  std::vector<std::string> observations() const override { return law_.observer_names; }
  std::vector<std::string> robots() const override { return robots_; }
  std::vector<std::string> timer_columns() const override {
    // trace.csv names them timer_<controller> (pipeline/run_output.cpp).
    std::vector<std::string> out;
    for (const std::string& c : law_.timer_names) out.push_back("timer_" + c);
    return out;
  }
  std::optional<bool> holds(std::size_t i, std::span<const double> xy,
                            std::span<const double> timers) const override {
    const runtime::ObserverRange& r = law_.observers[i];
    auto leaf = [&](std::size_t k) {
      const runtime::ObserverConstraint& c = law_.observer_constraints[k];
      double scale = 1;
      for (std::uint32_t q = 0; q < c.num_terms; ++q) {
        const runtime::ObserverTerm& t = law_.observer_terms[c.first_term + q];
        if (t.kind == runtime::VariableKind::Timer &&
            (t.a >= timers.size() || !std::isfinite(timers[t.a])))
          return runtime::Truth::Unknown;
        scale += std::abs(t.coefficient);
      }
      const double v =
          runtime::constraint_value(c, law_.observer_terms.data(), xy.data(), timers.data(),
                                    law_.observer_regions.data(), law_.observer_vertices.data());
      if (!std::isfinite(v) || std::abs(v) <= 1e-7 * scale) return runtime::Truth::Unknown;
      return runtime::compare(v, c.op) ? runtime::Truth::True : runtime::Truth::False;
    };
    std::vector<runtime::Truth> stack(law_.observer_stack_size);
    const runtime::Truth t = runtime::evaluate_observer(
        law_.observer_nodes.data() + r.first_node, r.num_nodes, leaf, stack.data(), stack.size());
    if (t == runtime::Truth::Unknown) return std::nullopt;
    return t == runtime::Truth::True;
  }
  std::string describe(std::size_t i) const override { return law_.observer_text[i]; }

 private:
  const synthesis::LawData& law_;
  std::vector<std::string> robots_;
};

std::optional<verify::TraceFormat> format_of(const std::string& name, const std::string& forced,
                                             Diagnostics& diags) {
  if (forced == "csv") return verify::TraceFormat::Csv;
  if (forced == "jsonl") return verify::TraceFormat::Jsonl;
  if (forced == "word") return verify::TraceFormat::Word;
  if (name == "-") return verify::TraceFormat::Csv;
  if (auto f = verify::format_from_path(name)) return f;
  diags.error(
      "usage", {},
      "cannot tell the format of '" + name + "' from its name (.csv, .jsonl, .word): use --format");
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

}  // namespace

CheckReport check(const CheckOptions& o, const spec::Spec* spec, const Task* task) {
  CheckReport rep;
  Diagnostics& diags = rep.diagnostics;
  verify::CheckConfig cfg;
  cfg.semantics = o.semantics;
  cfg.stop_on_violation = o.stop_on_violation;
  cfg.max_states = o.max_states;
  if (o.traces.empty()) diags.error("usage", {}, "no trace given (use TRACE... or - for stdin)");
  if (o.formulas.empty() && o.automata.empty() && spec == nullptr) {
    diags.error("usage", {}, "nothing to check against: give --formula, --automaton or --spec");
  }
  // ---- temporal properties ----
  if (spec != nullptr) {
    verify::TemporalSpec t;
    t.name = "ltl";
    t.formula = spec->task;
    t.source = ltl::to_string(spec->task);
    // The witness of a violation names the controllers separately from the
    // observations (docs/check.md).
    for (const spec::Predicate& pr : spec->predicates) {
      if (pr.role == spec::Role::Controller)
        t.controllers.push_back(pr.name);
      else if (pr.role == spec::Role::Observation)
        t.observations.push_back(pr.name);
      else
        t.globals.push_back(pr.name);
    }
    cfg.temporal.push_back(std::move(t));
  }
  for (std::size_t i = 0; i < o.formulas.size(); ++i) {
    auto file = std::make_shared<const SourceFile>(
        o.formulas.size() == 1 ? "<formula>" : "<formula " + std::to_string(i + 1) + ">",
        o.formulas[i]);
    ltl::ParsedFormula p = ltl::parse_formula(file, diags);
    if (!p.ok()) continue;
    verify::TemporalSpec t;
    const bool several = o.formulas.size() + (spec ? 1 : 0) > 1;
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
  if (spec && o.physical) {
    for (const spec::Robot& r : spec->robots) {
      // Bodies at the centres; a unicycle's goal is its off-axis point's.
      ph.robots.push_back({r.name, r.radius, verify::Point2{r.goal.x, r.goal.y},
                           r.is_unicycle() ? r.unicycle.offset : 0.0});
    }
    ph.collision = true;
    if (spec->workspace.shape == spec::WorkspaceShape::Rectangle) {
      ph.rectangle = verify::RectWorkspace{{spec->workspace.lower.x, spec->workspace.lower.y},
                                           {spec->workspace.upper.x, spec->workspace.upper.y}};
    } else if (spec->workspace.radius > 0) {
      ph.workspace = verify::DiskWorkspace{{spec->workspace.center.x, spec->workspace.center.y},
                                           spec->workspace.radius};
    }
    for (const spec::Obstacle& ob : spec->obstacles) {
      ph.obstacles.push_back({ob.name, {ob.center.x, ob.center.y}, ob.radius});
    }
    ph.phi_tolerance = o.phi_tolerance.value_or(1e-6);
    ph.goal_epsilon = o.goal_epsilon.value_or(spec->sim.goal_tolerance);
  }
  // The formulas' propositions get their BDD variables now, before the compilation below
  // translates anything (verify::CheckConfig::dict), and every trace's Checker shares them.
  cfg.dict = std::make_shared<automata::PropDict>();
  for (const verify::TemporalSpec& t : cfg.temporal)
    if (t.formula)
      for (const std::string& ap : t.formula->atomic_propositions()) cfg.dict->intern(ap);
  // ---- Δ and observer conformance, through the task ----
  std::optional<Task> compiled_task;
  if (spec && task == nullptr && o.delta) {
    Diagnostics sdiags;
    Compiled c = compile(*spec, o.compile, sdiags);
    if (c.task) {
      compiled_task = std::move(c.task);
      task = &*compiled_task;
    } else {
      diags.warning("no-delta-table", {},
                    "the spec has no Δ table (" +
                        std::string(c.status == synthesis::PipelineStatus::Unrealizable
                                        ? "unrealizable"
                                        : "synthesis failed") +
                        "): delta_conformance is not checked");
    }
  }
  std::unique_ptr<TaskObservers> observers;
  std::unique_ptr<TaskDelta> delta;
  std::optional<synthesis::LawData> law;
  if (spec && o.observers && !spec->observers.empty()) {
    // The spec's observers, lowered as the closed loop lowers them.
    law = task ? task->law : synthesis::law_data(*spec, {}, {});
    observers = std::make_unique<TaskObservers>(*spec, *law);
    cfg.observers = observers.get();
  }
  if (spec && o.delta && task != nullptr) {
    delta = std::make_unique<TaskDelta>(*task, o.lookahead);
    cfg.delta = delta.get();
  }
  if (o.radius) ph.collision = true;
  if (o.workspace.size() == 3) {
    ph.workspace = verify::DiskWorkspace{{o.workspace[0], o.workspace[1]}, o.workspace[2]};
  } else if (!o.workspace.empty()) {
    diags.error("usage", {}, "--workspace takes CX,CY,R");
  }
  if (o.phi_tolerance) ph.phi_tolerance = o.phi_tolerance;
  if (o.goal_epsilon) ph.goal_epsilon = o.goal_epsilon;
  ph.deadline = o.deadline;
  ph.swept = o.swept;
  ph.collision_tolerance = o.collision_tolerance;
  std::vector<std::pair<std::string, verify::Point2>> goals;
  for (const std::string& g : o.goals) {
    std::string name;
    verify::Point2 p;
    if (!parse_goal(g, name, p))
      diags.error("usage", {}, "--goal takes NAME=X,Y, got '" + g + "'");
    else
      goals.emplace_back(name, p);
  }
  if (diags.has_errors()) return rep;
  verify::ReaderOptions ropt;
  ropt.max_line_bytes = o.max_line_bytes;
  const bool needs_columns = !spec && (o.radius || ph.workspace || !goals.empty());
  for (const TraceInput& in : o.traces) {
    Diagnostics tdiags;
    auto fmt = format_of(in.name, o.format, tdiags);
    verify::TraceResult r;
    if (fmt) {
      // Robots come from the spec, or from the trace's x_/y_ columns.
      verify::CheckConfig per = cfg;
      std::unique_ptr<verify::TraceReader> reader =
          in.text ? verify::open_trace_text(in.name, *in.text, *fmt, tdiags, ropt)
                  : verify::open_trace(in.name, *fmt, tdiags, ropt);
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
          if (!found)
            tdiags.error("usage", {},
                         "--goal names robot '" + gn + "', but '" + in.name +
                             "' has no columns x_" + gn + ", y_" + gn);
        }
      }
      Diagnostics cdiags;
      verify::Checker checker(per, cdiags);
      if (reader && !tdiags.has_errors()) {
        r = checker.check(*reader);
      } else {
        r.trace = in.name;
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
      r.trace = in.name;
      r.complete = false;
      r.diagnostics = tdiags;
    }
    rep.results.push_back(std::move(r));
  }
  rep.text = verify::text_report(rep.results, o.report);
  rep.json = verify::json_report(rep.results, o.report);
  rep.junit = verify::junit_report(rep.results, o.report);
  rep.exit_status = verify::exit_status(rep.results, o.report.strict);
  return rep;
}

}  // namespace ltlc::pipeline
