#pragma once
/// \file
/// The hybrid closed loop of a compiled task (paper Fig. 2): the control model built
/// from a Task, and the run, in which Δ is stepped at every sampling instant.
///
/// simulate() is reentrant: it reads the Task and writes only its own state, does no BDD
/// operation and touches no formula, so several threads may simulate one shared Task
/// (with other starts or parameters) at once.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/simulate.h"
#include "pipeline/task.h"

namespace ltlc::pipeline {

struct RunOptions {
  /// docs/errata.md E6: a step whose label leaves controllers free ("∅") applies the next
  /// state's Δ at once. Off = free controllers are off.
  bool lookahead = true;
  /// Overrides of the task's horizon.
  std::optional<double> horizon;
  /// Another start (2m robot coordinates, stacked) instead of the task's.
  std::optional<std::vector<double>> start;
  /// Other start headings (radians), one per unicycle robot in robot order, instead of
  /// the task's.
  std::optional<std::vector<double>> headings;
  /// Called at every sampling instant with its time (for progress output).
  std::function<void(double t, double horizon)> progress;
};

/// The control objects of one run.  Secondary controller bit c and observer o follow the
/// Δ table's order, so the supervisor passes bits through unchanged.  The observers refer
/// to the task's tables: the task must outlive the model.
struct ControlModel {
  control::NavigationFunction nf;
  control::BlendParams blend;
  control::SecondaryBank bank;
  std::vector<control::Observer> observers;
  Eigen::VectorXd x0;  ///< robot coordinates, then the virtual timers (0), then the headings
  control::SimulationParams sim;
};

/// Builds the control model; γ_ref is the run's start's.  Throws InvalidArgument on
/// inconsistent input (the spec checker has rejected those already) or a start of the
/// wrong size.
ControlModel build_control_model(const Task& task, const RunOptions& options = {});

struct Transition {
  std::size_t sample = 0;
  double t = 0;
  std::uint32_t from = 0, to = 0;  ///< state ids (Task::delta.state_names)
};

struct ClosedLoopRun {
  control::Trace trace;
  std::optional<std::uint32_t> initial;  ///< nullopt: no initial state qualifies (S_{0,f} empty)
  std::vector<Transition> transitions;   ///< automaton state changes
  std::string supervisor_error;          ///< a Δ step failed (no activatable label): where and why
};

/// Runs the hybrid closed loop of a task.  Throws InvalidArgument as build_control_model.
ClosedLoopRun simulate(const Task& task, const RunOptions& options = {});

}  // namespace ltlc::pipeline
