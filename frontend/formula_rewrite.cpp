#include "frontend/formula_rewrite.h"

#include <map>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace ltlc::ltl {

namespace {

// Note [grouping rules]:
// Each rule merges operands of one n-ary & or | that share a shape: the
// operands are put into buckets keyed by (shape, shared operand), and each
// bucket of two or more becomes one formula built from the bucket's
// remaining operands.  Operands that match no shape are kept as they are.
// The merged formula may itself match a shape of the parent (e.g. G(a&b)
// inside another &), so the node is rebuilt until it stops changing; the
// factories keep operands in canonical order, which makes the result
// independent of the operand order of the input.
enum class Shape : std::uint8_t { F, X, GF, FG, G, ULhs, URhs, WLhs, WRhs, RLhs, RRhs, MRhs };

struct Key {
  Shape shape;
  std::size_t shared;  // id of the shared operand (0 if none)
  bool operator<(const Key& o) const {
    return shape != o.shape ? shape < o.shape : shared < o.shared;
  }
};

// Shapes that an operand of | can be merged by, with the varying part.
bool or_shape(const Formula& f, Key& key, Formula& part) {
  switch (f.op()) {
    case Op::Eventually: key = {Shape::F, 0}; part = f[0]; return true;
    case Op::Next: key = {Shape::X, 0}; part = f[0]; return true;
    case Op::Always:
      if (f[0].is(Op::Eventually)) {
        key = {Shape::GF, 0};
        part = f[0][0];
        return true;
      }
      return false;
    case Op::Until: key = {Shape::ULhs, f[0].id()}; part = f[1]; return true;
    case Op::WeakUntil: key = {Shape::WLhs, f[0].id()}; part = f[1]; return true;
    case Op::Release: key = {Shape::RRhs, f[1].id()}; part = f[0]; return true;
    case Op::StrongRelease: key = {Shape::MRhs, f[1].id()}; part = f[0]; return true;
    default: return false;
  }
}

bool and_shape(const Formula& f, Key& key, Formula& part) {
  switch (f.op()) {
    case Op::Always: key = {Shape::G, 0}; part = f[0]; return true;
    case Op::Next: key = {Shape::X, 0}; part = f[0]; return true;
    case Op::Eventually:
      if (f[0].is(Op::Always)) {
        key = {Shape::FG, 0};
        part = f[0][0];
        return true;
      }
      return false;
    case Op::Until: key = {Shape::URhs, f[1].id()}; part = f[0]; return true;
    case Op::WeakUntil: key = {Shape::WRhs, f[1].id()}; part = f[0]; return true;
    case Op::Release: key = {Shape::RLhs, f[0].id()}; part = f[1]; return true;
    default: return false;
  }
}

struct Bucket {
  Formula shared;  // the common operand, if any
  std::vector<Formula> parts;
  std::vector<Formula> originals;
};

Formula rebuild(Shape s, const Formula& shared, Formula inner) {
  switch (s) {
    case Shape::F: return Formula::F(std::move(inner));
    case Shape::X: return Formula::X(std::move(inner));
    case Shape::GF: return Formula::G(Formula::F(std::move(inner)));
    case Shape::FG: return Formula::F(Formula::G(std::move(inner)));
    case Shape::G: return Formula::G(std::move(inner));
    case Shape::ULhs: return Formula::U(shared, std::move(inner));
    case Shape::URhs: return Formula::U(std::move(inner), shared);
    case Shape::WLhs: return Formula::W(shared, std::move(inner));
    case Shape::WRhs: return Formula::W(std::move(inner), shared);
    case Shape::RLhs: return Formula::R(shared, std::move(inner));
    case Shape::RRhs: return Formula::R(std::move(inner), shared);
    case Shape::MRhs: return Formula::M(std::move(inner), shared);
  }
  throw std::logic_error("reduce_basics: shape");
}

Formula shared_operand(Shape s, const Formula& f) {
  switch (s) {
    case Shape::ULhs:
    case Shape::WLhs:
    case Shape::RLhs: return f[0];
    case Shape::URhs:
    case Shape::WRhs:
    case Shape::RRhs:
    case Shape::MRhs: return f[1];
    default: return Formula::tt();
  }
}

Formula group(const Formula& f) {
  const bool is_or = f.is(Op::Or);
  std::map<Key, Bucket> buckets;
  std::vector<Formula> rest;
  for (const Formula& c : f.children()) {
    Key key{};
    Formula part;
    if (is_or ? or_shape(c, key, part) : and_shape(c, key, part)) {
      Bucket& b = buckets[key];
      if (b.originals.empty()) b.shared = shared_operand(key.shape, c);
      b.parts.push_back(part);
      b.originals.push_back(c);
    } else {
      rest.push_back(c);
    }
  }
  bool changed = false;
  for (auto& [key, b] : buckets) {
    if (b.parts.size() < 2) {
      rest.push_back(b.originals.front());
      continue;
    }
    changed = true;
    Formula inner = is_or ? Formula::Or(std::move(b.parts)) : Formula::And(std::move(b.parts));
    rest.push_back(rebuild(key.shape, b.shared, std::move(inner)));
  }
  if (!changed) return f;
  return is_or ? Formula::Or(std::move(rest)) : Formula::And(std::move(rest));
}

class Rewriter {
 public:
  Formula run(const Formula& f) {
    auto it = memo_.find(f.id());
    if (it != memo_.end()) return it->second;
    Formula r = f;
    if (f.arity() > 0) {
      std::vector<Formula> cs;
      cs.reserve(f.arity());
      for (const Formula& c : f.children()) cs.push_back(run(c));
      r = Formula::make(f.op(), std::move(cs));
      // Grouping can create new children that group again (bounded by the
      // number of operands, which shrinks at every change).
      while (r.is(Op::And) || r.is(Op::Or)) {
        Formula g = group(r);
        if (g == r) break;
        // The merged operands are themselves rewritten (e.g. the new F(a|b)
        // may contain groupable disjuncts).
        r = rewrite_children(g);
      }
    }
    keep_.push_back(f);
    memo_.emplace(f.id(), r);
    return r;
  }

 private:
  Formula rewrite_children(const Formula& f) {
    if (f.arity() == 0) return f;
    std::vector<Formula> cs;
    for (const Formula& c : f.children()) cs.push_back(run(c));
    return Formula::make(f.op(), std::move(cs));
  }
  std::unordered_map<std::size_t, Formula> memo_;
  std::vector<Formula> keep_;  // keeps memo keys alive (ids are node addresses)
};

}  // namespace

Formula reduce_basics(const Formula& nnf) {
  if (!nnf.is_nnf()) throw std::invalid_argument("reduce_basics: formula not in NNF");
  return Rewriter{}.run(nnf);
}

}  // namespace ltlc::ltl
