#pragma once
/// \file
/// The pipeline glue between the stages, in one place (owned by the lead):
/// a spec's continuous side (navigation function, blending, secondary
/// controllers, observers) built from the spec, and the hybrid closed loop
/// driven by the synthesised Δ (paper Fig. 2). `ltlc simulate` and `ltlc run`
/// use it; its trace is what `ltlc check` reads back.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/simulate.h"
#include "frontend/spec.h"
#include "synthesis/codegen_pipeline.h"

namespace ltlc::cli {

/// The control objects of a spec. Secondary controller bit c and observer o
/// follow the Δ table's signature order (controllers/observations of the
/// automaton), so the supervisor passes bits through unchanged.
struct ControlModel {
  control::NavigationFunction nf;
  control::BlendParams blend;
  control::SecondaryBank bank;
  std::vector<control::Observer> observers;
  Eigen::VectorXd x0;  ///< robot coordinates, then the virtual timers (0)
  control::SimulationParams sim;
  /// timer index -> index into spec.controllers (for spec::evaluate's timer vector)
  std::vector<std::size_t> timer_controller;
};

/// Builds the control model; throws InvalidArgument on inconsistent input
/// (the spec checker has rejected those already).
ControlModel build_control_model(const spec::Spec& spec, const synthesis::Signature& sig);

struct ClosedLoopOptions {
  /// Paper errata E6: a step whose label leaves controllers free ("∅")
  /// applies the next state's Δ at once. Off = free controllers are off.
  bool lookahead = true;
  /// Overrides of the spec's horizon (negative: keep).
  double horizon = -1;
  /// Called at every sampling instant with its time (for progress output).
  std::function<void(double t, double horizon)> progress;
};

struct ClosedLoopRun {
  control::Trace trace;
  std::vector<std::string> state_names;       ///< index = automaton state id in the trace
  std::vector<std::string> controller_names;  ///< bit order
  std::vector<std::string> observation_names; ///< bit order
  std::optional<synthesis::StateId> initial;  ///< nullopt: no initial state qualifies (S_{0,f} empty)
  /// Automaton transitions (sample index where the state changed, from, to).
  struct Transition {
    std::size_t sample;
    double t;
    std::string from, to;
  };
  std::vector<Transition> transitions;
  /// A Δ step failed (no activatable label): the sample and message.
  std::string supervisor_error;
};

/// Runs the hybrid closed loop of a compiled (realizable) task.
ClosedLoopRun run_closed_loop(const spec::Spec& spec, const synthesis::CompiledTask& task,
                              const ClosedLoopOptions& options = {});

/// trace.csv: header `t,x_<robot>,y_<robot>,...,state,<predicate>...,phi,beta,u_norm`
/// with one 0/1 column per spec predicate (global always 1), deterministic
/// number formatting (%.9g). The schema is documented in docs/control.md.
std::string trace_to_csv(const spec::Spec& spec, const ClosedLoopRun& run);

/// summary.json: convergence, times, clearances, monotonicity of φ,
/// transitions and controller switches.
std::string summary_to_json(const spec::Spec& spec, const ClosedLoopRun& run);

}  // namespace ltlc::cli
