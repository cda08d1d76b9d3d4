#pragma once
/// \file
/// Immutable, hash-consed LTL formulas.
///
/// Every formula is built through the static factories of Formula, which
/// apply the trivial identities of docs/semantics.md ("constant folding") and
/// then look the node up in one unique table: two formulas are structurally
/// equal iff they are the same node, so `==` is a pointer comparison.
/// Operands of the commutative operators (&, |, xor, <->) are kept in a
/// canonical structural order, so printing does not depend on the order in
/// which formulas happened to be built.
///
/// Nodes are reference counted and freed when the last handle goes.  The
/// library is single-threaded: formulas must not be shared between threads.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ltlc::ltl {

/// Operators; the order is also the first key of the canonical order.
enum class Op : std::uint8_t {
  False,
  True,
  Ap,
  Not,
  Next,           ///< X
  Eventually,     ///< F
  Always,         ///< G
  And,            ///< n-ary, flattened
  Or,             ///< n-ary, flattened
  Xor,            ///< binary, commutative
  Implies,        ///< ->
  Equiv,          ///< <->, binary, commutative
  Until,          ///< U (strong)
  WeakUntil,      ///< W (the paper's "unless")
  Release,        ///< R (weak)
  StrongRelease,  ///< M
};

/// Name of the operator as printed ("U", "&", ...).
const char* op_symbol(Op op);
/// True for the binary operators (Xor, Implies, Equiv, U, W, R, M).
bool is_binary(Op op);
bool is_unary(Op op);

/// Syntactic class of a formula (Manna & Pnueli hierarchy, syntactic
/// fragments as in Černá & Pelánek 2003 / Spot).  Ordered from the most
/// specific: a Boolean formula is also a safety and a guarantee formula.
enum class FormulaClass : std::uint8_t {
  Boolean,
  Safety,
  Guarantee,
  Obligation,
  Recurrence,
  Persistence,
  Reactivity,
};
const char* to_string(FormulaClass c);

namespace detail {
struct Node;
}

class Formula {
 public:
  /// A default-constructed Formula is `false`.
  Formula();
  Formula(const Formula& other) noexcept;
  Formula(Formula&& other) noexcept;
  Formula& operator=(const Formula& other) noexcept;
  Formula& operator=(Formula&& other) noexcept;
  ~Formula();

  // ---- factories (all apply the trivial identities) ----
  static Formula tt();
  static Formula ff();
  static Formula constant(bool value) { return value ? tt() : ff(); }
  static Formula ap(std::string_view name);
  static Formula unop(Op op, Formula child);
  static Formula binop(Op op, Formula lhs, Formula rhs);
  static Formula multop(Op op, std::vector<Formula> children);
  static Formula make(Op op, std::vector<Formula> children);

  static Formula Not(Formula f) { return unop(Op::Not, std::move(f)); }
  static Formula X(Formula f) { return unop(Op::Next, std::move(f)); }
  static Formula F(Formula f) { return unop(Op::Eventually, std::move(f)); }
  static Formula G(Formula f) { return unop(Op::Always, std::move(f)); }
  static Formula And(std::vector<Formula> fs) { return multop(Op::And, std::move(fs)); }
  static Formula Or(std::vector<Formula> fs) { return multop(Op::Or, std::move(fs)); }
  static Formula Xor(Formula a, Formula b) { return binop(Op::Xor, std::move(a), std::move(b)); }
  static Formula Implies(Formula a, Formula b) {
    return binop(Op::Implies, std::move(a), std::move(b));
  }
  static Formula Equiv(Formula a, Formula b) { return binop(Op::Equiv, std::move(a), std::move(b)); }
  static Formula U(Formula a, Formula b) { return binop(Op::Until, std::move(a), std::move(b)); }
  static Formula W(Formula a, Formula b) { return binop(Op::WeakUntil, std::move(a), std::move(b)); }
  static Formula R(Formula a, Formula b) { return binop(Op::Release, std::move(a), std::move(b)); }
  static Formula M(Formula a, Formula b) {
    return binop(Op::StrongRelease, std::move(a), std::move(b));
  }

  // ---- observers ----
  Op op() const;
  bool is(Op o) const { return op() == o; }
  bool is_true() const { return op() == Op::True; }
  bool is_false() const { return op() == Op::False; }
  bool is_constant() const { return is_true() || is_false(); }
  /// Name of an atomic proposition (empty for other operators).
  const std::string& ap_name() const;
  std::size_t arity() const;
  const Formula& operator[](std::size_t i) const;
  const std::vector<Formula>& children() const;
  /// Unique id of the node, stable for the node's lifetime (usable as hash).
  std::size_t id() const;
  /// Number of nodes of the syntax tree (shared subformulas counted each time), saturated.
  std::size_t tree_size() const;
  /// Height of the syntax tree (an atom has depth 1).
  std::uint32_t depth() const;

  bool is_boolean() const;
  bool is_syntactic_safety() const;
  bool is_syntactic_guarantee() const;
  bool is_syntactic_obligation() const;
  bool is_syntactic_recurrence() const;
  bool is_syntactic_persistence() const;
  /// True if no Not appears above a non-atom and no ->, <->, xor appears.
  bool is_nnf() const;
  /// Pure eventuality (left-append closed: F f has the models of f) and
  /// purely universal formula (suffix closed: G f has the models of f), by
  /// the syntactic rules of Etessami & Holzmann, CONCUR 2000 (Note
  /// [eventual and universal] in formula.cpp).  Both: "suspendable".
  bool is_eventual() const;
  bool is_universal() const;
  FormulaClass syntactic_class() const;

  /// Atomic propositions in order of first occurrence (left to right in the
  /// canonical order).
  std::vector<std::string> atomic_propositions() const;

  friend bool operator==(const Formula& a, const Formula& b) { return a.node_ == b.node_; }
  friend bool operator!=(const Formula& a, const Formula& b) { return a.node_ != b.node_; }
  /// Canonical structural order (operator, then AP name, then operands).
  friend bool operator<(const Formula& a, const Formula& b);

  /// Number of live nodes in the unique table (for tests and leak checks).
  static std::size_t live_nodes();

 private:
  explicit Formula(detail::Node* n) noexcept;  // takes one reference
  detail::Node* node_;
  friend struct detail::Node;
  friend class FormulaFactoryAccess;
};

/// Three-way structural comparison used for the canonical order.
int compare(const Formula& a, const Formula& b);

/// Negation normal form: negations only on atoms, ->, <-> and xor expanded,
/// U/R/W/M dualised.  Preserves the language exactly.
Formula to_nnf(const Formula& f);

/// Rewrites the formula bottom-up with `fn` applied to each rebuilt node.
Formula map(const Formula& f, const std::function<Formula(const Formula&)>& fn);

/// Evaluates a Boolean formula (is_boolean()) under a valuation of its APs.
bool eval_boolean(const Formula& f, const std::function<bool(const std::string&)>& value);

}  // namespace ltlc::ltl

template <>
struct std::hash<ltlc::ltl::Formula> {
  std::size_t operator()(const ltlc::ltl::Formula& f) const noexcept { return f.id(); }
};
