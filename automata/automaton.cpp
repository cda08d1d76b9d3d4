#include "automata/automaton.h"

#include "automata/bdd_partition.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace ltlc::automata {

const char* to_string(ApRole r) {
  switch (r) {
    case ApRole::Unspecified:
      return "unspecified";
    case ApRole::Observation:
      return "observation";
    case ApRole::Controller:
      return "controller";
    case ApRole::Global:
      return "global";
  }
  return "unspecified";
}

namespace {

void bdd_error_handler(int code) {
  throw BddError(std::string("BDD package error: ") + bdd_errstring(code));
}

void quiet_gbc(int, bddGbcStat*) {}

}  // namespace

extern "C" {
extern int* bddrefstack;     // BuDDy's reference stack (kernel.c)
extern int* bddrefstacktop;  // and its top
int bdd_noderesize(int rehash);  // BuDDy's table growth (kernel.c; not in bdd.h)
}

// Note [reference stack]:
// BuDDy keeps the results of unfinished recursive operations on its reference stack, which
// the garbage collection marks from, and pushes them with `*(bddrefstacktop++) = f(...)`.
// C leaves the order of the increment and the call unspecified, and Debian's build of
// BuDDy 2.4 does the increment first: while the recursive call runs, the slot it will
// fill is already on the stack, holding whatever the memory held.  A collection inside
// that call marks from the stale value.  A value left there by an earlier push is a node
// index that existed (the table never shrinks), so marking it only keeps a node one
// collection longer; but bdd_setvarnum allocates a new stack each time the variables are
// extended, and a fresh allocation holds anything (seen: 32 767 in a table of 4 073
// nodes, and a crash in bdd_gbc).  bdd_setvarnum itself pushes that way around the
// bdd_makenode of each new variable, so a collection there marks from the new stack's
// first slot before anything is written to it: ensure_vars makes sure the table has a
// free node for every node the extension makes, so that no collection happens inside
// it, and the stack is cleared after every extension: 0 is the constant false, which
// marking skips.  Its size is the one bdd_setvarnum allocates.
void detail::clear_bdd_reference_stack() {
  if (bddrefstack != nullptr) std::fill_n(bddrefstack, 2 * bdd_varnum() + 4, 0);
}

void ensure_bdd_initialized() {
  static bool done = [] {
    if (!bdd_isrunning()) {
      // Start small and grow with the work: bdd_init writes every node and
      // every cache entry, so a table sized for the largest job costs a
      // small formula more than its whole translation (2^18 nodes and six
      // 2^18-entry caches were 40 MiB of page faults and ~60 ms per
      // process; 8191 nodes and six caches of 2047 entries were still 100
      // of the 290 page faults of `ltlc translate -f p`).  BuDDy doubles
      // the node table whenever a garbage collection frees less than
      // minfreenodes percent, and with a cache ratio the operation caches
      // grow with it (one cache entry per four nodes: the subset
      // construction and the tableau are cache-bound).  The caches are
      // created at a token size because bdd_setcacheratio sizes them
      // anew at once.  The sizes are primes, which BuDDy otherwise
      // searches for (its Miller-Rabin test was a tenth of the start-up).
      // Results do not depend on the sizes, only the time does; the test
      // `automata/small_bdd_table` translates the benchmark formulas from
      // a 131-node table (collections and resizes inside nearly every
      // operation) and compares with the default.
      int nodes = kInitialBddNodes;
      if (const char* env = std::getenv("LTLC_BDD_INITIAL_NODES")) {
        long n = std::strtol(env, nullptr, 10);
        if (n >= 3 && n <= (1L << 24)) nodes = static_cast<int>(n);
      }
      bdd_init(nodes, 3);
      bdd_setcacheratio(4);
      bdd_setmaxincrease(1 << 22);
      bdd_setvarnum(8);
    }
    detail::clear_bdd_reference_stack();  // Note [reference stack]
    bdd_error_hook(bdd_error_handler);
    bdd_gbc_hook(quiet_gbc);
    return true;
  }();
  (void)done;
}

namespace {
int node_cap_for(std::size_t nodes) {
  constexpr std::size_t kLargest = std::size_t{1} << 30;
  return static_cast<int>(
      std::min(std::max(nodes, static_cast<std::size_t>(bdd_getallocnum()) + 1), kLargest));
}
}  // namespace

int detail::set_bdd_node_cap(std::size_t nodes) {
  ensure_bdd_initialized();
  return bdd_setmaxnodenum(nodes == 0 ? 0 : node_cap_for(nodes));
}

detail::BddNodeCapScope::BddNodeCapScope(std::size_t nodes, bool keep_tighter) {
  ensure_bdd_initialized();
  const int cap = node_cap_for(nodes);
  previous_ = bdd_setmaxnodenum(cap);
  if (keep_tighter && previous_ > 0 && previous_ < cap)
    set_bdd_node_cap(static_cast<std::size_t>(previous_));
}

detail::BddNodeCapScope::~BddNodeCapScope() {
  set_bdd_node_cap(previous_ < 0 ? 0 : static_cast<std::size_t>(previous_));
}

// Variables are taken from a process-wide counter so that several
// dictionaries never share a BDD variable.  The counter starts after the
// reserved block of state variables: the block must be above every
// proposition, and a proposition may be created before any game is solved
// (ltlc compile parses the spec first), so the block cannot be allocated on
// demand.  Nothing here reorders BuDDy's variables, so a variable's number is
// its level everywhere (code walking BDDs compares numbers); the fixed block
// costs 256 nodes (BuDDy's two literals per variable) once.
//
// The scratch variables (bdd_partition.h) have their own region below the
// propositions, for the same reason: the subset construction and the letter
// partition branch on the letter first and keep one cofactor over scratch
// variables per letter class; with scratch variables above some proposition
// the BDDs of a state's edges grow with the number of destination subsets
// instead (a relation sum_d m_d & x_d over disjoint guards m_d has 2k nodes
// with the k scratch variables x_d below, 2^k above).  Taken from one
// counter, scratch variables created before a proposition (ltlc run: the
// compile's translation, then the checker's letters) sat above it, and the
// checker's subset construction was several times slower than in a process
// that had created its propositions first.
//
// Note [proposition block]:
// The block between the state variables and the scratch region starts at
// detail::kInitialPropositionBlock variables.  When a proposition finds it full and no
// scratch variable has been created below it, the block doubles in place (the scratch
// region starts lower).  When scratch variables exist below it, a new block twice as
// large starts after them, with a new scratch region after it, and the scratch pool
// takes its variables from the new region from the next outermost detail::ScratchScope
// on (the old scratch variables stay, unused; Note [scratch variables] in
// bdd_partition.cpp).  So every proposition is above every scratch variable in use,
// whatever the order of creation, and the relative order of the variables a
// translation uses is the one a fixed block gives.  A fixed block of 1 024 made BuDDy
// create 1 153 variables, and collect and double its node table, in every process: half
// of the instructions of `ltlc translate -f p`.
//
// Nothing here reorders BuDDy's variables: numbers stay levels (code walking BDDs
// compares numbers).  Moving new variables up with bdd_setvarorder was tried and
// crashed in bdd_gbc from small tables (the cause was not pinned down), and BuDDy 2.4's
// reordering has hazards for BDDs in use: it skips rewriting the nodes of two adjacent
// variables that its interaction matrix says no BDD uses together, and it fills that
// matrix root by root in node-table order, where a referenced node met first as the
// child of an earlier root contributes only what the matrix already holds for its
// variable (so a BDD can be recorded as independent of variables it uses); it leaves
// the reference counts it added to roots that are children of other roots (a leak);
// and its dependencies cost the square of the number of variables per root.
//
// A process that translates many formulas one after the other (ltlc translate -F, a
// test binary) creates more propositions over its life than a block holds, but few at
// any one time.  So the variables of a dictionary go back to the blocks when its last
// copy is destroyed (no automaton refers to it then: each holds its dictionary), and a
// new proposition takes the lowest free variable above the dictionary's previous one,
// so that a dictionary's variables still increase in the order of its propositions.
// BuDDy's nodes and caches stay valid across a reuse: a node names a variable, not a
// proposition, and a BDD of a dead dictionary is not used with a new one.
namespace {
int next_bdd_var = kStateVarBlock;  // the next variable of the current block
int block_size = detail::kInitialPropositionBlock;
int block_end = kStateVarBlock + block_size;  // the end of the current block
int scratch_start = block_end;                // the current scratch region
int next_low_var = scratch_start;
// Free variables of the blocks, and the number of dictionaries holding each allocated
// proposition variable (copies share them).  Never destroyed: a dictionary in a static
// object may be destroyed after them at exit.
std::set<int>& free_prop_vars() {
  static auto* s = new std::set<int>;
  return *s;
}
std::unordered_map<int, unsigned>& prop_var_holders() {
  static auto* m = new std::unordered_map<int, unsigned>;
  return *m;
}

// Creates BuDDy's variables up to v, a quarter more at a time so that a process
// creating many scratch variables extends the table a logarithmic number of times
// (each extension reallocates BuDDy's per-variable arrays).
//
// The extension runs without a node cap: BuDDy makes two nodes per new variable, and
// an error there (the hook throws) leaves it half done, with the variable count raised
// but the constants' level, the operator tables and the pair tables still sized for
// the old count (bdd_setvarnum), which later operations overrun.
void ensure_vars(int v) {
  ensure_bdd_initialized();
  if (v < bdd_varnum()) return;
  const int count = std::max(v + 1 - bdd_varnum(), bdd_varnum() / 4);
  const int cap = bdd_setmaxnodenum(0);
  // Two nodes per new variable, all from the free list (Note [reference stack]).
  const int needed = 2 * count + 2;
  if (bdd_getallocnum() - bdd_getnodenum() < needed) {
    bddrefstacktop = bddrefstack;  // no BuDDy operation is running here
    bdd_gbc();
    while (bdd_getallocnum() - bdd_getnodenum() < needed)
      if (bdd_noderesize(1) != 0) break;
  }
  bdd_extvarnum(count);
  detail::clear_bdd_reference_stack();  // Note [reference stack]
  detail::set_bdd_node_cap(cap < 0 ? 0 : static_cast<std::size_t>(cap));
}

// A variable above `after` (the dictionary's last one, or -1).
int allocate_var(int after) {
  std::set<int>& free = free_prop_vars();
  int v;
  if (auto it = free.upper_bound(after); it != free.end()) {
    v = *it;
    free.erase(it);
  } else {
    if (next_bdd_var >= block_end) {
      block_size *= 2;
      if (next_low_var > scratch_start) {
        // Scratch variables below the block: a new block after them.
        next_bdd_var = next_low_var;
        detail::retire_scratch_pool();
      }
      block_end = next_bdd_var + block_size;
      scratch_start = next_low_var = block_end;
    }
    v = next_bdd_var++;
  }
  ensure_vars(v);
  prop_var_holders()[v] = 1;
  return v;
}

void hold_vars(const std::vector<int>& vars) {
  for (int v : vars) ++prop_var_holders()[v];
}

void release_vars(const std::vector<int>& vars) {
  auto& holders = prop_var_holders();
  for (int v : vars) {
    auto it = holders.find(v);
    if (it == holders.end() || --it->second > 0) continue;
    holders.erase(it);
    free_prop_vars().insert(v);
  }
}
}  // namespace

std::size_t detail::free_proposition_vars() { return free_prop_vars().size(); }

int detail::scratch_var_base() { return scratch_start; }

int detail::proposition_var_end() { return next_bdd_var; }

int detail::allocate_low_var() {
  int v = next_low_var++;
  ensure_vars(v);
  return v;
}

int state_block_var(int i) {
  if (i < 0 || i >= kStateVarBlock) throw std::out_of_range("state_block_var: outside the block");
  ensure_vars(kStateVarBlock - 1);
  return i;
}

PropDict::PropDict() { ensure_bdd_initialized(); }

PropDict::PropDict(const PropDict& other)
    : names_(other.names_), roles_(other.roles_), vars_(other.vars_) {
  hold_vars(vars_);
}

PropDict& PropDict::operator=(const PropDict& other) {
  if (this == &other) return *this;
  hold_vars(other.vars_);
  release_vars(vars_);
  names_ = other.names_;
  roles_ = other.roles_;
  vars_ = other.vars_;
  return *this;
}

PropDict::~PropDict() { release_vars(vars_); }

std::size_t PropDict::intern(std::string_view name, ApRole role) {
  if (auto i = find(name)) {
    if (roles_[*i] == ApRole::Unspecified) roles_[*i] = role;
    return *i;
  }
  names_.emplace_back(name);
  roles_.push_back(role);
  vars_.push_back(allocate_var(vars_.empty() ? kStateVarBlock - 1 : vars_.back()));
  return names_.size() - 1;
}

std::optional<std::size_t> PropDict::find(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> PropDict::index_of_var(int v) const {
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (vars_[i] == v) return i;
  return std::nullopt;
}

bdd PropDict::literal(std::size_t index) const { return bdd_ithvar(vars_.at(index)); }
bdd PropDict::literal(std::string_view name) { return literal(intern(name)); }

bdd PropDict::varset(ApRole r) const {
  bdd s = bddtrue;
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (roles_[i] == r) s &= bdd_ithvar(vars_[i]);
  return s;
}

bdd PropDict::varset(std::span<const std::size_t> indices) const {
  bdd s = bddtrue;
  for (std::size_t i : indices) s &= bdd_ithvar(vars_.at(i));
  return s;
}

// ---------------------------------------------------------------------------

Automaton::Automaton(std::shared_ptr<PropDict> dict) : dict_(std::move(dict)) {
  if (!dict_) throw std::invalid_argument("Automaton: null PropDict");
}

StateId Automaton::new_state() {
  out_.emplace_back();
  return static_cast<StateId>(out_.size() - 1);
}

StateId Automaton::new_states(std::size_t n) {
  StateId first = static_cast<StateId>(out_.size());
  out_.resize(out_.size() + n);
  return first;
}

EdgeId Automaton::new_edge(StateId src, StateId dst, bdd cond, AccMarks acc) {
  if (src >= out_.size() || dst >= out_.size())
    throw std::out_of_range("Automaton::new_edge: no such state");
  EdgeId id = static_cast<EdgeId>(edges_.size());
  edges_.push_back({src, dst, std::move(cond), acc});
  out_[src].push_back(id);
  return id;
}

void Automaton::add_initial(StateId s) {
  if (std::find(initial_.begin(), initial_.end(), s) == initial_.end()) initial_.push_back(s);
}

void Automaton::set_num_acc_sets(unsigned n) {
  if (n > kMaxAccSets) throw std::invalid_argument("Automaton: more than 32 acceptance sets");
  num_acc_sets_ = n;
}

bool Automaton::is_state_based() const {
  for (const auto& o : out_) {
    for (std::size_t i = 1; i < o.size(); ++i)
      if (edges_[o[i]].acc != edges_[o[0]].acc) return false;
  }
  return true;
}

std::size_t Automaton::add_ap(std::size_t dict_index) {
  auto it = std::find(aps_.begin(), aps_.end(), dict_index);
  if (it != aps_.end()) return static_cast<std::size_t>(it - aps_.begin());
  aps_.push_back(dict_index);
  return aps_.size() - 1;
}

bdd Automaton::ap_varset() const { return dict_->varset(aps_); }

bool Automaton::is_deterministic() const {
  if (initial_.size() > 1) return false;
  for (const auto& o : out_) {
    bdd seen = bddfalse;
    for (EdgeId e : o) {
      if ((seen & edges_[e].cond) != bddfalse) return false;
      seen |= edges_[e].cond;
    }
  }
  return true;
}

bool Automaton::is_complete() const {
  if (initial_.empty()) return false;
  for (const auto& o : out_) {
    bdd all = bddfalse;
    for (EdgeId e : o) all |= edges_[e].cond;
    if (all != bddtrue) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------

namespace {

// Enumerates the cubes of a BDD (disjoint paths) in a fixed order: low
// branch before high branch.  Each cube is a list of (var, positive).
void collect_cubes(const bdd& b, std::vector<std::pair<int, bool>>& path,
                   std::vector<std::vector<std::pair<int, bool>>>& out) {
  if (b == bddfalse) return;
  if (b == bddtrue) {
    out.push_back(path);
    return;
  }
  int v = bdd_var(b);
  path.push_back({v, false});
  collect_cubes(bdd_low(b), path, out);
  path.back().second = true;
  collect_cubes(bdd_high(b), path, out);
  path.pop_back();
}

}  // namespace

std::string guard_to_string(const PropDict& dict, const bdd& guard) {
  if (guard == bddtrue) return "true";
  if (guard == bddfalse) return "false";
  std::vector<std::pair<int, bool>> path;
  std::vector<std::vector<std::pair<int, bool>>> cubes;
  collect_cubes(guard, path, cubes);
  std::string out;
  for (std::size_t c = 0; c < cubes.size(); ++c) {
    if (c) out += " | ";
    // Literals of a cube ordered by proposition index for readability.
    std::vector<std::pair<std::size_t, bool>> lits;
    for (auto [v, pos] : cubes[c]) {
      auto idx = dict.index_of_var(v);
      lits.push_back({idx ? *idx : static_cast<std::size_t>(v), pos});
    }
    std::sort(lits.begin(), lits.end());
    for (std::size_t i = 0; i < lits.size(); ++i) {
      if (i) out += " & ";
      if (!lits[i].second) out += "!";
      out += lits[i].first < dict.size() ? dict.name(lits[i].first)
                                         : "v" + std::to_string(lits[i].first);
    }
  }
  return out;
}

std::string guard_to_string(const Automaton& aut, const bdd& guard) {
  return guard_to_string(aut.props(), guard);
}

std::vector<StateId> reachable_states(const Automaton& aut) {
  std::vector<bool> seen(aut.num_states(), false);
  std::vector<StateId> order;
  std::deque<StateId> queue;
  for (StateId s : aut.initial_states()) {
    if (s < aut.num_states() && !seen[s]) {
      seen[s] = true;
      queue.push_back(s);
    }
  }
  while (!queue.empty()) {
    StateId s = queue.front();
    queue.pop_front();
    order.push_back(s);
    for (EdgeId e : aut.out(s)) {
      StateId d = aut.edge(e).dst;
      if (!seen[d]) {
        seen[d] = true;
        queue.push_back(d);
      }
    }
  }
  return order;
}

namespace {

Automaton rebuild(const Automaton& aut, const std::vector<StateId>& old_of_new,
                  std::vector<StateId>* out_map) {
  Automaton res(aut.dict());
  for (std::size_t ap : aut.aps()) res.add_ap(ap);
  res.set_num_acc_sets(aut.num_acc_sets());
  res.prefer_state_acc = aut.prefer_state_acc;
  res.name = aut.name;
  constexpr StateId kNone = ~StateId{0};
  std::vector<StateId> new_of_old(aut.num_states(), kNone);
  for (std::size_t i = 0; i < old_of_new.size(); ++i)
    new_of_old[old_of_new[i]] = static_cast<StateId>(i);
  res.new_states(old_of_new.size());
  if (!aut.state_names.empty()) {
    for (StateId o : old_of_new) res.state_names.push_back(aut.state_names[o]);
  }
  for (StateId s : aut.initial_states())
    if (s < new_of_old.size() && new_of_old[s] != kNone) res.add_initial(new_of_old[s]);
  for (StateId o : old_of_new) {
    for (EdgeId e : aut.out(o)) {
      const Edge& ed = aut.edge(e);
      if (new_of_old[ed.dst] == kNone) continue;
      res.new_edge(new_of_old[o], new_of_old[ed.dst], ed.cond, ed.acc);
    }
  }
  if (out_map) *out_map = old_of_new;
  return res;
}

}  // namespace

Automaton restrict_states(const Automaton& aut, const std::vector<bool>& keep,
                          std::vector<StateId>* old_of_new) {
  std::vector<StateId> order;
  for (StateId s = 0; s < aut.num_states(); ++s)
    if (s < keep.size() && keep[s]) order.push_back(s);
  return rebuild(aut, order, old_of_new);
}

Automaton canonicalize(const Automaton& aut) {
  return rebuild(aut, reachable_states(aut), nullptr);
}

}  // namespace ltlc::automata
