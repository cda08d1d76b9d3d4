#pragma once
// Helpers for the synthesis tests: the paper's automaton (docs/errata.md E4) built by
// hand, and random automata whose guards are kept as explicit DNFs so that
// brute-force checks never touch a BDD.

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "automata/automaton.h"

namespace ltlc::synthesis::testing {

using automata::ApRole;
using automata::Automaton;
using automata::PropDict;

/// The reconstructed automaton of eq. (8), docs/errata.md E4/E5: guards are the
/// successor states' labels, A's self-loop excludes p_d14, all states accept.
inline Automaton paper_automaton() {
  auto d = std::make_shared<PropDict>();
  Automaton a(d);
  for (auto [n, r] : {std::pair{"g", ApRole::Global}, {"pd14", ApRole::Observation},
                      {"pf1", ApRole::Controller}, {"pst4", ApRole::Controller},
                      {"pf2", ApRole::Controller}})
    a.add_ap(d->intern(n, r));
  bdd g = d->literal("g"), pd = d->literal("pd14"), f1 = d->literal("pf1"),
      s4 = d->literal("pst4"), f2 = d->literal("pf2");
  a.new_states(3);
  a.state_names = {"A", "B", "C"};
  a.set_initial(0);
  a.new_edge(0, 0, g & !pd & f1 & s4);
  a.new_edge(0, 1, g & pd);
  a.new_edge(1, 2, g & f2);
  a.new_edge(2, 2, g & f2);
  return a;
}

/// A literal of a cube: proposition (index into Random::props) and polarity.
struct Lit {
  std::size_t prop;
  bool positive;
};
using Cube = std::vector<Lit>;
using Dnf = std::vector<Cube>;

/// A random automaton with its guards as DNFs.
struct RandomAut {
  Automaton aut;
  std::vector<std::size_t> props;  ///< dict indices, in aps() order
  std::vector<ApRole> roles;       ///< declared role of each
  std::vector<Dnf> guard;          ///< per edge
  std::vector<std::size_t> obs, ctrl, glob;  ///< positions in props, by effective role
};

inline bool eval_dnf(const Dnf& f, const std::vector<bool>& val) {
  for (const Cube& c : f) {
    bool ok = true;
    for (const Lit& l : c)
      if (val[l.prop] != l.positive) ok = false;
    if (ok) return true;
  }
  return false;
}

inline RandomAut random_automaton(std::mt19937& rng, unsigned max_states = 6,
                                  unsigned max_acc = 2, bool allow_unspecified = true) {
  static int counter = 0;
  auto d = std::make_shared<PropDict>();
  RandomAut r{Automaton(d), {}, {}, {}, {}, {}, {}};
  std::uniform_int_distribution<int> pick(0, 1 << 30);
  unsigned nobs = 1 + pick(rng) % 3, nctrl = 1 + pick(rng) % 3, nglob = pick(rng) % 2;
  unsigned nunspec = allow_unspecified ? pick(rng) % 2 : 0;
  std::string tag = "r" + std::to_string(counter++) + "_";
  auto add = [&](const std::string& n, ApRole role) {
    std::size_t i = d->intern(tag + n, role);
    r.aut.add_ap(i);
    r.props.push_back(i);
    r.roles.push_back(role);
    return r.props.size() - 1;
  };
  // Interleave roles so that the bit order differs from the BDD order of roles.
  for (unsigned i = 0; i < std::max({nobs, nctrl, nglob, nunspec}); ++i) {
    if (i < nctrl) r.ctrl.push_back(add("c" + std::to_string(i), ApRole::Controller));
    if (i < nobs) r.obs.push_back(add("o" + std::to_string(i), ApRole::Observation));
    if (i < nglob) r.glob.push_back(add("g" + std::to_string(i), ApRole::Global));
    if (i < nunspec) r.obs.push_back(add("u" + std::to_string(i), ApRole::Unspecified));
  }
  // Effective observation order = aps order of observation-like propositions.
  std::sort(r.obs.begin(), r.obs.end());
  unsigned n = 1 + pick(rng) % max_states;
  unsigned nacc = pick(rng) % (max_acc + 1);
  r.aut.new_states(n);
  r.aut.set_num_acc_sets(nacc);
  r.aut.set_initial(0);
  for (unsigned s = 0; s < n; ++s) {
    unsigned ne = pick(rng) % 4;
    for (unsigned k = 0; k < ne; ++k) {
      Dnf f;
      unsigned ncubes = 1 + pick(rng) % 2;
      for (unsigned c = 0; c < ncubes; ++c) {
        Cube cube;
        for (std::size_t p = 0; p < r.props.size(); ++p) {
          int x = pick(rng) % 5;
          if (x == 0) cube.push_back({p, true});
          else if (x == 1) cube.push_back({p, false});
        }
        // Globals appear positively mostly, sometimes negatively (then dead under G).
        for (Lit& l : cube)
          if (std::find(r.glob.begin(), r.glob.end(), l.prop) != r.glob.end() && pick(rng) % 4)
            l.positive = true;
        f.push_back(cube);
      }
      bdd b = bddfalse;
      for (const Cube& c : f) {
        bdd cb = bddtrue;
        for (const Lit& l : c) cb &= l.positive ? d->literal(r.props[l.prop]) : !d->literal(r.props[l.prop]);
        b |= cb;
      }
      automata::AccMarks acc = nacc ? static_cast<automata::AccMarks>(pick(rng)) & r.aut.all_acc() : 0;
      r.aut.new_edge(s, pick(rng) % n, b, acc);
      r.guard.push_back(f);
    }
  }
  return r;
}

/// Valuation of all props from observation bits, controller bits, G = 1.
inline std::vector<bool> valuation(const RandomAut& r, std::uint32_t o, std::uint32_t c) {
  std::vector<bool> v(r.props.size(), true);
  for (std::size_t i = 0; i < r.obs.size(); ++i) v[r.obs[i]] = o >> i & 1u;
  for (std::size_t i = 0; i < r.ctrl.size(); ++i) v[r.ctrl[i]] = c >> i & 1u;
  return v;
}

}  // namespace ltlc::synthesis::testing
