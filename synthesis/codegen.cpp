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
      return "(constraint_" + std::to_string(k) + "(x, timers)" + comparison(e.constraint.op) + ")";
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

