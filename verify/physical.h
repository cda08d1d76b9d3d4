#pragma once
/// \file
/// Physical invariants of the closed loop (Loizou & Kyriakopoulos 2004,
/// Sec. IV and Prop. 3), checked on recorded coordinates, and conformance of
/// the recorded controller vector to the driving function Δ (Sec. III).
/// Each invariant is its own property with its own verdict and margin.
///
/// Coordinates are the columns `x_<robot>`, `y_<robot>` (docs/check.md,
/// "Trace schema").

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "verify/result.h"
#include "verify/trace.h"

namespace ltlc::verify {

struct Point2 {
  double x = 0;
  double y = 0;
};

struct RobotGeometry {
  std::string name;
  double radius = 0;
  std::optional<Point2> goal;
  /// A unicycle's off-axis distance ℓ > 0: its goal is for the point ℓ ahead of the centre
  /// along the heading column theta_<name> (docs/control.md, "Unicycle robots"); 0: the
  /// centre's.
  double goal_offset = 0;
};

/// A disk workspace (frontend/spec.h: spec::Workspace).
struct DiskWorkspace {
  Point2 center;
  double radius = 0;
};

/// A rectangular workspace [lower.x, upper.x] × [lower.y, upper.y].
struct RectWorkspace {
  Point2 lower;
  Point2 upper;
};

/// A static disk obstacle (frontend/spec.h: spec::Obstacle).
struct DiskObstacle {
  std::string name;
  Point2 center;
  double radius = 0;
};

struct PhysicalConfig {
  std::vector<RobotGeometry> robots;
  /// no_collision: ‖x_i − x_j‖ ≥ r_i + r_j − tolerance at every sample and,
  /// with `swept`, on the segment between consecutive samples (linear interpolation).
  bool collision = false;
  bool swept = true;
  double collision_tolerance = 0;
  /// workspace: every robot disk inside the workspace disk (convex, so the
  /// samples decide the segments too).
  std::optional<DiskWorkspace> workspace;
  /// workspace, for a rectangle (checked instead of `workspace` when set).
  std::optional<RectWorkspace> rectangle;
  /// no_obstacle_collision (with `collision`): ‖x_i − c_o‖ ≥ r_i + ρ_o − tolerance at
  /// every sample and, with `swept`, on the segment between consecutive samples.
  std::vector<DiskObstacle> obstacles;
  /// phi_nonincreasing: φ_k ≤ φ_{k−1} + tolerance (Prop. 3's Lyapunov argument), from column `phi`.
  std::optional<double> phi_tolerance;
  /// convergence: every robot within `goal_epsilon` of its goal from some
  /// sample with t ≤ deadline on (nullopt deadline: by the end of the trace).
  std::optional<double> goal_epsilon;
  std::optional<double> deadline;
};

/// Δ as a black box (the synthesis stepping function lives in a library
/// verify must not link; the command line fills this in).  States are named
/// by strings, compared with the trace's `state` column when it has one.
class DeltaOracle {
 public:
  virtual ~DeltaOracle() = default;
  /// Observation and controller predicates, in the order of the vectors below.
  virtual std::vector<std::string> observations() const = 0;
  virtual std::vector<std::string> controllers() const = 0;
  /// The global predicate, which must be 1 at every sample ("" for none).
  virtual std::string global() const { return {}; }
  /// The initial state s_0 chosen for the first observations (paper
  /// Sec. III: the first initial state with Δ(s_0, O) ≠ ∅), or nullopt.
  virtual std::optional<std::string> initial_state(std::span<const bool> obs) = 0;
  /// Δ(s, O) given the vector applied at the previous sample (empty at step
  /// 0); nullopt when no label can be activated.
  virtual std::optional<std::vector<bool>> delta(std::string_view state, std::span<const bool> obs,
                                                 std::span<const bool> previous) = 0;
  /// The successor of `state` on the letter [obs, controllers, G]; nullopt if none.
  virtual std::optional<std::string> next_state(std::string_view state, std::span<const bool> obs,
                                                std::span<const bool> controllers) = 0;
};

/// The observers of a spec, evaluated on the recorded coordinates (the
/// "observer_conformance" property: is each observation column what the
/// observer gives for the positions in the same row?).
class ObserverOracle {
 public:
  virtual ~ObserverOracle() = default;
  /// Observation predicates (trace columns), in order.
  virtual std::vector<std::string> observations() const = 0;
  /// Robots whose x_/y_ columns form the stacked state, in stacked order.
  virtual std::vector<std::string> robots() const = 0;
  /// Optional columns of the virtual timers, indexed as holds() expects its
  /// `timers` ("" for an index without a timer).
  virtual std::vector<std::string> timer_columns() const { return {}; }
  /// Observation i at stacked state `xy` with timer values `timers` (NaN:
  /// not in the trace), or nullopt when the trace cannot decide it: it reads
  /// a timer the trace lacks, or a constraint is within the rounding margin
  /// of its threshold.
  virtual std::optional<bool> holds(std::size_t i, std::span<const double> xy,
                                    std::span<const double> timers) const = 0;
  /// Human-readable observer of observation i (for reports).
  virtual std::string describe(std::size_t i) const = 0;
};

/// A streaming checker of one property.  The driver (check.h) collects the
/// fields of every checker, binds them once, and feeds each sample.
class PropertyChecker {
 public:
  virtual ~PropertyChecker() = default;
  virtual std::string name() const = 0;
  /// Adds the fields this checker reads (through add_field) and remembers
  /// their indices.
  virtual void request(std::vector<Field>& fields) = 0;
  /// Called once after binding, with the final field list (to compute
  /// slots) and the reader (to learn which optional fields exist).
  virtual void bound(const std::vector<Field>& fields, const TraceReader& reader) = 0;
  /// One sample.
  virtual void observe(const Sample& s) = 0;
  /// True once the verdict can no longer change (the driver may stop feeding).
  virtual bool decided() const = 0;
  /// True once a violation has been found.
  virtual bool violated() const = 0;
  virtual PropertyResult finish() = 0;

  /// Adds a field (or finds the same name and kind already requested) and
  /// returns its index in `fields`.
  static std::size_t add_field(std::vector<Field>& fields, const std::string& name, FieldKind kind,
                               bool required);
  /// Position of field `field_index` in the Sample vector of its kind.
  static std::size_t slot(const std::vector<Field>& fields, std::size_t field_index);
};

/// The physical checkers for `config` ("no_collision", "no_obstacle_collision",
/// "workspace", "phi_nonincreasing", "convergence"), in that order, only those enabled.
std::vector<std::unique_ptr<PropertyChecker>> physical_checkers(const PhysicalConfig& config);

/// The "delta_conformance" checker (does not own the oracle).
std::unique_ptr<PropertyChecker> delta_checker(DeltaOracle& oracle);

/// The "observer_conformance" checker (does not own the oracle).
std::unique_ptr<PropertyChecker> observer_checker(const ObserverOracle& oracle);

/// Minimum over s ∈ [0, 1] of ‖d0 + s (d1 − d0)‖ and the minimising s, for
/// the relative positions d0, d1 of two robots at consecutive samples.
std::pair<double, double> segment_min_distance(Point2 d0, Point2 d1);

/// Robots named by coordinate columns: every `x_<name>` with a matching
/// `y_<name>`, in column order.
std::vector<std::string> robots_in_columns(const std::vector<std::string>& columns);

}  // namespace ltlc::verify
