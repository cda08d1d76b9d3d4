#include "frontend/formula.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace ltlc::ltl {

namespace detail {

enum Prop : std::uint16_t {
  kBoolean = 1 << 0,
  kSafety = 1 << 1,
  kGuarantee = 1 << 2,
  kObligation = 1 << 3,
  kRecurrence = 1 << 4,
  kPersistence = 1 << 5,
  kNnf = 1 << 6,
  kEventual = 1 << 7,   // pure eventuality: left-append closed, F f = f
  kUniversal = 1 << 8,  // purely universal: suffix closed, G f = f
};

struct Node {
  Op op;
  std::uint16_t props = 0;
  std::uint32_t depth = 1;
  std::size_t refs = 0;
  std::size_t id = 0;
  std::size_t hash = 0;
  std::size_t size = 1;
  std::string name;
  std::vector<Formula> children;
};

struct NodeHash {
  std::size_t operator()(const Node* n) const noexcept { return n->hash; }
};
struct NodeEq {
  bool operator()(const Node* a, const Node* b) const noexcept {
    return a->op == b->op && a->name == b->name && a->children == b->children;
  }
};

struct Table {
  std::unordered_set<Node*, NodeHash, NodeEq> nodes;
  std::size_t next_id = 1;
  Node* false_node = nullptr;
  Node* true_node = nullptr;
};

// Leaked on purpose: formulas in static storage may outlive any static table.
Table& table() {
  static Table* t = new Table();
  return *t;
}

void release(Node* n) noexcept {
  if (n == nullptr) return;
  if (--n->refs == 0) {
    table().nodes.erase(n);
    delete n;  // releases the children
  }
}

}  // namespace detail

using detail::Node;

namespace {

std::size_t mix(std::size_t h, std::size_t v) {
  return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

std::uint16_t compute_props(Op op, const std::vector<Formula>& c);
std::uint16_t compute_event_univ(Op op, const std::vector<Formula>& c);

}  // namespace

class FormulaFactoryAccess {
 public:
  static Formula intern(Op op, std::string name, std::vector<Formula> children) {
    auto& t = detail::table();
    Node probe;
    probe.op = op;
    probe.name = std::move(name);
    probe.children = std::move(children);
    std::size_t h = std::hash<std::string>()(probe.name);
    h = mix(h, static_cast<std::size_t>(op));
    for (const Formula& c : probe.children) h = mix(h, c.id());
    probe.hash = h;
    auto it = t.nodes.find(&probe);
    if (it != t.nodes.end()) {
      ++(*it)->refs;
      return Formula(*it);
    }
    Node* n = new Node(std::move(probe));
    n->id = t.next_id++;
    n->refs = 1;
    std::size_t size = 1;
    std::uint32_t depth = 0;
    for (const Formula& c : n->children) {
      size = (size > std::numeric_limits<std::size_t>::max() - c.tree_size())
                 ? std::numeric_limits<std::size_t>::max()
                 : size + c.tree_size();
      depth = std::max(depth, c.depth());
    }
    n->size = size;
    n->depth = depth + 1;
    n->props = compute_props(op, n->children) | compute_event_univ(op, n->children);
    t.nodes.insert(n);
    return Formula(n);
  }
  static Node* node(const Formula& f) { return f.node_; }
};

namespace {

Formula intern(Op op, std::vector<Formula> children) {
  return FormulaFactoryAccess::intern(op, {}, std::move(children));
}

std::uint16_t all_of(const std::vector<Formula>& c, std::uint16_t mask) {
  std::uint16_t r = mask;
  for (const Formula& f : c) r &= FormulaFactoryAccess::node(f)->props;
  return r;
}

std::uint16_t p(const Formula& f) { return FormulaFactoryAccess::node(f)->props; }

// Syntactic classes of the negation of a formula with properties `x`.
std::uint16_t dual(std::uint16_t x) {
  using namespace detail;
  std::uint16_t r = x & (kBoolean | kObligation);
  if (x & kSafety) r |= kGuarantee;
  if (x & kGuarantee) r |= kSafety;
  if (x & kRecurrence) r |= kPersistence;
  if (x & kPersistence) r |= kRecurrence;
  return r;
}

// Note [syntactic classes]: the rules follow the syntactic hierarchy of
// Černá & Pelánek (2003) as Spot implements it.  The classes are closed under
// &, | and X; F adds guarantee/recurrence, G safety/persistence, and the
// binary temporal operators combine their operands' classes.  Negation, ->,
// <-> and xor are handled through the duality of the classes, which is the
// same as classifying the negation normal form.
std::uint16_t compute_props(Op op, const std::vector<Formula>& c) {
  using namespace detail;
  constexpr std::uint16_t kAll =
      kBoolean | kSafety | kGuarantee | kObligation | kRecurrence | kPersistence;
  constexpr std::uint16_t kClasses = kAll;
  switch (op) {
    case Op::False:
    case Op::True:
    case Op::Ap:
      return kAll | kNnf;
    case Op::Not: {
      std::uint16_t r = dual(p(c[0]) & kClasses);
      if (c[0].is(Op::Ap)) r |= kNnf;
      return r;
    }
    case Op::Next:
      return (p(c[0]) & (kClasses | kNnf)) & ~kBoolean;
    case Op::Eventually: {
      std::uint16_t x = p(c[0]);
      std::uint16_t r = x & kNnf;
      if (x & kGuarantee) r |= kGuarantee | kObligation | kRecurrence;
      if (x & kPersistence) r |= kPersistence;
      return r;
    }
    case Op::Always: {
      std::uint16_t x = p(c[0]);
      std::uint16_t r = x & kNnf;
      if (x & kSafety) r |= kSafety | kObligation | kPersistence;
      if (x & kRecurrence) r |= kRecurrence;
      return r;
    }
    case Op::And:
    case Op::Or:
      return all_of(c, kClasses | kNnf);
    case Op::Implies: {
      std::uint16_t a = dual(p(c[0]) & kClasses), b = p(c[1]) & kClasses;
      return a & b;
    }
    case Op::Equiv:
    case Op::Xor: {
      std::uint16_t a = p(c[0]) & kClasses, b = p(c[1]) & kClasses;
      std::uint16_t r = a & dual(a) & b & dual(b);
      return r;
    }
    case Op::Until: {
      std::uint16_t a = p(c[0]), b = p(c[1]);
      std::uint16_t r = (a & b) & kNnf;
      if ((a & kGuarantee) && (b & kGuarantee)) r |= kGuarantee;
      if ((a & kObligation) && (b & kGuarantee)) r |= kObligation;
      if ((a & kRecurrence) && (b & kGuarantee)) r |= kRecurrence;
      if ((a & kPersistence) && (b & kPersistence)) r |= kPersistence;
      return r;
    }
    case Op::StrongRelease: {
      std::uint16_t a = p(c[0]), b = p(c[1]);
      std::uint16_t r = (a & b) & kNnf;
      if ((a & kGuarantee) && (b & kGuarantee)) r |= kGuarantee;
      if ((a & kGuarantee) && (b & kObligation)) r |= kObligation;
      if ((a & kGuarantee) && (b & kRecurrence)) r |= kRecurrence;
      if ((a & kPersistence) && (b & kPersistence)) r |= kPersistence;
      return r;
    }
    case Op::WeakUntil: {
      std::uint16_t a = p(c[0]), b = p(c[1]);
      std::uint16_t r = (a & b) & kNnf;
      if ((a & kSafety) && (b & kSafety)) r |= kSafety;
      if ((a & kSafety) && (b & kObligation)) r |= kObligation;
      if ((a & kRecurrence) && (b & kRecurrence)) r |= kRecurrence;
      if ((a & kSafety) && (b & kPersistence)) r |= kPersistence;
      return r;
    }
    case Op::Release: {
      std::uint16_t a = p(c[0]), b = p(c[1]);
      std::uint16_t r = (a & b) & kNnf;
      if ((a & kSafety) && (b & kSafety)) r |= kSafety;
      if ((a & kObligation) && (b & kSafety)) r |= kObligation;
      if ((a & kRecurrence) && (b & kRecurrence)) r |= kRecurrence;
      if ((a & kPersistence) && (b & kSafety)) r |= kPersistence;
      return r;
    }
  }
  return 0;
}

// Note [eventual and universal]: the syntactic classes of pure
// eventualities (E) and purely universal formulas (U) of Etessami &
// Holzmann (CONCUR 2000), as Spot's manual gives them:
//   E ::= true | false | X E | F f | G E | E & E | E | E | !U | f U E
//         | true U f | E R E | E W E | E M E | f M true
//   U ::= true | false | X U | F U | G f | U & U | U | U | !E | U U U
//         | f R U | false R f | U W U | f W false | U M U
// (f any formula).  ->, <-> and xor are classified through their
// expansion; <-> and xor only when both operands are in both classes.
std::uint16_t compute_event_univ(Op op, const std::vector<Formula>& c) {
  using namespace detail;
  constexpr std::uint16_t kE = kEventual, kU = kUniversal, kEU = kE | kU;
  auto e = [&](std::size_t i) { return (p(c[i]) & kE) != 0; };
  auto u = [&](std::size_t i) { return (p(c[i]) & kU) != 0; };
  auto flag = [&](bool ev, bool un) {
    return static_cast<std::uint16_t>((ev ? kE : 0) | (un ? kU : 0));
  };
  switch (op) {
    case Op::False:
    case Op::True: return kEU;
    case Op::Ap: return 0;
    case Op::Not: return flag(u(0), e(0));
    case Op::Next: return p(c[0]) & kEU;
    case Op::Eventually: return flag(true, u(0));
    case Op::Always: return flag(e(0), true);
    case Op::And:
    case Op::Or: return all_of(c, kEU);
    case Op::Implies: return flag(u(0) && e(1), e(0) && u(1));
    case Op::Equiv:
    case Op::Xor: return (e(0) && u(0) && e(1) && u(1)) ? kEU : 0;
    case Op::Until: return flag(e(1) || c[0].is_true(), u(0) && u(1));
    case Op::WeakUntil: return flag(e(0) && e(1), (u(0) && u(1)) || c[1].is_false());
    case Op::Release: return flag(e(0) && e(1), u(1) || c[0].is_false());
    case Op::StrongRelease: return flag((e(0) && e(1)) || c[1].is_true(), u(0) && u(1));
  }
  return 0;
}

// Obligation, recurrence and persistence contain safety and guarantee.
std::uint16_t close_props(std::uint16_t x) {
  using namespace detail;
  if (x & (kSafety | kGuarantee)) x |= kObligation;
  if (x & kObligation) x |= kRecurrence | kPersistence;
  return x;
}

}  // namespace

// ---------------------------------------------------------------------------
// Handle plumbing.

Formula::Formula() : Formula(ff()) {}
Formula::Formula(detail::Node* n) noexcept : node_(n) {}
Formula::Formula(const Formula& other) noexcept : node_(other.node_) { ++node_->refs; }
Formula::Formula(Formula&& other) noexcept : node_(other.node_) {
  other.node_ = nullptr;
}
Formula& Formula::operator=(const Formula& other) noexcept {
  if (node_ != other.node_) {
    ++other.node_->refs;
    detail::release(node_);
    node_ = other.node_;
  }
  return *this;
}
Formula& Formula::operator=(Formula&& other) noexcept {
  if (this != &other) {
    detail::release(node_);
    node_ = other.node_;
    other.node_ = nullptr;
  }
  return *this;
}
Formula::~Formula() { detail::release(node_); }

Op Formula::op() const { return node_->op; }
const std::string& Formula::ap_name() const { return node_->name; }
std::size_t Formula::arity() const { return node_->children.size(); }
const Formula& Formula::operator[](std::size_t i) const { return node_->children[i]; }
const std::vector<Formula>& Formula::children() const { return node_->children; }
std::size_t Formula::id() const { return node_->id; }
std::size_t Formula::tree_size() const { return node_->size; }
std::uint32_t Formula::depth() const { return node_->depth; }
bool Formula::is_boolean() const { return node_->props & detail::kBoolean; }
bool Formula::is_syntactic_safety() const { return close_props(node_->props) & detail::kSafety; }
bool Formula::is_syntactic_guarantee() const {
  return close_props(node_->props) & detail::kGuarantee;
}
bool Formula::is_syntactic_obligation() const {
  return close_props(node_->props) & detail::kObligation;
}
bool Formula::is_syntactic_recurrence() const {
  return close_props(node_->props) & detail::kRecurrence;
}
bool Formula::is_syntactic_persistence() const {
  return close_props(node_->props) & detail::kPersistence;
}
bool Formula::is_nnf() const { return node_->props & detail::kNnf; }
bool Formula::is_eventual() const { return node_->props & detail::kEventual; }
bool Formula::is_universal() const { return node_->props & detail::kUniversal; }

FormulaClass Formula::syntactic_class() const {
  if (is_boolean()) return FormulaClass::Boolean;
  if (is_syntactic_safety()) return FormulaClass::Safety;
  if (is_syntactic_guarantee()) return FormulaClass::Guarantee;
  if (is_syntactic_obligation()) return FormulaClass::Obligation;
  if (is_syntactic_recurrence()) return FormulaClass::Recurrence;
  if (is_syntactic_persistence()) return FormulaClass::Persistence;
  return FormulaClass::Reactivity;
}

std::size_t Formula::live_nodes() { return detail::table().nodes.size(); }

std::vector<std::string> Formula::atomic_propositions() const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  std::vector<const Formula*> stack{this};
  std::unordered_set<std::size_t> visited;
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (!visited.insert(f->id()).second) continue;
    if (f->is(Op::Ap)) {
      if (seen.insert(f->ap_name()).second) out.push_back(f->ap_name());
      continue;
    }
    for (auto it = f->children().rbegin(); it != f->children().rend(); ++it) stack.push_back(&*it);
  }
  return out;
}

const char* op_symbol(Op op) {
  switch (op) {
    case Op::False: return "false";
    case Op::True: return "true";
    case Op::Ap: return "ap";
    case Op::Not: return "!";
    case Op::Next: return "X";
    case Op::Eventually: return "F";
    case Op::Always: return "G";
    case Op::And: return "&";
    case Op::Or: return "|";
    case Op::Xor: return "xor";
    case Op::Implies: return "->";
    case Op::Equiv: return "<->";
    case Op::Until: return "U";
    case Op::WeakUntil: return "W";
    case Op::Release: return "R";
    case Op::StrongRelease: return "M";
  }
  return "?";
}

bool is_binary(Op op) {
  switch (op) {
    case Op::Xor:
    case Op::Implies:
    case Op::Equiv:
    case Op::Until:
    case Op::WeakUntil:
    case Op::Release:
    case Op::StrongRelease:
      return true;
    default:
      return false;
  }
}

bool is_unary(Op op) {
  return op == Op::Not || op == Op::Next || op == Op::Eventually || op == Op::Always;
}

const char* to_string(FormulaClass c) {
  switch (c) {
    case FormulaClass::Boolean: return "boolean";
    case FormulaClass::Safety: return "safety";
    case FormulaClass::Guarantee: return "guarantee";
    case FormulaClass::Obligation: return "obligation";
    case FormulaClass::Recurrence: return "recurrence";
    case FormulaClass::Persistence: return "persistence";
    case FormulaClass::Reactivity: return "reactivity";
  }
  return "reactivity";
}

int compare(const Formula& a, const Formula& b) {
  if (a == b) return 0;
  if (a.op() != b.op()) return a.op() < b.op() ? -1 : 1;
  if (a.is(Op::Ap)) return a.ap_name() < b.ap_name() ? -1 : 1;
  std::size_t n = std::min(a.arity(), b.arity());
  for (std::size_t i = 0; i < n; ++i) {
    int c = compare(a[i], b[i]);
    if (c != 0) return c;
  }
  if (a.arity() != b.arity()) return a.arity() < b.arity() ? -1 : 1;
  return 0;  // unreachable for distinct hash-consed nodes
}

bool operator<(const Formula& a, const Formula& b) { return compare(a, b) < 0; }

// ---------------------------------------------------------------------------
// Factories with the trivial identities (docs/semantics.md, "Simplification on
// construction").

Formula Formula::tt() {
  auto& t = detail::table();
  if (t.true_node == nullptr) {
    Formula f = FormulaFactoryAccess::intern(Op::True, {}, {});
    t.true_node = FormulaFactoryAccess::node(f);
    ++t.true_node->refs;  // pinned forever
  }
  ++t.true_node->refs;
  return Formula(t.true_node);
}

Formula Formula::ff() {
  auto& t = detail::table();
  if (t.false_node == nullptr) {
    Formula f = FormulaFactoryAccess::intern(Op::False, {}, {});
    t.false_node = FormulaFactoryAccess::node(f);
    ++t.false_node->refs;
  }
  ++t.false_node->refs;
  return Formula(t.false_node);
}

Formula Formula::ap(std::string_view name) {
  return FormulaFactoryAccess::intern(Op::Ap, std::string(name), {});
}

Formula Formula::unop(Op op, Formula f) {
  switch (op) {
    case Op::Not:
      if (f.is_true()) return ff();
      if (f.is_false()) return tt();
      if (f.is(Op::Not)) return f[0];
      break;
    case Op::Next:
      if (f.is_constant()) return f;
      break;
    case Op::Eventually:
      if (f.is_constant() || f.is(Op::Eventually)) return f;
      break;
    case Op::Always:
      if (f.is_constant() || f.is(Op::Always)) return f;
      break;
    default:
      throw std::invalid_argument("Formula::unop: not a unary operator");
  }
  return intern(op, {std::move(f)});
}

Formula Formula::multop(Op op, std::vector<Formula> children) {
  if (op != Op::And && op != Op::Or) throw std::invalid_argument("Formula::multop: not & or |");
  const bool is_and = op == Op::And;
  std::vector<Formula> flat;
  flat.reserve(children.size());
  for (Formula& c : children) {
    if (c.is(op)) {
      flat.insert(flat.end(), c.children().begin(), c.children().end());
    } else if (is_and ? c.is_true() : c.is_false()) {
      continue;  // neutral element
    } else if (is_and ? c.is_false() : c.is_true()) {
      return c;  // absorbing element
    } else {
      flat.push_back(std::move(c));
    }
  }
  std::sort(flat.begin(), flat.end());
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  // f & !f = false, f | !f = true.
  for (const Formula& c : flat) {
    if (c.is(Op::Not) && std::binary_search(flat.begin(), flat.end(), c[0])) {
      return constant(!is_and);
    }
  }
  if (flat.empty()) return constant(is_and);
  if (flat.size() == 1) return flat[0];
  return intern(op, std::move(flat));
}

Formula Formula::binop(Op op, Formula a, Formula b) {
  switch (op) {
    case Op::Xor:
      if (a == b) return ff();
      if (a.is_true()) return Not(b);
      if (b.is_true()) return Not(a);
      if (a.is_false()) return b;
      if (b.is_false()) return a;
      if (b < a) std::swap(a, b);
      break;
    case Op::Equiv:
      if (a == b) return tt();
      if (a.is_true()) return b;
      if (b.is_true()) return a;
      if (a.is_false()) return Not(b);
      if (b.is_false()) return Not(a);
      if (b < a) std::swap(a, b);
      break;
    case Op::Implies:
      if (a.is_true()) return b;
      if (a.is_false() || b.is_true() || a == b) return tt();
      if (b.is_false()) return Not(a);
      break;
    case Op::Until:  // a U b
      if (b.is_constant() || a.is_false() || a == b) return b;
      if (a.is_true()) return F(b);
      break;
    case Op::WeakUntil:  // a W b
      if (b.is_true() || a.is_false() || a == b) return b;
      if (b.is_false()) return G(a);
      if (a.is_true()) return tt();
      break;
    case Op::Release:  // a R b
      if (b.is_constant() || a.is_true() || a == b) return b;
      if (a.is_false()) return G(b);
      break;
    case Op::StrongRelease:  // a M b
      if (b.is_false() || a.is_false()) return ff();
      if (a.is_true() || a == b) return b;
      if (b.is_true()) return F(a);
      break;
    default:
      throw std::invalid_argument("Formula::binop: not a binary operator");
  }
  return intern(op, {std::move(a), std::move(b)});
}

Formula Formula::make(Op op, std::vector<Formula> children) {
  switch (op) {
    case Op::False: return ff();
    case Op::True: return tt();
    case Op::Ap: throw std::invalid_argument("Formula::make: use Formula::ap for atoms");
    case Op::And:
    case Op::Or: return multop(op, std::move(children));
    default: break;
  }
  if (is_unary(op)) {
    if (children.size() != 1) throw std::invalid_argument("Formula::make: arity");
    return unop(op, std::move(children[0]));
  }
  if (children.size() != 2) throw std::invalid_argument("Formula::make: arity");
  return binop(op, std::move(children[0]), std::move(children[1]));
}

// ---------------------------------------------------------------------------

Formula map(const Formula& f, const std::function<Formula(const Formula&)>& fn) {
  if (f.arity() == 0) return fn(f);
  std::vector<Formula> cs;
  cs.reserve(f.arity());
  for (const Formula& c : f.children()) cs.push_back(map(c, fn));
  return fn(Formula::make(f.op(), std::move(cs)));
}

namespace {

// Note [memoised NNF]: the negation normal form of a formula with nested
// <-> or xor needs both polarities of each operand, so its syntax tree can be
// exponentially larger than the input.  With hash-consing it is a DAG of
// linear size, provided each (subformula, polarity) is computed once: hence
// the memo table.
struct NnfMemo {
  std::unordered_map<std::size_t, Formula> pos, neg;
  std::vector<Formula> keep_alive;  // the keys' nodes must outlive the map
};

Formula nnf(const Formula& f, bool neg, NnfMemo& memo);

Formula nnf_all(Op op, const Formula& f, bool neg, NnfMemo& memo) {
  std::vector<Formula> cs;
  cs.reserve(f.arity());
  for (const Formula& c : f.children()) cs.push_back(nnf(c, neg, memo));
  return Formula::make(op, std::move(cs));
}

Formula nnf_uncached(const Formula& f, bool neg, NnfMemo& memo) {
  switch (f.op()) {
    case Op::False:
    case Op::True:
      return Formula::constant(f.is_true() != neg);
    case Op::Ap:
      return neg ? Formula::Not(f) : f;
    case Op::Not:
      return nnf(f[0], !neg, memo);
    case Op::Next:
      return Formula::X(nnf(f[0], neg, memo));
    case Op::Eventually:
      return neg ? Formula::G(nnf(f[0], true, memo)) : Formula::F(nnf(f[0], false, memo));
    case Op::Always:
      return neg ? Formula::F(nnf(f[0], true, memo)) : Formula::G(nnf(f[0], false, memo));
    case Op::And:
      return nnf_all(neg ? Op::Or : Op::And, f, neg, memo);
    case Op::Or:
      return nnf_all(neg ? Op::And : Op::Or, f, neg, memo);
    case Op::Implies:  // a -> b = !a | b
      return neg ? Formula::And({nnf(f[0], false, memo), nnf(f[1], true, memo)})
                 : Formula::Or({nnf(f[0], true, memo), nnf(f[1], false, memo)});
    case Op::Equiv:
    case Op::Xor: {
      // a <-> b = (a & b) | (!a & !b);  a xor b = !(a <-> b).
      bool equiv = (f.op() == Op::Equiv) != neg;
      Formula a = nnf(f[0], false, memo), na = nnf(f[0], true, memo);
      Formula b = nnf(f[1], false, memo), nb = nnf(f[1], true, memo);
      if (equiv) return Formula::Or({Formula::And({a, b}), Formula::And({na, nb})});
      return Formula::Or({Formula::And({a, nb}), Formula::And({na, b})});
    }
    case Op::Until:
      return neg ? Formula::R(nnf(f[0], true, memo), nnf(f[1], true, memo))
                 : Formula::U(nnf(f[0], false, memo), nnf(f[1], false, memo));
    case Op::WeakUntil:
      return neg ? Formula::M(nnf(f[0], true, memo), nnf(f[1], true, memo))
                 : Formula::W(nnf(f[0], false, memo), nnf(f[1], false, memo));
    case Op::Release:
      return neg ? Formula::U(nnf(f[0], true, memo), nnf(f[1], true, memo))
                 : Formula::R(nnf(f[0], false, memo), nnf(f[1], false, memo));
    case Op::StrongRelease:
      return neg ? Formula::W(nnf(f[0], true, memo), nnf(f[1], true, memo))
                 : Formula::M(nnf(f[0], false, memo), nnf(f[1], false, memo));
  }
  return f;
}

Formula nnf(const Formula& f, bool neg, NnfMemo& memo) {
  if (f.arity() == 0) return nnf_uncached(f, neg, memo);
  auto& table = neg ? memo.neg : memo.pos;
  auto it = table.find(f.id());
  if (it != table.end()) return it->second;
  Formula r = nnf_uncached(f, neg, memo);
  memo.keep_alive.push_back(f);
  table.emplace(f.id(), r);
  return r;
}

}  // namespace

Formula to_nnf(const Formula& f) {
  NnfMemo memo;
  return nnf(f, false, memo);
}

bool eval_boolean(const Formula& f, const std::function<bool(const std::string&)>& value) {
  switch (f.op()) {
    case Op::False: return false;
    case Op::True: return true;
    case Op::Ap: return value(f.ap_name());
    case Op::Not: return !eval_boolean(f[0], value);
    case Op::And:
      for (const Formula& c : f.children())
        if (!eval_boolean(c, value)) return false;
      return true;
    case Op::Or:
      for (const Formula& c : f.children())
        if (eval_boolean(c, value)) return true;
      return false;
    case Op::Xor: return eval_boolean(f[0], value) != eval_boolean(f[1], value);
    case Op::Implies: return !eval_boolean(f[0], value) || eval_boolean(f[1], value);
    case Op::Equiv: return eval_boolean(f[0], value) == eval_boolean(f[1], value);
    default: throw std::invalid_argument("eval_boolean: temporal operator");
  }
}

}  // namespace ltlc::ltl
