#pragma once
/// \file
/// The automaton type shared by the whole pipeline: index-based states and
/// edges, edges labelled by BDDs over atomic propositions (BuDDy), and
/// transition-based generalized Büchi acceptance.
///
/// Conventions (see docs/automata.md):
///  * StateId/EdgeId are dense 32-bit indices; edges are stored in one vector
///    and each state keeps the ids of its outgoing edges in insertion order,
///    so iteration order, and every artifact printed from it, is deterministic.
///  * Acceptance is Inf(0) & ... & Inf(n-1) over `num_acc_sets()` = n sets
///    of edges; n = 0 means every infinite run is accepting ("t", as for
///    safety automata).  An automaton is "state-based" when all edges leaving
///    a state carry the same marks; HOA output then uses state acceptance.
///  * Every automaton refers to a PropDict, shared between automata, that maps
///    proposition names to BDD variables and remembers each one's role.

#include <bdd.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ltlc::automata {

using StateId = std::uint32_t;
using EdgeId = std::uint32_t;
/// Bit i set = the edge belongs to acceptance set i (at most kMaxAccSets sets: fam_kr-n
/// n = 8 has 34 eventualities while it is built, 1 set once simplified).
using AccMarks = std::uint64_t;
inline constexpr unsigned kMaxAccSets = 64;

/// Role of an atomic proposition (paper Sec. II: P = O ⊎ C ⊎ {G}).
enum class ApRole : std::uint8_t {
  Unspecified,  ///< plain LTL use: no role declared
  Observation,  ///< uncontrollable: chosen by the environment
  Controller,   ///< controllable: chosen by ltlc
  Global,       ///< the global controller predicate, always true
};
const char* to_string(ApRole r);

/// Initialises BuDDy once per process (idempotent).  BuDDy errors are turned
/// into exceptions of type BddError.  Called by PropDict's constructor.  The
/// node table starts at kInitialBddNodes nodes (or at the number in the
/// environment variable LTLC_BDD_INITIAL_NODES, 3 to 2^24, for tests) and
/// grows with the work.
void ensure_bdd_initialized();
inline constexpr int kInitialBddNodes = 2039;

/// BuDDy variables 0 .. kStateVarBlock-1, the top of the variable order, are
/// reserved for the state bits of symbolic games (synthesis/gr1.cpp, Note
/// [state variables]); every proposition's variable comes after them.
/// BuDDy never reorders here, so a variable's number is its level, and a
/// relation over state bits and propositions branches on the state first
/// whichever was created first (docs/synthesis.md, "Game mode").
inline constexpr int kStateVarBlock = 128;

/// Variable `i` (0 <= i < kStateVarBlock) of the reserved block.
int state_block_var(int i);

namespace detail {
/// Caps BuDDy's node table for the life of the scope (bdd_setmaxnodenum), then restores
/// the cap it found.  Growth beyond the cap ends the operation with a BddError.  The cap
/// is at least the table's size + 1 (BuDDy refuses a cap at or below its size, with an
/// error); with keep_tighter, an enclosing cap that is already tighter stays.  The
/// restored cap is likewise at least the table's size + 1: a variable extension lifts
/// every cap (ensure_vars in automaton.cpp), so the table may have grown past it.
class BddNodeCapScope {
 public:
  explicit BddNodeCapScope(std::size_t nodes, bool keep_tighter = false);
  ~BddNodeCapScope();
  BddNodeCapScope(const BddNodeCapScope&) = delete;
  BddNodeCapScope& operator=(const BddNodeCapScope&) = delete;

 private:
  int previous_;
};

/// Sets BuDDy's node cap to max(nodes, table size + 1) (0: no cap) and returns the
/// previous cap.
int set_bdd_node_cap(std::size_t nodes);

/// Zeroes BuDDy's reference stack (Note [reference stack] in automaton.cpp); done after
/// every change of the number of variables made here.
void clear_bdd_reference_stack();
}  // namespace detail

class BddError : public std::exception {
 public:
  explicit BddError(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  std::string what_;
};

/// Atomic propositions: name <-> BDD variable, plus the role of each.
/// Proposition indices (0, 1, ...) are dense and ordered by registration;
/// the BDD variable of a proposition is `var(index)`.
class PropDict {
 public:
  PropDict();
  /// A copy shares the variables (the same propositions); the variables of a dictionary
  /// return to the proposition block when its last copy is destroyed, and later
  /// dictionaries reuse them (Note [proposition block] in automaton.cpp).
  PropDict(const PropDict& other);
  PropDict& operator=(const PropDict& other);
  ~PropDict();
  /// Index of `name`, registering it (with `role`) if new.  If the name
  /// exists with role Unspecified and a role is given, the role is set.
  std::size_t intern(std::string_view name, ApRole role = ApRole::Unspecified);
  std::optional<std::size_t> find(std::string_view name) const;
  std::size_t size() const { return names_.size(); }
  const std::string& name(std::size_t index) const { return names_[index]; }
  ApRole role(std::size_t index) const { return roles_[index]; }
  void set_role(std::size_t index, ApRole r) { roles_[index] = r; }
  /// BDD variable number of proposition `index`.
  int var(std::size_t index) const { return vars_[index]; }
  /// Proposition index of BDD variable `v`, if it belongs to this dictionary.
  std::optional<std::size_t> index_of_var(int v) const;
  /// The BDD of the proposition (a single positive literal).
  bdd literal(std::size_t index) const;
  bdd literal(std::string_view name);
  /// Conjunction of the variables of all propositions with role `r` (a BDD
  /// variable set for bdd_exist / bdd_forall).
  bdd varset(ApRole r) const;
  /// Conjunction of the variables of the given propositions.
  bdd varset(std::span<const std::size_t> indices) const;

 private:
  std::vector<std::string> names_;
  std::vector<ApRole> roles_;
  std::vector<int> vars_;
};

struct Edge {
  StateId src = 0;
  StateId dst = 0;
  bdd cond;          ///< guard over the automaton's propositions
  AccMarks acc = 0;  ///< acceptance sets this edge belongs to
};

/// A transition-based generalized Büchi automaton (TGBA).
class Automaton {
 public:
  explicit Automaton(std::shared_ptr<PropDict> dict);

  const std::shared_ptr<PropDict>& dict() const { return dict_; }
  PropDict& props() const { return *dict_; }

  // ---- states and edges ----
  StateId new_state();
  /// Adds `n` states and returns the first id.
  StateId new_states(std::size_t n);
  EdgeId new_edge(StateId src, StateId dst, bdd cond, AccMarks acc = 0);
  std::size_t num_states() const { return out_.size(); }
  std::size_t num_edges() const { return edges_.size(); }
  const Edge& edge(EdgeId e) const { return edges_[e]; }
  Edge& edge(EdgeId e) { return edges_[e]; }
  const std::vector<Edge>& edges() const { return edges_; }
  /// Ids of the edges leaving `s`, in insertion order.
  std::span<const EdgeId> out(StateId s) const { return out_[s]; }

  /// Keeps the edges for which `keep(edge)` is true (and, unless false is
  /// passed, drops edges whose guard is bddfalse); edge ids are renumbered
  /// densely in their previous order.
  template <typename Pred>
  void retain_edges(Pred keep, bool drop_false = true);

  // ---- initial states ----
  /// Most automata have one initial state; HOA allows several.
  const std::vector<StateId>& initial_states() const { return initial_; }
  void set_initial(StateId s) { initial_ = {s}; }
  void add_initial(StateId s);
  StateId initial() const { return initial_.empty() ? 0 : initial_.front(); }

  // ---- acceptance ----
  unsigned num_acc_sets() const { return num_acc_sets_; }
  void set_num_acc_sets(unsigned n);
  AccMarks all_acc() const {
    return num_acc_sets_ >= kMaxAccSets ? ~AccMarks{0} : ((AccMarks{1} << num_acc_sets_) - 1);
  }
  /// True if all edges leaving each state carry the same marks.
  bool is_state_based() const;
  /// When set, printers prefer state-based acceptance (HOA `state-acc`).
  bool prefer_state_acc = false;

  // ---- atomic propositions ----
  /// The propositions this automaton talks about (indices into dict(), in
  /// HOA `AP:` order).  Guards only use these.
  const std::vector<std::size_t>& aps() const { return aps_; }
  /// Registers a proposition with the automaton (idempotent) and returns its
  /// position in aps().
  std::size_t add_ap(std::size_t dict_index);
  std::size_t add_ap(std::string_view name) { return add_ap(dict_->intern(name)); }
  /// Conjunction of the BDD variables of aps() (for bdd_exist, satcount).
  bdd ap_varset() const;

  // ---- names (optional, for printing) ----
  /// One name per state or empty; e.g. the formula a tableau state stands for.
  std::vector<std::string> state_names;
  std::string name;  ///< HOA `name:` (usually the formula)

  // ---- properties (computed, not cached) ----
  /// Guards of each state's edges are pairwise disjoint and one initial state.
  bool is_deterministic() const;
  /// Every state has, for every letter, some edge.
  bool is_complete() const;

 private:
  std::shared_ptr<PropDict> dict_;
  std::vector<Edge> edges_;
  std::vector<std::vector<EdgeId>> out_;
  std::vector<StateId> initial_;
  unsigned num_acc_sets_ = 0;
  std::vector<std::size_t> aps_;
};

/// Textual form of a guard over the automaton's propositions, as a sum of
/// products in Spot/HOA-like syntax with proposition names ("a & !b | c"),
/// printed as `true`/`false` for the constants.  Deterministic.
std::string guard_to_string(const Automaton& aut, const bdd& guard);
std::string guard_to_string(const PropDict& dict, const bdd& guard);

/// States reachable from the initial states (BFS order from the first
/// initial state).
std::vector<StateId> reachable_states(const Automaton& aut);

/// A copy of `aut` restricted to the states for which keep[s] is true,
/// renumbered in increasing old id; `old_of_new` (if given) receives, for
/// each new state, its old id.  Edges into removed states are dropped.
Automaton restrict_states(const Automaton& aut, const std::vector<bool>& keep,
                          std::vector<StateId>* old_of_new = nullptr);

/// Removes unreachable states and renumbers the rest in BFS order from the
/// initial state(s), which makes the numbering canonical for a given graph.
Automaton canonicalize(const Automaton& aut);

// ---------------------------------------------------------------------------

template <typename Pred>
void Automaton::retain_edges(Pred keep, bool drop_false) {
  std::vector<Edge> kept;
  kept.reserve(edges_.size());
  for (auto& o : out_) o.clear();
  for (Edge& e : edges_) {
    if (drop_false && e.cond == bddfalse) continue;
    if (!keep(static_cast<const Edge&>(e))) continue;
    out_[e.src].push_back(static_cast<EdgeId>(kept.size()));
    kept.push_back(std::move(e));
  }
  edges_ = std::move(kept);
}

}  // namespace ltlc::automata
