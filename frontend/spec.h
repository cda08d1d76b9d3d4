#pragma once
/// \file
/// The task specification: robots, workspace, typed predicates, control laws,
/// observers, simulation settings and the LTL formula (Loizou & Kyriakopoulos
/// 2004, Sections II and IV).  Plain, documented structs; later stages read
/// them directly.  A Spec is produced by parse_spec() (frontend/spec_parse.h)
/// or spec_from_json() (frontend/spec_json.h), both of which run
/// check_spec() so that a Spec handed to later stages is resolved (every
/// robot/controller reference has its index) and consistent.
///
/// Conventions used throughout:
/// * The stacked state is x = (x1, y1, x2, y2, ..., xm, ym) (paper Sec. IV),
///   so robot i (0-based) owns the coordinates 2i (x) and 2i+1 (y).
/// * Dense matrices are std::vector<double>, row-major.
/// * SourceRange members locate the element in the text (or JSON) it came
///   from; they may be invalid for elements built in code.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/diagnostic.h"
#include "frontend/formula.h"
#include "frontend/formula_parse.h"
#include "frontend/number_format.h"

namespace ltlc::spec {

/// Where each named parameter's value was written, for diagnostics
/// ("gain" -> the range of its number).  Empty for specs built in code.
struct ParameterRanges {
  std::vector<std::pair<std::string, SourceRange>> items;
  void set(std::string_view name, SourceRange r);
  /// The range of `name`, or `fallback` if it was not written.
  SourceRange find(std::string_view name, const SourceRange& fallback) const;
};

/// A point of the plane.
struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// The shape of the workspace (docs/spec-language.md, "Workspace").
enum class WorkspaceShape : std::uint8_t {
  Disk,       ///< the paper's: centre and radius
  Rectangle,  ///< axis-aligned: lower-left and upper-right corners
};

/// The workspace W: a disk (paper Sec. IV; the centre and radius are not in
/// the paper; the paper's spec uses R_W = 1.5 centred at the origin) or an
/// axis-aligned rectangle (docs/navigation.md, "Rectangular workspace").
struct Workspace {
  WorkspaceShape shape = WorkspaceShape::Disk;
  Point center;                  ///< Disk
  double radius = 0;             ///< Disk
  Point lower;                   ///< Rectangle: (x0, y0)
  Point upper;                   ///< Rectangle: (x1, y1), x1 > x0 and y1 > y0
  SourceRange range;             ///< the `workspace` declaration
  ParameterRanges value_ranges;  ///< "center", "radius", "lower", "upper"
  /// Distance from p to the boundary, positive inside (for a rectangle, outside points
  /// get the most negative side distance, a lower bound of minus the true distance).
  double clearance(Point p) const;
  /// The centre of the disk or of the rectangle.
  Point middle() const;
};

/// A static disk obstacle {q : |q - center| <= radius} (docs/spec-language.md,
/// "Obstacles"): the navigation function keeps every robot off it.
struct Obstacle {
  std::string name;
  Point center;
  double radius = 0;
  SourceRange range;         ///< the name
  SourceRange center_range;  ///< the centre point
  SourceRange radius_range;  ///< the radius value
};

/// The shape of a region (docs/spec-language.md, "Regions").
enum class RegionShape : std::uint8_t {
  Disk,     ///< centre and radius
  Polygon,  ///< a simple polygon: its vertices in order (either orientation)
};

/// A named region of the plane that observers test robots against (`in(R, NAME)`,
/// `dist(R, NAME)`) and control laws may target (`centre_x(NAME)`, `centre_y(NAME)`).
/// Regions are closed sets: their boundary belongs to them.  Unlike obstacles they do
/// not enter the navigation function; robots drive through them freely.
struct Region {
  std::string name;
  RegionShape shape = RegionShape::Disk;
  Point center;                            ///< Disk
  double radius = 0;                       ///< Disk
  std::vector<Point> vertices;             ///< Polygon, at least 3, no edge crossing another
  SourceRange range;                       ///< the name
  SourceRange center_range;                ///< Disk: the centre point
  SourceRange radius_range;                ///< Disk: the radius value
  SourceRange shape_range;                 ///< the shape keyword ('disk' or 'polygon')
  std::vector<SourceRange> vertex_ranges;  ///< Polygon: each vertex as written (may be empty)

  /// Signed Euclidean distance from p to the region's boundary: negative inside,
  /// zero on the boundary, positive outside (docs/spec-language.md, "Regions").
  double signed_distance(Point p) const;
  /// p is in the closed region: signed_distance(p) <= 0.
  bool contains(Point p) const { return signed_distance(p) <= 0; }
  /// The disk's centre or the polygon's centroid (the centre of its area).
  Point centre() const;
  /// The polygon's signed area (positive counter-clockwise); π r² for a disk.
  double area() const;
};

/// How a robot moves (docs/spec-language.md, "Robots"; docs/control.md, "Unicycle robots").
enum class Dynamics : std::uint8_t {
  Holonomic,  ///< ẋ = u, the paper's single integrator (the default)
  Unicycle,   ///< ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, driven through its off-axis point
};
const char* to_string(Dynamics d);

/// The unicycle part of a robot: the heading at the start, the off-axis distance ℓ of the
/// point the holonomic law drives, and the optional actuator limits.
struct UnicycleParams {
  double heading = 0;  ///< θ0, radians, counter-clockwise from +x
  /// ℓ > 0; 0 when not written (the parser and the JSON reader then set r/2).
  double offset = 0;
  std::optional<double> max_speed;      ///< |v| ≤ this (none: unlimited)
  std::optional<double> max_turn_rate;  ///< |ω| ≤ this, rad/s (none: unlimited)
  SourceRange heading_range, offset_range, max_speed_range, max_turn_rate_range;
};

/// A disk-shaped robot R_i = {q : |q - x_i| <= r_i} (paper Sec. IV).  For a unicycle,
/// x_i is the centre of the body; start and goal follow docs/control.md, "Unicycle robots"
/// (the start is the centre's, the goal is the off-axis point's).
struct Robot {
  std::string name;
  double radius = 0;
  Point start;               ///< x_0 restricted to this robot
  Point goal;                ///< g restricted to this robot (the global controller's target)
  SourceRange range;         ///< the robot's name
  SourceRange radius_range;  ///< the radius value
  SourceRange start_range;   ///< the start point
  SourceRange goal_range;    ///< the goal point
  Dynamics dynamics = Dynamics::Holonomic;
  SourceRange dynamics_range;  ///< the dynamics word
  UnicycleParams unicycle;     ///< meaningful for Dynamics::Unicycle only
  bool is_unicycle() const { return dynamics == Dynamics::Unicycle; }
  /// The off-axis point at the start: start + ℓ(cos θ0, sin θ0) (the start itself for a
  /// holonomic robot).
  Point control_start() const;
  /// The radius the navigation function sees: r + ℓ for a unicycle (the body disk around
  /// the centre lies inside the disk of radius r + ℓ around the off-axis point), r otherwise.
  double control_radius() const;
};

/// Predicate roles: P = O ∪ C ∪ {G} (paper Sec. II, docs/design.md decision 2).
enum class Role : std::uint8_t {
  Observation,  ///< uncontrollable, computed by an observer from the state
  Controller,   ///< controllable: true iff its control law is active
  Global,       ///< the global controller; always true (□G is implied)
};
const char* to_string(Role r);

/// A declared atomic proposition.
struct Predicate {
  std::string name;
  Role role = Role::Observation;
  SourceRange range;  ///< the name in its declaration
};

/// Multi-robot navigation function used by the global controller
/// (docs/design.md decision 8, docs/navigation.md §3-§5).
enum class NavigationKind : std::uint8_t {
  Normalized,  ///< normalised, saturated MRNF (docs/navigation.md §5.2), the default
  Printed,     ///< the literal construction of refs [7],[8] (docs/navigation.md §3)
  Pairwise,    ///< product of pairwise terms only; scales to large teams
};
const char* to_string(NavigationKind k);
std::optional<NavigationKind> navigation_kind_from_string(std::string_view s);

/// The largest team for which the exact normalised form is the default: its 2^{m(m−1)/2}−1
/// relations make one evaluation cost 0.8 µs for m = 4 but 56 µs for m = 5, and a pair
/// inside d_s makes φ = 1 to double precision from m = 5 on (docs/navigation.md §5.3,
/// "The default form by team size").
inline constexpr std::size_t kExactNavigationMaxRobots = 4;
/// The form a spec gets when its global block does not name one.
NavigationKind default_navigation_kind(std::size_t robots);

/// The global controller u = -k1 ∇φ + β u2* (paper eq. 5/7).  Defaults are
/// those of docs/navigation.md §9 (the paper gives none, docs/errata.md E20).
struct GlobalController {
  std::string predicate;  ///< the global predicate's name (e.g. "g")
  NavigationKind kind = NavigationKind::Normalized;
  /// `navigation` was written (spec, JSON, `--set`); otherwise the checker sets `kind` to
  /// default_navigation_kind(number of robots).
  bool kind_given = false;
  double k = 4;                       ///< NF exponent k (docs/errata.md E9: `k_nf`)
  double lambda = 1;                  ///< RVF λ (docs/navigation.md §3, 3.5)
  double h = 0.5;                     ///< RVF h (docs/navigation.md §3, 3.5)
  double saturation_distance = 0.15;  ///< d_s: β̂ saturates here (docs/navigation.md §5.2)
  double gain = 2;                    ///< k1 of eq. 5
  double eps1 = 0.01;                 ///< ε1 of c1
  double eps2 = 1e-3;                 ///< ε2 of c2±
  double eps3 = 0.5;                  ///< ε3, fading time of eq. 6 (seconds)
  /// The gradient term moves at least at this rate times the distance to the goal (1/s)
  /// where it acts alone or φ > 0.99 (docs/navigation.md, "The flat far field"); 0 = off.
  double far_field_rate = 0.3;
  SourceRange range;             ///< the global predicate's name in its declaration
  ParameterRanges value_ranges;  ///< by parameter name ("k", "gain", "navigation", ...)
};

/// One coordinate of the stacked state: x(R) or y(R).
enum class Axis : std::uint8_t { X = 0, Y = 1 };

/// A reference to a robot by name; `index` is filled by check_spec().
struct RobotRef {
  std::string name;
  std::size_t index = 0;
  SourceRange range;
};

/// `x(R)` or `y(R)`; its stacked index is 2*robot.index + axis.
struct CoordinateRef {
  RobotRef robot;
  Axis axis = Axis::X;
  std::size_t stacked_index() const { return 2 * robot.index + static_cast<std::size_t>(axis); }
};

/// One linear equation of a control law, as written: Σ coeff·coord + constant = 0
/// (the written `lhs = rhs` moved to one side).  The first coordinate written
/// on the left-hand side is the one the equation drives: it becomes the row of
/// A for that coordinate's velocity (paper Sec. IV: row i of A drives u_i and
/// has a non-negative diagonal element).
struct Equation {
  struct Term {
    double coefficient = 0;
    CoordinateRef coordinate;
  };
  std::vector<Term> terms;  ///< in source order, may repeat a coordinate
  double constant = 0;      ///< the numbers as written (without region centres)
  /// `c·centre_x(NAME)` / `c·centre_y(NAME)` terms: constants taken from a region's centre
  /// (Region::centre()), added to `constant` by check_spec() in ControllerLaw::rows_b.
  struct Centre {
    double coefficient = 0;
    std::string region;
    Axis axis = Axis::X;
    SourceRange range;
  };
  std::vector<Centre> centres;
  std::size_t driven = 0;  ///< index into `terms` of the driven coordinate (the first one)
  SourceRange range;
};

/// How a control law was written.
enum class LawForm : std::uint8_t {
  None,       ///< no law given (an error reported by check_spec)
  Matrix,     ///< A and B over the stacked state, as the paper prints them
  Equations,  ///< equations over named coordinates
};

/// A secondary controller u = -k(Ax + s_B·B) (paper Sec. IV), attached to a
/// controller predicate.  Controllers active together add their signals.
struct ControllerLaw {
  std::string predicate;
  std::vector<RobotRef> moves;  ///< the robots whose velocities this law sets
  double gain = 6;              ///< k of u = -k(Ax+B) (docs/errata.md E9: `k_lin`)
  /// s_B: the offset B is multiplied by this (docs/errata.md E14: the paper's
  /// formations are ten times the robots' spacing; s_B = 0.1 makes them fit).
  double offset_scale = 1;
  LawForm form = LawForm::None;

  // ---- as written, Matrix form ----
  /// A has `matrix_rows` rows and 2m columns.  Either 2m rows (the whole
  /// stacked state) or 2·|moves| rows: the rows of the moved robots, in the
  /// order of `moves` (docs/errata.md E18: the paper's pf1 ∧ pst4 matrix is rows 1-6
  /// of pf1 and rows 7-8 of pst4).
  std::size_t matrix_rows = 0;
  std::size_t matrix_cols = 0;
  std::vector<double> a;  ///< matrix_rows × matrix_cols, row-major
  std::vector<double> b;  ///< B as printed (before offset_scale), matrix_rows entries
  SourceRange a_range, b_range;
  std::vector<SourceRange> a_row_ranges;  ///< each row of A as written (may be empty)

  // ---- as written, Equations form ----
  std::vector<Equation> equations;

  // ---- resolved by check_spec() (both forms) ----
  /// Stacked index of the coordinate each row drives.
  std::vector<std::size_t> row_coordinates;
  /// One row of A per entry of row_coordinates, over the full stacked state (2m columns).
  std::vector<double> rows_a;
  /// B entries per row, as written (not yet multiplied by offset_scale).
  std::vector<double> rows_b;

  SourceRange range;             ///< the predicate name in the `controller` declaration
  ParameterRanges value_ranges;  ///< "gain", "offset_scale", "moves"
};

/// A real-valued quantity an observer can read (paper Sec. IV: linear
/// observing functions and virtual timer states x_virt).
struct Variable {
  enum class Kind : std::uint8_t {
    Coordinate,     ///< x(R) or y(R)
    RobotDistance,  ///< dist(R, S) = |x_R - x_S| (centres)
    PointDistance,  ///< dist(R, (px, py)) = |x_R - p|
    Timer,          ///< timer(c): total time controller c has been active (ẋ_virt = 1 while on)
    /// dist(R, NAME) for a region NAME: the signed distance from x_R to the region's
    /// boundary, negative inside (Region::signed_distance).
    RegionDistance,
  };
  Kind kind = Kind::Coordinate;
  CoordinateRef coordinate;  ///< Coordinate; its robot is also the first robot of a distance
  /// RobotDistance: the second robot.  RegionDistance: the region (`index` into
  /// Spec::regions).  The parsers read `dist(R, NAME)` as a robot distance; check_spec()
  /// turns it into a region distance when NAME is a region.
  RobotRef other;
  /// RegionDistance: the region's geometry, copied by check_spec() so that evaluate()
  /// needs no Spec.
  std::shared_ptr<const Region> region;
  Point point;               ///< PointDistance
  std::string controller;    ///< Timer: the controller predicate
  std::size_t controller_index = 0;  ///< Timer: index into Spec::controllers (check_spec)
  SourceRange range;
};

/// Comparison of an atomic constraint.
enum class Comparison : std::uint8_t { Less, LessEqual, Greater, GreaterEqual };
const char* to_string(Comparison c);

/// An atomic observer constraint: Σ coeff·var + constant  OP  0.
struct Constraint {
  struct Term {
    double coefficient = 0;
    Variable variable;
  };
  std::vector<Term> terms;
  double constant = 0;
  Comparison op = Comparison::GreaterEqual;
  /// Written `in(R, NAME)`: the one term is dist(R, NAME), op <= and constant 0 (the
  /// region is closed).  Printed back in that form.
  bool membership = false;
  SourceRange range;
};

/// Boolean combination of constraints (& | !).  Nesting depth is bounded by
/// the parsers (SpecParseOptions::max_depth).
struct ObserverExpr {
  enum class Kind : std::uint8_t { Constraint, Not, And, Or };
  Kind kind = Kind::Constraint;
  spec::Constraint constraint;         ///< Kind::Constraint
  std::vector<ObserverExpr> children;  ///< Not: one; And/Or: two or more
  SourceRange range;
};

/// The observer of an observation predicate: the predicate is true at a
/// sampling instant iff `expr` holds in the current state (docs/design.md decision 7).
struct Observer {
  std::string predicate;
  ObserverExpr expr;
  SourceRange range;  ///< the predicate name in its declaration
};

/// Closed-loop simulation settings (docs/design.md decision 7; docs/navigation.md §9).
struct SimulationSettings {
  double sampling_period = 0.01;  ///< T_s: the automaton steps at t_k = k·T_s (seconds)
  double horizon = 30;            ///< simulated time (seconds)
  double rtol = 1e-6;             ///< relative tolerance of the adaptive integrator
  double atol = 1e-9;             ///< absolute tolerance of the adaptive integrator
  double goal_tolerance = 0.01;   ///< a robot is "at its goal" within this distance
  /// Minimum time a controller vector stays applied after a switch (seconds;
  /// 0: none; docs/synthesis.md, "Minimum dwell").
  double min_dwell = 0;
  // Perturbations of the closed loop (docs/sweep.md, "Noise"); all off by default.
  double observation_noise = 0;  ///< σ of Gaussian noise on the coordinates observers read
  double disturbance = 0;        ///< σ of a Gaussian velocity disturbance held over each T_s
  double sampling_jitter = 0;    ///< sampling instants are late by U[0, jitter) seconds
  double seed = 0;               ///< the noise's seed: an integer in [0, 2^53]
  SourceRange range;             ///< the `simulation` declaration (invalid if absent)
  ParameterRanges value_ranges;  ///< by parameter name ("sampling_period", ...)
};

/// An `assume` declaration: what the environment (the physics) guarantees,
/// over observation and controller predicates (docs/spec-language.md).
struct AssumptionDecl {
  ltl::Formula formula;
  std::string text;                     ///< the formula's source text
  SourceRange range;                    ///< the formula
  std::vector<ltl::ApOccurrence> aps;   ///< its propositions' occurrences, for located checks
  std::vector<ltl::FormulaSpan> spans;  ///< its subformulas' ranges (conjuncts, for located errors)
};

/// A whole task.
struct Spec {
  std::string name;
  Workspace workspace;
  std::vector<Obstacle> obstacles;    ///< in declaration order
  std::vector<Region> regions;        ///< in declaration order
  std::vector<Robot> robots;          ///< in declaration order = stacked-state order
  std::vector<Predicate> predicates;  ///< in declaration order
  GlobalController global;
  std::vector<ControllerLaw> controllers;  ///< one per controller predicate, declaration order
  std::vector<Observer> observers;         ///< one per observation predicate, declaration order
  SimulationSettings sim;
  std::vector<AssumptionDecl> assumptions;  ///< in declaration order
  ltl::Formula formula;                     ///< the formula as the user wrote it
  ltl::Formula task;                        ///< G global & formula (the compiled task formula)
  std::string formula_text;                 ///< the formula's source text
  SourceRange name_range;
  SourceRange formula_range;
  /// The file the spec was read from (null for specs built in code).
  std::shared_ptr<const SourceFile> source;

  /// Dimension of the stacked state, 2m.
  std::size_t dimension() const { return 2 * robots.size(); }
  /// Whether some robot has unicycle dynamics (and so a heading).
  bool has_unicycles() const;
  const Robot* find_robot(std::string_view name) const;
  const Region* find_region(std::string_view name) const;
  std::optional<std::size_t> robot_index(std::string_view name) const;
  const Predicate* find_predicate(std::string_view name) const;
  std::optional<Role> role_of(std::string_view name) const;
  const ControllerLaw* find_controller(std::string_view predicate) const;
  const Observer* find_observer(std::string_view predicate) const;
  /// Names of the predicates with the given role, in declaration order.
  std::vector<std::string> predicates_with_role(Role r) const;
  std::vector<std::string> observation_predicates() const {
    return predicates_with_role(Role::Observation);
  }
  std::vector<std::string> controller_predicates() const {
    return predicates_with_role(Role::Controller);
  }
  /// Stacked start configuration x_0 and goal g.
  std::vector<double> start_state() const;
  std::vector<double> goal_state() const;
};

/// A linear law u = -gain·(A x + B) over the full stacked state.
struct LinearLaw {
  std::size_t dimension = 0;  ///< 2m
  std::vector<double> a;      ///< dimension × dimension, row-major
  std::vector<double> b;      ///< dimension entries; offset_scale already applied
  double gain = 1;
};

/// The law of controller predicate `predicate` expanded to the full stacked
/// state: rows of robots it does not move are zero; B is multiplied by the
/// law's offset_scale.  Throws InvalidArgument for an unknown predicate.
LinearLaw controller_matrix(const Spec& spec, std::string_view predicate);

/// The sum of the laws of several active controllers (paper Sec. IV: "their
/// control signals are added"): returns gain 1 and A = Σ k_i A_i, B = Σ k_i s_B,i B_i.
LinearLaw combined_law(const Spec& spec, const std::vector<std::string>& active);

/// u = -gain (A x + B) for state `x` (size dimension).
std::vector<double> apply_law(const LinearLaw& law, std::span<const double> x);

/// Controllers that have a virtual timer (referenced by some timer(c)), in
/// Spec::controllers order; the timer vector passed to evaluate() is indexed
/// like Spec::controllers (entries of controllers without timers are ignored).
std::vector<std::string> timed_controllers(const Spec& spec);

/// Value of an observer variable at stacked state `x` with timer values
/// `timers` (indexed like Spec::controllers; may be empty if no timers).
double evaluate(const Variable& v, std::span<const double> x, std::span<const double> timers);
/// Σ coeff·var + constant (the constraint holds iff this value compares to 0 with op).
double constraint_value(const Constraint& c, std::span<const double> x,
                        std::span<const double> timers);
bool evaluate(const Constraint& c, std::span<const double> x, std::span<const double> timers);
bool evaluate(const ObserverExpr& e, std::span<const double> x, std::span<const double> timers);

/// Numbers in messages and summaries: the shortest round-trip form
/// (frontend/number_format.h).
using ltlc::format_number;

/// Human-readable forms (also used by the spec printer and `ltlc spec`).
std::string to_string(const Variable& v);
std::string to_string(const Constraint& c);
std::string to_string(const ObserverExpr& e);
std::string to_string(const Equation& e);

}  // namespace ltlc::spec
