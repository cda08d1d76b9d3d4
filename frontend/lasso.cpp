#include "frontend/lasso.h"

#include <unordered_map>

#include "frontend/diagnostic.h"

namespace ltlc::ltl {

std::size_t Lasso::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < aps.size(); ++i)
    if (aps[i] == name) return i;
  return aps.size();
}

namespace {

// Note [lasso fixpoints]:
// On a lasso with n positions, the suffix at position i is a function of i
// only, and position n-1 is followed by position |u|.  The semantics of
// a U b is the least solution of  x_i = b_i | (a_i & x_next(i)),  the one of
// a W b the greatest solution of the same equations; dually a M b is the
// least and a R b the greatest solution of  x_i = b_i & (a_i | x_next(i)).
// Kleene iteration from false (least) or true (greatest) reaches the
// fixpoint after at most n+1 rounds; sweeping positions from n-1 down to 0
// makes one round usually enough (the prefix is acyclic).
class Evaluator {
 public:
  explicit Evaluator(const Lasso& w) : w_(w), n_(w.size()) {}

  const std::vector<bool>& eval(const Formula& f) {
    auto it = memo_.find(f);
    if (it != memo_.end()) return it->second;
    std::vector<bool> v = compute(f);
    return memo_.emplace(f, std::move(v)).first->second;
  }

 private:
  enum class Kind { UntilLike, ReleaseLike };

  std::vector<bool> fix(const std::vector<bool>& a, const std::vector<bool>& b, Kind kind,
                        bool greatest) {
    std::vector<bool> x(n_, greatest);
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t k = n_; k-- > 0;) {
        bool nx = x[w_.next(k)];
        bool v = kind == Kind::UntilLike ? (b[k] || (a[k] && nx)) : (b[k] && (a[k] || nx));
        if (v != x[k]) {
          x[k] = v;
          changed = true;
        }
      }
    }
    return x;
  }

  std::vector<bool> compute(const Formula& f) {
    std::vector<bool> r(n_, false);
    switch (f.op()) {
      case Op::False: return r;
      case Op::True: return std::vector<bool>(n_, true);
      case Op::Ap: {
        std::size_t idx = w_.index_of(f.ap_name());
        if (idx == w_.aps.size()) return r;
        for (std::size_t i = 0; i < n_; ++i) r[i] = w_.at(i)[idx];
        return r;
      }
      case Op::Not: {
        const auto& a = eval(f[0]);
        for (std::size_t i = 0; i < n_; ++i) r[i] = !a[i];
        return r;
      }
      case Op::Next: {
        const auto& a = eval(f[0]);
        for (std::size_t i = 0; i < n_; ++i) r[i] = a[w_.next(i)];
        return r;
      }
      case Op::Eventually: {
        std::vector<bool> t(n_, true);
        return fix(t, eval(f[0]), Kind::UntilLike, false);
      }
      case Op::Always: {
        std::vector<bool> fl(n_, false);
        return fix(fl, eval(f[0]), Kind::ReleaseLike, true);
      }
      case Op::And:
      case Op::Or: {
        bool is_and = f.op() == Op::And;
        r.assign(n_, is_and);
        for (const Formula& c : f.children()) {
          const auto& a = eval(c);
          for (std::size_t i = 0; i < n_; ++i) r[i] = is_and ? (r[i] && a[i]) : (r[i] || a[i]);
        }
        return r;
      }
      case Op::Xor:
      case Op::Implies:
      case Op::Equiv: {
        std::vector<bool> a = eval(f[0]);
        const auto& b = eval(f[1]);
        for (std::size_t i = 0; i < n_; ++i) {
          if (f.op() == Op::Xor) r[i] = a[i] != b[i];
          else if (f.op() == Op::Implies) r[i] = !a[i] || b[i];
          else r[i] = a[i] == b[i];
        }
        return r;
      }
      case Op::Until:
      case Op::WeakUntil:
      case Op::Release:
      case Op::StrongRelease: {
        std::vector<bool> a = eval(f[0]);
        std::vector<bool> b = eval(f[1]);
        bool until_like = f.op() == Op::Until || f.op() == Op::WeakUntil;
        bool greatest = f.op() == Op::WeakUntil || f.op() == Op::Release;
        return fix(a, b, until_like ? Kind::UntilLike : Kind::ReleaseLike, greatest);
      }
    }
    throw InvalidArgument("evaluate_positions: unknown operator");
  }

  const Lasso& w_;
  std::size_t n_;
  std::unordered_map<Formula, std::vector<bool>> memo_;
};

void check(const Lasso& w) {
  if (w.cycle.empty()) throw InvalidArgument("Lasso: the cycle must be non-empty");
  for (std::size_t i = 0; i < w.size(); ++i)
    if (w.at(i).size() != w.aps.size())
      throw InvalidArgument("Lasso: valuation " + std::to_string(i) + " has " +
                            std::to_string(w.at(i).size()) + " entries, expected " +
                            std::to_string(w.aps.size()));
}

}  // namespace

std::vector<bool> evaluate_positions(const Formula& f, const Lasso& w) {
  check(w);
  Evaluator ev(w);
  return ev.eval(f);
}

bool holds(const Formula& f, const Lasso& w) { return evaluate_positions(f, w)[0]; }

std::string to_string(const Lasso& w) {
  auto letter = [&](const Valuation& v) {
    if (w.aps.empty()) return std::string("1");
    std::string s;
    for (std::size_t i = 0; i < w.aps.size(); ++i) {
      if (i) s += "&";
      if (!v[i]) s += "!";
      s += w.aps[i];
    }
    return s;
  };
  std::string out;
  for (const auto& v : w.prefix) out += letter(v) + ";";
  out += "cycle{";
  for (std::size_t i = 0; i < w.cycle.size(); ++i) {
    if (i) out += ";";
    out += letter(w.cycle[i]);
  }
  out += "}";
  return out;
}

}  // namespace ltlc::ltl
