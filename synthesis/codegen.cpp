#include "synthesis/codegen.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <limits>

#include "automata/automaton.h"
#include "frontend/formula_print.h"
#include "synthesis/codegen_writer.h"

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

std::size_t relation_pairs(std::size_t m) { return m * (m - 1) / 2; }

/// The discrete part: Δ's tables, one comment per row.
struct DiscreteModel {
  std::vector<std::string> observation_names, controller_names, state_names;
  std::vector<std::string> observation_docs;  ///< the observer expression of each observation
  Table rows, cells, choices, cubes, initial;
  std::string state_type, cell_type, choice_type, cube_type, edge_type;
  bool sticky = false;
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
  d.edge_type = codegen::index_type(std::max<std::size_t>(aut.num_edges(), 1));
  const unsigned nobs = static_cast<unsigned>(sig.observations.size());
  const unsigned nctl = static_cast<unsigned>(sig.controllers.size());
  auto state_label = [&](StateId s) {
    return "S" + std::to_string(s) + " \"" + codegen::comment_text(t.state_names[s]) + "\"";
  };

  d.rows = {"kRows[state]: the observations the state reads and its first cell "
            "(paper Sec. III: Δ(s, O) depends only on the observations s's guards read).",
            "Row", "kRows", {}, 2};
  d.cells = {"kCells[kRows[s].first_cell + pack_bits(O, kRows[s].reads)]: the best choices of "
             "Δ(s, O)\n(fewest active controllers first; DESIGN.md 6) and the enabled cubes.",
             "Cell", "kCells", {}, 4};
  d.choices = {"kChoices: Δ's candidate answers, best first; the l_active rule keeps the current "
               "vector\nwhen it is among a cell's choices, else the cell's first choice is taken.",
               "Choice", "kChoices", {}, 4};
  d.cubes = {"kCubes: every enabled allowed edge of a cell as a controller cube (V & mask) == "
             "value;\nthe sticky policy keeps the current vector if it matches one of them.",
             "Cube", "kCubes", {}, 4};
  for (StateId s = 0; s < t.num_states(); ++s) {
    const DeltaTable::Row& r = t.rows[s];
    d.rows.rows.push_back({{bits_literal(r.reads, std::max(1u, nobs)), unsigned_literal(r.first_cell)},
                           state_label(s)});
    const std::uint32_t n = std::uint32_t{1} << std::popcount(r.reads);
    for (std::uint32_t i = 0; i < n; ++i) {
      const DeltaTable::Cell& c = t.cells[r.first_cell + i];
      const ObservationBits o = unpack_bits(i, r.reads);
      std::string what = state_label(s) + " | " + obs_valuation(sig, o, r.reads);
      if (c.num_choices == 0) what += " | no activatable label";
      d.cells.rows.push_back({{unsigned_literal(c.first_choice), unsigned_literal(c.num_choices),
                               unsigned_literal(d.sticky ? c.first_cube : 0),
                               unsigned_literal(d.sticky ? c.num_cubes : 0)},
                              what});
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
  if (d.sticky) {
    for (const EnabledCube& k : t.cubes)
      d.cubes.rows.push_back({{bits_literal(k.mask, std::max(1u, nctl)),
                               bits_literal(k.value, std::max(1u, nctl)),
                               unsigned_literal(k.successor), unsigned_literal(k.edge)},
                              "-> S" + std::to_string(k.successor) + " on [" +
                                  automata::guard_to_string(aut, aut.edge(k.edge).cond) + "]"});
  }
  d.initial = {"The initial states in order (paper S_{0,f}: the first one with an activatable "
               "label is s0).",
               "State", "kInitialStates", {}, 1, true};
  for (StateId s : aut.initial_states()) {
    d.initial.rows.push_back({{"State::S" + std::to_string(s)}, state_label(s)});
  }
  d.num_initial = aut.initial_states().size();
  return d;
}

/// The continuous part: constants and tables of the spec's team.
struct ContinuousModel {
  spec::NavigationKind kind = spec::NavigationKind::Normalized;
  std::size_t robots = 0, pairs = 0, relations = 0;
  std::vector<Table> tables;
  std::vector<std::pair<std::string, std::string>> constants;  ///< name, value (double)
  std::vector<std::string> constant_docs;
};

/// ln Π_R g_R at β̂ ≡ 1 (mrnf.md §5.2 item 2), with the library's operation order.
double ln_g_far(std::size_t np, double lambda, double h) {
  const std::size_t nrel = (std::size_t{1} << np) - 1;
  std::vector<double> b(nrel + 1, 0.0), lnb(nrel + 1, 0.0), S(np + 1, 0.0);
  std::vector<std::uint32_t> level_size(np + 1, 0);
  for (std::size_t R = 1; R <= nrel; ++R) {
    b[R] = b[R & (R - 1)] + 1.0;
    lnb[R] = std::log(b[R]);
    const auto l = static_cast<std::size_t>(std::popcount(static_cast<std::uint32_t>(R)));
    S[l] += lnb[R];
    ++level_size[l];
  }
  double ln_G = 0;
  for (std::size_t R = 1; R <= nrel; ++R) {
    const auto l = static_cast<std::size_t>(std::popcount(static_cast<std::uint32_t>(R)));
    const bool single = level_size[l] == 1;
    const double lnC = single ? 0.0 : (S[l] - lnb[R]) * (1.0 / h);
    const double a = lnb[R], c = lnC;
    const double L = a >= c ? a + std::log1p(std::exp(c - a)) : c + std::log1p(std::exp(a - c));
    const double rho = std::exp(lnb[R] - L);
    ln_G += std::log(b[R] + lambda * rho);
  }
  return ln_G;
}

ContinuousModel continuous_model(const spec::Spec& spec) {
  ContinuousModel c;
  const spec::GlobalController& g = spec.global;
  c.kind = g.kind;
  c.robots = spec.robots.size();
  c.pairs = relation_pairs(c.robots);
  const bool relations = g.kind != spec::NavigationKind::Pairwise;
  c.relations = relations ? (std::size_t{1} << c.pairs) - 1 : 0;
  const bool printed = g.kind == spec::NavigationKind::Printed;
  auto constant = [&](std::string name, double v, std::string doc) {
    c.constants.emplace_back(std::move(name), number(v));
    c.constant_docs.push_back(std::move(doc));
  };
  double gamma_ref = 0;
  for (const spec::Robot& r : spec.robots) {
    const double ex = r.start.x - r.goal.x, ey = r.start.y - r.goal.y;
    gamma_ref += ex * ex + ey * ey;
  }
  if (printed || !(gamma_ref > 0)) gamma_ref = 1;
  const double ds = g.saturation_distance;
  constant("kWorkspaceCenterX", spec.workspace.center.x, "workspace W: disk centre (mrnf.md §1)");
  constant("kWorkspaceCenterY", spec.workspace.center.y, "");
  constant("kNavK", g.k, "NF exponent k (errata E9: k_nf)");
  constant("kNavLambda", g.lambda, "RVF λ (mrnf.md 3.5)");
  constant("kNavInvH", 1.0 / g.h, "1/h of the RVF (h = " + number(g.h) + ")");
  constant("kSaturationDistanceSq", ds * ds, "d_s² (d_s = " + number(ds) + ", mrnf.md §5.2)");
  constant("kGammaRef", gamma_ref,
           printed ? "γ_ref (1: the printed form is not normalised)" : "γ_ref = γ_d(x_0)");
  constant("kTwoOverGammaRef", 2.0 / gamma_ref, "2/γ_ref (∇γ̂ = 2(x − g)/γ_ref)");
  constant("kLnGFar", g.kind == spec::NavigationKind::Normalized ? ln_g_far(c.pairs, g.lambda, g.h)
                                                               : 0.0,
           "ln G_far = ln Π_R g_R at β̂ ≡ 1 (Normalised; 0 otherwise)");
  constant("kPairwiseFar", std::log(1.0 + g.lambda / 2.0), "ln ĝ_1(1) = ln(1 + λ/2) (Pairwise)");
  constant("kGain", g.gain, "k1 of eq. (5)");
  constant("kEps1", g.eps1, "ε1 of c1");
  constant("kEps2", g.eps2, "ε2 of c2±");
  constant("kEps3", g.eps3, "ε3: fading time of eq. (6), corrected (errata E12)");

  Table goal{"g, stacked like x (the global controller's target)", "double", "kGoal", {}, 1, true};
  Table start{"x_0, stacked (the spec's start configuration)", "double", "kStart", {}, 1, true};
  Table wall{"(R_W − r_i)² per robot", "double", "kWall", {}, 1, true};
  Table ln_wall{"ln (R_W − r_i)² per robot (normalised w_i = β_0i/(R_W − r_i)²)", "double",
                "kLnWall", {}, 1, true};
  for (const spec::Robot& r : spec.robots) {
    goal.rows.push_back({{number(r.goal.x)}, "x(" + r.name + ")"});
    goal.rows.push_back({{number(r.goal.y)}, "y(" + r.name + ")"});
    start.rows.push_back({{number(r.start.x)}, "x(" + r.name + ")"});
    start.rows.push_back({{number(r.start.y)}, "y(" + r.name + ")"});
    const double rw = spec.workspace.radius - r.radius;
    wall.rows.push_back({{number(rw * rw)}, r.name});
    ln_wall.rows.push_back({{number(std::log(rw * rw))}, r.name});
  }
  Table pairs{"The pairs P = {(i, j) : i < j} in lexicographic order (mrnf.md §1): robots, "
              "(r_i + r_j)², d_s² − (r_i + r_j)²",
              "Pair", "kPairs", {}, 4};
  for (std::size_t i = 0; i < c.robots; ++i) {
    for (std::size_t j = i + 1; j < c.robots; ++j) {
      const double rr = spec.robots[i].radius + spec.robots[j].radius;
      pairs.rows.push_back({{unsigned_literal(i), unsigned_literal(j), number(rr * rr),
                             number(ds * ds - rr * rr)},
                            "p" + std::to_string(pairs.rows.size()) + " = (" +
                                spec.robots[i].name + ", " + spec.robots[j].name + ")"});
    }
  }
  c.tables = {goal, start, wall, ln_wall, pairs};
  if (relations) {
    // Relations R ⊆ P are the bitmasks 1..2^|P|−1 (bit p = pair p; the incidence of
    // mrnf.md §6.2).  Level l(R) = |R|; b_R = b_{R without its lowest pair} + β̂_low.
    Table level{"Level l(R) = |R| of relation R (bitmask over kPairs, mrnf.md 3.3)", "std::uint8_t",
                "kRelationLevel", {}, 1, true};
    Table low{"Lowest pair of R: b_R = b_{R & (R − 1)} + β̂_low (mrnf.md 3.4)", "std::uint8_t",
              "kRelationLow", {}, 1, true};
    std::vector<std::uint32_t> level_size(c.pairs + 1, 0);
    level.rows.push_back({{"0u"}, "R = {} (unused)"});
    low.rows.push_back({{"0u"}, "R = {} (unused)"});
    for (std::size_t R = 1; R <= c.relations; ++R) {
      const auto l = static_cast<unsigned>(std::popcount(static_cast<std::uint32_t>(R)));
      ++level_size[l];
      level.rows.push_back({{unsigned_literal(l)}, ""});
      low.rows.push_back(
          {{unsigned_literal(static_cast<unsigned>(std::countr_zero(static_cast<std::uint32_t>(R))))},
           ""});
    }
    Table sizes{"C(|P|, l): relations per level; a single-relation level has B_{R^c} = 1 "
                "(mrnf.md §8.8)",
                "std::uint32_t", "kLevelSize", {}, 1, true};
    for (std::size_t l = 0; l <= c.pairs; ++l)
      sizes.rows.push_back({{unsigned_literal(level_size[l])}, "level " + std::to_string(l)});
    c.tables.push_back(level);
    c.tables.push_back(low);
    c.tables.push_back(sizes);
  }
  return c;
}

/// A linear secondary controller per controller bit (paper Sec. IV), sparse.
struct SecondaryModel {
  Table ranges, terms, offsets, gains, timer_bits;
};

SecondaryModel secondary_model(const spec::Spec& spec, const Signature& sig) {
  SecondaryModel s;
  s.ranges = {"Per controller bit: [first, first + count) of kLinearTerms and kLinearOffsets",
              "LinearRange", "kLinearRanges", {}, 4};
  s.terms = {"Non-zero entries of A (row, column, value) per controller", "LinearTerm",
             "kLinearTerms", {}, 3};
  s.offsets = {"Non-zero entries of s_B·B (row, value) per controller", "LinearOffset",
               "kLinearOffsets", {}, 2};
  s.gains = {"k of u = −k(Ax + B) per controller bit (errata E9: k_lin)", "double", "kLinearGain",
             {}, 1, true};
  s.timer_bits = {"Timer k (indexed like the spec's controllers) runs while this controller "
                  "bit is on (0: never)",
                  "Bits", "kTimerControllerBit", {}, 1, true};
  for (std::size_t c = 0; c < sig.controller_names.size(); ++c) {
    const std::string& name = sig.controller_names[c];
    std::size_t t0 = s.terms.rows.size(), o0 = s.offsets.rows.size();
    double gain = 0;
    if (spec.find_controller(name)) {
      spec::LinearLaw law = spec::controller_matrix(spec, name);
      gain = law.gain;
      for (std::size_t r = 0; r < law.dimension; ++r) {
        for (std::size_t k = 0; k < law.dimension; ++k) {
          const double v = law.a[r * law.dimension + k];
          if (v != 0) s.terms.rows.push_back({{unsigned_literal(r), unsigned_literal(k), number(v)}, ""});
        }
        if (law.b[r] != 0) s.offsets.rows.push_back({{unsigned_literal(r), number(law.b[r])}, ""});
      }
      if (s.terms.rows.size() > t0) s.terms.rows[t0].comment = name;
      if (s.offsets.rows.size() > o0) s.offsets.rows[o0].comment = name;
    }
    s.ranges.rows.push_back({{unsigned_literal(t0), unsigned_literal(s.terms.rows.size() - t0),
                              unsigned_literal(o0), unsigned_literal(s.offsets.rows.size() - o0)},
                             name});
    s.gains.rows.push_back({{number(gain)}, name});
  }
  for (const spec::ControllerLaw& law : spec.controllers) {
    std::uint32_t bit = 0;
    for (std::size_t c = 0; c < sig.controller_names.size(); ++c)
      if (sig.controller_names[c] == law.predicate) bit = std::uint32_t{1} << c;
    s.timer_bits.rows.push_back({{bits_literal(bit, std::max<unsigned>(
                                                          1u, static_cast<unsigned>(sig.controller_names.size())))},
                                 "timer(" + law.predicate + ")"});
  }
  return s;
}

// ---------------------------------------------------------------------------------------
// Observers: the spec's expression tree rendered as C++.

std::string variable_expr(const spec::Variable& v) {
  switch (v.kind) {
    case spec::Variable::Kind::Coordinate:
      return "x[" + std::to_string(v.coordinate.stacked_index()) + "]";
    case spec::Variable::Kind::RobotDistance: {
      const std::size_t i = 2 * v.coordinate.robot.index, j = 2 * v.other.index;
      return "std::hypot(x[" + std::to_string(i) + "] - x[" + std::to_string(j) + "], x[" +
             std::to_string(i + 1) + "] - x[" + std::to_string(j + 1) + "])";
    }
    case spec::Variable::Kind::PointDistance: {
      const std::size_t i = 2 * v.coordinate.robot.index;
      return "std::hypot(x[" + std::to_string(i) + "] - T(" + number(v.point.x) + "), x[" +
             std::to_string(i + 1) + "] - T(" + number(v.point.y) + "))";
    }
    case spec::Variable::Kind::Timer:
      return "timers[" + std::to_string(v.controller_index) + "]";
  }
  return "T(0)";
}

struct ObserverModel {
  std::vector<std::vector<std::string>> constraint_bodies;  ///< lines of each constraint function
  std::vector<std::string> constraint_docs;
  std::vector<std::string> observation_exprs;  ///< per observation bit; empty: no observer
  bool uses_timers = false;
};

std::string comparison(spec::Comparison c) {
  switch (c) {
    case spec::Comparison::Less: return " < T(0)";
    case spec::Comparison::LessEqual: return " <= T(0)";
    case spec::Comparison::Greater: return " > T(0)";
    case spec::Comparison::GreaterEqual: return " >= T(0)";
  }
  return " >= T(0)";
}

std::string observer_expr(const spec::ObserverExpr& e, ObserverModel& m) {
  switch (e.kind) {
    case spec::ObserverExpr::Kind::Constraint: {
      const std::size_t k = m.constraint_bodies.size();
      std::vector<std::string> body{"T s = T(" + number(e.constraint.constant) + ");"};
      for (const spec::Constraint::Term& t : e.constraint.terms) {
        body.push_back("s += T(" + number(t.coefficient) + ") * " + variable_expr(t.variable) + ";");
        if (t.variable.kind == spec::Variable::Kind::Timer) m.uses_timers = true;
      }
      body.push_back("return s;");
      m.constraint_bodies.push_back(std::move(body));
      m.constraint_docs.push_back(spec::to_string(e.constraint));
      return "(detail::constraint_" + std::to_string(k) + "(x, timers)" + comparison(e.constraint.op) + ")";
    }
    case spec::ObserverExpr::Kind::Not: return "!" + observer_expr(e.children.at(0), m);
    case spec::ObserverExpr::Kind::And:
    case spec::ObserverExpr::Kind::Or: {
      std::string s = "(";
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        if (i) s += e.kind == spec::ObserverExpr::Kind::And ? " && " : " || ";
        s += observer_expr(e.children[i], m);
      }
      return s + ")";
    }
  }
  return "false";
}

ObserverModel observer_model(const spec::Spec& spec, const Signature& sig) {
  ObserverModel m;
  for (const std::string& n : sig.observation_names) {
    const spec::Observer* o = spec.find_observer(n);
    m.observation_exprs.push_back(o ? observer_expr(o->expr, m) : std::string());
  }
  return m;
}

// ---------------------------------------------------------------------------------------
// Rendering.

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
      "LTL Specifications\", CDC 2004 (Sec. III: Δ and S_{0,f}; Sec. IV: eq. (5)-(7)); the\n"
      "navigation function and its numerics follow ltlc's docs/codegen.md and mrnf.md §5-§8.\n"
      "Header-only C++17: no heap, no exceptions, no RTTI, no virtual calls; <array>,\n"
      "<cmath>, <cstddef>, <cstdint>, <limits>, <type_traits> only.");
}

void render_discrete(Writer& w, const DiscreteModel& d, const std::string& ns) {
  const std::size_t nobs = d.observation_names.size(), nctl = d.controller_names.size();
  w.comment("---- Discrete part: the automaton and Δ (paper Sec. III) ----");
  w.line("using Bits = std::uint32_t;");
  w.line("inline constexpr std::size_t kNumStates = " + std::to_string(d.num_states) + ";");
  w.line("inline constexpr std::size_t kNumObservations = " + std::to_string(nobs) + ";");
  w.line("inline constexpr std::size_t kNumControllers = " + std::to_string(nctl) + ";");
  w.line(std::string("inline constexpr bool kStickyPolicy = ") + (d.sticky ? "true" : "false") +
         ";");
  w.line();
  w.comment("Observation bits (bit i = observation i) with their observers.");
  for (std::size_t i = 0; i < nobs; ++i)
    w.line("inline constexpr Bits kObs_" + cpp_identifier(d.observation_names[i]) + " = " +
           bits_literal(std::uint32_t{1} << i, static_cast<unsigned>(nobs)) + ";  // " +
           codegen::comment_text(d.observation_docs[i]));
  w.comment("Controller bits (bit i = controller predicate i); controllers a label leaves free "
            "are off.");
  for (std::size_t i = 0; i < nctl; ++i)
    w.line("inline constexpr Bits kCtl_" + cpp_identifier(d.controller_names[i]) + " = " +
           bits_literal(std::uint32_t{1} << i, static_cast<unsigned>(nctl)) + ";");
  w.line("inline constexpr Bits kAllControllers = " +
         bits_literal(nctl >= 32 ? ~0u : (std::uint32_t{1} << nctl) - 1,
                      std::max(1u, static_cast<unsigned>(nctl))) +
         ";");
  auto names = [&](const std::string& name, const std::vector<std::string>& v) {
    Table t{"", "const char*", name, {}, 1, true};
    for (const std::string& s : v) t.rows.push_back({{string_literal(s)}, ""});
    if (v.empty()) t.rows.push_back({{"\"\""}, "padding: none"});
    w.table(t);
  };
  names("kObservationNames", d.observation_names);
  names("kControllerNames", d.controller_names);
  names("kStateNames", d.state_names);
  w.line();
  w.comment("Automaton states (kStateNames gives the automaton's names).");
  std::string states = "enum class State : " + d.state_type + " {";
  for (std::size_t s = 0; s < d.num_states; ++s) states += (s ? ", S" : " S") + std::to_string(s);
  w.line(states + " };");
  w.open("enum class Status : std::uint8_t {");
  w.line("Ok,");
  w.line("NoActivatableLabel,  // no allowed edge can be enabled under these observations");
  w.line("InvalidState,        // the current state is not a state of the table");
  w.close("};");
  w.line();
  w.open("struct Row {");
  w.line("Bits reads;  // observations this state's guards read");
  w.line(d.cell_type + " first_cell;");
  w.close("};");
  w.open("struct Cell {");
  w.line(d.choice_type + " first_choice;");
  w.line(d.choice_type + " num_choices;");
  w.line(d.cube_type + " first_cube;  // sticky policy only");
  w.line(d.cube_type + " num_cubes;");
  w.close("};");
  w.open("struct Choice {");
  w.line("Bits controllers;  // the vector to apply (free controllers off)");
  w.line("Bits free;         // controllers the label leaves free (\"don't care\", errata E6)");
  w.line(d.state_type + " next;");
  w.line(d.edge_type + " edge;");
  w.close("};");
  w.open("struct Cube {");
  w.line("Bits mask;");
  w.line("Bits value;");
  w.line(d.state_type + " next;");
  w.line(d.edge_type + " edge;");
  w.close("};");
  w.line();
  w.table(d.rows);
  w.table(d.cells);
  w.table(d.choices);
  w.table(d.cubes);
  w.table(d.initial);
  w.line("inline constexpr std::size_t kTableBytes = sizeof(kRows) + sizeof(kCells) + "
         "sizeof(kChoices) +");
  w.line("                                           sizeof(kCubes) + sizeof(kInitialStates);");
  w.line();
  w.comment("The observations selected by `mask`, packed into the low bits (pext).");
  w.open("constexpr Bits pack_bits(Bits o, Bits mask) noexcept {");
  w.line("Bits r = 0u;");
  w.line("Bits out = 1u;");
  w.open("for (Bits m = mask; m != 0u; m &= m - 1u) {");
  w.line("if ((o & m & (~m + 1u)) != 0u) r |= out;");
  w.line("out <<= 1u;");
  w.close();
  w.line("return r;");
  w.close();
  w.line();
  w.open("constexpr unsigned popcount(Bits v) noexcept {");
  w.line("unsigned n = 0;");
  w.line("for (; v != 0u; v &= v - 1u) ++n;");
  w.line("return n;");
  w.close();
  w.comment("Structural invariants of the tables, checked at compile time.");
  w.open("constexpr bool tables_consistent() noexcept {");
  w.line("if (kRows.size() != kNumStates) return false;");
  w.open("for (std::size_t s = 0; s < kNumStates; ++s) {");
  w.line("const std::size_t cells = std::size_t{1} << popcount(kRows[s].reads);");
  w.line("if (kRows[s].first_cell + cells > kCells.size()) return false;");
  w.close();
  w.open("for (const Cell& c : kCells) {");
  w.line("if (c.num_choices != 0u && c.first_choice + c.num_choices > kChoices.size()) return false;");
  w.line("if (c.num_cubes != 0u && c.first_cube + c.num_cubes > kCubes.size()) return false;");
  w.close();
  w.line("for (const Choice& c : kChoices) if (c.next >= kNumStates && kChoices.size() > 1u) return false;");
  w.line("return true;");
  w.close();
  w.line("static_assert(tables_consistent(), \"ltlc: inconsistent generated tables\");");
  w.line();
  w.open("struct StepResult {");
  w.line("State next;         // the state after this sample");
  w.line("Bits controllers;   // the controller vector to apply");
  w.line("Bits free;          // controllers the taken label leaves free");
  w.line("std::uint32_t edge; // edge of the pruned automaton (for traces)");
  w.line("Status status;");
  w.close("};");
  w.line();
  w.comment(
      "Δ(current, observations) given the vector `current_vector` now applied: the same answer\n"
      "as ltlc's synthesis::step.  On failure `next` is `current` and `controllers` is\n"
      "`current_vector`.");
  w.open("constexpr StepResult step(State current, Bits observations, Bits current_vector) noexcept {");
  w.line("const auto s = static_cast<std::size_t>(current);");
  w.line("if (s >= kNumStates) return {current, current_vector, 0u, 0u, Status::InvalidState};");
  w.line("const Row& row = kRows[s];");
  w.line("const Cell& c = kCells[static_cast<std::size_t>(row.first_cell) + pack_bits(observations, row.reads)];");
  w.line("if (c.num_choices == 0u) return {current, current_vector, 0u, 0u, Status::NoActivatableLabel};");
  w.open("if (kStickyPolicy) {");
  w.open("for (std::size_t i = 0; i < c.num_cubes; ++i) {");
  w.line("const Cube& k = kCubes[static_cast<std::size_t>(c.first_cube) + i];");
  w.line("if ((current_vector & k.mask) == k.value)");
  w.line("  return {static_cast<State>(k.next), current_vector & kAllControllers,");
  w.line("          kAllControllers & ~k.mask, k.edge, Status::Ok};");
  w.close();
  w.close();
  w.comment("l_active rule (paper Sec. III): keep the current vector if it is a best choice.");
  w.line("std::size_t pick = c.first_choice;");
  w.open("for (std::size_t i = 0; i < c.num_choices; ++i) {");
  w.open("if (kChoices[static_cast<std::size_t>(c.first_choice) + i].controllers == current_vector) {");
  w.line("pick = static_cast<std::size_t>(c.first_choice) + i;");
  w.line("break;");
  w.close();
  w.close();
  w.line("const Choice& ch = kChoices[pick];");
  w.line("return {static_cast<State>(ch.next), ch.controllers, ch.free, ch.edge, Status::Ok};");
  w.close();
  w.line();
  w.comment(
      "Errata E6 \"lookahead\": the controllers step `r` leaves free take the values\n"
      "Δ(r.next, observations) gives them (synthesis::apply_lookahead).");
  w.open("constexpr Bits apply_lookahead(const StepResult& r, Bits observations) noexcept {");
  w.line("if (r.status != Status::Ok || r.free == 0u) return r.controllers;");
  w.line("const StepResult n = step(r.next, observations, r.controllers);");
  w.line("if (n.status != Status::Ok) return r.controllers;");
  w.line("return (r.controllers & ~r.free) | (n.controllers & r.free);");
  w.close();
  w.line();
  w.open("struct InitialState {");
  w.line("State state;");
  w.line("bool found;  // false: no initial state has an activatable label (S_{0,f} is empty)");
  w.close("};");
  w.comment("Paper S_{0,f}: the first initial state for which some label can be activated\n"
            "under the initial observations.");
  w.open("constexpr InitialState choose_initial(Bits observations) noexcept {");
  if (d.num_initial == 0) {
    w.line("(void)observations;");
  } else {
    w.open("for (std::size_t i = 0; i < " + std::to_string(d.num_initial) + "u; ++i) {");
    w.line("const State s = kInitialStates[i];");
    w.line("const Row& row = kRows[static_cast<std::size_t>(s)];");
    w.line("if (kCells[static_cast<std::size_t>(row.first_cell) + pack_bits(observations, row.reads)].num_choices != 0u)");
    w.line("  return {s, true};");
    w.close();
  }
  w.line("return {State::S0, false};");
  w.close();
  w.line();
  w.comment(
      "The supervisor of one run: trivially copyable, no allocation.  The first step() chooses\n"
      "s0 from its observations (S_{0,f}) and then applies Δ(s0, O0), with the all-off vector\n"
      "as the current one; every step() is one sampling instant t_k = k·T_s.");
  w.open("class Controller {");
  w.line(" public:");
  w.line("constexpr Controller() noexcept = default;");
  w.open("constexpr void reset() noexcept {");
  w.line("state_ = State::S0;");
  w.line("vector_ = 0u;");
  w.line("started_ = false;");
  w.close();
  w.open("constexpr StepResult step(Bits observations) noexcept {");
  w.open("if (!started_) {");
  w.line("const InitialState init = choose_initial(observations);");
  w.line("if (!init.found) return {state_, vector_, 0u, 0u, Status::NoActivatableLabel};");
  w.line("state_ = init.state;");
  w.line("started_ = true;");
  w.close();
  w.line("StepResult r = " + ns + "::step(state_, observations, vector_);");
  w.line("if (r.status != Status::Ok) return r;");
  w.line("if (kLookahead) r.controllers = apply_lookahead(r, observations);");
  w.line("state_ = r.next;");
  w.line("vector_ = r.controllers;");
  w.line("return r;");
  w.close();
  w.line("constexpr State state() const noexcept { return state_; }");
  w.line("constexpr Bits controllers() const noexcept { return vector_; }");
  w.line("constexpr bool started() const noexcept { return started_; }");
  w.line();
  w.line(" private:");
  w.line("State state_ = State::S0;");
  w.line("Bits vector_ = 0u;");
  w.line("bool started_ = false;");
  w.close("};");
  w.line("static_assert(std::is_trivially_copyable<Controller>::value, \"ltlc: Controller\");");
  w.line();
}

void render_continuous(Writer& w, const ContinuousModel& c, std::size_t timers) {
  w.comment("---- Continuous part (paper Sec. IV): φ, ∇φ, blending, fading, secondary laws ----");
  w.line("inline constexpr std::size_t kNumRobots = " + std::to_string(c.robots) + ";");
  w.line("inline constexpr std::size_t kDimension = " + std::to_string(2 * c.robots) +
         ";  // x = (x1, y1, ..., xm, ym)");
  w.line("inline constexpr std::size_t kNumPairs = " + std::to_string(c.pairs) + ";");
  w.line("inline constexpr std::size_t kNumRelations = " + std::to_string(c.relations) +
         ";  // 2^|P| - 1 (0: pairwise form)");
  w.line("inline constexpr std::size_t kNumTimers = " + std::to_string(timers) +
         ";  // one per spec controller: timer(c)");
  const char* kind = c.kind == spec::NavigationKind::Normalized ? "normalized"
                     : c.kind == spec::NavigationKind::Printed ? "printed"
                                                               : "pairwise";
  w.line(std::string("inline constexpr const char* kNavigationKind = \"") + kind + "\";");
  for (std::size_t i = 0; i < c.constants.size(); ++i) {
    std::string l = "inline constexpr double " + c.constants[i].first + " = " +
                    c.constants[i].second + ";";
    if (!c.constant_docs[i].empty()) l += "  // " + c.constant_docs[i];
    w.line(l);
  }
  w.open("struct Pair {");
  w.line("std::uint8_t i;");
  w.line("std::uint8_t j;");
  w.line("double contact;  // (r_i + r_j)²");
  w.line("double beta_s;   // d_s² − (r_i + r_j)²");
  w.close("};");
  for (const Table& t : c.tables) w.table(t);
  w.line();
  w.line("namespace detail {");
  w.comment("sat of eq. (3) and the switch s_k(x, a) of eq. (4): a ramp from 0 at a to 1 at a + k.");
  w.open("template <class T> constexpr T sat(T x) noexcept {");
  w.line("return x <= T(-1) ? T(-1) : (x >= T(1) ? T(1) : x);");
  w.close();
  w.open("template <class T> constexpr T switch_ramp(T x, T a, T k) noexcept {");
  w.line("return T(0.5) * (sat(T(2) / k * (x - a) - T(1)) + T(1));");
  w.close();
  w.comment("ln(e^a + e^b) and softplus(y) = ln(1 + e^y), stable for large arguments (mrnf.md §8).");
  w.open("template <class T> T log_add_exp(T a, T b) noexcept {");
  w.line("if (a == -std::numeric_limits<T>::infinity()) return b;");
  w.line("if (b == -std::numeric_limits<T>::infinity()) return a;");
  w.line("if (a >= b) return a + std::log1p(std::exp(b - a));");
  w.line("return b + std::log1p(std::exp(a - b));");
  w.close();
  w.open("template <class T> T softplus(T y) noexcept {");
  w.line("if (y > T(0)) return y + std::log1p(std::exp(-y));");
  w.line("return std::log1p(std::exp(y));");
  w.close();
  w.line("}  // namespace detail");
  w.line();
  w.open("template <class T> struct NavResult {");
  w.line("T phi;                           // φ in [0, 1]; 1 outside the free space");
  w.line("std::array<T, kDimension> grad;  // ∇φ (0 outside the free space)");
  w.line("bool feasible;                   // false: contact, outside W, or a non-finite input");
  w.close("};");
  if (c.kind != spec::NavigationKind::Pairwise) {
    w.comment("Per-relation work arrays of navigation(); pass one explicitly (e.g. static) to keep\n"
              "large teams off the stack: sizeof = 2·(kNumRelations + 1)·sizeof(T).");
    w.open("template <class T> struct NavScratch {");
    w.line("std::array<T, kNumRelations + 1> b;     // b_R (RPF, mrnf.md 3.4)");
    w.line("std::array<T, kNumRelations + 1> part;  // (∂g/∂b)/g − τ_R/b_R (mrnf.md §6.5)");
    w.close("};");
  } else {
    w.open("template <class T> struct NavScratch {");
    w.line("std::array<T, 1> unused;  // the pairwise form needs no relation arrays");
    w.close("};");
  }
  w.comment(
      "φ and ∇φ at x (mrnf.md §5-§6): φ = γ̂/(γ̂^k + Ĝ)^{1/k} evaluated in log space as\n"
      "exp(ln γ̂ − ln Ĝ/k − softplus(ln r)/k), ln r = k ln γ̂ − ln Ĝ, and\n"
      "∇φ = Ĝ^{−1/k}(1 + r)^{−1/k−1}(∇γ̂ − (γ̂/k)∇ln Ĝ), finite at the goal.");
}

void render_navigation(Writer& w, const ContinuousModel& c) {
  const bool relations = c.kind != spec::NavigationKind::Pairwise;
  const bool printed = c.kind == spec::NavigationKind::Printed;
  const bool has_pairs = c.pairs > 0;
  w.open("template <class T = Scalar>");
  w.line("NavResult<T> navigation(const std::array<T, kDimension>& x, NavScratch<T>& scratch) noexcept {");
  w.line("NavResult<T> out{T(1), {}, false};");
  w.line("for (std::size_t c = 0; c < kDimension; ++c)");
  w.line("  if (!std::isfinite(x[c])) return out;");
  w.comment("Workspace: β_0i = (R_W − r_i)² − ‖x_i − c‖² (mrnf.md 3.7).");
  w.line("std::array<T, kNumRobots> qx{}, qy{}, beta0{};");
  w.open("for (std::size_t i = 0; i < kNumRobots; ++i) {");
  w.line("qx[i] = x[2 * i] - T(kWorkspaceCenterX);");
  w.line("qy[i] = x[2 * i + 1] - T(kWorkspaceCenterY);");
  w.line("beta0[i] = T(kWall[i]) - (qx[i] * qx[i] + qy[i] * qy[i]);");
  w.line("if (!(beta0[i] > T(0))) return out;");
  w.close();
  w.line("std::array<T, kNumPairs + 1> bh{}, dbh{}, dx{}, dy{}, weight{};");
  if (!relations) {
    w.line("std::array<bool, kNumPairs + 1> close{};");
    w.line("std::size_t num_close = 0;");
  }
  if (has_pairs) {
    w.comment(printed ? "Pair level: β_ij = ‖x_i − x_j‖² − (r_i + r_j)² (mrnf.md 3.2)."
                      : "Pair level: β̂ = σ(β/β_s), σ(z) = 1 − (1 − min(z, 1))³, C² at z = 1 "
                        "(mrnf.md §5.2).");
    w.open("for (std::size_t p = 0; p < kNumPairs; ++p) {");
    w.line("const Pair& pr = kPairs[p];");
    w.line("dx[p] = x[2u * pr.i] - x[2u * pr.j];");
    w.line("dy[p] = x[2u * pr.i + 1u] - x[2u * pr.j + 1u];");
    if (!relations) {
      w.comment("Pairwise: only pairs closer than d_s contribute; contact implies closeness.");
      w.line("if (!(dx[p] * dx[p] + dy[p] * dy[p] < T(kSaturationDistanceSq))) continue;");
      w.line("close[p] = true;");
      w.line("++num_close;");
    }
    w.line("const T beta = dx[p] * dx[p] + dy[p] * dy[p] - T(pr.contact);");
    w.line("if (!(beta > T(0))) return out;");
    if (printed) {
      w.line("bh[p] = beta;");
      w.line("dbh[p] = T(1);");
    } else {
      w.line("const T z = beta / T(pr.beta_s);");
      w.open("if (z >= T(1)) {");
      w.line("bh[p] = T(1);");
      w.line("dbh[p] = T(0);");
      w.mid("} else {");
      w.line("const T u = T(1) - z;");
      w.line("bh[p] = T(1) - u * u * u;");
      w.line("dbh[p] = T(3) * u * u / T(pr.beta_s);");
      w.close();
    }
    w.close();
  }
  w.line("T ln_G = T(0);");
  if (relations && has_pairs) {
    w.comment(
        "Relations R (bitmasks over the pairs): b_R = Σ_{p∈R} β̂_p, S_l = Σ_{R∈L_l} ln b_R, the RVF\n"
        "g_R = b + λb/(b + C) with C = B_{R^c}^{1/h} = exp((S_l − ln b)/h), all through\n"
        "L = ln(b + C) so that C may over- or underflow harmlessly (mrnf.md 3.5, §6.3-§6.5, §8.1).");
    w.line("std::array<T, kNumPairs + 1> S{}, kappa{};");
    w.line("scratch.b[0] = T(0);");
    w.open("for (std::size_t R = 1; R <= kNumRelations; ++R) {");
    w.line("scratch.b[R] = scratch.b[R & (R - 1)] + bh[kRelationLow[R]];");
    w.line("S[kRelationLevel[R]] += std::log(scratch.b[R]);");
    w.close();
    w.open("for (std::size_t R = 1; R <= kNumRelations; ++R) {");
    w.line("const std::size_t l = kRelationLevel[R];");
    w.line("const bool single = kLevelSize[l] == 1u;");
    w.line("const T b = scratch.b[R];");
    w.line("const T lnb = std::log(b);");
    w.line("const T lnC = single ? T(0) : (S[l] - lnb) * T(kNavInvH);");
    w.line("const T L = detail::log_add_exp(lnb, lnC);");
    w.line("const T rho = std::exp(lnb - L);");
    w.line("const T one_minus_rho = std::exp(lnC - L);");
    w.line("const T g = b + T(kNavLambda) * rho;");
    w.line("ln_G += std::log(g);");
    w.line("const T inv_bc = std::exp(-L);");
    w.line("const T a = (T(1) + T(kNavLambda) * one_minus_rho * inv_bc) / g;");
    w.line("T tau_b = T(0);");
    w.open("if (!single) {");
    w.line("kappa[l] += -T(kNavLambda) * rho * one_minus_rho * T(kNavInvH) / g;");
    w.line("tau_b = -T(kNavLambda) * one_minus_rho * inv_bc * T(kNavInvH) / g;");
    w.close();
    w.line("scratch.part[R] = a - tau_b;");
    w.close();
    w.comment("Pair weights W_p = ∂ ln G/∂β̂_p = Σ_{R∋p} ω_R, ω_R = part_R + κ_l/b_R (mrnf.md §6.5).");
    w.open("for (std::size_t R = 1; R <= kNumRelations; ++R) {");
    w.line("const T omega = scratch.part[R] + kappa[kRelationLevel[R]] / scratch.b[R];");
    w.line("for (std::size_t bits = R; bits != 0; bits &= bits - 1) weight[kRelationLow[bits]] += omega;");
    w.close();
  } else if (has_pairs) {
    w.line("(void)scratch;");
    w.comment("ĝ_1(b) = b + λb/(b + 1), relative to its far value ĝ_1(1) (pairs beyond d_s add 0).");
    w.open("for (std::size_t p = 0; p < kNumPairs; ++p) {");
    w.line("if (!close[p]) continue;");
    w.line("const T b = bh[p];");
    w.line("const T bp1 = b + T(1);");
    w.line("const T g = b + T(kNavLambda) * b / bp1;");
    w.line("ln_G += std::log(g);");
    w.line("weight[p] = (T(1) + T(kNavLambda) / (bp1 * bp1)) / g;");
    w.close();
    w.line("ln_G = ln_G - T(static_cast<double>(num_close) * kPairwiseFar);");
  } else {
    w.line("(void)scratch;");
  }
  w.comment(printed ? "Workspace term ln β_0 = Σ_i ln β_0i (mrnf.md 3.7)."
                    : "Workspace term Σ_i ln w_i, w_i = β_0i/(R_W − r_i)² (mrnf.md §5.2).");
  w.line("T ln_ws = T(0);");
  w.open("for (std::size_t i = 0; i < kNumRobots; ++i) {");
  w.line("ln_ws += std::log(beta0[i]);");
  if (!printed) w.line("ln_ws -= T(kLnWall[i]);");
  w.close();
  w.comment("γ̂ = γ_d/γ_ref and ∇γ̂ = 2(x − g)/γ_ref.");
  w.line("T gamma = T(0);");
  w.line("std::array<T, kDimension> dgamma{};");
  w.open("for (std::size_t i = 0; i < kNumRobots; ++i) {");
  w.line("const T ex = x[2 * i] - T(kGoal[2 * i]);");
  w.line("const T ey = x[2 * i + 1] - T(kGoal[2 * i + 1]);");
  w.line("gamma += ex * ex + ey * ey;");
  w.line("dgamma[2 * i] = T(kTwoOverGammaRef) * ex;");
  w.line("dgamma[2 * i + 1] = T(kTwoOverGammaRef) * ey;");
  w.close();
  w.line("const T gamma_hat = gamma / T(kGammaRef);");
  w.line("const T ln_G_hat = ln_G - T(kLnGFar) + ln_ws;");
  w.line("out.feasible = true;");
  w.line("T sp = T(0);");
  w.open("if (gamma_hat == T(0)) {");
  w.line("out.phi = T(0);");
  w.mid("} else {");
  w.line("const T ln_gamma_hat = std::log(gamma_hat);");
  w.line("sp = detail::softplus(T(kNavK) * ln_gamma_hat - ln_G_hat);");
  w.line("out.phi = std::exp(ln_gamma_hat - ln_G_hat / T(kNavK) - sp / T(kNavK));");
  w.line("if (out.phi > T(1)) out.phi = T(1);  // rounding only");
  w.close();
  w.comment("∇ln Ĝ = Σ_p W_p ∇β̂_p + Σ_i ∇ln β_0i (mrnf.md §6.5-§6.6).");
  w.line("std::array<T, kDimension> dlnG{};");
  if (has_pairs) {
    w.open("for (std::size_t p = 0; p < kNumPairs; ++p) {");
    if (!relations) w.line("if (!close[p]) continue;");
    w.line("const Pair& pr = kPairs[p];");
    w.line("const T c = T(2) * weight[p] * dbh[p];");
    w.line("const T gx = c * dx[p];");
    w.line("const T gy = c * dy[p];");
    w.line("dlnG[2u * pr.i] += gx;");
    w.line("dlnG[2u * pr.i + 1u] += gy;");
    w.line("dlnG[2u * pr.j] -= gx;");
    w.line("dlnG[2u * pr.j + 1u] -= gy;");
    w.close();
  }
  w.open("for (std::size_t i = 0; i < kNumRobots; ++i) {");
  w.line("const T c = T(-2) / beta0[i];");
  w.line("dlnG[2 * i] += c * qx[i];");
  w.line("dlnG[2 * i + 1] += c * qy[i];");
  w.close();
  w.comment("∇φ = Ĝ^{−1/k}(1 + r)^{−1/k−1}(∇γ̂ − (γ̂/k)∇ln Ĝ) (mrnf.md §6.7).");
  w.line("const T factor = std::exp(-ln_G_hat / T(kNavK) - (T(1) + T(1) / T(kNavK)) * sp);");
  w.line("for (std::size_t c = 0; c < kDimension; ++c)");
  w.line("  out.grad[c] = factor * (dgamma[c] - gamma_hat / T(kNavK) * dlnG[c]);");
  w.line("return out;");
  w.close();
  w.comment("The same with the scratch arrays on the stack (sizeof(NavScratch<T>) bytes).");
  w.open("template <class T = Scalar>");
  w.line("NavResult<T> navigation(const std::array<T, kDimension>& x) noexcept {");
  w.line("NavScratch<T> scratch{};");
  w.line("return navigation<T>(x, scratch);");
  w.close();
  w.line();
}

void render_blend(Writer& w) {
  w.open("template <class T> struct BlendWeights {");
  w.line("T c1;          // s_{ε1/2}(k1‖∇φ‖² − ε1/2, ε1/2)");
  w.line("T c2_minus;    // s_{ε2}(−u2·∇φ, 0)");
  w.line("T c2_plus;     // s_{ε2}(u2·∇φ, 0)");
  w.line("T c2_plus_c3;  // c2+·c3, guarded (errata E11)");
  w.line("T beta;        // c1·(c2− + c2+·c3)");
  w.close("};");
  w.comment(
      "β of eq. (5).  c3 = s_1(N/p, 0) appears only as c2+·c3, which is 0 for p = u2·∇φ ≤ 0 or\n"
      "c1 = 0; otherwise c3 = 1 if N ≥ p, else max(N, 0)/p: no 0·NaN (errata E11).");
  w.open("template <class T = Scalar>");
  w.line("constexpr BlendWeights<T> blend_weights(const std::array<T, kDimension>& grad_phi,");
  w.line("                                        const std::array<T, kDimension>& u2) noexcept {");
  w.line("T g2 = T(0);");
  w.line("T p = T(0);");
  w.open("for (std::size_t c = 0; c < kDimension; ++c) {");
  w.line("g2 += grad_phi[c] * grad_phi[c];");
  w.line("p += u2[c] * grad_phi[c];");
  w.close();
  w.line("const T budget = T(kGain) * g2 - T(kEps1) / T(2);  // N");
  w.line("BlendWeights<T> w{};");
  w.line("w.c1 = detail::switch_ramp(budget, T(kEps1) / T(2), T(kEps1) / T(2));");
  w.line("w.c2_minus = detail::switch_ramp(-p, T(0), T(kEps2));");
  w.line("w.c2_plus = detail::switch_ramp(p, T(0), T(kEps2));");
  w.line("w.c2_plus_c3 = T(0);");
  w.open("if (p > T(0) && w.c1 > T(0)) {");
  w.line("const T c3 = budget >= p ? T(1) : (budget > T(0) ? budget : T(0)) / p;");
  w.line("w.c2_plus_c3 = w.c2_plus * c3;");
  w.close();
  w.line("w.beta = w.c1 * (w.c2_minus + w.c2_plus_c3);");
  w.line("return w;");
  w.close();
  w.comment("u = −k1∇φ + β·u2 (eq. 7 with u2 = u2*, the faded secondary signal).");
  w.open("template <class T = Scalar>");
  w.line("constexpr std::array<T, kDimension> global_control(const std::array<T, kDimension>& grad_phi,");
  w.line("                                                 const std::array<T, kDimension>& u2,");
  w.line("                                                 BlendWeights<T>* weights = nullptr) noexcept {");
  w.line("const BlendWeights<T> bw = blend_weights<T>(grad_phi, u2);");
  w.line("if (weights != nullptr) *weights = bw;");
  w.line("std::array<T, kDimension> u{};");
  w.open("for (std::size_t c = 0; c < kDimension; ++c) {");
  w.line("u[c] = -T(kGain) * grad_phi[c];");
  w.line("if (bw.beta != T(0)) u[c] += bw.beta * u2[c];");
  w.close();
  w.line("return u;");
  w.close();
  w.comment(
      "Corrected eq. (6) (errata E12): u2*(τ) = (1 − τ/ε3)·u⁻ + (τ/ε3)·u2 on [0, ε3], u2 after.");
  w.open("template <class T = Scalar>");
  w.line("constexpr std::array<T, kDimension> fade(T tau, const std::array<T, kDimension>& u_minus,");
  w.line("                                       const std::array<T, kDimension>& u2) noexcept {");
  w.line("const T w_old = detail::switch_ramp(T(kEps3) - tau, T(0), T(kEps3));");
  w.line("const T w_new = detail::switch_ramp(tau, T(0), T(kEps3));");
  w.line("if (w_old == T(0)) return u2;");
  w.line("std::array<T, kDimension> out{};");
  w.line("for (std::size_t c = 0; c < kDimension; ++c) out[c] = w_old * u_minus[c] + w_new * u2[c];");
  w.line("return out;");
  w.close();
  w.comment(
      "Tracks t_Tr and u⁻ (errata E12): a fade starts when the *set of active controllers*\n"
      "changes, from the u2* applied just before the change.  The first set_active() only\n"
      "records the set.");
  w.open("template <class T = Scalar> class Fader {");
  w.line(" public:");
  w.open("constexpr void set_active(Bits controllers, T t, const std::array<T, kDimension>& u2_star_before) noexcept {");
  w.open("if (!initialised_) {");
  w.line("initialised_ = true;");
  w.line("active_ = controllers;");
  w.line("return;");
  w.close();
  w.line("if (controllers == active_) return;");
  w.line("active_ = controllers;");
  w.line("has_switched_ = true;");
  w.line("t_tr_ = t;");
  w.line("u_minus_ = u2_star_before;");
  w.line("++switches_;");
  w.close();
  w.open("constexpr std::array<T, kDimension> apply(T t, const std::array<T, kDimension>& u2) const noexcept {");
  w.line("if (!has_switched_) return u2;");
  w.line("return fade<T>(t - t_tr_, u_minus_, u2);");
  w.close();
  w.line("constexpr Bits active() const noexcept { return active_; }");
  w.line("constexpr bool fading(T t) const noexcept { return has_switched_ && t - t_tr_ < T(kEps3); }");
  w.line("constexpr std::uint32_t switch_count() const noexcept { return switches_; }");
  w.line();
  w.line(" private:");
  w.line("Bits active_ = 0u;");
  w.line("bool initialised_ = false;");
  w.line("bool has_switched_ = false;");
  w.line("T t_tr_ = T(0);");
  w.line("std::uint32_t switches_ = 0u;");
  w.line("std::array<T, kDimension> u_minus_{};");
  w.close("};");
  w.line();
}

void render_secondary(Writer& w, const SecondaryModel& s, std::size_t nctl, std::size_t timers) {
  w.open("struct LinearRange {");
  w.line("std::uint32_t first_term;");
  w.line("std::uint32_t num_terms;");
  w.line("std::uint32_t first_offset;");
  w.line("std::uint32_t num_offsets;");
  w.close("};");
  w.open("struct LinearTerm {");
  w.line("std::uint32_t row;");
  w.line("std::uint32_t col;");
  w.line("double value;");
  w.close("};");
  w.open("struct LinearOffset {");
  w.line("std::uint32_t row;");
  w.line("double value;");
  w.close("};");
  w.table(s.ranges);
  w.table(s.terms);
  w.table(s.offsets);
  w.table(s.gains);
  w.table(s.timer_bits);
  w.comment(
      "u2 = Σ over active controllers of −k(A x + s_B·B) (paper Sec. IV: the signals of\n"
      "simultaneously active controllers add).");
  w.open("template <class T = Scalar>");
  w.line("constexpr std::array<T, kDimension> secondary(Bits active, const std::array<T, kDimension>& x) noexcept {");
  w.line("std::array<T, kDimension> u{};");
  if (nctl == 0) {
    w.line("(void)active;");
    w.line("(void)x;");
  } else {
    w.open("for (std::size_t c = 0; c < kNumControllers; ++c) {");
    w.line("if (((active >> c) & 1u) == 0u) continue;");
    w.line("const LinearRange& r = kLinearRanges[c];");
    w.line("std::array<T, kDimension> ax{};");
    w.open("for (std::size_t k = 0; k < r.num_terms; ++k) {");
    w.line("const LinearTerm& e = kLinearTerms[r.first_term + k];");
    w.line("ax[e.row] += T(e.value) * x[e.col];");
    w.close();
    w.open("for (std::size_t k = 0; k < r.num_offsets; ++k) {");
    w.line("const LinearOffset& e = kLinearOffsets[r.first_offset + k];");
    w.line("ax[e.row] += T(e.value);");
    w.close();
    w.line("for (std::size_t d = 0; d < kDimension; ++d) u[d] -= T(kLinearGain[c]) * ax[d];");
    w.close();
  }
  w.line("return u;");
  w.close();
  w.comment("ẋ of the virtual timer states (paper Sec. IV): 1 while their controller is active.");
  w.open("template <class T = Scalar>");
  w.line("constexpr std::array<T, kNumTimers> timer_rates(Bits active) noexcept {");
  w.line("std::array<T, kNumTimers> r{};");
  if (timers == 0) {
    w.line("(void)active;");
  } else {
    w.line("for (std::size_t k = 0; k < kNumTimers; ++k)");
    w.line("  r[k] = (active & kTimerControllerBit[k]) != 0u ? T(1) : T(0);");
  }
  w.line("return r;");
  w.close();
  w.line();
}

void render_observers(Writer& w, const ObserverModel& m, const std::vector<std::string>& names) {
  w.line("namespace detail {");
  for (std::size_t k = 0; k < m.constraint_bodies.size(); ++k) {
    w.comment("Σ coeff·var + constant of: " + codegen::comment_text(m.constraint_docs[k]));
    w.open("template <class T>");
    w.line("T constraint_" + std::to_string(k) +
           "([[maybe_unused]] const std::array<T, kDimension>& x, [[maybe_unused]] const std::array<T, kNumTimers>& timers) noexcept {");
    for (const std::string& l : m.constraint_bodies[k]) w.line(l);
    w.close();
  }
  w.line("}  // namespace detail");
  w.comment(
      "The observation bits at a sampling instant (DESIGN.md 7): bit i = observation i holds in\n"
      "state x with timer values `timers` (indexed like the spec's controllers).");
  w.open("template <class T = Scalar>");
  w.line("Bits observe(const std::array<T, kDimension>& x, const std::array<T, kNumTimers>& timers) noexcept {");
  w.line("Bits o = 0u;");
  if (m.constraint_bodies.empty()) {
    w.line("(void)x;");
    w.line("(void)timers;");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (m.observation_exprs[i].empty()) {
      w.comment(names[i] + ": no observer in the spec; always false");
      continue;
    }
    w.line("if (" + m.observation_exprs[i] + ") o |= kObs_" + cpp_identifier(names[i]) + ";");
  }
  w.line("return o;");
  w.close();
  w.open("template <class T = Scalar>");
  w.line("Bits observe(const std::array<T, kDimension>& x) noexcept {");
  w.line("return observe<T>(x, std::array<T, kNumTimers>{});");
  w.close();
  w.line();
}

}  // namespace

Diagnostics check_codegen(const spec::Spec& spec, const CompiledTask& task,
                          const CodegenOptions& options) {
  Diagnostics d;
  if (!options.name_space.empty() && !valid_namespace(options.name_space))
    d.error("codegen-bad-namespace", {},
            "'" + options.name_space + "' is not a C++ namespace name (identifiers joined by ::)");
  if (options.scalar != "double" && options.scalar != "float")
    d.error("codegen-bad-scalar", {}, "--scalar must be 'double' or 'float', not '" +
                                          options.scalar + "'");
  const std::size_t m = spec.robots.size();
  if (m == 0) d.error("codegen-no-robots", spec.name_range, "the spec has no robots");
  if (spec.global.kind != spec::NavigationKind::Pairwise && m > 6)
    d.error("codegen-too-many-relations", spec.global.range,
            "the " + std::string(spec::to_string(spec.global.kind)) +
                " navigation function enumerates 2^(m(m-1)/2) - 1 relations and supports at "
                "most 6 robots; use 'navigation pairwise' for " +
                std::to_string(m));
  if (m > 255) d.error("codegen-too-many-robots", spec.name_range, "at most 255 robots");
  if (task.table.num_states() == 0)
    d.error("codegen-empty-table", {}, "the task has no Δ table (unrealizable?)");
  return d;
}

std::string generate_controller_header(const spec::Spec& spec, const CompiledTask& task,
                                       const CodegenOptions& options) {
  Diagnostics problems = check_codegen(spec, task, options);
  if (problems.has_errors())
    throw InvalidArgument("generate_controller_header: " + problems.items().front().message);
  const std::string ns = namespace_of(spec, options);
  const DiscreteModel dm = discrete_model(spec, task);
  const ContinuousModel cm = continuous_model(spec);
  const SecondaryModel sm = secondary_model(spec, task.table.signature);
  const ObserverModel om = observer_model(spec, task.table.signature);
  Writer w;
  render_provenance(w, spec, task, options, ns);
  w.line("#pragma once");
  w.line();
  for (const char* h : {"array", "cmath", "cstddef", "cstdint", "limits", "type_traits"})
    w.line(std::string("#include <") + h + ">");
  w.line();
  w.line("namespace " + ns + " {");
  w.line();
  w.line("inline constexpr int kFormatVersion = 1;  // of this header's API");
  w.line("inline constexpr const char* kLtlcVersion = " + string_literal(options.ltlc_version) + ";");
  w.line("inline constexpr const char* kSpecSha256 = " + string_literal(options.spec_sha256) + ";");
  w.line("inline constexpr const char* kTaskName = " + string_literal(spec.name) + ";");
  w.line("inline constexpr const char* kTaskFormula = " + string_literal(ltl::to_string(spec.task)) +
         ";");
  w.line(std::string("inline constexpr bool kLookahead = ") + (options.lookahead ? "true" : "false") +
         ";  // errata E6");
  w.line("using Scalar = " + options.scalar + ";  // default scalar of the continuous part");
  w.line();
  render_discrete(w, dm, ns);
  render_continuous(w, cm, spec.controllers.size());
  render_navigation(w, cm);
  render_blend(w);
  render_secondary(w, sm, dm.controller_names.size(), spec.controllers.size());
  render_observers(w, om, dm.observation_names);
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
      for (std::uint32_t i = 0; i < (std::uint32_t{1} << std::popcount(reads)); ++i)
        obs.push_back(unpack_bits(i, reads));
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
  w.comment(
      "Self test of " + header_name + ": every (state, observations, current vector) case\n"
      "against the answers of ltlc's synthesis::step / apply_lookahead / choose_initial.\n"
      "Exit status 0: all agree; 1: a mismatch (printed).");
  w.line("#include <cstdio>");
  w.line();
  w.line("#include \"" + header_name + "\"");
  w.line();
  w.line("namespace {");
  w.open("struct Case {");
  w.line("std::uint32_t state, observations, current, next, controllers, free, edge, status, applied;");
  w.close("};");
  Table t{"", "Case", "kCases", {}, 9};
  for (const StepCase& c : cases)
    t.rows.push_back({{unsigned_literal(c.state), unsigned_literal(c.observations),
                       unsigned_literal(c.current), unsigned_literal(c.expected.next),
                       unsigned_literal(c.expected.controllers), unsigned_literal(c.expected.free),
                       unsigned_literal(c.expected.edge),
                       unsigned_literal(static_cast<unsigned>(c.expected.status)),
                       unsigned_literal(c.applied)},
                      ""});
  w.table(t);
  w.open("struct Init {");
  w.line("std::uint32_t observations, found, state;");
  w.close("};");
  Table init{"", "Init", "kInit", {}, 3};
  const std::size_t ninit = nobs <= 12 ? (std::size_t{1} << nobs) : 1;
  for (std::size_t o = 0; o < ninit; ++o) {
    std::optional<StateId> s = choose_initial(task.nb, task.table, static_cast<ObservationBits>(o));
    init.rows.push_back({{unsigned_literal(o), s ? "1u" : "0u", unsigned_literal(s ? *s : 0)}, ""});
  }
  w.table(init);
  w.line("}  // namespace");
  w.line();
  w.open("int main() {");
  w.line("namespace g = " + ns + ";");
  w.line("unsigned failures = 0;");
  w.open("for (const Case& c : kCases) {");
  w.line("const g::StepResult r = g::step(static_cast<g::State>(c.state), c.observations, c.current);");
  w.line("const std::uint32_t applied = g::kLookahead ? g::apply_lookahead(r, c.observations) : r.controllers;");
  w.line("const bool same = static_cast<std::uint32_t>(r.next) == c.next && r.controllers == c.controllers &&");
  w.line("                  r.free == c.free && r.edge == c.edge &&");
  w.line("                  static_cast<std::uint32_t>(r.status) == c.status && applied == c.applied;");
  w.open("if (!same && ++failures <= 20) {");
  w.line("std::printf(\"mismatch: state %u obs %u current %u: got next %u ctl %u status %u, want next %u ctl %u status %u\\n\",");
  w.line("            static_cast<unsigned>(c.state), static_cast<unsigned>(c.observations), static_cast<unsigned>(c.current),");
  w.line("            static_cast<unsigned>(r.next), static_cast<unsigned>(r.controllers), static_cast<unsigned>(r.status),");
  w.line("            static_cast<unsigned>(c.next), static_cast<unsigned>(c.controllers), static_cast<unsigned>(c.status));");
  w.close();
  w.close();
  w.open("for (const Init& i : kInit) {");
  w.line("const g::InitialState s = g::choose_initial(i.observations);");
  w.open("if ((s.found ? 1u : 0u) != i.found || (s.found && static_cast<std::uint32_t>(s.state) != i.state)) {");
  w.line("if (++failures <= 20) std::printf(\"initial-state mismatch for observations %u\\n\", static_cast<unsigned>(i.observations));");
  w.close();
  w.close();
  w.line("std::printf(\"%s: %zu step cases, %zu initial cases, %u mismatches\\n\", g::kTaskName,");
  w.line("            sizeof(kCases) / sizeof(kCases[0]), sizeof(kInit) / sizeof(kInit[0]), failures);");
  w.line("return failures == 0 ? 0 : 1;");
  w.close();
  return w.str();
}

}  // namespace ltlc::synthesis
