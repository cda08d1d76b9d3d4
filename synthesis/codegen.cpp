#include "synthesis/codegen.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <limits>

#include "automata/automaton.h"
#include "frontend/formula_print.h"
#include "synthesis/codegen_embedded.h"
#include "synthesis/codegen_writer.h"
#include "synthesis/law_data.h"

namespace ltlc::synthesis {

using codegen::bits_literal;
using codegen::number;
using codegen::string_literal;
using codegen::Table;
using codegen::TableRow;
using codegen::unsigned_literal;
using codegen::Writer;

std::string cpp_identifier(const std::string& name) {
  std::string out;
  for (unsigned char c : name) out += std::isalnum(c) ? static_cast<char>(c) : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "ltlc_" + out;
  return out;
}

namespace {

// ---------------------------------------------------------------------------------------
// The model: everything the renderers print, computed from (Spec, Δ) only.

bool valid_namespace(const std::string& ns) {
  if (ns.empty()) return false;
  std::size_t start = 0;
  while (true) {
    std::size_t end = ns.find("::", start);
    std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.empty() || std::isdigit(static_cast<unsigned char>(part[0]))) return false;
    for (unsigned char c : part)
      if (!std::isalnum(c) && c != '_') return false;
    if (end == std::string::npos) return true;
    start = end + 2;
  }
}

std::string namespace_of(const spec::Spec& spec, const CodegenOptions& o) {
  return o.name_space.empty() ? cpp_identifier(spec.name) : o.name_space;
}

/// The discrete part: Δ's tables, one comment per row.
struct DiscreteModel {
  std::vector<std::string> observation_names, controller_names, state_names;
  std::vector<std::string> observation_docs;  ///< the observer expression of each observation
  Table rows, cells, choices, cubes, initial, dwell_cells, dwell_cubes;
  std::string state_type, cell_type, choice_type, cube_type, edge_type, dwell_cube_type;
  bool sticky = false;
  /// The minimum dwell in samples (0: none); with one, the cubes and the dwell
  /// cubes are emitted whatever the policy (runtime::step_dwell reads them).
  std::uint32_t dwell_samples = 0;
  std::size_t num_states = 0, num_initial = 0;
};

std::string obs_valuation(const Signature& sig, ObservationBits o, ObservationBits reads) {
  if (reads == 0) return "any observations";
  return observation_to_string(sig, o, reads);
}

DiscreteModel discrete_model(const spec::Spec& spec, const CompiledTask& task) {
  const DeltaTable& t = task.table;
  const Signature& sig = t.signature;
  const automata::Automaton& aut = task.nb.automaton;
  DiscreteModel d;
  d.sticky = t.policy == Policy::Sticky;
  d.dwell_samples =
      static_cast<std::uint32_t>(dwell_samples_for(spec.sim.min_dwell, spec.sim.sampling_period));
  const bool with_cubes = d.sticky || d.dwell_samples > 1;
  d.observation_names = sig.observation_names;
  d.controller_names = sig.controller_names;
  for (const std::string& n : sig.observation_names) {
    const spec::Observer* o = spec.find_observer(n);
    d.observation_docs.push_back(o ? spec::to_string(o->expr) : "no observer in the spec");
  }
  d.num_states = t.num_states();
  for (StateId s = 0; s < t.num_states(); ++s) d.state_names.push_back(t.state_names[s]);
  d.state_type = codegen::index_type(std::max<std::size_t>(t.num_states(), 1));
  d.cell_type = codegen::index_type(t.cells.size());
  d.choice_type = codegen::index_type(t.choices.size());
  d.cube_type = codegen::index_type(t.cubes.size());
  d.dwell_cube_type = codegen::index_type(t.dwell_cubes.size());
  d.edge_type = codegen::index_type(std::max<std::size_t>(aut.num_edges(), 1));
  const unsigned nobs = static_cast<unsigned>(sig.observations.size());
  const unsigned nctl = static_cast<unsigned>(sig.controllers.size());
  auto state_label = [&](StateId s) {
    return "S" + std::to_string(s) + " \"" + codegen::comment_text(t.state_names[s]) + "\"";
  };

  d.rows = {
      "kRows[state]: the observations the state reads and its first cell "
      "(paper Sec. III: Δ(s, O) depends only on the observations s's guards read).",
      "Row",
      "kRows",
      {},
      2};
  d.cells = {
      "kCells[kRows[s].first_cell + pack_bits(O, kRows[s].reads)]: the best choices of "
      "Δ(s, O)\n(fewest active controllers first; docs/synthesis.md) and the enabled cubes.",
      "Cell",
      "kCells",
      {},
      4};
  d.choices = {
      "kChoices: Δ's candidate answers, best first; the l_active rule keeps the current "
      "vector\nwhen it is among a cell's choices, else the cell's first choice is taken.",
      "Choice",
      "kChoices",
      {},
      4};
  d.cubes = {
      "kCubes: every enabled allowed edge of a cell as a controller cube (V & mask) == "
      "value;\nthe sticky policy keeps the current vector if it matches one of them.",
      "Cube",
      "kCubes",
      {},
      4};
  d.dwell_cells = {
      "kDwellCells (indexed like kCells): the cell's dwell cubes, the edges that "
      "keep a vector\nduring its minimum dwell besides Δ's own (docs/synthesis.md, "
      "\"Minimum dwell\").",
      "DwellSpan",
      "kDwellCells",
      {},
      2};
  d.dwell_cubes = {
      "kDwellCubes: enabled edges into a state of no worse rank, as controller "
      "cubes.",
      "DwellCube",
      "kDwellCubes",
      {},
      4};
  for (StateId s = 0; s < t.num_states(); ++s) {
    const DeltaTable::Row& r = t.rows[s];
    d.rows.rows.push_back(
        {{bits_literal(r.reads, std::max(1u, nobs)), unsigned_literal(r.first_cell)},
         state_label(s)});
    const std::uint32_t n = std::uint32_t{1} << runtime::popcount(r.reads);
    for (std::uint32_t i = 0; i < n; ++i) {
      const DeltaTable::Cell& c = t.cells[r.first_cell + i];
      const ObservationBits o = unpack_bits(i, r.reads);
      std::string what = state_label(s) + " | " + obs_valuation(sig, o, r.reads);
      if (c.num_choices == 0) what += " | no activatable label";
      d.cells.rows.push_back({{unsigned_literal(c.first_choice), unsigned_literal(c.num_choices),
                               unsigned_literal(with_cubes ? c.first_cube : 0),
                               unsigned_literal(with_cubes ? c.num_cubes : 0)},
                              what});
      if (d.dwell_samples > 1)
        d.dwell_cells.rows.push_back(
            {{unsigned_literal(c.first_dwell), unsigned_literal(c.num_dwell)}, what});
      for (std::uint32_t k = 0; k < c.num_choices; ++k) {
        const Choice& ch = t.choices[c.first_choice + k];
        std::string comment = state_label(s) + " -> S" + std::to_string(ch.successor) + " on [" +
                              automata::guard_to_string(aut, aut.edge(ch.edge).cond) + "], " +
                              controllers_to_string(sig, ch.controllers);
        d.choices.rows.push_back({{bits_literal(ch.controllers, std::max(1u, nctl)),
                                   bits_literal(ch.free, std::max(1u, nctl)),
                                   unsigned_literal(ch.successor), unsigned_literal(ch.edge)},
                                  comment});
      }
    }
  }
  auto cube_rows = [&](const std::vector<EnabledCube>& cubes, Table& out) {
    for (const EnabledCube& k : cubes)
      out.rows.push_back(
          {{bits_literal(k.mask, std::max(1u, nctl)), bits_literal(k.value, std::max(1u, nctl)),
            unsigned_literal(k.successor), unsigned_literal(k.edge)},
           "-> S" + std::to_string(k.successor) + " on [" +
               automata::guard_to_string(aut, aut.edge(k.edge).cond) + "]"});
  };
  if (with_cubes) cube_rows(t.cubes, d.cubes);
  if (d.dwell_samples > 1) cube_rows(t.dwell_cubes, d.dwell_cubes);
  d.initial = {
      "The initial states in order (paper S_{0,f}: the first one with an activatable "
      "label is s0).",
      "State",
      "kInitialStates",
      {},
      1,
      true};
  for (StateId s : aut.initial_states()) {
    d.initial.rows.push_back({{"State::S" + std::to_string(s)}, state_label(s)});
  }
  d.num_initial = aut.initial_states().size();
  return d;
}

/// A `inline constexpr <type> <name> = <value>;  // doc` line.
struct Constant {
  std::string type, name, value, doc;
};

void constants(Writer& w, const std::vector<Constant>& cs) {
  for (const Constant& c : cs) {
    w.line("inline constexpr " + c.type + " " + c.name + " = " + c.value + ";" +
           (c.doc.empty() ? "" : "  // " + c.doc));
  }
}

Constant real(std::string name, double v, std::string doc) {
  return {"double", std::move(name), number(v), std::move(doc)};
}
Constant size(std::string name, std::size_t v, std::string doc) {
  return {"std::size_t", std::move(name), std::to_string(v), std::move(doc)};
}

/// The continuous part: the team's constants and the navigation function's tables.
struct ContinuousModel {
  std::vector<Constant> constants;
  std::vector<Table> tables;
};

ContinuousModel continuous_model(const spec::Spec& spec, std::size_t timers) {
  ContinuousModel c;
  const spec::GlobalController& g = spec.global;
  const std::size_t m = spec.robots.size();
  const std::size_t np = m * (m - 1) / 2;
  const bool relations = g.kind != spec::NavigationKind::Pairwise;
  const std::size_t nrel = relations ? (std::size_t{1} << np) - 1 : 0;
  const double ds = g.saturation_distance;
  const bool rectangle = spec.workspace.shape == spec::WorkspaceShape::Rectangle;
  const char* kind = g.kind == spec::NavigationKind::Normalized ? "Normalised"
                     : g.kind == spec::NavigationKind::Printed  ? "Printed"
                                                                : "Pairwise";
  c.constants = {
      size("kNumRobots", m, ""),
      size("kDimension", 2 * m, "x = (x1, y1, ..., xm, ym)"),
      size("kNumPairs", np, ""),
      size("kNumRelations", nrel, "2^|P| - 1 (0: pairwise form)"),
      size("kNumTimers", timers, "virtual timers the observers read (kTimerNames)"),
      {"const char*", "kNavigationKind", string_literal(spec::to_string(g.kind)), ""},
      {"ltlc::runtime::NavKind", "kNavKind", std::string("ltlc::runtime::NavKind::") + kind, ""},
      real("kWorkspaceCenterX", spec.workspace.center.x, "workspace W: a disk"),
      real("kWorkspaceCenterY", spec.workspace.center.y, ""),
      real("kWorkspaceRadius", spec.workspace.radius, "R_W"),
      {"bool", "kWorkspaceRectangle", rectangle ? "true" : "false",
       "W = [x0, x1] × [y0, y1] instead of the disk (docs/navigation.md)"},
      real("kWorkspaceX0", spec.workspace.lower.x, ""),
      real("kWorkspaceY0", spec.workspace.lower.y, ""),
      real("kWorkspaceX1", spec.workspace.upper.x, ""),
      real("kWorkspaceY1", spec.workspace.upper.y, ""),
      size("kNumObstacles", spec.obstacles.size(), "static disk obstacles"),
      size("kNumObstaclePairs", m * spec.obstacles.size(), "(robot, obstacle) pairs"),
      real("kNavK", g.k, "NF exponent k (docs/errata.md E9: k_nf)"),
      real("kNavLambda", g.lambda, "RVF λ"),
      real("kNavInvH", 1.0 / g.h, "1/h of the RVF (h = " + number(g.h) + ")"),
      real("kSaturationDistanceSq", ds * ds, "d_s² (d_s = " + number(ds) + ")"),
      real("kPairwiseFar", std::log(1.0 + g.lambda / 2.0), "ln ĝ_1(1) = ln(1 + λ/2) (pairwise)"),
      real("kGain", g.gain, "k1 of eq. (5)"),
      real("kEps1", g.eps1, "ε1 of c1"),
      real("kEps2", g.eps2, "ε2 of c2±"),
      real("kEps3", g.eps3, "ε3: fading time of eq. (6), corrected (docs/errata.md E12)"),
      real("kFarFieldRate", g.far_field_rate,
           "far-field gain: k1·σ·‖∇φ‖ ≥ this · ‖x − g‖ where u2 = 0 or φ > kFarFieldPhi (0: off)"),
      real("kFarFieldPhi", 0.99, "φ above which the far-field gain acts with u2 ≠ 0"),
      real("kSamplePeriod", spec.sim.sampling_period, "T_s: Δ steps at t_k = k·T_s (s)"),
      real("kHorizon", spec.sim.horizon, "the spec's simulated time (s)"),
      real("kGoalTolerance", spec.sim.goal_tolerance, "converged: every ‖x_i − g_i‖ ≤ this"),
  };
  Table radius{"r_i per robot", "double", "kRobotRadius", {}, 1, true};
  Table goal{"g, stacked like x (the global controller's target)", "double", "kGoal", {}, 1, true};
  Table start{
      "The spec's start configuration x_0, stacked (a run may start elsewhere: "
      "reference_gamma(x0))",
      "double",
      "kStart",
      {},
      1,
      true};
  Table wall{"(R_W − r_i)² per robot", "double", "kWall", {}, 1, true};
  Table ln_wall{"ln (R_W − r_i)² per robot (normalised w_i = β_0i/(R_W − r_i)²)",
                "double",
                "kLnWall",
                {},
                1,
                true};
  for (const spec::Robot& r : spec.robots) {
    radius.rows.push_back({{number(r.radius)}, r.name});
    goal.rows.push_back({{number(r.goal.x)}, "x(" + r.name + ")"});
    goal.rows.push_back({{number(r.goal.y)}, "y(" + r.name + ")"});
    start.rows.push_back({{number(r.start.x)}, "x(" + r.name + ")"});
    start.rows.push_back({{number(r.start.y)}, "y(" + r.name + ")"});
    if (rectangle) {
      // Unused for a rectangle; ln of β_0i at its centre normalises w_i.
      const double a = 0.5 * (spec.workspace.upper.x - spec.workspace.lower.x) - r.radius;
      const double b = 0.5 * (spec.workspace.upper.y - spec.workspace.lower.y) - r.radius;
      wall.rows.push_back({{number(0.0)}, r.name});
      ln_wall.rows.push_back({{number(2.0 * std::log(a) + 2.0 * std::log(b))}, r.name});
    } else {
      const double rw = spec.workspace.radius - r.radius;
      wall.rows.push_back({{number(rw * rw)}, r.name});
      ln_wall.rows.push_back({{number(std::log(rw * rw))}, r.name});
    }
  }
  Table obstacle_centre{"Obstacle centres (x, y)", "double", "kObstacleCentre", {}, 1, true};
  for (const spec::Obstacle& o : spec.obstacles) {
    obstacle_centre.rows.push_back({{number(o.center.x)}, "x(" + o.name + ")"});
    obstacle_centre.rows.push_back({{number(o.center.y)}, "y(" + o.name + ")"});
  }
  Table obstacle_pairs{
      "The (robot, obstacle) pairs in lexicographic order: robot, obstacle, (r_i + ρ_o)², "
      "(r_i + ρ_o + d_s)² − (r_i + ρ_o)²",
      "Pair",
      "kObstaclePairs",
      {},
      4};
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t o = 0; o < spec.obstacles.size(); ++o) {
      const double rr = spec.robots[i].radius + spec.obstacles[o].radius;
      obstacle_pairs.rows.push_back({{unsigned_literal(i), unsigned_literal(o), number(rr * rr),
                                      number((rr + ds) * (rr + ds) - rr * rr)},
                                     spec.robots[i].name + ", " + spec.obstacles[o].name});
    }
  }
  Table pairs{
      "The pairs P = {(i, j) : i < j} in lexicographic order: robots, (r_i + r_j)², "
      "d_s² − (r_i + r_j)²",
      "Pair",
      "kPairs",
      {},
      4};
  std::vector<runtime::NavPair<std::uint32_t>> pair_data;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      const double rr = spec.robots[i].radius + spec.robots[j].radius;
      pair_data.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), rr * rr,
                           ds * ds - rr * rr});
      pairs.rows.push_back(
          {{unsigned_literal(i), unsigned_literal(j), number(rr * rr), number(ds * ds - rr * rr)},
           "p" + std::to_string(pairs.rows.size()) + " = (" + spec.robots[i].name + ", " +
               spec.robots[j].name + ")"});
    }
  }
  // Relations R ⊆ P are the bitmasks 1..2^|P|−1 (bit p = pair p); level l(R) = |R| and
  // b_R = b_{R without its lowest pair} + β̂_low.
  Table level{"Level l(R) = |R| of relation R (a bitmask over kPairs)",
              "std::uint8_t",
              "kRelationLevel",
              {},
              1,
              true};
  Table low{"Lowest pair of R: b_R = b_{R & (R − 1)} + β̂_low",
            "std::uint8_t",
            "kRelationLow",
            {},
            1,
            true};
  Table sizes{"C(|P|, l): relations per level; a single-relation level has B_{R^c} = 1",
              "std::uint32_t",
              "kLevelSize",
              {},
              1,
              true};
  std::vector<std::uint8_t> level_data(nrel + 1, 0), low_data(nrel + 1, 0);
  std::vector<std::uint32_t> size_data(np + 1, 0);
  if (relations) {
    level.rows.push_back({{"0u"}, "R = {} (unused)"});
    low.rows.push_back({{"0u"}, "R = {} (unused)"});
    for (std::size_t R = 1; R <= nrel; ++R) {
      const auto bits = static_cast<runtime::Bits>(R);
      level_data[R] = static_cast<std::uint8_t>(runtime::popcount(bits));
      low_data[R] = static_cast<std::uint8_t>(runtime::lowest_bit(bits));
      ++size_data[level_data[R]];
      level.rows.push_back({{unsigned_literal(level_data[R])}, ""});
      low.rows.push_back({{unsigned_literal(low_data[R])}, ""});
    }
    for (std::size_t l = 0; l <= np; ++l)
      sizes.rows.push_back({{unsigned_literal(size_data[l])}, "level " + std::to_string(l)});
  }
  // ln G_far of the normalised form, computed by the runtime itself.
  double ln_g_far = 0;
  if (g.kind == spec::NavigationKind::Normalized && np > 0) {
    std::vector<double> zero(2 * m, 0.0), b(nrel + 1), part(nrel + 1), pad(np + 1),
        level_sum(np + 1), kappa(np + 1), bh(np + 1);
    std::vector<std::uint32_t> close(np + 1);
    const runtime::NavModel<runtime::NavPair<std::uint32_t>> model{runtime::NavKind::Normalised,
                                                                   m,
                                                                   0,
                                                                   0,
                                                                   zero.data(),
                                                                   zero.data(),
                                                                   zero.data(),
                                                                   g.k,
                                                                   g.lambda,
                                                                   1.0 / g.h,
                                                                   ds * ds,
                                                                   0,
                                                                   0,
                                                                   pair_data.data(),
                                                                   np,
                                                                   level_data.data(),
                                                                   low_data.data(),
                                                                   size_data.data(),
                                                                   nrel,
                                                                   nullptr,
                                                                   0,
                                                                   nullptr,
                                                                   false,
                                                                   0,
                                                                   0,
                                                                   0,
                                                                   0,
                                                                   nullptr};
    const runtime::NavWork<double> work{zero.data(),  zero.data(),      zero.data(),  bh.data(),
                                        pad.data(),   pad.data(),       pad.data(),   pad.data(),
                                        close.data(), level_sum.data(), kappa.data(), b.data(),
                                        part.data(),  zero.data(),      zero.data()};
    ln_g_far = runtime::relation_far_value(model, work);
  }
  c.constants.push_back(
      real("kLnGFar", ln_g_far, "ln G_far = ln Π_R g_R at β̂ ≡ 1 (normalised; 0 otherwise)"));
  c.tables = {radius, goal,  start,           wall,          ln_wall, pairs, level,
              low,    sizes, obstacle_centre, obstacle_pairs};
  return c;
}

/// The secondary laws, timers and observers: the runtime's tables (synthesis/law_data.h).
std::vector<Table> law_tables(const LawData& d, std::size_t nctl) {
  Table ranges{"Per controller bit: [first, first + count) of kLinearTerms and kLinearOffsets",
               "ltlc::runtime::LinearRange",
               "kLinearRanges",
               {},
               4};
  Table terms{"Non-zero entries of A (row, column, value) per controller, row-major",
              "ltlc::runtime::LinearTerm",
              "kLinearTerms",
              {},
              3};
  Table offsets{"Non-zero entries of s_B·B (row, value) per controller",
                "ltlc::runtime::LinearOffset",
                "kLinearOffsets",
                {},
                2};
  Table gains{"k of u = −k(Ax + B) per controller bit (docs/errata.md E9: k_lin)",
              "double",
              "kLinearGain",
              {},
              1,
              true};
  for (std::size_t c = 0; c < d.linear_ranges.size(); ++c) {
    const runtime::LinearRange& r = d.linear_ranges[c];
    const std::string& name = d.controller_names[c];
    for (std::uint32_t k = 0; k < r.num_terms; ++k) {
      const runtime::LinearTerm& t = d.linear_terms[r.first_term + k];
      terms.rows.push_back(
          {{unsigned_literal(t.row), unsigned_literal(t.col), number(t.value)}, k ? "" : name});
    }
    for (std::uint32_t k = 0; k < r.num_offsets; ++k) {
      const runtime::LinearOffset& o = d.linear_offsets[r.first_offset + k];
      offsets.rows.push_back({{unsigned_literal(o.row), number(o.value)}, k ? "" : name});
    }
    ranges.rows.push_back({{unsigned_literal(r.first_term), unsigned_literal(r.num_terms),
                            unsigned_literal(r.first_offset), unsigned_literal(r.num_offsets)},
                           name});
    gains.rows.push_back({{number(d.linear_gains[c])}, name});
  }
  Table timer_names{
      "The virtual timers (paper Sec. IV: ẋ_virt = 1 while the controller is on) "
      "that the observers read: timer(c) per controller c",
      "const char*",
      "kTimerNames",
      {},
      1,
      true};
  Table timer_bits{"Timer k runs while this controller bit is on (0: never)",
                   "Bits",
                   "kTimerControllerBit",
                   {},
                   1,
                   true};
  for (std::size_t k = 0; k < d.timer_names.size(); ++k) {
    timer_names.rows.push_back({{string_literal(d.timer_names[k])}, ""});
    timer_bits.rows.push_back({{bits_literal(d.timer_controller_bits[k],
                                             std::max<unsigned>(1u, static_cast<unsigned>(nctl)))},
                               "timer(" + d.timer_names[k] + ")"});
  }
  if (d.timer_names.empty()) timer_names.rows.push_back({{"\"\""}, "padding: none"});
  Table oterms{
      "Observer terms: coefficient, variable (x[a]; ‖x_a − x_b‖; ‖x_a − (px, py)‖; "
      "timers[a]; signed distance from x_a to region b), a, b, px, py",
      "ltlc::runtime::ObserverTerm",
      "kObserverTerms",
      {},
      6};
  Table ocons{"Observer constraints: constant + Σ terms [first, first + count) compared with 0",
              "ltlc::runtime::ObserverConstraint",
              "kObserverConstraints",
              {},
              4};
  Table onodes{
      "Observers in postfix: a constraint (its index), ! (1 operand), & and | "
      "(arg operands)",
      "ltlc::runtime::ObserverNode",
      "kObserverNodes",
      {},
      2};
  Table obs{
      "Per observation bit: [first, first + count) of kObserverNodes (0 nodes: no "
      "observer, always false)",
      "ltlc::runtime::ObserverRange",
      "kObservers",
      {},
      2};
  Table oregions{
      "Regions of the observers (RegionDistance terms: b is the index): centre (the "
      "polygon's centroid), radius, [first, first + count) of kObserverVertices (count 0: "
      "a disk)",
      "ltlc::runtime::ObserverRegion",
      "kObserverRegions",
      {},
      5};
  Table overtices{"Vertices of the polygon regions, in order around each polygon",
                  "ltlc::runtime::ObserverVertex",
                  "kObserverVertices",
                  {},
                  2};
  for (std::size_t k = 0; k < d.observer_regions.size(); ++k) {
    const runtime::ObserverRegion& r = d.observer_regions[k];
    oregions.rows.push_back({{number(r.cx), number(r.cy), number(r.radius),
                              unsigned_literal(r.first_vertex), unsigned_literal(r.num_vertices)},
                             k < d.region_names.size() ? d.region_names[k] : ""});
    for (std::uint32_t q = 0; q < r.num_vertices; ++q) {
      const runtime::ObserverVertex& v = d.observer_vertices[r.first_vertex + q];
      overtices.rows.push_back({{number(v.x), number(v.y)},
                                q == 0 && k < d.region_names.size() ? d.region_names[k] : ""});
    }
  }
  static const char* kVar[] = {"Coordinate", "RobotDistance", "PointDistance", "Timer",
                               "RegionDistance"};
  static const char* kCmp[] = {"Less", "LessEqual", "Greater", "GreaterEqual"};
  static const char* kOp[] = {"Constraint", "Not", "And", "Or"};
  for (const runtime::ObserverTerm& t : d.observer_terms) {
    oterms.rows.push_back(
        {{number(t.coefficient),
          std::string("ltlc::runtime::VariableKind::") + kVar[static_cast<unsigned>(t.kind)],
          unsigned_literal(t.a), unsigned_literal(t.b), number(t.px), number(t.py)},
         ""});
  }
  for (std::size_t k = 0; k < d.observer_constraints.size(); ++k) {
    const runtime::ObserverConstraint& c = d.observer_constraints[k];
    ocons.rows.push_back(
        {{number(c.constant), unsigned_literal(c.first_term), unsigned_literal(c.num_terms),
          std::string("ltlc::runtime::Comparison::") + kCmp[static_cast<unsigned>(c.op)]},
         "c" + std::to_string(k) + ": " + d.constraint_text[k]});
  }
  for (const runtime::ObserverNode& n : d.observer_nodes) {
    onodes.rows.push_back(
        {{std::string("ltlc::runtime::ObserverOp::") + kOp[static_cast<unsigned>(n.op)],
          unsigned_literal(n.arg)},
         ""});
  }
  for (std::size_t i = 0; i < d.observation_ranges.size(); ++i) {
    const std::int32_t o = d.observation_observer[i];
    obs.rows.push_back({{unsigned_literal(d.observation_ranges[i].first_node),
                         unsigned_literal(d.observation_ranges[i].num_nodes)},
                        d.observation_names[i] + ": " +
                            (o >= 0 ? d.observer_text[static_cast<std::size_t>(o)]
                                    : std::string("no observer in the spec"))});
  }
  return {ranges, terms, offsets, gains, timer_names, timer_bits,
          oterms, ocons, onodes,  obs,   oregions,    overtices};
}

void render_provenance(Writer& w, const spec::Spec& spec, const CompiledTask& task,
                       const CodegenOptions& o, const std::string& ns) {
  w.comment("Generated by ltlc " + o.ltlc_version + " from " +
            (o.spec_file_name.empty() ? std::string("<spec>") : o.spec_file_name) +
            " -- do not edit.");
  w.comment("Spec SHA-256: " + (o.spec_sha256.empty() ? std::string("unknown") : o.spec_sha256));
  w.comment("Options: --namespace " + ns + " --scalar " + o.scalar + " --mode " +
            to_string(o.mode) + " --policy " + to_string(task.table.policy) +
            (o.lookahead ? " --lookahead" : " --no-lookahead"));
  w.comment("Task " + spec.name + ": " + codegen::comment_text(ltl::to_string(spec.task)));
  w.comment(
      "Paper: Loizou & Kyriakopoulos, \"Automatic Synthesis of Multi-Agent Motion Tasks Based on\n"
      "LTL Specifications\", CDC 2004 (Sec. III: Δ and S_{0,f}; Sec. IV: eq. (5)-(7)).\n"
      "The ltlc runtime below (the code ltlc's simulator runs), then the task's tables and\n"
      "constants, then its API over them (ltlc's docs/codegen.md).\n"
      "Header-only C++17: no heap, no exceptions, no RTTI, no virtual calls; <array>,\n"
      "<cmath>, <cstddef>, <cstdint>, <limits>, <type_traits> only.");
}

void render_discrete(Writer& w, const DiscreteModel& d) {
  const std::size_t nobs = d.observation_names.size(), nctl = d.controller_names.size();
  w.comment("---- Discrete part: the automaton and Δ (paper Sec. III) ----");
  // One 64-bit word while every vector fits (the form of every task up to 64 observations
  // and 64 controllers), else the runtime's WideBits of as many words as needed.
  const std::size_t width = std::max(nobs, nctl);
  const bool wide = width > 64;
  w.line(wide ? "using Bits = ltlc::runtime::WideBits<" + std::to_string((width + 63) / 64) + ">;"
              : std::string("using Bits = std::uint64_t;"));
  constants(w, {size("kNumStates", d.num_states, ""),
                size("kNumObservations", nobs, ""),
                size("kNumControllers", nctl, ""),
                {"bool", "kStickyPolicy", d.sticky ? "true" : "false", ""},
                {"std::uint32_t", "kDwellSamples", std::to_string(d.dwell_samples) + "u",
                 "minimum dwell in samples (0: none)"}});
  w.comment("Observation bits (bit i = observation i) with their observers.");
  for (std::size_t i = 0; i < nobs; ++i)
    w.line("inline constexpr Bits kObs_" + cpp_identifier(d.observation_names[i]) + " = " +
           bits_literal(runtime::Bits{1u} << i, static_cast<unsigned>(nobs)) + ";  // " +
           codegen::comment_text(d.observation_docs[i]));
  w.comment(
      "Controller bits (bit i = controller predicate i); controllers a label leaves free "
      "are off.");
  for (std::size_t i = 0; i < nctl; ++i)
    w.line("inline constexpr Bits kCtl_" + cpp_identifier(d.controller_names[i]) + " = " +
           bits_literal(runtime::Bits{1u} << i, static_cast<unsigned>(nctl)) + ";");
  w.line("inline constexpr Bits kAllControllers = " +
         bits_literal(runtime::low_bits<runtime::Bits>(nctl),
                      std::max(1u, static_cast<unsigned>(nctl))) +
         ";");
  for (const auto& [name, v] : {std::pair{"kObservationNames", &d.observation_names},
                                std::pair{"kControllerNames", &d.controller_names},
                                std::pair{"kStateNames", &d.state_names}}) {
    Table t{"", "const char*", name, {}, 1, true};
    for (const std::string& s : *v) t.rows.push_back({{string_literal(s)}, ""});
    if (v->empty()) t.rows.push_back({{"\"\""}, "padding: none"});
    w.table(t);
  }
  std::string states = "enum class State : " + d.state_type + " {";
  for (std::size_t s = 0; s < d.num_states; ++s) states += (s ? ", S" : " S") + std::to_string(s);
  w.line(states + " };  // kStateNames gives the automaton's names");
  const std::string bits_arg = wide ? ", Bits" : "";
  w.line("using Row = ltlc::runtime::DeltaRow<" + d.cell_type + bits_arg + ">;");
  w.line("using Cell = ltlc::runtime::DeltaCell<" + d.choice_type + ", " + d.cube_type + ">;");
  w.line("using Choice = ltlc::runtime::DeltaChoice<" + d.state_type + ", " + d.edge_type +
         bits_arg + ">;");
  w.line("using Cube = ltlc::runtime::DeltaCube<" + d.state_type + ", " + d.edge_type + bits_arg +
         ">;");
  w.table(d.rows);
  w.table(d.cells);
  w.table(d.choices);
  w.table(d.cubes);
  w.line("using DwellSpan = ltlc::runtime::DwellSpan<" + d.dwell_cube_type + ">;");
  w.line("using DwellCube = ltlc::runtime::DeltaCube<" + d.state_type + ", " + d.edge_type +
         bits_arg + ">;");
  w.table(d.dwell_cells);
  w.table(d.dwell_cubes);
  w.table(d.initial);
  constants(w, {size("kNumInitialStates", d.num_initial, "")});
}

}  // namespace

Diagnostics check_codegen(const spec::Spec& spec, const CompiledTask& task,
                          const CodegenOptions& options) {
  Diagnostics d;
  if (!options.name_space.empty() && !valid_namespace(options.name_space))
    d.error("codegen-bad-namespace", {},
            "'" + options.name_space + "' is not a C++ namespace name (identifiers joined by ::)");
  if (options.scalar != "double" && options.scalar != "float")
    d.error("codegen-bad-scalar", {},
            "--scalar must be 'double' or 'float', not '" + options.scalar + "'");
  const std::size_t m = spec.robots.size();
  if (m == 0) d.error("codegen-no-robots", spec.name_range, "the spec has no robots");
  if (spec.global.kind != spec::NavigationKind::Pairwise && m > 6)
    d.error("codegen-too-many-relations", spec.global.range,
            "the " + std::string(spec::to_string(spec.global.kind)) +
                " navigation function enumerates 2^(m(m-1)/2) - 1 relations and supports at "
                "most 6 robots; use 'navigation pairwise' for " +
                std::to_string(m));
  if (m > 255) d.error("codegen-too-many-robots", spec.name_range, "at most 255 robots");
  if (spec.obstacles.size() > 255)
    d.error("codegen-too-many-robots", spec.name_range, "at most 255 obstacles");
  if (task.table.num_states() == 0)
    d.error("codegen-empty-table", {}, "the task has no Δ table (unrealizable?)");
  return d;
}

namespace {

// The (v, ω) output of a task with unicycles (docs/codegen.md, "Unicycle robots"), after
// the task API; nothing for a holonomic team.
void render_unicycles(Writer& w, const spec::Spec& spec) {
  std::vector<std::size_t> robots;
  for (std::size_t i = 0; i < spec.robots.size(); ++i)
    if (spec.robots[i].is_unicycle()) robots.push_back(i);
  if (robots.empty()) return;
  w.comment(
      "---- Unicycles (runtime section 9): the law above runs on the off-axis points "
      "p = c + l(cos th, sin th); unicycle_commands turns its u into (v, omega) ----");
  constants(w, {size("kNumUnicycles", robots.size(), "robots with dynamics unicycle")});
  auto limit = [](const std::optional<double>& v) {
    return v ? number(*v) : std::string("std::numeric_limits<double>::infinity()");
  };
  Table index{"Robot index of each unicycle", "std::size_t", "kUnicycleRobot", {}, 1, true};
  Table offset{"Off-axis distance l per unicycle", "double", "kUnicycleOffset", {}, 1, true};
  Table vmax{"|v| limit per unicycle (infinity: none)", "double", "kUnicycleMaxSpeed", {}, 1, true};
  Table wmax{"|omega| limit per unicycle, rad/s (infinity: none)",
             "double",
             "kUnicycleMaxTurnRate",
             {},
             1,
             true};
  Table heading{
      "The spec's start heading per unicycle, radians", "double", "kStartHeading", {}, 1, true};
  Table centre{
      "The spec's start of the robots' centres, stacked like x (kStart holds the "
      "off-axis points)",
      "double",
      "kStartCentre",
      {},
      1,
      true};
  for (const std::size_t i : robots) {
    const spec::Robot& r = spec.robots[i];
    index.rows.push_back({{std::to_string(i) + "u"}, r.name});
    offset.rows.push_back({{number(r.unicycle.offset)}, r.name});
    vmax.rows.push_back({{limit(r.unicycle.max_speed)}, r.name});
    wmax.rows.push_back({{limit(r.unicycle.max_turn_rate)}, r.name});
    heading.rows.push_back({{number(r.unicycle.heading)}, r.name});
  }
  for (const spec::Robot& r : spec.robots) {
    centre.rows.push_back({{number(r.start.x)}, "x(" + r.name + ")"});
    centre.rows.push_back({{number(r.start.y)}, "y(" + r.name + ")"});
  }
  for (const Table& t : {index, offset, vmax, wmax, heading, centre}) w.table(t);
  w.line();
  w.verbatim(R"CPP(/// The state the law reads: the robots' centres with each unicycle's replaced by
                   /// its
                   /// off-axis point p = c + l(cos th, sin th) (headings in kUnicycleRobot order).
                   /// Pass the result to navigation(), secondary(), global_control();
                   /// reference_gamma(kStart) is γ_ref.
                   template <class T = Scalar>
                   std::array<T, kDimension> off_axis_points(
                       const std::array<T, kDimension>& centres,
                       const std::array<T, kNumUnicycles>& headings) noexcept {
                     std::array<T, kDimension> p = centres;
                     for (std::size_t j = 0; j < kNumUnicycles; ++j) {
                       const std::size_t a = 2u * kUnicycleRobot[j];
                       ltlc::runtime::off_axis_point<T>(centres[a], centres[a + 1u], headings[j],
                                                        kUnicycleOffset[j], p.data() + a);
                     }
                     return p;
                   }

                   /// (v, omega) per unicycle and the common factor `scale` <= 1 of the limits.
                   template <class T = Scalar>
                   struct UnicycleCommands {
                     std::array<ltlc::runtime::UnicycleCommand<T>, kNumUnicycles> command;
                     T scale;  ///< multiply a holonomic robot's u by this too (docs/codegen.md)
                   };

                   /// The commands that give the off-axis points the velocity u (u =
                   /// global_control(...) at off_axis_points(...)), scaled together so that every
                   /// limit holds: the same numbers as the closed loop of ltlc simulate.
                   template <class T = Scalar>
                   UnicycleCommands<T> unicycle_commands(
                       const std::array<T, kDimension>& u,
                       const std::array<T, kNumUnicycles>& headings) noexcept {
                     UnicycleCommands<T> out{};
                     for (std::size_t j = 0; j < kNumUnicycles; ++j) {
                       const std::size_t a = 2u * kUnicycleRobot[j];
                       out.command[j] = ltlc::runtime::unicycle_command<T>(
                           u[a], u[a + 1u], headings[j], kUnicycleOffset[j]);
                     }
                     out.scale = ltlc::runtime::unicycle_scale<T>(
                         out.command.data(), kUnicycleMaxSpeed.data(), kUnicycleMaxTurnRate.data(),
                         kNumUnicycles);
                     for (std::size_t j = 0; j < kNumUnicycles; ++j) {
                       out.command[j].v = out.command[j].v * out.scale;
                       out.command[j].omega = out.command[j].omega * out.scale;
                     }
                     return out;
                   }
  )CPP");
  w.line();
}

}  // namespace

std::string generate_controller_header(const spec::Spec& spec, const CompiledTask& task,
                                       const CodegenOptions& options) {
  Diagnostics problems = check_codegen(spec, task, options);
  if (problems.has_errors())
    throw InvalidArgument("generate_controller_header: " + problems.items().front().message);
  const std::string ns = namespace_of(spec, options);
  const DiscreteModel dm = discrete_model(spec, task);
  const Signature& sig = task.table.signature;
  const LawData law = law_data(spec, sig.observation_names, sig.controller_names);
  // The law sees a unicycle as its off-axis point with radius r + ℓ (docs/codegen.md,
  // "Unicycle robots"): φ's tables, kRobotRadius and kStart are that view's.
  spec::Spec law_view = spec;
  for (spec::Robot& r : law_view.robots) {
    r.start = r.control_start();
    r.radius = r.control_radius();
  }
  const ContinuousModel cm = continuous_model(law_view, law.timer_names.size());
  Writer w;
  render_provenance(w, spec, task, options, ns);
  w.line("#pragma once");
  w.line();
  for (const char* h : {"array", "cmath", "cstddef", "cstdint", "limits", "type_traits"})
    w.line(std::string("#include <") + h + ">");
  w.line();
  w.verbatim(codegen::runtime_header_text());
  w.line();
  w.line("#if LTLC_RUNTIME_VERSION != " + std::to_string(LTLC_RUNTIME_VERSION));
  w.line("#error \"ltlc: generated headers of different ltlc versions in one translation unit\"");
  w.line("#endif");
  w.line();
  w.line("namespace " + ns + " {");
  w.line();
  constants(w, {{"int", "kFormatVersion", "2", "of this header's API (docs/codegen.md)"},
                {"const char*", "kLtlcVersion", string_literal(options.ltlc_version), ""},
                {"const char*", "kSpecSha256", string_literal(options.spec_sha256), ""},
                {"const char*", "kTaskName", string_literal(spec.name), ""},
                {"const char*", "kTaskFormula", string_literal(ltl::to_string(spec.task)), ""},
                {"bool", "kLookahead", options.lookahead ? "true" : "false", "docs/errata.md E6"}});
  w.line("using Scalar = " + options.scalar + ";  // default scalar of the continuous part");
  w.line();
  render_discrete(w, dm);
  w.line();
  w.comment(
      "---- Continuous part (paper Sec. IV): the team, φ's tables, secondary laws, "
      "observers ----");
  constants(w, cm.constants);
  w.line("using Pair = ltlc::runtime::NavPair<std::uint8_t>;");
  for (const Table& t : cm.tables) w.table(t);
  for (const Table& t : law_tables(law, sig.controller_names.size())) w.table(t);
  constants(w, {size("kObserverStackSize", law.observer_stack_size, "")});
  w.line();
  w.verbatim(codegen::task_api_text());
  w.line();
  render_unicycles(w, spec);
  w.line("}  // namespace " + ns);
  return w.str();
}

std::vector<StepCase> selftest_cases(const CompiledTask& task, bool lookahead) {
  const DeltaTable& t = task.table;
  const Signature& sig = t.signature;
  const std::size_t nobs = sig.observations.size(), nctl = sig.controllers.size();
  std::vector<ControllerBits> vectors;
  if (nctl <= 8) {
    for (ControllerBits v = 0; v < (ControllerBits{1} << nctl); ++v) vectors.push_back(v);
  } else {
    vectors.push_back(0);
    for (const Choice& c : t.choices) vectors.push_back(c.controllers);
    std::sort(vectors.begin(), vectors.end());
    vectors.erase(std::unique(vectors.begin(), vectors.end()), vectors.end());
  }
  std::vector<StepCase> out;
  auto add = [&](StateId s, ObservationBits o, ControllerBits v) {
    StepCase c;
    c.state = s;
    c.observations = o;
    c.current = v;
    c.expected = step(t, s, o, v);
    c.applied = lookahead ? apply_lookahead(t, c.expected, o) : c.expected.controllers;
    out.push_back(c);
  };
  for (StateId s = 0; s < t.num_states(); ++s) {
    std::vector<ObservationBits> obs;
    if (nobs <= 10) {
      for (ObservationBits o = 0; o < (ObservationBits{1} << nobs); ++o) obs.push_back(o);
    } else {
      const ObservationBits reads = t.rows[s].reads;
      for (std::uint32_t i = 0; i < (std::uint32_t{1} << runtime::popcount(reads)); ++i)
        obs.push_back(unpack_bits(i, reads));
    }
    if (nctl > 64) {
      // Wide tasks (hundreds of controllers, a state per phase): the current vectors of a
      // state are the all-off one and its own cells' choices, not every choice of the
      // table, so that the cases grow with the table rather than with its square.
      std::vector<ControllerBits> own{0u};
      const DeltaTable::Row& r = t.rows[s];
      for (std::uint32_t i = 0; i < (std::uint32_t{1} << runtime::popcount(r.reads)); ++i) {
        const DeltaTable::Cell& c = t.cells[r.first_cell + i];
        for (std::uint32_t k = 0; k < c.num_choices; ++k)
          own.push_back(t.choices[c.first_choice + k].controllers);
      }
      std::sort(own.begin(), own.end());
      own.erase(std::unique(own.begin(), own.end()), own.end());
      for (ObservationBits o : obs)
        for (ControllerBits v : own) add(s, o, v);
      continue;
    }
    for (ObservationBits o : obs)
      for (ControllerBits v : vectors) add(s, o, v);
  }
  add(static_cast<StateId>(t.num_states()), 0, 0);  // InvalidState
  return out;
}

std::string generate_selftest(const spec::Spec& spec, const CompiledTask& task,
                              const CodegenOptions& options, const std::string& header_name) {
  const std::string ns = namespace_of(spec, options);
  const std::vector<StepCase> cases = selftest_cases(task, options.lookahead);
  const Signature& sig = task.table.signature;
  const std::size_t nobs = sig.observations.size();
  Writer w;
  w.comment("Generated by ltlc " + options.ltlc_version + " from " +
            (options.spec_file_name.empty() ? std::string("<spec>") : options.spec_file_name) +
            " -- do not edit.");
  w.comment("Spec SHA-256: " + options.spec_sha256);
  w.comment("Self test of " + header_name +
            ": every (state, observations, current vector) case\n"
            "against the answers of ltlc's synthesis::step / apply_lookahead / choose_initial.\n"
            "Exit status 0: all agree; 1: a mismatch (printed).");
  w.line("#include <cstdio>");
  w.line();
  w.line("#include \"" + header_name + "\"");
  w.line();
  w.line("namespace {");
  w.line();
  w.line("namespace g = " + ns + ";");
  w.line("struct Case {");
  w.line("  std::uint32_t state;");
  w.line("  g::Bits observations, current;");
  w.line("  std::uint32_t next;");
  w.line("  g::Bits controllers, free;");
  w.line("  std::uint32_t edge, status;");
  w.line("  g::Bits applied;");
  w.line("};");
  // Vectors as integers while they fit one word (the header's Bits is then std::uint64_t),
  // else in the header's WideBits literal form.
  const unsigned width =
      static_cast<unsigned>(std::max(nobs, task.table.signature.controllers.size()));
  auto vec = [&](const runtime::Bits& v) {
    return width > 64 ? "g::" + bits_literal(v, width) : unsigned_literal(v.w[0]);
  };
  Table t{"", "Case", "kCases", {}, 9};
  for (const StepCase& c : cases)
    t.rows.push_back({{unsigned_literal(c.state), vec(c.observations), vec(c.current),
                       unsigned_literal(c.expected.next), vec(c.expected.controllers),
                       vec(c.expected.free), unsigned_literal(c.expected.edge),
                       unsigned_literal(static_cast<unsigned>(c.expected.status)), vec(c.applied)},
                      ""});
  w.table(t);
  w.line("struct Init {");
  w.line("  g::Bits observations;");
  w.line("  std::uint32_t found, state;");
  w.line("};");
  Table init{"", "Init", "kInit", {}, 3};
  const std::size_t ninit = nobs <= 12 ? (std::size_t{1} << nobs) : 1;
  for (std::size_t o = 0; o < ninit; ++o) {
    std::optional<StateId> s = choose_initial(task.nb, task.table, static_cast<ObservationBits>(o));
    init.rows.push_back({{unsigned_literal(o), s ? "1u" : "0u", unsigned_literal(s ? *s : 0)}, ""});
  }
  w.table(init);
  w.line();
  w.verbatim(codegen::selftest_text());
  w.line();
  w.line("}  // namespace");
  w.line();
  w.line("int main() { return run_selftest(); }");
  return w.str();
}

}  // namespace ltlc::synthesis
