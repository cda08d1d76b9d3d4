#include "verify/check.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <map>
#include <set>

#include "automata/emptiness.h"
#include "automata/translate.h"
#include "frontend/cancel.h"
#include "frontend/formula_print.h"
#include "frontend/lasso.h"
#include "verify/format.h"
#include "verify/ltlf.h"
#include "verify/monitor.h"

namespace ltlc::verify {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Satisfied:
      return "satisfied";
    case Verdict::Violated:
      return "violated";
    case Verdict::Inconclusive:
      return "inconclusive";
    case Verdict::Error:
      return "error";
    case Verdict::PresumablySatisfied:
      return "presumably-satisfied";
    case Verdict::PresumablyViolated:
      return "presumably-violated";
  }
  return "error";
}

const char* to_string(Semantics s) {
  switch (s) {
    case Semantics::Rv:
      return "rvltl";
    case Semantics::Ltl3:
      return "ltl3";
    case Semantics::Ltlf:
      return "ltlf";
  }
  return "rvltl";
}

// The budget of A_¬φ (Checker::Checker): at least this many states, or this many per state
// of A_φ.
constexpr std::size_t kNegationMinStates = 256;
constexpr std::size_t kNegationStatesPerState = 4;

struct Checker::Prepared {
  TemporalSpec spec;
  /// Letter bits of the controllers and of the observations (with roles).
  Letter controller_bits = 0, observation_bits = 0, global_bits = 0;
  bool has_roles = false;
  std::shared_ptr<automata::PropDict> dict;
  std::optional<automata::Automaton> pos_storage, neg_storage;
  const automata::Automaton* pos = nullptr;
  const automata::Automaton* neg = nullptr;
  std::vector<std::string> aps;
  std::unique_ptr<Ltl3Monitor> monitor;
  std::unique_ptr<Progressor> progressor;
  std::string error;  ///< non-empty: the property cannot be checked
};

namespace {

std::string at_step(std::uint64_t step, double time) {
  return "step " + std::to_string(step) + " (t=" + fmt(time) + ")";
}

// Note [temporal checker]: one streaming pass.  Under LTL3 each sample moves
// the monitor's macro-state; the first ⊥ is the violation (sticky: the
// checker stops looking), the first ⊤ a good prefix.  Alongside, when the
// property is a formula, formula progression keeps the residual obligation
// for the report.  Under LTLf only progression runs (Note [ltlf verdict]).
// For a lasso word the samples are also kept (a word is small) and the
// exact ω-verdict is computed at the end.
class TemporalChecker final : public PropertyChecker {
 public:
  TemporalChecker(Checker::Prepared& p, Semantics sem) : p_(p), sem_(sem) {}
  std::string name() const override { return p_.spec.name; }

  void request(std::vector<Field>& fields) override {
    idx_.clear();
    for (const std::string& a : p_.aps)
      idx_.push_back(add_field(fields, a, FieldKind::Boolean, true));
  }
  void bound(const std::vector<Field>& fields, const TraceReader& reader) override {
    for (auto& i : idx_) i = slot(fields, i);
    contiguous_ = true;
    for (std::size_t i = 0; i < idx_.size(); ++i) contiguous_ = contiguous_ && idx_[i] == i;
    loop_start_ = reader.loop_start();
    if (p_.monitor) m_ = p_.monitor->initial();
    if (p_.progressor) {
      residual_ = p_.progressor->initial();
      tracker_.emplace(*p_.progressor);
    }
    if (p_.monitor && sem_ != Semantics::Ltlf && !loop_start_) {
      Ltl3 v = p_.monitor->verdict(m_);
      if (v != Ltl3::Unknown) decide_initial(v);
    }
  }

  // The per-sample path: build the letter; a letter repeated after a step
  // that changed nothing (same macro-state, same obligation) changes nothing
  // again (traces hold their values for many samples), so only the
  // position is recorded.  Everything else is in step_letter.
  void observe(const Sample& s) override {
    Letter a = 0;
    const std::uint8_t* const bools = s.bools.data();
    const std::size_t n = idx_.size();
    if (contiguous_ && n <= 8) {
      a = pack8(bools, n);
    } else if (contiguous_) {
      for (std::size_t i = 0; i < n; ++i) a |= Letter{bools[i] != 0} << i;
    } else {
      const std::size_t* const idx = idx_.data();
      for (std::size_t i = 0; i < n; ++i) a |= Letter{bools[idx[i]] != 0} << i;
    }
    ++samples_;
    const bool repeat = a == last_.letter && unchanged_;
    last_ = {s.step, s.time, s.line, a};
    if (repeat) return;
    step_letter(s, a);
  }

  // Bit i = byte i (0 or 1, as the readers store predicates) for n <= 8
  // bytes: two overlapping loads (bytes they share are equal, so OR-ing them
  // is harmless) and one multiplication that moves byte i's low bit to bit
  // 56 + i (the partial products never overlap, so nothing carries).
  static Letter pack8(const std::uint8_t* b, std::size_t n) {
    if constexpr (std::endian::native != std::endian::little) {
      Letter a = 0;
      for (std::size_t i = 0; i < n; ++i) a |= Letter{b[i] != 0} << i;
      return a;
    }
    std::uint64_t w;
    if (n >= 4) {
      std::uint32_t lo, hi;
      std::memcpy(&lo, b, 4);
      std::memcpy(&hi, b + n - 4, 4);
      w = lo | (std::uint64_t{hi} << (8 * (n - 4)));
    } else if (n >= 2) {
      std::uint16_t lo, hi;
      std::memcpy(&lo, b, 2);
      std::memcpy(&hi, b + n - 2, 2);
      w = lo | (std::uint64_t{hi} << (8 * (n - 2)));
    } else {
      w = n ? b[0] : 0;
    }
    return ((w & 0x0101010101010101u) * 0x0102040810204080u) >> 56;
  }

  [[gnu::noinline]] void step_letter(const Sample& s, Letter a) {
    unchanged_ = false;
    if (loop_start_) {
      letters_.push_back(a);
      return;
    }
    if (decided_) return;
    if (sem_ == Semantics::Ltlf) return observe_ltlf(s, a);
    Ltl3Monitor& mon = *p_.monitor;
    Ltl3Monitor::MacroId before = m_;
    m_ = mon.step(m_, a);
    before_ = before;
    Ltl3 v = mon.verdict(m_);
    if (v == Ltl3::Bottom) {
      violation(s, before, a, tracker_ ? tracker_->current() : ltl::Formula());
      return;
    }
    unchanged_ = m_ == before && samples_ > 1;
    if (tracker_) {
      tracker_->step(a);
      unchanged_ = unchanged_ && tracker_->self_loop();
    }
    if (v == Ltl3::Top) {
      decided_ = true;
      result_.verdict = Verdict::Satisfied;
      result_.decided_at = s.step;
      result_.summary = "satisfied at " + at_step(s.step, s.time) +
                        ": a good prefix, every continuation satisfies the property";
    }
  }

  bool decided() const override { return decided_; }
  bool violated() const override { return decided_ && result_.verdict == Verdict::Violated; }

  PropertyResult finish() override {
    result_.property = name();
    if (loop_start_) return finish_lasso();
    if (sem_ == Semantics::Ltlf) return finish_ltlf();
    if (decided_) return result_;
    if (sem_ == Semantics::Rv && samples_ > 0) return finish_presumptive();
    result_.verdict = Verdict::Inconclusive;
    result_.summary = "inconclusive after " + std::to_string(samples_) +
                      " samples: no violation, but some continuation could still fail";
    add_pending();
    return result_;
  }

 private:
  // Note [presumptive verdict]: RV-LTL refines LTL3's "?" by the verdict of
  // the finite trace itself: for a formula, FLTL (Manna & Pnueli's finite
  // LTL, X strong), which is LTLf, computed as holds_at_last(ψ, a) with ψ the
  // obligation before the last letter a (Note [ltlf verdict]); so
  // G(req -> F serve) is presumably satisfied iff every req was served
  // within the trace.  An automaton given without a formula has no FLTL
  // reading; its analogue is that some run ends with an edge that carries
  // every acceptance set (Ltl3Monitor::accepting_step).
  PropertyResult finish_presumptive() {
    bool holds =
        tracker_ ? tracker_->holds_at_end() : p_.monitor->accepting_step(before_, last_.letter);
    if (holds) {
      result_.verdict = Verdict::PresumablySatisfied;
      result_.summary = "presumably satisfied after " + std::to_string(samples_) +
                        " samples: no violation, and the finite trace satisfies it (every "
                        "eventuality discharged)";
      return result_;
    }
    result_.verdict = Verdict::PresumablyViolated;
    result_.summary = "presumably violated after " + std::to_string(samples_) +
                      " samples: no violation yet, but the trace ends with an eventuality pending";
    add_pending();
    return result_;
  }

  void add_pending() {
    const Ltl3Monitor& mon = *p_.monitor;
    std::string states;
    for (automata::StateId q : mon.pos_states(m_)) {
      states += (states.empty() ? "" : ", ") + mon.state_label(q);
    }
    result_.pending.push_back("automaton state" +
                              std::string(mon.pos_states(m_).size() > 1 ? "s " : " ") + states);
    if (tracker_)
      result_.pending.push_back("residual obligation: " + ltl::to_string(tracker_->current()));
    if (!mon.top_detectable()) {
      result_.pending.push_back(
          "(without the automaton of the negation, 'satisfied' cannot be detected)");
    }
  }

  void decide_initial(Ltl3 v) {
    decided_ = true;
    result_.decided_at = std::nullopt;
    if (v == Ltl3::Bottom) {
      result_.verdict = Verdict::Violated;
      result_.summary = "violated before the first sample: the property is unsatisfiable";
      Witness w;
      w.details.push_back("no infinite word satisfies the property");
      result_.witness = w;
    } else {
      result_.verdict = Verdict::Satisfied;
      result_.summary = "satisfied before the first sample: the property is valid";
    }
  }

  void fill_letter(Witness& w, Letter a) const {
    for (std::size_t i = 0; i < p_.aps.size(); ++i) w.valuation.emplace_back(p_.aps[i], a.test(i));
  }

  void violation(const Sample& s, Ltl3Monitor::MacroId before, Letter a,
                 const ltl::Formula& residual) {
    decided_ = true;
    const Ltl3Monitor& mon = *p_.monitor;
    Witness w;
    w.step = s.step;
    w.time = s.time;
    w.line = s.line;
    for (automata::StateId q : mon.pos_states(before)) w.states.push_back(mon.state_label(q));
    fill_letter(w, a);
    for (const Ltl3Monitor::Allowed& al : mon.allowed(before)) {
      w.allowed.push_back("from " + std::to_string(al.state) + ": " + al.guard);
    }
    explain_guard(w, before, a);
    if (p_.progressor)
      w.details.push_back("obligation before this step: " + ltl::to_string(residual));
    result_.verdict = Verdict::Violated;
    result_.decided_at = s.step;
    result_.summary = "violated at " + at_step(s.step, s.time);
    if (!w.differences.empty()) {
      std::string d;
      for (const Difference& x : w.differences) {
        d += (d.empty() ? "" : ", ") + std::string("expected ") + x.predicate + "=" +
             (x.expected ? "1" : "0") + ", got " + x.predicate + "=" + (x.got ? "1" : "0");
      }
      if (w.blame == "controllers")
        d = "the controllers broke the guard: " + d;
      else if (w.blame == "global")
        d = "the global controller was off: " + d;
      else if (w.blame == "observations")
        d = "no controller vector meets an allowed guard under the observations read "
            "(the environment's move): " +
            d;
      result_.summary += ": " + d;
    }
    result_.witness = std::move(w);
  }

  // Note [blame]: with the predicates' roles known, the nearest allowed guard
  // is first sought by changing controllers only (observations and the
  // global predicate as read).  If one exists, the controller vector broke
  // the guard and the witness names those controllers.  Otherwise, if
  // switching the global predicate on (with controllers) would do, the
  // global controller was off.  Otherwise no controller vector could have
  // continued under these observations: the environment's move broke it,
  // and the nearest guard over all predicates is reported, each with its role.
  void explain_guard(Witness& w, Ltl3Monitor::MacroId before, Letter a) const {
    const Ltl3Monitor& mon = *p_.monitor;
    auto fill = [&](const std::pair<Ltl3Monitor::Allowed, NearestAssignment>& near) {
      w.nearest = near.first.guard;
      for (std::size_t b : near.second.flips) {
        bool got = a.test(b);
        w.differences.push_back({p_.aps[b], !got, got, role_of(b)});
      }
    };
    if (p_.has_roles) {
      const Letter system = p_.controller_bits | p_.global_bits;
      if (p_.controller_bits != 0)
        if (auto near = mon.nearest(before, a, p_.controller_bits)) {
          w.blame = "controllers";
          fill(*near);
          return;
        }
      if (p_.global_bits != 0)
        if (auto near = mon.nearest(before, a, system)) {
          w.blame = "global";
          fill(*near);
          return;
        }
    }
    if (auto near = mon.nearest(before, a)) {
      if (p_.has_roles) w.blame = "observations";
      fill(*near);
    }
  }

  std::string role_of(std::size_t bit) const {
    if (!p_.has_roles) return {};
    if ((p_.controller_bits >> bit) & 1) return "controller";
    if ((p_.observation_bits >> bit) & 1) return "observation";
    if ((p_.global_bits >> bit) & 1) return "global";
    return {};
  }

  // Note [ltlf verdict]: with ψ the obligation before sample k (letter a),
  // the trace ending at k satisfies φ iff holds_at_last(ψ, a), and every
  // longer trace is judged by ψ' = prog(ψ, a) on the rest.  So ψ' = false
  // and ¬holds_at_last decides "violated at k"; ψ' = false alone decides
  // "violated if the trace goes on", reported at the next sample (the
  // formula required the trace to end); ψ' = true with holds_at_last
  // decides "satisfied".  Otherwise the verdict is holds_at_last at the end.
  void observe_ltlf(const Sample& s, Letter a) {
    Progressor& pr = *p_.progressor;
    if (must_end_) {
      decided_ = true;
      Witness w;
      w.step = s.step;
      w.time = s.time;
      w.line = s.line;
      fill_letter(w, a);
      w.details.push_back("the formula required the trace to end after step " +
                          std::to_string(s.step - 1));
      result_.verdict = Verdict::Violated;
      result_.decided_at = s.step;
      result_.summary = "violated at " + at_step(s.step, s.time) + ": the trace should have ended";
      result_.witness = std::move(w);
      return;
    }
    bool ends_ok = pr.holds_at_last(residual_, a);
    ltl::Formula next = pr.progress(residual_, a);
    if (next.is_false() && !ends_ok) {
      decided_ = true;
      Witness w;
      w.step = s.step;
      w.time = s.time;
      w.line = s.line;
      fill_letter(w, a);
      w.details.push_back("obligation before this step: " + ltl::to_string(residual_));
      result_.verdict = Verdict::Violated;
      result_.decided_at = s.step;
      result_.summary =
          "violated at " + at_step(s.step, s.time) + " (no finite continuation can satisfy it)";
      result_.witness = std::move(w);
      return;
    }
    if (next.is_true() && ends_ok) {
      decided_ = true;
      result_.verdict = Verdict::Satisfied;
      result_.decided_at = s.step;
      result_.summary =
          "satisfied at " + at_step(s.step, s.time) + ": every finite continuation satisfies it";
      return;
    }
    must_end_ = next.is_false();
    last_ok_ = ends_ok;
    prev_residual_ = residual_;
    residual_ = next;
  }

  PropertyResult finish_ltlf() {
    if (decided_) return result_;
    if (samples_ == 0) {
      result_.verdict = Verdict::Inconclusive;
      result_.summary = "empty trace: LTLf is defined on non-empty traces";
      result_.pending.push_back("no samples were read");
      return result_;
    }
    if (last_ok_) {
      result_.verdict = Verdict::Satisfied;
      result_.summary = "satisfied: the finite trace of " + std::to_string(samples_) +
                        " samples is a model (LTLf)";
    } else {
      Witness w;
      w.step = last_.step;
      w.time = last_.time;
      w.line = last_.line;
      fill_letter(w, last_.letter);
      w.details.push_back("the trace ends here with an open obligation: " +
                          ltl::to_string(prev_residual_));
      result_.verdict = Verdict::Violated;
      result_.decided_at = last_.step;
      result_.summary =
          "violated at the end of the trace, " + at_step(last_.step, last_.time) + " (LTLf)";
      result_.witness = std::move(w);
    }
    return result_;
  }

  // Exact ω-verdict on u·v^ω, plus the first bad or good prefix of the
  // infinite word (the monitor's macro-state and the cycle position repeat
  // after finitely many steps, so the search terminates).
  PropertyResult finish_lasso() {
    result_.witness.reset();
    std::size_t loop = static_cast<std::size_t>(*loop_start_);
    std::size_t n = letters_.size();
    if (n == 0 || loop >= n) {
      result_.verdict = Verdict::Error;
      result_.summary = "empty cycle";
      return result_;
    }
    ltl::Lasso word;
    word.aps = p_.aps;
    for (std::size_t i = 0; i < n; ++i) {
      ltl::Valuation v(p_.aps.size());
      for (std::size_t b = 0; b < p_.aps.size(); ++b) v[b] = letters_[i].test(b);
      (i < loop ? word.prefix : word.cycle).push_back(std::move(v));
    }
    bool accepted = p_.spec.formula ? ltl::holds(*p_.spec.formula, word)
                                    : automata::accepts_lasso(*p_.pos, word);
    Ltl3Monitor& mon = *p_.monitor;
    Ltl3Monitor::MacroId m = mon.initial();
    std::set<std::pair<Ltl3Monitor::MacroId, std::size_t>> seen;
    std::optional<std::uint64_t> bad, good;
    Ltl3Monitor::MacroId bad_before = m;
    std::uint64_t k = 0;
    std::size_t pos = 0;
    for (;;) {
      if (pos >= loop && !seen.insert({m, pos}).second) break;
      Ltl3Monitor::MacroId next = mon.step(m, letters_[pos]);
      if (mon.verdict(next) == Ltl3::Bottom) {
        bad = k;
        bad_before = m;
        break;
      }
      if (mon.verdict(next) == Ltl3::Top) {
        good = k;
        break;
      }
      m = next;
      ++k;
      pos = pos + 1 < n ? pos + 1 : loop;
    }
    std::string word_text = ltl::to_string(word);
    if (accepted) {
      result_.verdict = Verdict::Satisfied;
      result_.summary = "satisfied: the lasso word u.v^w is a model (exact)";
      if (good) result_.decided_at = *good;
      return result_;
    }
    result_.verdict = Verdict::Violated;
    Witness w;
    if (bad) {
      std::size_t p = *bad < n ? static_cast<std::size_t>(*bad)
                               : loop + static_cast<std::size_t>((*bad - loop) % (n - loop));
      w.step = *bad;
      w.time = static_cast<double>(*bad);
      Letter a = letters_[p];
      for (automata::StateId q : mon.pos_states(bad_before)) w.states.push_back(mon.state_label(q));
      fill_letter(w, a);
      for (const Ltl3Monitor::Allowed& al : mon.allowed(bad_before)) {
        w.allowed.push_back("from " + std::to_string(al.state) + ": " + al.guard);
      }
      explain_guard(w, bad_before, a);
      if (p != *bad) {
        w.details.push_back("step " + std::to_string(*bad) + " is position " + std::to_string(p) +
                            " of the word (in a repetition of the cycle)");
      }
      result_.decided_at = *bad;
      result_.summary = "violated at step " + std::to_string(*bad) + " of the lasso word (exact)";
    } else {
      w.details.push_back(
          "no finite prefix is bad: the violation is in the infinite repetition of the cycle");
      result_.summary =
          "violated: the lasso word u.v^w is not a model (exact; no finite bad prefix)";
    }
    w.details.push_back("word: " + word_text);
    result_.witness = std::move(w);
    return result_;
  }

  Checker::Prepared& p_;
  Semantics sem_;
  std::vector<std::size_t> idx_;
  std::optional<std::uint64_t> loop_start_;
  std::vector<Letter> letters_;
  Ltl3Monitor::MacroId m_ = 0;
  ltl::Formula residual_, prev_residual_;
  bool decided_ = false, must_end_ = false, last_ok_ = false;
  std::uint64_t samples_ = 0;
  struct Last {
    std::uint64_t step = 0;
    double time = 0;
    std::uint64_t line = 0;
    Letter letter = 0;
  } last_;
  Ltl3Monitor::MacroId before_ = 0;  ///< the macro-state before the last letter
  bool unchanged_ = false;   ///< the last letter left macro-state and obligation as they were
  bool contiguous_ = false;  ///< the letter's predicates are Sample::bools[0 .. n)
  std::optional<ProgressionTracker> tracker_;
  PropertyResult result_;
};

PropertyResult error_result(const std::string& property, const std::string& why) {
  PropertyResult r;
  r.property = property;
  r.verdict = Verdict::Error;
  r.summary = why;
  return r;
}

}  // namespace

Checker::Checker(CheckConfig config, Diagnostics& diags) : config_(std::move(config)) {
  for (const TemporalSpec& ts : config_.temporal) {
    auto p = std::make_unique<Prepared>();
    p->spec = ts;
    if (ts.formula) {
      p->dict = config_.dict ? config_.dict : std::make_shared<automata::PropDict>();
      automata::TranslateOptions opt;
      opt.max_states = config_.max_states;
      p->aps = ts.formula->atomic_propositions();
      if (p->aps.size() > kMaxLetterAps) {
        p->error = "more than " + std::to_string(kMaxLetterAps) + " propositions";
      } else {
        // The monitor simulates subsets of the automata on the fly (monitor.h), so it needs
        // no deterministic automaton: a determinisation that multiplies the states (2^n − 1
        // for a chain of n phases, docs/check.md "Cost") is skipped, as synthesis skips it.
        opt.bound_determinization = automata::TranslateOptions::DeterminizationBound{};
        automata::TranslateResult pos = automata::translate(*ts.formula, p->dict, opt);
        std::optional<automata::TranslateResult> neg;
        if (pos.ok()) {
          // A_¬φ only serves the verdict ⊤.  Its tableau can be exponential where A_φ is
          // linear (the negation of a phase chain must guess which phase fails), so it gets
          // a budget relative to A_φ; beyond it the monitor runs without A_¬φ and reports
          // that ⊤ cannot be detected (never a wrong verdict: only ⊤ becomes ?).
          automata::TranslateOptions nopt = opt;
          nopt.max_states = std::min(
              opt.max_states,
              std::max(kNegationMinStates, kNegationStatesPerState * pos.automaton->num_states()));
          neg = automata::translate(ltl::Formula::Not(*ts.formula), p->dict, nopt);
          if (!neg->ok() && neg->status == automata::TranslateStatus::TooManyStates &&
              nopt.max_states < opt.max_states)
            neg.reset();
        }
        if (!pos.ok() || (neg && !neg->ok())) {
          const automata::TranslateResult& bad = pos.ok() ? *neg : pos;
          p->error = bad.diagnostics.empty()
                         ? std::string("translation failed: ") + automata::to_string(bad.status)
                         : bad.diagnostics.items().front().message;
        } else {
          p->pos_storage = std::move(*pos.automaton);
          p->pos = &*p->pos_storage;
          if (neg) {
            p->neg_storage = std::move(*neg->automaton);
            p->neg = &*p->neg_storage;
          }
        }
      }
      if (p->error.empty()) {
        p->monitor = std::make_unique<Ltl3Monitor>(*p->pos, p->neg, p->aps);
        p->progressor = std::make_unique<Progressor>(*ts.formula, p->aps);
      }
    } else if (ts.automaton) {
      p->pos = ts.automaton.get();
      for (std::size_t ap : p->pos->aps()) p->aps.push_back(p->pos->props().name(ap));
      if (p->aps.size() > kMaxLetterAps)
        p->error = "more than " + std::to_string(kMaxLetterAps) + " propositions";
      else
        p->monitor = std::make_unique<Ltl3Monitor>(*p->pos, nullptr, p->aps);
      if (config_.semantics == Semantics::Ltlf && p->error.empty()) {
        p->error =
            "--semantics ltlf needs a formula (an omega-automaton has no finite-trace semantics)";
      }
    } else {
      throw InvalidArgument("TemporalSpec '" + ts.name +
                            "' has neither a formula nor an automaton");
    }
    if (!ts.controllers.empty() || !ts.observations.empty()) {
      p->has_roles = true;
      for (std::size_t b = 0; b < p->aps.size(); ++b) {
        auto in = [&](const std::vector<std::string>& v) {
          return std::find(v.begin(), v.end(), p->aps[b]) != v.end();
        };
        if (in(ts.controllers))
          p->controller_bits |= Letter{1} << b;
        else if (in(ts.observations))
          p->observation_bits |= Letter{1} << b;
        else if (in(ts.globals))
          p->global_bits |= Letter{1} << b;
      }
    }
    if (!p->error.empty()) {
      diags.error("property-error", {},
                  "property '" + ts.name + "' (" + ts.source + "): " + p->error);
    }
    temporal_.push_back(std::move(p));
  }
}

Checker::~Checker() = default;

std::vector<std::string> Checker::property_names(TraceFormat format) const {
  std::vector<std::string> out;
  for (const auto& p : temporal_) out.push_back(p->spec.name);
  if (format != TraceFormat::Word) {
    for (const auto& c : physical_checkers(config_.physical)) out.push_back(c->name());
  }
  if (config_.delta) out.push_back("delta_conformance");
  if (config_.observers && format != TraceFormat::Word) out.push_back("observer_conformance");
  return out;
}

TraceResult Checker::check(TraceReader& reader) {
  TraceResult result;
  result.trace = reader.name();
  result.format = to_string(reader.format());
  result.semantics = reader.loop_start() ? "lasso" : to_string(config_.semantics);
  std::vector<std::unique_ptr<PropertyChecker>> checkers;
  std::vector<std::string> names;
  std::vector<std::size_t> failed;  // indices into names of properties that cannot run
  for (const auto& p : temporal_) {
    names.push_back(p->spec.name);
    if (p->error.empty())
      checkers.push_back(std::make_unique<TemporalChecker>(*p, config_.semantics));
    else
      checkers.push_back(nullptr);
  }
  if (reader.format() != TraceFormat::Word) {
    for (auto& c : physical_checkers(config_.physical)) {
      names.push_back(c->name());
      checkers.push_back(std::move(c));
    }
  }
  if (config_.delta) {
    names.push_back("delta_conformance");
    checkers.push_back(delta_checker(*config_.delta));
  }
  if (config_.observers && reader.format() != TraceFormat::Word) {
    names.push_back("observer_conformance");
    checkers.push_back(observer_checker(*config_.observers));
  }
  std::vector<Field> fields;
  for (auto& c : checkers) {
    if (c) c->request(fields);
  }
  if (!reader.bind(fields, result.diagnostics)) {
    result.complete = false;
    for (std::size_t i = 0; i < names.size(); ++i) {
      result.properties.push_back(
          error_result(names[i], "the trace lacks a column this property needs"));
    }
    return result;
  }
  for (auto& c : checkers) {
    if (c) c->bound(fields, reader);
  }
  // The checkers still undecided, fed every sample; a decided one leaves
  // the list (its verdict can no longer change).
  std::vector<PropertyChecker*> active;
  for (auto& c : checkers)
    if (c && !c->decided()) active.push_back(c.get());
  Sample s;
  bool stopped = false;
  if (active.empty() && !reader.loop_start()) stopped = true;
  while (!stopped && reader.next(s, result.diagnostics)) {
    if ((result.steps & 4095) == 0) check_cancel();  // rarely: rows cost nanoseconds
    ++result.steps;
    bool some_decided = false;
    for (PropertyChecker* c : active) {
      c->observe(s);
      some_decided = some_decided || c->decided();
    }
    if (config_.stop_on_violation) {
      for (auto& c : checkers)
        if (c && c->violated()) stopped = true;
      if (stopped) break;
    }
    if (some_decided) {
      std::erase_if(active, [](PropertyChecker* c) { return c->decided(); });
      if (active.empty() && !reader.loop_start()) stopped = true;
    }
  }
  if (stopped) {
    // Decided at the last sample?  Then nothing was skipped.
    Diagnostics ignored;
    Sample extra;
    if (!reader.next(extra, ignored) && !ignored.has_errors()) stopped = false;
  }
  bool read_error = result.diagnostics.has_errors();
  result.complete = !stopped && !read_error;
  for (std::size_t i = 0; i < checkers.size(); ++i) {
    if (!checkers[i]) {
      result.properties.push_back(error_result(names[i], temporal_[i]->error));
      continue;
    }
    PropertyResult r = checkers[i]->finish();
    // After a read error only verdicts decided on the prefix before it stand.
    bool final_verdict =
        r.verdict == Verdict::Violated || (r.verdict == Verdict::Satisfied && r.decided_at);
    if (read_error && !final_verdict)
      r = error_result(names[i], "the trace has an error before a verdict was reached");
    result.properties.push_back(std::move(r));
  }
  return result;
}

TraceResult Checker::check_file(const std::string& path, TraceFormat format,
                                const ReaderOptions& opt) {
  Diagnostics diags;
  std::unique_ptr<TraceReader> reader = open_trace(path, format, diags, opt);
  if (!reader) {
    TraceResult r;
    r.trace = path;
    r.format = to_string(format);
    r.semantics = to_string(config_.semantics);
    r.complete = false;
    r.diagnostics = diags;
    for (const std::string& n : property_names(format))
      r.properties.push_back(error_result(n, "the trace cannot be read"));
    return r;
  }
  TraceResult r = check(*reader);
  Diagnostics all = diags;
  all.append(r.diagnostics);
  r.diagnostics = all;
  return r;
}

int exit_status(const std::vector<TraceResult>& results, bool strict) {
  bool error = false, violated = false, inconclusive = false;
  for (const TraceResult& t : results) {
    if (t.diagnostics.has_errors()) error = true;
    for (const PropertyResult& p : t.properties) {
      error = error || p.verdict == Verdict::Error;
      violated = violated || p.verdict == Verdict::Violated;
      inconclusive = inconclusive || p.verdict == Verdict::Inconclusive ||
                     p.verdict == Verdict::PresumablyViolated;
    }
  }
  if (error) return 2;
  if (violated) return 1;
  if (strict && inconclusive) return 3;
  return 0;
}

}  // namespace ltlc::verify
