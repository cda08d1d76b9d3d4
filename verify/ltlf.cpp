#include "verify/ltlf.h"

#include <algorithm>
#include <functional>
#include <map>

#include "frontend/diagnostic.h"

namespace ltlc::verify {

using ltl::Formula;
using ltl::Op;

Progressor::Progressor(const Formula& f, std::vector<std::string> aps) : aps_(std::move(aps)) {
  if (aps_.size() > kMaxLetterAps) {
    throw InvalidArgument("Progressor: more than " + std::to_string(kMaxLetterAps) +
                          " propositions");
  }
  for (unsigned i = 0; i < aps_.size(); ++i) bit_of_[aps_[i]] = i;
  for (const std::string& p : f.atomic_propositions()) {
    if (!bit_of_.count(p))
      throw InvalidArgument("Progressor: proposition '" + p + "' not in the letter");
  }
  initial_ = f;
}

bool Progressor::bit(const Formula& ap, Letter a) const { return a.test(bit_of_.at(ap.ap_name())); }

Formula Progressor::progress(const Formula& psi, Letter a) {
  if (have_last_ && a == last_letter_ && psi == last_in_) return last_out_;
  if (memo_.size() > max_cache) {
    memo_.clear();
    keep_.clear();
  }
  last_out_ = prog(psi, a);
  last_in_ = psi;
  last_letter_ = a;
  have_last_ = true;
  return last_out_;
}

// Note [progression rules]: the one-step expansions are
//   f U g = g | (f & X(f U g))     f W g = g | (f & X(f W g))
//   f R g = g & (f | X(f R g))     f M g = g & (f | X(f M g))
//   F f   = f | X F f              G f   = f & X G f
// and progression replaces "now" parts by their value under the letter and
// strips one X.  The factories fold constants, so a violated obligation
// becomes `false` and a discharged one `true`.  Boolean connectives
// (including !, xor, ->, <->) commute with progression: ψ holds at k iff
// prog(ψ, a_k) holds at k+1, for LTL and for LTLf as long as position k+1
// exists.  So the formula is NOT put in negation normal form: NNF would use
// ¬X f = X ¬f, which is false in LTLf (there ¬X f is the weak next of ¬f).
Formula Progressor::prog(const Formula& psi, Letter a) {
  switch (psi.op()) {
    case Op::True:
    case Op::False:
      return psi;
    case Op::Ap:
      return Formula::constant(bit(psi, a));
    default:
      break;
  }
  Key key{psi.id(), a};
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  Formula r;
  switch (psi.op()) {
    case Op::Next:
      r = psi[0];
      break;
    case Op::Eventually:
      r = Formula::Or({prog(psi[0], a), psi});
      break;
    case Op::Always:
      r = Formula::And({prog(psi[0], a), psi});
      break;
    case Op::Until:
    case Op::WeakUntil:
      r = Formula::Or({prog(psi[1], a), Formula::And({prog(psi[0], a), psi})});
      break;
    case Op::Release:
    case Op::StrongRelease:
      r = Formula::And({prog(psi[1], a), Formula::Or({prog(psi[0], a), psi})});
      break;
    case Op::Not:
      r = Formula::Not(prog(psi[0], a));
      break;
    case Op::Xor:
      r = Formula::Xor(prog(psi[0], a), prog(psi[1], a));
      break;
    case Op::Implies:
      r = Formula::Implies(prog(psi[0], a), prog(psi[1], a));
      break;
    case Op::Equiv:
      r = Formula::Equiv(prog(psi[0], a), prog(psi[1], a));
      break;
    case Op::And:
    case Op::Or: {
      std::vector<Formula> cs;
      cs.reserve(psi.arity());
      for (const Formula& c : psi.children()) cs.push_back(prog(c, a));
      r = Formula::multop(psi.op(), std::move(cs));
      break;
    }
    default:
      throw InvalidArgument("Progressor: unexpected operator");
  }
  keep_.push_back(psi);
  memo_.emplace(key, r);
  return r;
}

bool Progressor::holds_at_last(const Formula& psi, Letter a) { return last(psi, a); }

// At the last position of a finite trace (LTLf, strong X):
//   X f = false, F f = G f = f, f U g = f R g = g, f W g = g | f, f M g = g & f.
bool Progressor::last(const Formula& psi, Letter a) {
  switch (psi.op()) {
    case Op::True:
      return true;
    case Op::False:
      return false;
    case Op::Ap:
      return bit(psi, a);
    case Op::Not:
      return !last(psi[0], a);
    case Op::Xor:
      return last(psi[0], a) != last(psi[1], a);
    case Op::Implies:
      return !last(psi[0], a) || last(psi[1], a);
    case Op::Equiv:
      return last(psi[0], a) == last(psi[1], a);
    case Op::Next:
      return false;
    case Op::Eventually:
    case Op::Always:
      return last(psi[0], a);
    case Op::Until:
    case Op::Release:
      return last(psi[1], a);
    case Op::WeakUntil:
      return last(psi[1], a) || last(psi[0], a);
    case Op::StrongRelease:
      return last(psi[1], a) && last(psi[0], a);
    case Op::And:
      return std::all_of(psi.children().begin(), psi.children().end(),
                         [&](const Formula& c) { return last(c, a); });
    case Op::Or:
      return std::any_of(psi.children().begin(), psi.children().end(),
                         [&](const Formula& c) { return last(c, a); });
    default:
      throw InvalidArgument("Progressor: unexpected operator");
  }
}

ProgressionTracker::ProgressionTracker(Progressor& p) : p_(&p), dense_(p.aps().size() <= 10) {
  cur_ = prev_ = intern(p.initial());
}

ProgressionTracker::Id ProgressionTracker::intern(const Formula& f) {
  auto [it, fresh] = id_of_.emplace(f.id(), static_cast<Id>(formulas_.size()));
  if (fresh) {
    formulas_.push_back(f);
    if (dense_)
      dense_next_.resize(dense_next_.size() + (std::size_t{1} << p_->aps().size()), kUnknown);
  }
  return it->second;
}

// Keeps the two obligations in use (a pathological formula whose progression
// never repeats must not grow the tables without bound).
void ProgressionTracker::restart() {
  Formula cur = formulas_[cur_], prev = formulas_[prev_];
  formulas_.clear();
  id_of_.clear();
  dense_next_.clear();
  sparse_next_.clear();
  prev_ = intern(prev);
  cur_ = intern(cur);
}

void ProgressionTracker::step(Letter a) {
  // The last step was a self-loop on the same letter: it is again (traces
  // repeat letters, and obligations like G f & G g loop on them).
  if (letters_ != 0 && a == last_letter_ && prev_ == cur_) {
    ++letters_;
    return;
  }
  const unsigned width = static_cast<unsigned>(p_->aps().size());
  Id next = kUnknown;
  if (dense_) {
    next = dense_next_[(std::size_t{cur_} << width) | a.w[0]];
  } else if (auto it = sparse_next_.find({cur_, a}); it != sparse_next_.end()) {
    next = it->second;
  }
  if (next == kUnknown) {
    if (formulas_.size() >= max_ids) restart();
    Formula f = p_->progress(formulas_[cur_], a);
    next = intern(f);
    if (dense_)
      dense_next_[(std::size_t{cur_} << width) | a.w[0]] = next;
    else
      sparse_next_.emplace(Key{cur_, a}, next);
  }
  prev_ = cur_;
  cur_ = next;
  last_letter_ = a;
  ++letters_;
}

bool ProgressionTracker::holds_at_end() const {
  if (letters_ == 0) throw InvalidArgument("ProgressionTracker::holds_at_end: no letter read");
  return p_->holds_at_last(formulas_[prev_], last_letter_);
}

bool ltlf_holds(const Formula& f, const std::vector<std::string>& aps,
                const std::vector<Letter>& trace) {
  if (trace.empty()) throw InvalidArgument("ltlf_holds: empty trace");
  std::map<std::string, unsigned> bit;
  for (unsigned i = 0; i < aps.size(); ++i) bit[aps[i]] = i;
  const std::size_t n = trace.size();
  // Truth vectors of every distinct subformula, computed children first.
  std::map<std::size_t, std::vector<bool>> val;
  std::function<const std::vector<bool>&(const Formula&)> eval =
      [&](const Formula& g) -> const std::vector<bool>& {
    if (auto it = val.find(g.id()); it != val.end()) return it->second;
    std::vector<bool> v(n);
    std::vector<const std::vector<bool>*> c;
    for (const Formula& ch : g.children()) c.push_back(&eval(ch));
    switch (g.op()) {
      case Op::True:
        v.assign(n, true);
        break;
      case Op::False:
        v.assign(n, false);
        break;
      case Op::Ap: {
        auto it = bit.find(g.ap_name());
        if (it == bit.end())
          throw InvalidArgument("ltlf_holds: unknown proposition '" + g.ap_name() + "'");
        for (std::size_t i = 0; i < n; ++i) v[i] = trace[i].test(it->second);
        break;
      }
      case Op::Not:
        for (std::size_t i = 0; i < n; ++i) v[i] = !(*c[0])[i];
        break;
      case Op::And:
        for (std::size_t i = 0; i < n; ++i) {
          v[i] =
              std::all_of(c.begin(), c.end(), [&](const std::vector<bool>* x) { return (*x)[i]; });
        }
        break;
      case Op::Or:
        for (std::size_t i = 0; i < n; ++i) {
          v[i] =
              std::any_of(c.begin(), c.end(), [&](const std::vector<bool>* x) { return (*x)[i]; });
        }
        break;
      case Op::Xor:
        for (std::size_t i = 0; i < n; ++i) v[i] = (*c[0])[i] != (*c[1])[i];
        break;
      case Op::Implies:
        for (std::size_t i = 0; i < n; ++i) v[i] = !(*c[0])[i] || (*c[1])[i];
        break;
      case Op::Equiv:
        for (std::size_t i = 0; i < n; ++i) v[i] = (*c[0])[i] == (*c[1])[i];
        break;
      default: {
        // Temporal operators, from the last position backwards; `after`
        // is the value at i+1 (none at the last position).
        for (std::size_t k = n; k-- > 0;) {
          bool has_next = k + 1 < n;
          bool nx = has_next && v[k + 1];
          const bool a = (*c[0])[k];
          const bool b = c.size() > 1 ? (*c[1])[k] : false;
          switch (g.op()) {
            case Op::Next:
              v[k] = has_next && (*c[0])[k + 1];
              break;
            case Op::Eventually:
              v[k] = a || nx;
              break;
            case Op::Always:
              v[k] = a && (!has_next || v[k + 1]);
              break;
            case Op::Until:
              v[k] = b || (a && nx);
              break;
            case Op::WeakUntil:
              v[k] = b || (a && (!has_next || v[k + 1]));
              break;
            case Op::Release:
              v[k] = b && (a || !has_next || v[k + 1]);
              break;
            case Op::StrongRelease:
              v[k] = b && (a || nx);
              break;
            default:
              throw InvalidArgument("ltlf_holds: unexpected operator");
          }
        }
      }
    }
    return val.emplace(g.id(), std::move(v)).first->second;
  };
  return eval(f)[0];
}

}  // namespace ltlc::verify
