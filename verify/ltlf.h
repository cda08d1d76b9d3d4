#pragma once
/// \file
/// Formula progression and finite-trace (LTLf) evaluation.
///
/// Letters are bit masks over a fixed list of propositions (bit i = aps[i]),
/// so at most kMaxLetterAps (576) propositions.  Progression (Bacchus & Kabanza, "Using
/// temporal logics to express search control knowledge for planning", AIJ
/// 2000) rewrites the obligation ψ on the suffix at position k into the
/// obligation on the suffix at k+1 after reading letter a_k:
///   prog(X f) = f,  prog(f U g) = prog(g) | (prog(f) & f U g),  ...
/// It serves two purposes: the readable residual obligation of an
/// inconclusive LTL3 verdict ("pending: G g & G pf2"), and the streaming
/// engine of `--semantics ltlf`, where the verdict on a trace of length n is
/// holds_at_last(ψ_{n-1}, a_{n-1}) (De Giacomo & Vardi, IJCAI 2013; X is the
/// strong next: false at the last position).
///
/// ltlf_holds() is the independent reference: the textbook dynamic program
/// over positions n-1 .. 0 on the formula as written (no NNF, no
/// progression), used by the tests as the second opinion.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "frontend/formula.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::verify {

// A task of n controllers and n observations (and its global predicates) has 2n + 1 or more
// propositions, and Δ's vectors hold runtime::kMaxBits of each kind: twice that and one
// word for the globals.
using Letter = runtime::WideBits<2 * runtime::kMaxBits / 64 + 1>;
inline constexpr std::size_t kMaxLetterAps = 64 * Letter::kWords;

/// A hash of a letter that mixes every word (letters of long traces differ in high bits).
constexpr std::size_t letter_hash(const Letter& a) noexcept {
  std::uint64_t h = 0;
  for (unsigned k = 0; k < Letter::kWords; ++k)
    h = (h ^ a.w[k]) * 0xc2b2ae3d27d4eb4fULL + 0x9e3779b97f4a7c15ULL;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

class Progressor {
 public:
  /// `aps` must contain every proposition of `f` (else InvalidArgument);
  /// more than kMaxLetterAps propositions throws InvalidArgument.
  Progressor(const ltl::Formula& f, std::vector<std::string> aps);

  const std::vector<std::string>& aps() const { return aps_; }
  /// The formula itself: the obligation before any letter.
  const ltl::Formula& initial() const { return initial_; }
  /// The obligation after reading `a` at the current position.  Memoised;
  /// the memo is cleared when it exceeds `max_cache` entries, so memory stays bounded.
  ltl::Formula progress(const ltl::Formula& psi, Letter a);
  /// LTLf truth of ψ at the last position of a trace, `a` being that letter.
  bool holds_at_last(const ltl::Formula& psi, Letter a);

  std::size_t max_cache = 1 << 20;

 private:
  ltl::Formula prog(const ltl::Formula& psi, Letter a);
  bool last(const ltl::Formula& psi, Letter a);
  bool bit(const ltl::Formula& ap, Letter a) const;

  std::vector<std::string> aps_;
  std::unordered_map<std::string, unsigned> bit_of_;
  ltl::Formula initial_;
  struct Key {
    std::size_t id;
    Letter letter;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      return k.id * 0x9e3779b97f4a7c15ULL ^ (letter_hash(k.letter) + (k.id << 7));
    }
  };
  // Values keep their formulas alive; keys refer to formulas kept alive by
  // `keep_` (ids are only unique among live nodes).
  std::unordered_map<Key, ltl::Formula, KeyHash> memo_;
  std::vector<ltl::Formula> keep_;
  // One-entry cache in front of the memo: traces repeat letters.
  ltl::Formula last_in_, last_out_;
  Letter last_letter_ = 0;
  bool have_last_ = false;
};

/// Streaming progression of one formula over one trace, as a lazily built
/// automaton: each distinct obligation gets a small id and the successor of
/// (id, letter) is computed once by the Progressor (a dense table per id for
/// up to 10 propositions, a hash map beyond), so a sample costs one table
/// look-up.  Keeps the obligation before and after the last letter, which is
/// what the finite-trace (FLTL/LTLf) verdict of the prefix needs.  Memory is
/// bounded: past `max_ids` obligations the tables restart from the two live ones.
class ProgressionTracker {
 public:
  /// `p` must outlive the tracker.
  explicit ProgressionTracker(Progressor& p);
  /// Reads one letter.
  void step(Letter a);
  std::uint64_t letters() const { return letters_; }
  /// The obligation on the rest of the trace (the formula before any letter).
  const ltl::Formula& current() const { return formulas_[cur_]; }
  /// The obligation before the last letter read (requires letters() > 0).
  const ltl::Formula& previous() const { return formulas_[prev_]; }
  Letter last_letter() const { return last_letter_; }
  /// Whether the last letter left the obligation unchanged.
  bool self_loop() const { return letters_ != 0 && prev_ == cur_; }
  /// Whether the trace read so far satisfies the formula as a finite trace
  /// (LTLf / FLTL, strong X).  Requires letters() > 0.
  bool holds_at_end() const;

  std::size_t max_ids = std::size_t{1} << 16;

 private:
  using Id = std::uint32_t;
  static constexpr Id kUnknown = ~Id{0};
  Id intern(const ltl::Formula& f);
  void restart();

  Progressor* p_;
  bool dense_;
  std::vector<ltl::Formula> formulas_;
  std::unordered_map<std::size_t, Id> id_of_;  ///< formula id → obligation id
  std::vector<Id> dense_next_;                 ///< [id << aps | letter], when dense_
  struct Key {
    Id id;
    Letter letter;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      return k.id * 0x9e3779b97f4a7c15ULL ^ letter_hash(k.letter);
    }
  };
  std::unordered_map<Key, Id, KeyHash> sparse_next_;
  Id cur_ = 0, prev_ = 0;
  Letter last_letter_ = 0;
  std::uint64_t letters_ = 0;
};

/// LTLf truth of `f` on the finite, non-empty trace `trace` (letters over
/// `aps`), by backward dynamic programming.  Throws InvalidArgument for an
/// empty trace or a proposition of `f` missing from `aps`.
bool ltlf_holds(const ltl::Formula& f, const std::vector<std::string>& aps,
                const std::vector<Letter>& trace);

}  // namespace ltlc::verify
