// ltlc runtime: the laws of a compiled task (Loizou & Kyriakopoulos, "Automatic Synthesis of
// Multi-Agent Motion Tasks Based on LTL Specifications", CDC 2004), in one header-only C++17
// file with no heap, no exceptions, no RTTI, no virtual calls and no recursion.
//
// ltlc's control library instantiates these templates (with double, and with dual numbers to
// check the gradients), and `ltlc codegen` copies this file verbatim into every generated
// controller header, which adds the task's tables and constants.  So the simulator, the
// checker and the generated code compute the same numbers with the same code.
//
// Contents (see ltlc's docs/codegen.md, docs/control.md and docs/navigation.md):
//   1. bits         WideBits (vectors wider than 64 bits), pack_bits / unpack_bits / popcount
//   2. Δ            step, apply_lookahead, choose_initial, supervise (with a minimum dwell)
//                   over explicit tables
//   3. scalars      sat, switch_ramp, log_add_exp, softplus, saturate
//   4. blending     c1, c2±, the guarded c2+·c3 (docs/errata.md E11), β, u = −k1∇φ + β·u2
//   5. fading       the corrected eq. (6) (docs/errata.md E12) and the Fader state machine
//   6. navigation   φ and ∇φ: printed, normalised (saturated) and pairwise forms, log space
//   7. secondary    u2 = Σ −k(Ax + s_B·B) over active controllers, virtual timer rates
//   8. observers    linear constraints over coordinates, distances, timers and region
//                   distances (disks, simple polygons), & | ! in three-valued (Kleene) logic
//   9. unicycles    the off-axis point, (v, ω) from its velocity, the common saturation
//                   factor (placed before section 8)
//
// All functions take plain pointers and sizes (or std::array via .data()); the caller owns
// every buffer.  Numbers are templates on the scalar T (float, double, or a dual number
// providing + − * /, comparisons and ADL exp/log/log1p); constants are double.
#ifndef LTLC_RUNTIME_H
#define LTLC_RUNTIME_H

// Bumped whenever this file changes in a way a generated header can observe: two generated
// headers embedding different runtimes cannot be used in one translation unit.
#define LTLC_RUNTIME_VERSION 7

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace ltlc {
namespace runtime {

/// A bit vector of 64·W bits with the operators of an unsigned integer (bitwise, shifts,
/// + and − modulo 2^{64·W}, comparisons, contextual conversion to bool), so the same code
/// runs over std::uint64_t and over wider vectors.  Shifts by the width or more give 0.
template <unsigned W>
struct WideBits {
  static_assert(W >= 1u, "WideBits needs at least one word");
  static constexpr unsigned kWords = W;
  std::uint64_t w[W];

  constexpr WideBits() noexcept : w{} {}
  // Implicit, as for an unsigned integer: `Bits v = 0u;`, `(v & 1u) != 0u`.
  constexpr WideBits(std::uint64_t low) noexcept : w{} { w[0] = low; }  // NOLINT
  /// The vector of the given words, lowest first (the generated headers' literals).
  template <class... Words>
  static constexpr WideBits from_words(Words... words) noexcept {
    static_assert(sizeof...(Words) <= W, "WideBits::from_words: too many words");
    const std::uint64_t in[] = {static_cast<std::uint64_t>(words)...};
    WideBits r;
    for (std::size_t k = 0; k < sizeof...(Words); ++k) r.w[k] = in[k];
    return r;
  }

  /// Bit i (i < 64·W).
  constexpr bool test(std::size_t i) const noexcept {
    return i < 64u * W && ((w[i / 64u] >> (i % 64u)) & 1u) != 0u;
  }
  constexpr bool any() const noexcept {
    for (unsigned k = 0; k < W; ++k)
      if (w[k] != 0u) return true;
    return false;
  }
  /// bool: any bit set; other integers: the low word (as static_cast of an integer).
  template <class I, typename std::enable_if<std::is_integral<I>::value, int>::type = 0>
  constexpr explicit operator I() const noexcept {
    return std::is_same<I, bool>::value ? static_cast<I>(any()) : static_cast<I>(w[0]);
  }

  friend constexpr WideBits operator&(WideBits a, const WideBits& b) noexcept {
    for (unsigned k = 0; k < W; ++k) a.w[k] &= b.w[k];
    return a;
  }
  friend constexpr WideBits operator|(WideBits a, const WideBits& b) noexcept {
    for (unsigned k = 0; k < W; ++k) a.w[k] |= b.w[k];
    return a;
  }
  friend constexpr WideBits operator^(WideBits a, const WideBits& b) noexcept {
    for (unsigned k = 0; k < W; ++k) a.w[k] ^= b.w[k];
    return a;
  }
  friend constexpr WideBits operator~(WideBits a) noexcept {
    for (unsigned k = 0; k < W; ++k) a.w[k] = ~a.w[k];
    return a;
  }
  friend constexpr WideBits operator+(WideBits a, const WideBits& b) noexcept {
    std::uint64_t carry = 0u;
    for (unsigned k = 0; k < W; ++k) {
      const std::uint64_t s = a.w[k] + b.w[k];
      const std::uint64_t c1 = s < a.w[k] ? 1u : 0u;
      a.w[k] = s + carry;
      carry = c1 | (a.w[k] < s ? 1u : 0u);
    }
    return a;
  }
  friend constexpr WideBits operator-(const WideBits& a, const WideBits& b) noexcept {
    return a + (~b + WideBits(1u));
  }
  friend constexpr WideBits operator<<(const WideBits& a, std::size_t n) noexcept {
    WideBits r;
    if (n >= 64u * W) return r;
    const std::size_t words = n / 64u, bits = n % 64u;
    for (std::size_t k = W; k-- > words;) {
      r.w[k] = a.w[k - words] << bits;
      if (bits != 0u && k > words) r.w[k] |= a.w[k - words - 1u] >> (64u - bits);
    }
    return r;
  }
  friend constexpr WideBits operator>>(const WideBits& a, std::size_t n) noexcept {
    WideBits r;
    if (n >= 64u * W) return r;
    const std::size_t words = n / 64u, bits = n % 64u;
    for (std::size_t k = 0; k + words < W; ++k) {
      r.w[k] = a.w[k + words] >> bits;
      if (bits != 0u && k + words + 1u < W) r.w[k] |= a.w[k + words + 1u] << (64u - bits);
    }
    return r;
  }
  friend constexpr bool operator==(const WideBits& a, const WideBits& b) noexcept {
    for (unsigned k = 0; k < W; ++k)
      if (a.w[k] != b.w[k]) return false;
    return true;
  }
  friend constexpr bool operator!=(const WideBits& a, const WideBits& b) noexcept {
    return !(a == b);
  }
  friend constexpr bool operator<(const WideBits& a, const WideBits& b) noexcept {
    for (unsigned k = W; k-- > 0u;)
      if (a.w[k] != b.w[k]) return a.w[k] < b.w[k];
    return false;
  }
  friend constexpr bool operator>(const WideBits& a, const WideBits& b) noexcept { return b < a; }
  friend constexpr bool operator<=(const WideBits& a, const WideBits& b) noexcept {
    return !(b < a);
  }
  friend constexpr bool operator>=(const WideBits& a, const WideBits& b) noexcept {
    return !(a < b);
  }
  constexpr WideBits& operator&=(const WideBits& b) noexcept { return *this = *this & b; }
  constexpr WideBits& operator|=(const WideBits& b) noexcept { return *this = *this | b; }
  constexpr WideBits& operator^=(const WideBits& b) noexcept { return *this = *this ^ b; }
  constexpr WideBits& operator<<=(std::size_t n) noexcept { return *this = *this << n; }
  constexpr WideBits& operator>>=(std::size_t n) noexcept { return *this = *this >> n; }
  constexpr WideBits& operator+=(const WideBits& b) noexcept { return *this = *this + b; }
  constexpr WideBits& operator-=(const WideBits& b) noexcept { return *this = *this - b; }
  constexpr WideBits& operator++() noexcept { return *this += WideBits(1u); }
  constexpr WideBits operator++(int) noexcept {
    const WideBits old = *this;
    ++*this;
    return old;
  }
};

/// The width of a bit-vector type (std::uint64_t or WideBits<W>).
template <class B>
struct bit_width_of {
  static constexpr unsigned value = 64u;
};
template <unsigned W>
struct bit_width_of<WideBits<W>> {
  static constexpr unsigned value = 64u * W;
};

/// ltlc's own vectors: bit i = observation (or controller) i of a task.  Generated headers
/// use std::uint64_t when a task has at most 64 of each and WideBits beyond.
inline constexpr unsigned kMaxBits = 256u;
using Bits = WideBits<kMaxBits / 64u>;

// ============================================================================================
// 1. Bits

/// The bits of `o` selected by `mask`, packed into the low bits (x86 pext); at most the
/// first 64 selected bits count (a state of Δ reads at most 16 observations).
template <class B>
constexpr std::uint64_t pack_bits(const B& o, const B& mask) noexcept {
  std::uint64_t r = 0u;
  std::uint64_t out = 1u;
  for (B m = mask; m != 0u && out != 0u; m &= m - 1u) {
    if ((o & m & (~m + 1u)) != 0u) r |= out;
    out <<= 1u;
  }
  return r;
}
constexpr std::uint64_t pack_bits(std::uint64_t o, std::uint64_t mask) noexcept {
  return pack_bits<std::uint64_t>(o, mask);
}

/// Inverse of pack_bits (x86 pdep).
template <class B>
constexpr B unpack_bits(std::uint64_t packed, const B& mask) noexcept {
  B r = 0u;
  std::uint64_t in = 1u;
  for (B m = mask; m != 0u && in != 0u; m &= m - 1u) {
    if ((packed & in) != 0u) r |= m & (~m + 1u);
    in <<= 1u;
  }
  return r;
}
constexpr std::uint64_t unpack_bits(std::uint64_t packed, std::uint64_t mask) noexcept {
  return unpack_bits<std::uint64_t>(packed, mask);
}

template <class B>
constexpr unsigned popcount(B v) noexcept {
  unsigned n = 0;
  for (; v != 0u; v &= v - 1u) ++n;
  return n;
}
constexpr unsigned popcount(std::uint64_t v) noexcept { return popcount<std::uint64_t>(v); }

/// Index of the lowest set bit (v ≠ 0).
template <class B>
constexpr unsigned lowest_bit(B v) noexcept {
  unsigned n = 0;
  for (; v != 0u && (v & 1u) == 0u; v >>= 1u) ++n;
  return n;
}
constexpr unsigned lowest_bit(std::uint64_t v) noexcept { return lowest_bit<std::uint64_t>(v); }

/// The vector with the low n bits set.
template <class B>
constexpr B low_bits(std::size_t n) noexcept {
  return n >= bit_width_of<B>::value ? ~B(0u) : (B(1u) << n) - 1u;
}

// ============================================================================================
// 2. Δ over explicit tables (paper Sec. III; ltlc's docs/synthesis.md)
//
// Δ(s, O, current vector) is stored per state s as one cell per valuation of the
// observations s reads: the ordered best choices (the first is taken unless the current
// vector is among them: the paper's l_active rule) and, for the sticky policy, every
// enabled edge as a controller cube.  The element types are the caller's (the generated
// headers use the smallest index types); fields: Row {reads, first_cell}, Cell
// {first_choice, num_choices, first_cube, num_cubes}, Choice {controllers, free, next or
// successor, edge}, Cube {mask, value, next or successor, edge}.

enum class StepStatus : std::uint8_t {
  Ok,
  NoActivatableLabel,  ///< no allowed edge can be enabled under these observations
  InvalidState,        ///< the current state is not a state of the table
};

/// Δ's answer over vectors of type B (std::uint64_t or WideBits).
template <class B>
struct BasicStepResult {
  std::uint32_t next;  ///< the state after this sample
  B controllers;       ///< the controller vector to apply (free controllers off)
  B free;              ///< controllers the taken label leaves free ("don't care")
  std::uint32_t edge;  ///< edge of the pruned automaton
  StepStatus status;
};
using StepResult = BasicStepResult<Bits>;

/// Table elements with the caller's index types (the generated headers use the smallest) and
/// vector type B (generated headers: std::uint64_t up to 64 observations and controllers).
template <class CellIndex, class B = std::uint64_t>
struct DeltaRow {
  B reads;  ///< observations this state's guards read
  CellIndex first_cell;
};
template <class ChoiceIndex, class CubeIndex>
struct DeltaCell {
  ChoiceIndex first_choice;
  ChoiceIndex num_choices;
  CubeIndex first_cube;  ///< sticky policy only
  CubeIndex num_cubes;
};
template <class StateIndex, class EdgeIndex, class B = std::uint64_t>
struct DeltaChoice {
  B controllers;  ///< the vector to apply (free controllers off)
  B free;         ///< controllers the label leaves free ("don't care", docs/errata.md E6)
  StateIndex next;
  EdgeIndex edge;
};
template <class StateIndex, class EdgeIndex, class B = std::uint64_t>
struct DeltaCube {
  B mask;  ///< any vector V with (V & mask) == value enables the edge
  B value;
  StateIndex next;
  EdgeIndex edge;
};

template <class Row, class Cell, class Choice, class Cube, class InitialState,
          class B = std::uint64_t>
struct DeltaTables {
  const Row* rows;
  std::size_t num_states;
  const Cell* cells;
  const Choice* choices;
  const Cube* cubes;
  const InitialState* initial_states;  ///< in order: S_{0,f} takes the first that can move
  std::size_t num_initial_states;
  B all_controllers;
  bool sticky;  ///< keep the current vector while it enables an allowed edge
};

namespace detail {
// The successor field is `next` in generated tables and `successor` in ltlc's own.
template <class C>
constexpr auto successor_of(const C& c, int) noexcept
    -> decltype(static_cast<std::uint32_t>(c.next)) {
  return static_cast<std::uint32_t>(c.next);
}
template <class C>
constexpr auto successor_of(const C& c, long) noexcept
    -> decltype(static_cast<std::uint32_t>(c.successor)) {
  return static_cast<std::uint32_t>(c.successor);
}
/// The vector type of a table set (its all_controllers).
template <class Tables>
using bits_of = typename std::remove_cv<decltype(Tables::all_controllers)>::type;
}  // namespace detail

/// One sampling instant: Δ's answer in state `current` under `observations` with the vector
/// `current_vector` now applied.  On failure `next` is `current` and `controllers` is
/// `current_vector`.
template <class Tables, class B = detail::bits_of<Tables>>
constexpr BasicStepResult<B> step(const Tables& t, std::uint32_t current,
                                  const detail::bits_of<Tables>& observations,
                                  const detail::bits_of<Tables>& current_vector) noexcept {
  if (current >= t.num_states) {
    return {current, current_vector, 0u, 0u, StepStatus::InvalidState};
  }
  const auto& row = t.rows[current];
  const auto& c = t.cells[static_cast<std::size_t>(row.first_cell) +
                          pack_bits<detail::bits_of<Tables>>(
                              observations, static_cast<detail::bits_of<Tables>>(row.reads))];
  if (c.num_choices == 0u) {
    return {current, current_vector, 0u, 0u, StepStatus::NoActivatableLabel};
  }
  if (t.sticky) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.num_cubes); ++i) {
      const auto& k = t.cubes[static_cast<std::size_t>(c.first_cube) + i];
      if ((current_vector & k.mask) == k.value) {
        return {detail::successor_of(k, 0), current_vector & t.all_controllers,
                t.all_controllers & ~static_cast<B>(k.mask), static_cast<std::uint32_t>(k.edge),
                StepStatus::Ok};
      }
    }
  }
  std::size_t pick = static_cast<std::size_t>(c.first_choice);
  for (std::size_t i = 0; i < static_cast<std::size_t>(c.num_choices); ++i) {
    if (t.choices[static_cast<std::size_t>(c.first_choice) + i].controllers == current_vector) {
      pick = static_cast<std::size_t>(c.first_choice) + i;
      break;
    }
  }
  const auto& ch = t.choices[pick];
  return {detail::successor_of(ch, 0), static_cast<B>(ch.controllers), static_cast<B>(ch.free),
          static_cast<std::uint32_t>(ch.edge), StepStatus::Ok};
}

/// docs/errata.md E6 "lookahead": the controllers step `r` leaves free take the values
/// Δ(r.next, observations) gives them, so a don't-care step already applies the next
/// state's vector.
template <class Tables, class B = detail::bits_of<Tables>>
constexpr B apply_lookahead(const Tables& t, const BasicStepResult<B>& r,
                            const detail::bits_of<Tables>& observations) noexcept {
  if (r.status != StepStatus::Ok || r.free == 0u) return r.controllers;
  const BasicStepResult<B> n = step(t, r.next, observations, r.controllers);
  if (n.status != StepStatus::Ok) return r.controllers;
  return (r.controllers & ~r.free) | (n.controllers & r.free);
}

struct InitialChoice {
  std::uint32_t state;
  bool found;  ///< false: no initial state has an activatable label (S_{0,f} is empty)
};

/// Paper S_{0,f}: the first initial state for which some label can be activated under the
/// initial observations.
template <class Tables>
constexpr InitialChoice choose_initial(const Tables& t,
                                       const detail::bits_of<Tables>& observations) noexcept {
  for (std::size_t i = 0; i < t.num_initial_states; ++i) {
    const auto s = static_cast<std::uint32_t>(t.initial_states[i]);
    if (s >= t.num_states) continue;
    const auto& row = t.rows[s];
    if (t.cells[static_cast<std::size_t>(row.first_cell) +
                pack_bits<detail::bits_of<Tables>>(observations,
                                                   static_cast<detail::bits_of<Tables>>(row.reads))]
            .num_choices != 0u) {
      return {s, true};
    }
  }
  return {0u, false};
}

/// The supervisor of one run: trivially copyable, no allocation.
template <class B>
struct BasicSupervisorState {
  std::uint32_t state = 0;
  B controllers = 0u;    ///< the vector applied since the last sample
  bool started = false;  ///< false until the first successful supervise()
};
using SupervisorState = BasicSupervisorState<Bits>;

/// One sampling instant of the closed loop (paper Fig. 2): the first call chooses s0 by
/// S_{0,f}; every call applies Δ with the applied vector as the current one and, with
/// `lookahead`, the lookahead of apply_lookahead.  Failures leave `s` unchanged.
template <class Tables, class B = detail::bits_of<Tables>>
constexpr BasicStepResult<B> supervise(const Tables& t, BasicSupervisorState<B>& s,
                                       const detail::bits_of<Tables>& observations,
                                       bool lookahead) noexcept {
  if (!s.started) {
    const InitialChoice init = choose_initial(t, observations);
    if (!init.found) return {s.state, s.controllers, 0u, 0u, StepStatus::NoActivatableLabel};
    s.state = init.state;
    s.started = true;
  }
  BasicStepResult<B> r = step(t, s.state, observations, s.controllers);
  if (r.status != StepStatus::Ok) return r;
  if (lookahead) r.controllers = apply_lookahead(t, r, observations);
  s.state = r.next;
  s.controllers = r.controllers;
  return r;
}

/// Minimum dwell (ltlc's docs/synthesis.md, "Minimum dwell"): per cell of Δ (indexed as
/// Tables::cells), the enabled edges that are not Δ's own but lead to a state of no worse
/// rank, as controller cubes (DwellSpan {first, num} into `cubes`).  A vector applied for
/// fewer than `samples` samples is kept while it enables one of Δ's edges (Tables::cubes)
/// or one of these; otherwise Δ switches as step() says.
template <class Index>
struct DwellSpan {
  Index first;
  Index num;
};
template <class Span, class Cube>
struct DwellTables {
  const Span* cells;  ///< nullptr: no dwell cubes (then only Δ's own edges keep a vector)
  const Cube* cubes;
  std::uint32_t samples;  ///< 0 or 1: no minimum dwell
};

/// Samples since the applied vector last changed (0 before the first step).
struct DwellState {
  std::uint32_t held = 0;
};

namespace detail {
template <class Tables, class Cube, class B>
constexpr bool keep_by_cubes(const Tables& t, const Cube* cubes, std::size_t first, std::size_t num,
                             const B& current_vector, BasicStepResult<B>& out) noexcept {
  for (std::size_t i = 0; i < num; ++i) {
    const auto& k = cubes[first + i];
    if ((current_vector & k.mask) == k.value) {
      out = {detail::successor_of(k, 0), current_vector & t.all_controllers,
             t.all_controllers & ~static_cast<B>(k.mask), static_cast<std::uint32_t>(k.edge),
             StepStatus::Ok};
      return true;
    }
  }
  return false;
}
}  // namespace detail

/// Δ in state `current` with the minimum dwell: while the applied vector is young
/// (d.held < dw.samples) it is kept if it enables one of Δ's edges or a dwell edge (no
/// lookahead then: nothing is switched); otherwise step() and, with `lookahead`,
/// apply_lookahead.  Updates `d`.
template <class Tables, class Dwell, class B = detail::bits_of<Tables>>
constexpr BasicStepResult<B> step_dwell(const Tables& t, const Dwell& dw, DwellState& d,
                                        std::uint32_t current,
                                        const detail::bits_of<Tables>& observations,
                                        const detail::bits_of<Tables>& current_vector,
                                        bool lookahead) noexcept {
  BasicStepResult<B> r{current, current_vector, 0u, 0u, StepStatus::InvalidState};
  bool kept = false;
  if (d.held > 0u && d.held < dw.samples && current < t.num_states) {
    const auto& row = t.rows[current];
    const std::size_t ci = static_cast<std::size_t>(row.first_cell) +
                           pack_bits<detail::bits_of<Tables>>(
                               observations, static_cast<detail::bits_of<Tables>>(row.reads));
    const auto& c = t.cells[ci];
    if (c.num_choices != 0u) {
      kept = detail::keep_by_cubes(t, t.cubes, static_cast<std::size_t>(c.first_cube),
                                   static_cast<std::size_t>(c.num_cubes), current_vector, r);
      if (!kept && dw.cells != nullptr) {
        kept = detail::keep_by_cubes(t, dw.cubes, static_cast<std::size_t>(dw.cells[ci].first),
                                     static_cast<std::size_t>(dw.cells[ci].num), current_vector, r);
      }
    }
  }
  if (!kept) {
    r = step(t, current, observations, current_vector);
    if (r.status != StepStatus::Ok) return r;
    if (lookahead) r.controllers = apply_lookahead(t, r, observations);
  }
  d.held = d.held > 0u && r.controllers == current_vector ? d.held + 1u : 1u;
  return r;
}

/// supervise() with the minimum dwell of `dw` (step_dwell instead of step).
template <class Tables, class Dwell, class B = detail::bits_of<Tables>>
constexpr BasicStepResult<B> supervise(const Tables& t, const Dwell& dw, BasicSupervisorState<B>& s,
                                       DwellState& d, const detail::bits_of<Tables>& observations,
                                       bool lookahead) noexcept {
  if (!s.started) {
    const InitialChoice init = choose_initial(t, observations);
    if (!init.found) return {s.state, s.controllers, 0u, 0u, StepStatus::NoActivatableLabel};
    s.state = init.state;
    s.started = true;
  }
  BasicStepResult<B> r = step_dwell(t, dw, d, s.state, observations, s.controllers, lookahead);
  if (r.status != StepStatus::Ok) return r;
  s.state = r.next;
  s.controllers = r.controllers;
  return r;
}

// ============================================================================================
// 3. Scalar functions

/// false for ±∞ and NaN (also for dual numbers, whose comparisons look at the value).
template <class T>
constexpr bool is_finite(const T& v) noexcept {
  return v - v == T(0);
}

/// sat(x) of eq. (3): clamp(x, −1, 1).
template <class T>
constexpr T sat(const T& x) noexcept {
  return x <= T(-1) ? T(-1) : (x >= T(1) ? T(1) : x);
}

/// s_k(x, a) = ½(sat((2/k)(x − a) − 1) + 1) of eq. (4): a ramp from 0 at x = a to 1 at
/// x = a + k (k > 0).
template <class T>
constexpr T switch_ramp(const T& x, const T& a, const T& k) noexcept {
  return T(0.5) * (sat(T(2) / k * (x - a) - T(1)) + T(1));
}

/// ln(e^a + e^b), stable for large |a − b| and for a or b = −∞.
template <class T>
T log_add_exp(const T& a, const T& b) noexcept {
  using std::exp;
  using std::log1p;
  const T minus_inf = T(-std::numeric_limits<double>::infinity());
  if (a == minus_inf) return b;
  if (b == minus_inf) return a;
  if (a >= b) return a + log1p(exp(b - a));
  return b + log1p(exp(a - b));
}

/// softplus(y) = ln(1 + e^y), stable for large |y|; softplus(−∞) = 0.
template <class T>
T softplus(const T& y) noexcept {
  using std::exp;
  using std::log1p;
  if (y > T(0)) return y + log1p(exp(-y));
  return log1p(exp(y));
}

/// The C² saturation σ(z) = 1 − (1 − min(z, 1))³ (docs/navigation.md) and σ′.
template <class T>
constexpr T saturate(const T& z) noexcept {
  if (z >= T(1)) return T(1);
  const T u = T(1) - z;
  return T(1) - u * u * u;
}
template <class T>
constexpr T saturate_slope(const T& z) noexcept {
  if (z >= T(1)) return T(0);
  const T u = T(1) - z;
  return T(3) * u * u;
}

// ============================================================================================
// 4. The blended global controller of paper Sec. IV, eq. (5)-(7)

template <class T>
struct BlendWeights {
  T c1;          ///< s_{ε1/2}(k1‖∇φ‖² − ε1/2, ε1/2)
  T c2_minus;    ///< s_{ε2}(−u2·∇φ, 0)
  T c2_plus;     ///< s_{ε2}(u2·∇φ, 0)
  T c2_plus_c3;  ///< c2+·c3, guarded (docs/errata.md E11)
  T beta;        ///< c1·(c2− + c2+·c3)
};

/// β of eq. (5) from g2 = ‖∇φ‖² and p = u2·∇φ.  c3 = s_1(N/p, 0), N = k1 g2 − ε1/2, appears
/// only as c2+·c3, which is 0 for p ≤ 0 or c1 = 0; otherwise c3 = 1 if N ≥ p, else
/// max(N, 0)/p: no division by 0 and no 0·NaN (docs/errata.md E11).
template <class T>
constexpr BlendWeights<T> blend_weights_from(const T& g2, const T& p, double k1, double eps1,
                                             double eps2) noexcept {
  const T budget = T(k1) * g2 - T(eps1) / T(2);
  BlendWeights<T> w{T(0), T(0), T(0), T(0), T(0)};
  w.c1 = switch_ramp(budget, T(eps1) / T(2), T(eps1) / T(2));
  w.c2_minus = switch_ramp(-p, T(0), T(eps2));
  w.c2_plus = switch_ramp(p, T(0), T(eps2));
  if (p > T(0) && w.c1 > T(0)) {
    const T c3 = budget >= p ? T(1) : (budget < T(0) ? T(0) : budget) / p;
    w.c2_plus_c3 = w.c2_plus * c3;
  }
  w.beta = w.c1 * (w.c2_minus + w.c2_plus_c3);
  return w;
}

/// β of eq. (5) for the gradient ∇φ and the secondary signal u2 (n entries each).
template <class T>
constexpr BlendWeights<T> blend_weights(const T* grad_phi, const T* u2, std::size_t n, double k1,
                                        double eps1, double eps2) noexcept {
  T g2 = T(0);
  T p = T(0);
  for (std::size_t c = 0; c < n; ++c) {
    g2 += grad_phi[c] * grad_phi[c];
    p += u2[c] * grad_phi[c];
  }
  return blend_weights_from(g2, p, k1, eps1, eps2);
}

/// u = −k1∇φ + β·u2 (eq. 7 with u2 = u2*, the faded secondary signal).
template <class T>
constexpr void global_control(const T* grad_phi, const T* u2, std::size_t n, double k1,
                              const T& beta, T* u) noexcept {
  for (std::size_t c = 0; c < n; ++c) {
    u[c] = -T(k1) * grad_phi[c];
    if (beta != T(0)) u[c] += beta * u2[c];
  }
}

/// The far-field gain σ ≥ 1 on the gradient term (docs/navigation.md, "The flat far field"):
/// u = −k1·σ·∇φ + β·u2*, with β still computed from k1 alone.  Far from the goals ∇φ can be
/// tiny (φ near 1, or γ_ref large for a large team); σ raises the gradient term's speed to
/// at least rate·‖x − g‖ (stacked), i.e. at least an exponential approach at `rate` per
/// second, where the global controller acts alone (`global_only`: u2 = 0) or where φ >
/// φ_on (weight w(φ) = clamp((φ − φ_on)/(1 − φ_on), 0, 1)):
///   floor = rate·‖x − g‖·max(w(φ), global_only ? 1 : 0),
///   σ = max(1, floor/(k1‖∇φ‖ + 10⁻⁹·floor)).
/// σ = 1 exactly where floor = 0 or the gradient term is faster, so runs that never get
/// there are unchanged.  Any σ ≥ 1 keeps the decrease of φ that eq. (5)'s blend guarantees
/// (φ̇ gains −k1(σ−1)‖∇φ‖²); the gradient term's speed stays below max(k1‖∇φ‖, floor), and
/// σ ≤ 10⁹ keeps it finite where ∇φ = 0.
template <class T>
constexpr T far_field_gain(const T& phi, const T& grad_norm, const T& goal_distance,
                           bool global_only, double k1, double rate, double phi_on) noexcept {
  if (!(rate > 0.0)) return T(1);
  const T w = global_only       ? T(1)
              : phi > T(phi_on) ? switch_ramp(phi, T(phi_on), T(1.0 - phi_on))
                                : T(0);
  const T floor = T(rate) * goal_distance * w;
  if (!(floor > T(0))) return T(1);
  const T target = floor / (T(k1) * grad_norm + floor * T(1e-9));
  return target > T(1) ? target : T(1);
}

// ============================================================================================
// 5. Fading, eq. (6) as corrected in docs/errata.md E12

/// u2*(τ) = (1 − τ/ε3)·u⁻ + (τ/ε3)·u2 for 0 ≤ τ ≤ ε3, u2 afterwards (weights
/// s_{ε3}(ε3 − τ, 0) and s_{ε3}(τ, 0)); `out` may alias `u2`.
template <class T>
constexpr void fade(const T& tau, double eps3, const T* u_minus, const T* u2, T* out,
                    std::size_t n) noexcept {
  const T w_old = switch_ramp(T(eps3) - tau, T(0), T(eps3));
  const T w_new = switch_ramp(tau, T(0), T(eps3));
  if (w_old == T(0)) {
    for (std::size_t c = 0; c < n; ++c) out[c] = u2[c];
    return;
  }
  for (std::size_t c = 0; c < n; ++c) out[c] = w_old * u_minus[c] + w_new * u2[c];
}

/// Tracks t_Tr and u⁻ (docs/errata.md E12): a fade starts whenever the *set* of active
/// controllers changes, from the u2* applied just before the change.  The first
/// set_active() only records the set.  `Vector` holds u⁻ (std::array, or the caller's
/// vector type with data() and size()).
template <class T, class Vector, class BitsT = Bits>
class Fader {
 public:
  constexpr explicit Fader(double eps3) noexcept : eps3_(eps3) {}
  constexpr Fader(double eps3, const Vector& zero) : eps3_(eps3), u_minus_(zero) {}

  /// Declares the active set `controllers` from time t on.
  constexpr void set_active(BitsT controllers, const T& t, const Vector& u2_star_before) {
    if (!initialised_) {
      initialised_ = true;
      active_ = controllers;
      return;
    }
    if (controllers == active_) return;
    active_ = controllers;
    has_switched_ = true;
    t_tr_ = t;
    u_minus_ = u2_star_before;
    ++switches_;
  }
  /// u2*(t) for the current controllers' raw signal u2(t) (n entries; `out` may alias u2).
  constexpr void apply(const T& t, const T* u2, T* out, std::size_t n) const noexcept {
    if (!has_switched_) {
      for (std::size_t c = 0; c < n; ++c) out[c] = u2[c];
      return;
    }
    fade(t - t_tr_, eps3_, u_minus_.data(), u2, out, n);
  }
  constexpr BitsT active() const noexcept { return active_; }
  constexpr bool fading(const T& t) const noexcept { return has_switched_ && t - t_tr_ < T(eps3_); }
  constexpr const T& switch_time() const noexcept { return t_tr_; }
  constexpr std::uint32_t switch_count() const noexcept { return switches_; }

 private:
  double eps3_;
  BitsT active_ = 0u;
  bool initialised_ = false;
  bool has_switched_ = false;
  T t_tr_ = T(0);
  std::uint32_t switches_ = 0u;
  Vector u_minus_{};
};

// ============================================================================================
// 6. Navigation functions φ : F → [0, 1] (paper Sec. IV; docs/navigation.md)
//
//   φ = γ̂ / (γ̂^k + Ĝ)^{1/k},  evaluated as exp(ln γ̂ − ln Ĝ/k − softplus(ln r)/k),
//   ln r = k ln γ̂ − ln Ĝ, with ln Ĝ a sum of logarithms (never a product), and
//   ∇φ = Ĝ^{−1/k}(1 + r)^{−1/k−1}(∇γ̂ − (γ̂/k)∇ln Ĝ), finite at the goal.
//
// Ĝ by kind:
//   Printed:    G·β_0, G = Π_R g_R over the 2^{|P|}−1 relations R ⊆ P, raw β_ij, γ_ref = 1.
//   Normalised: (Π_R g_R(β̂)/G_far)·Π_i w_i with saturated β̂_ij = σ(β_ij/β_s) and
//               w_i = β_0i/(R_W − r_i)².
//   Pairwise:   Π over pairs closer than d_s of ĝ_1(β̂_ij)/ĝ_1(1), times Π_i w_i.
// Static obstacles (docs/navigation.md, "Obstacles") multiply Ĝ by one factor per
// (robot, obstacle) pair like the workspace term: β_io = ‖x_i − c_o‖² − (r_i + ρ_o)² for
// Printed, its saturation σ(β_io/β_s,io) otherwise (exactly 1 once the gap reaches d_s).
// A rectangular workspace (docs/navigation.md, "Rectangular workspace") replaces β_0i by
// the product of the four distances to the sides shrunk by r_i (w_i: divided by its value
// at the centre).
// Outside the open free space (contact, touching an obstacle, leaving the workspace, or a
// non-finite coordinate) φ = 1, ∇φ = 0 and feasible = false.

enum class NavKind : std::uint8_t { Printed, Normalised, Pairwise };

/// A pair (i < j) of robots with (r_i + r_j)² and β_s = d_s² − (r_i + r_j)².
template <class Index>
struct NavPair {
  Index i;
  Index j;
  double contact;
  double beta_s;
};

/// The constants of one navigation function; the tables are the caller's.
template <class Pair>
struct NavModel {
  NavKind kind;
  std::size_t robots;             ///< m
  double centre_x, centre_y;      ///< workspace disk centre
  const double* goal;             ///< g, stacked like x (2m)
  const double* wall;             ///< (R_W − r_i)² (m)
  const double* ln_wall;          ///< ln (R_W − r_i)² (m)
  double k;                       ///< NF exponent (docs/errata.md E9: k_nf), k ≥ 1
  double lambda;                  ///< RVF λ
  double inv_h;                   ///< 1/h of the RVF
  double saturation_distance_sq;  ///< d_s²: pairs closer than this count (Pairwise)
  double ln_g_far;                ///< ln G_far (Normalised; 0 otherwise)
  double pairwise_far;            ///< ln ĝ_1(1) = ln(1 + λ/2) (Pairwise)
  /// Printed/Normalised: every pair in lexicographic order.  Pairwise: the candidate
  /// pairs, in lexicographic order; those closer than d_s are used (all pairs, or the
  /// candidates of a neighbour search).
  const Pair* pairs;
  std::size_t num_pairs;
  /// Relations R ∈ [1, 2^{|P|}) as bitmasks over the pairs: |R| and the lowest pair of R
  /// (index 0 unused), and C(|P|, l) per level l (Printed/Normalised).
  const std::uint8_t* relation_level;
  const std::uint8_t* relation_low;
  const std::uint32_t* level_size;
  std::size_t num_relations;
  /// Static obstacles: one entry per (robot i, obstacle j) with (r_i + ρ_j)² and
  /// β_s = (r_i + ρ_j + d_s)² − (r_i + ρ_j)², in lexicographic order (every pair, or the
  /// candidates of a neighbour search: pairs whose gap is d_s or more contribute exactly 0
  /// to the saturated kinds and are skipped).
  const Pair* obstacle_pairs;
  std::size_t num_obstacle_pairs;
  const double* obstacle_centre;  ///< (x, y) per obstacle
  /// Rectangular workspace [x0, x1] × [y0, y1] (otherwise the disk of centre/wall); `radius`
  /// holds r_i, and ln_wall the logarithm of the product at the centre.
  bool rectangle;
  double x0, y0, x1, y1;
  const double* radius;
};

/// Work arrays of one evaluation, provided by the caller.  Sizes: m for qx, qy, beta0;
/// num_pairs (at least 1) for bh, dbh, dx, dy, weight, close; num_pairs + 1 for level_sum,
/// kappa; num_relations + 1 for b, part; 2m for dgamma, dlnG.
template <class T>
struct NavWork {
  T* qx;
  T* qy;
  T* beta0;
  T* bh;
  T* dbh;
  T* dx;
  T* dy;
  T* weight;
  std::uint32_t* close;  ///< Pairwise: which pairs are closer than d_s
  T* level_sum;
  T* kappa;
  T* b;
  T* part;
  T* dgamma;
  T* dlnG;
};

/// The value of φ and the logarithmic pieces of Ĝ.
template <class T>
struct NavValue {
  T phi;
  bool feasible;
  std::uint32_t close_pairs;  ///< Pairwise: pairs closer than d_s (0 for the other kinds)
  T ln_gamma_hat;             ///< ln(γ_d/γ_ref); −∞ at the goal
  T ln_G;                     ///< Σ_R ln g_R, or Σ_{close p} ln(ĝ_1(β̂_p)/ĝ_1(1)) (Pairwise)
  T ln_G_far;
  T ln_workspace;  ///< Σ_i ln β_0i (Printed) or Σ_i ln w_i, plus the obstacle terms
};

/// γ_d(x) = Σ_i ‖x_i − g_i‖².
template <class T>
constexpr double goal_distance_squared(const double* goal, const T* x,
                                       std::size_t robots) noexcept {
  double s = 0.0;
  for (std::size_t i = 0; i < robots; ++i) {
    const double ex = static_cast<double>(x[2 * i]) - goal[2 * i];
    const double ey = static_cast<double>(x[2 * i + 1]) - goal[2 * i + 1];
    s += ex * ex + ey * ey;
  }
  return s;
}

/// γ_ref of a run: γ_d(x_0) so that γ̂(x_0) = 1 (docs/navigation.md), 1 if x_0 is the goal;
/// the printed form is not normalised (γ_ref = 1).
constexpr double reference_gamma(NavKind kind, double gamma_at_start) noexcept {
  if (kind == NavKind::Printed) return 1.0;
  return gamma_at_start > 0.0 ? gamma_at_start : 1.0;
}

/// The obstacle term of the relation forms in logarithms, for any scalar and any h:
/// ln G = Σ_R ln g_R from the pair proximities bh (β̂, or β for Printed), and with
/// `want_gradient` the pair weights W_p = ∂ln G/∂β̂_p.
/// RPF b_R = Σ_{p∈R} β̂_p by the lowest-pair recurrence, S_l = Σ_{R∈L_l} ln b_R, RVF
/// g_R = b + λρ, ρ = b/(b + C), C = B_{R^c}^{1/h} = exp((S_l − ln b)/h).  C may over- or
/// underflow, so it is never formed: with d = ln C − ln b and e = exp(−|d|) ≤ 1,
/// ρ = 1/(1 + e) and 1 − ρ = e/(1 + e) when C ≤ b (the roles swap when C > b), and
/// 1/(b + C) = ρ/b.  Each relation takes two transcendental calls, ln b_R and one exp; for
/// double, ln G is also the logarithm of a product of the g_R kept in range with frexp,
/// which replaces a logarithm per relation by one per evaluation.  `g_out` (may be null)
/// receives g_R per relation (index 0 unused).  relation_obstacle uses the rational form
/// below instead where it applies.
template <class T, class Pair>
T relation_obstacle_logs(const NavModel<Pair>& m, const NavWork<T>& w, bool want_gradient,
                         T* g_out) noexcept {
  using std::exp;
  using std::log;
  const std::size_t np = m.num_pairs;
  const std::size_t nrel = m.num_relations;
  const T lambda = T(m.lambda);
  const T inv_h = T(m.inv_h);
  for (std::size_t l = 0; l <= np; ++l) {
    w.level_sum[l] = T(0);
    w.kappa[l] = T(0);
  }
  // part[R] holds ln b_R until the second loop replaces it by a_R − τ_R/b_R.
  w.b[0] = T(0);
  for (std::size_t R = 1; R <= nrel; ++R) {
    w.b[R] = w.b[R & (R - 1)] + w.bh[m.relation_low[R]];
    w.part[R] = log(w.b[R]);
    w.level_sum[m.relation_level[R]] += w.part[R];
  }
  constexpr bool kProduct = std::is_same<T, double>::value;
  T ln_G = T(0);
  double product = 1.0;  // Π g_R · 2^{-exponent} (double only)
  int exponent = 0;
  for (std::size_t R = 1; R <= nrel; ++R) {
    const std::size_t l = m.relation_level[R];
    const bool single = m.level_size[l] == 1u;
    const T b = w.b[R];
    const T lnb = w.part[R];
    const T d = single ? -lnb : (w.level_sum[l] - lnb) * inv_h - lnb;  // ln C − ln b
    T rho, one_minus_rho;
    if (d > T(0)) {
      const T e = exp(-d);  // b/C
      one_minus_rho = T(1) / (T(1) + e);
      rho = e * one_minus_rho;
    } else {
      const T e = exp(d);  // C/b
      rho = T(1) / (T(1) + e);
      one_minus_rho = e * rho;
    }
    const T g = b + lambda * rho;
    if constexpr (kProduct) {
      product *= g;
      if ((R & 7u) == 0u) {  // eight factors stay far inside the double range
        int e2 = 0;
        product = std::frexp(product, &e2);
        exponent += e2;
      }
    } else {
      ln_G += log(g);
    }
    if (g_out != nullptr) g_out[R] = g;
    if (want_gradient) {
      const T inv_bc = rho / b;  // 1/(b + C)
      const T inv_g = T(1) / g;
      const T a = (T(1) + lambda * one_minus_rho * inv_bc) * inv_g;
      T tau_b = T(0);
      if (!single) {
        const T t = lambda * one_minus_rho * inv_h * inv_g;
        w.kappa[l] -= t * rho;
        tau_b = -t * inv_bc;
      }
      w.part[R] = a - tau_b;
    }
  }
  if constexpr (kProduct) {
    ln_G = std::log(product) + static_cast<double>(exponent) * 0.6931471805599453;
  }
  if (!want_gradient) return ln_G;
  // W_p = Σ_{R∋p} ω_R with ω_R = a_R − τ_R/b_R + κ_l/b_R.
  for (std::size_t p = 0; p < np; ++p) w.weight[p] = T(0);
  for (std::size_t R = 1; R <= nrel; ++R) {
    const T omega = w.part[R] + w.kappa[m.relation_level[R]] / w.b[R];
    for (std::size_t bits = R; bits != 0; bits &= bits - 1) {
      w.weight[m.relation_low[bits]] += omega;
    }
  }
  return ln_G;
}

/// The same obstacle term with no transcendental call per relation, for double when 1/h is
/// a whole number n (the default h = 0.5 gives n = 2; docs/navigation.md, "The rational
/// evaluation").  With Π_l = Π_{R'∈L_l} b_{R'}, the complement of R is B_R = Π_l/b_R, so
/// C_R = (Π_l/b_R)^n and
///   ρ = b/(b + C) = y/(y + K_l),  1 − ρ = K_l/(y + K_l),  y = b^{n+1},  K_l = Π_l^n
/// (on a level with one relation C = 1: y = b, K = 1).  That is exact algebra on the same
/// function: only the rounding differs from relation_obstacle_logs.  The cost is one product
/// per level, one division per relation for the value (three with the gradient) and one
/// logarithm per evaluation (of the product of the g_R, kept in range with frexp).  With
/// q_R = λρ(1 − ρ)/g_R the pair-weight form of docs/navigation.md §6.5 reads
///   ω_R = 1/g_R + ((1 + n_l) q_R + κ_l)/b_R,  κ_l = −n_l Σ_{R∈L_l} q_R
/// (n_l = n, or 0 on a single-relation level), and W_p = Σ_{R∋p} ω_R is summed only for the
/// pairs with dbh ≠ 0: a saturated pair's weight multiplies ∇β̂_p = 0, and is set to 0.
/// Returns false, with nothing written that the logarithmic form does not overwrite, where
/// the ranges this relies on are not guaranteed: 1/h not a whole number in 1..8, λ > 10^20,
/// a proximity outside [10^−30, 10^6], or some K_l outside [10^−280, 10^280].
template <class Pair>
bool relation_obstacle_rational(const NavModel<Pair>& m, const NavWork<double>& w,
                                bool want_gradient, double* g_out, double& ln_G) noexcept {
  const std::size_t np = m.num_pairs;
  const std::size_t nrel = m.num_relations;
  const double lambda = m.lambda;
  const double nh = m.inv_h;
  if (!(nh >= 1.0 && nh <= 8.0 && nh == std::floor(nh)) || !(lambda <= 1e20)) return false;
  const int n = static_cast<int>(nh);
  for (std::size_t p = 0; p < np; ++p) {
    if (!(w.bh[p] >= 1e-30 && w.bh[p] <= 1e6)) return false;
  }
  // b ∈ [10^−30, 1.5·10^7] ⊂ [2^−100, 2^24] and g ∈ [b, b + λ] ⊂ [2^−100, 2^67]: one more
  // factor keeps a product in [2^−500, 2^500] a normal number, so a product is rescaled
  // (frexp) only when it leaves that range.
  constexpr double kLow = 0x1p-500, kHigh = 0x1p500;
  // Pass 1: b_R by the lowest-pair recurrence, Π_l as level_sum[l]·2^kappa[l].
  for (std::size_t l = 0; l <= np; ++l) {
    w.level_sum[l] = 1.0;
    w.kappa[l] = 0.0;
  }
  w.b[0] = 0.0;
  for (std::size_t R = 1; R <= nrel; ++R) {
    const double b = w.b[R & (R - 1)] + w.bh[m.relation_low[R]];
    w.b[R] = b;
    const std::size_t l = m.relation_level[R];
    double prod = w.level_sum[l] * b;
    if (!(prod >= kLow && prod <= kHigh)) {
      int e = 0;
      prod = std::frexp(prod, &e);
      w.kappa[l] += static_cast<double>(e);
    }
    w.level_sum[l] = prod;
  }
  // K_l = Π_l^n into level_sum; kappa becomes κ_l.
  for (std::size_t l = 1; l <= np; ++l) {
    if (m.level_size[l] == 1u) {
      w.level_sum[l] = 1.0;
    } else {
      const double e = static_cast<double>(n) * w.kappa[l];
      if (!(e > -2000.0 && e < 2000.0)) return false;
      double mn = 1.0;
      for (int c = 0; c < n; ++c) mn *= w.level_sum[l];
      const double K = std::ldexp(mn, static_cast<int>(e));
      if (!(K >= 1e-280 && K <= 1e280)) return false;
      w.level_sum[l] = K;
    }
    w.kappa[l] = 0.0;
  }
  // Pass 2: ρ, g and the product of the g_R; with the gradient, q_R, κ_l, and
  // part[R] = 1/g + (1 + n_l)q/b, b[R] = 1/b (b_R is no longer needed).
  double product = 1.0;
  int exponent = 0;
  for (std::size_t R = 1; R <= nrel; ++R) {
    const std::size_t l = m.relation_level[R];
    const bool single = m.level_size[l] == 1u;
    const double b = w.b[R];
    const double K = w.level_sum[l];
    double y = b;
    if (!single) {
      for (int c = 0; c < n; ++c) y *= b;
    }
    const double inv_d = 1.0 / (y + K);
    const double rho = y * inv_d;
    const double g = b + lambda * rho;
    product *= g;
    if (!(product >= kLow && product <= kHigh)) {
      int e = 0;
      product = std::frexp(product, &e);
      exponent += e;
    }
    if (g_out != nullptr) g_out[R] = g;
    if (want_gradient) {
      const double inv_g = 1.0 / g;
      const double q = lambda * rho * (K * inv_d) * inv_g;
      const double inv_b = 1.0 / b;
      const double nl = single ? 0.0 : nh;
      w.kappa[l] -= nl * q;
      w.part[R] = inv_g + (1.0 + nl) * q * inv_b;
      w.b[R] = inv_b;
    }
  }
  ln_G = std::log(product) + static_cast<double>(exponent) * 0.6931471805599453;
  if (!want_gradient) return true;
  // Pass 3: ω_R into part, then W_p = Σ_{R∋p} ω_R over the 2^{|P|−1} relations holding p
  // (R = t with a 1 inserted at bit p), for the pairs whose β̂ moves.
  bool any = false;
  for (std::size_t p = 0; p < np; ++p) {
    w.weight[p] = 0.0;
    any = any || w.dbh[p] != 0.0;
  }
  if (!any) return true;
  for (std::size_t R = 1; R <= nrel; ++R) w.part[R] += w.kappa[m.relation_level[R]] * w.b[R];
  const std::size_t half = (nrel + 1) / 2;
  for (std::size_t p = 0; p < np; ++p) {
    if (w.dbh[p] == 0.0) continue;
    const std::size_t bit = std::size_t{1} << p, below = bit - 1;
    double s = 0.0;
    for (std::size_t t = 0; t < half; ++t) s += w.part[((t & ~below) << 1) | bit | (t & below)];
    w.weight[p] = s;
  }
  return true;
}

namespace detail {
/// |S| and the lowest element of S for the 64 subsets S of six pairs (the grouped form's
/// classes), built once at compile time rather than per evaluation.
struct SubsetTables {
  std::uint8_t size[64];
  std::uint8_t low[64];
};
constexpr SubsetTables make_subset_tables() noexcept {
  SubsetTables t{};
  for (std::size_t S = 1; S < 64; ++S) {
    t.size[S] = static_cast<std::uint8_t>(t.size[S & (S - 1)] + 1);
    std::uint8_t k = 0;
    while (((S >> k) & 1u) == 0u) ++k;
    t.low[S] = k;
  }
  return t;
}
inline constexpr SubsetTables kSubsetTables = make_subset_tables();
}  // namespace detail

/// x^e for a whole e ≥ 0 by repeated squaring (the multiplicities of the grouped form).
/// e = 1 returns x itself, as the loop would (1·x is exact), without the loop.
inline double power_whole(double x, std::uint32_t e) noexcept {
  if (e == 1u) return x;
  double r = 1.0;
  while (e != 0u) {
    if ((e & 1u) != 0u) r *= x;
    e >>= 1;
    if (e != 0u) x *= x;
  }
  return r;
}

/// The rational form with the relations grouped by their unsaturated pairs, for up to six
/// pairs (four robots, the normalised form's range; docs/navigation.md, "The rational
/// evaluation").  A pair whose β̂ is exactly 1 with ∇β̂ = 0 (saturated) adds 1 to b_R
/// whatever else R holds, so with U the other pairs, R is determined up to equal terms by
/// S = R ∩ U and j = |R ∖ U|: b_R = j + Σ_{p∈S} β̂_p, level |S| + j, and C(|P| − |U|, j)
/// relations share those values.  Each class is evaluated once and weighted by its
/// multiplicity: Π_l and the product of the g_R take whole powers, κ_l and W_p sums with
/// that factor.  2^{|U|}(|P| − |U| + 1) classes instead of 2^{|P|} − 1 relations (12
/// instead of 63 for one unsaturated pair of four robots).  Same function, same formulas
/// per class as relation_obstacle_rational; returns false (the caller falls back) outside
/// its ranges: more than six pairs, a proximity below 10^−12, λ > 10^6, or some K_l
/// outside [10^−280, 10^280].
template <class Pair>
bool relation_obstacle_grouped(const NavModel<Pair>& m, const NavWork<double>& w,
                               bool want_gradient, double& ln_G) noexcept {
  const std::size_t np = m.num_pairs;
  const double lambda = m.lambda;
  const double nh = m.inv_h;
  if (np > 6u || !(nh >= 1.0 && nh <= 8.0 && nh == std::floor(nh)) || !(lambda <= 1e6)) {
    return false;
  }
  const int n = static_cast<int>(nh);
  std::size_t unsat[6];
  std::size_t u = 0;
  for (std::size_t p = 0; p < np; ++p) {
    if (!(w.bh[p] >= 1e-12 && w.bh[p] <= 1.0)) return false;
    if (!(w.bh[p] == 1.0 && w.dbh[p] == 0.0)) unsat[u++] = p;
  }
  const std::size_t f = np - u, stride = f + 1, subsets = std::size_t{1} << u;
  std::uint32_t mult[7];  // C(f, j)
  mult[0] = 1u;
  for (std::size_t j = 0; j < f; ++j) {
    mult[j + 1] = mult[j] * static_cast<std::uint32_t>(f - j) / static_cast<std::uint32_t>(j + 1);
  }
  // b of class (S, j) at b[S·stride + j]; Π_l (plain: ≤ 20 factors in [10^−12, 6]) in
  // level_sum, then K_l = Π_l^n.
  for (std::size_t l = 0; l <= np; ++l) {
    w.level_sum[l] = 1.0;
    w.kappa[l] = 0.0;
  }
  // |S| and the lowest element of S, per subset S of U (at most 64).
  const std::uint8_t* const size_of = detail::kSubsetTables.size;
  const std::uint8_t* const low_of = detail::kSubsetTables.low;
  for (std::size_t S = 0; S < subsets; ++S) {
    const double s = S == 0 ? 0.0 : w.b[(S & (S - 1)) * stride] + w.bh[unsat[low_of[S]]];
    const std::size_t size = size_of[S];
    for (std::size_t j = 0; j < stride; ++j) {
      const double b = s + static_cast<double>(j);
      w.b[S * stride + j] = b;
      if (S == 0 && j == 0) continue;
      w.level_sum[size + j] *= power_whole(b, mult[j]);
    }
  }
  for (std::size_t l = 1; l <= np; ++l) {
    if (m.level_size[l] == 1u) {
      w.level_sum[l] = 1.0;
      continue;
    }
    const double K = power_whole(w.level_sum[l], static_cast<std::uint32_t>(n));
    if (!(K >= 1e-280 && K <= 1e280)) return false;
    w.level_sum[l] = K;
  }
  // Per class: ρ, g, the product of g^c (kept in [2^−200, 2^200]: g^c ∈ [2^−800, 2^400]),
  // and with the gradient q, κ_l, part = 1/g + (1 + n_l)q/b and 1/b in place of b.
  constexpr double kLow = 0x1p-200, kHigh = 0x1p200;
  double product = 1.0;
  int exponent = 0;
  for (std::size_t S = 0; S < subsets; ++S) {
    const std::size_t size = size_of[S];
    for (std::size_t j = S == 0 ? 1 : 0; j < stride; ++j) {
      const std::size_t l = size + j, c = S * stride + j;
      const bool single = m.level_size[l] == 1u;
      const double b = w.b[c];
      const double K = w.level_sum[l];
      double y = b;
      if (!single) {
        for (int e = 0; e < n; ++e) y *= b;
      }
      const double d = y + K;
      const double inv_d = 1.0 / d;
      const double rho = y * inv_d;
      const double g = b + lambda * rho;
      product *= power_whole(g, mult[j]);
      if (!(product >= kLow && product <= kHigh)) {
        int e2 = 0;
        product = std::frexp(product, &e2);
        exponent += e2;
      }
      if (want_gradient) {
        // 1/g = d/(b·d + λy) (g·d = b·d + λy): its division does not wait for 1/d, nor
        // 1/b for either, so the three overlap instead of running one after the other
        // (docs/navigation.md, "The rational evaluation").  b·d + λy ≤ 7·10^280.
        const double inv_g = d / (b * d + lambda * y);
        const double inv_b = 1.0 / b;
        const double q = lambda * rho * (K * inv_d) * inv_g;
        const double nl = single ? 0.0 : nh;
        w.kappa[l] -= nl * q * static_cast<double>(mult[j]);
        w.part[c] = inv_g + (1.0 + nl) * q * inv_b;
        w.b[c] = inv_b;
      }
    }
  }
  ln_G = std::log(product) + static_cast<double>(exponent) * 0.6931471805599453;
  if (!want_gradient) return true;
  // Ω_S = Σ_j C(f, j)·ω(S, j), then W_p = Σ_{S∋p} Ω_S for p ∈ U (b[c] holds 1/b now).
  for (std::size_t p = 0; p < np; ++p) w.weight[p] = 0.0;
  for (std::size_t S = 1; S < subsets; ++S) {
    const std::size_t size = size_of[S];
    double omega = 0.0;
    for (std::size_t j = 0; j < stride; ++j) {
      const std::size_t c = S * stride + j;
      omega += static_cast<double>(mult[j]) * (w.part[c] + w.kappa[size + j] * w.b[c]);
    }
    for (std::size_t bits = S; bits != 0; bits &= bits - 1) {
      w.weight[unsat[low_of[bits]]] += omega;
    }
  }
  return true;
}

/// The obstacle term of the relation forms (ln G and, with `want_gradient`, the pair
/// weights): the grouped rational form where it applies (it has no g_R per relation for
/// `g_out`), else the rational form, otherwise the logarithmic one.  Where
/// every proximity of the normalised form is saturated (β̂ ≡ 1 and ∇β̂ ≡ 0: just below the
/// knee β̂ rounds to 1 while its slope does not vanish) it is ln G_far itself,
/// which was computed by this function at β̂ ≡ 1 (m.ln_g_far > 0 once set: every g_R ≥ 1
/// there), and every weight multiplies ∇β̂ = 0: the stored value is returned, bit for bit
/// what the evaluation would give.
template <class T, class Pair>
T relation_obstacle(const NavModel<Pair>& m, const NavWork<T>& w, bool want_gradient,
                    T* g_out) noexcept {
  if constexpr (std::is_same<T, double>::value) {
    if (m.kind == NavKind::Normalised && m.ln_g_far > 0.0 && g_out == nullptr) {
      bool saturated = true;
      for (std::size_t p = 0; p < m.num_pairs; ++p) {
        saturated = saturated && w.bh[p] == 1.0 && w.dbh[p] == 0.0;
      }
      if (saturated) {
        for (std::size_t p = 0; p < m.num_pairs; ++p) w.weight[p] = 0.0;
        return m.ln_g_far;
      }
    }
    double ln_G = 0.0;
    if (g_out == nullptr && relation_obstacle_grouped(m, w, want_gradient, ln_G)) return ln_G;
    if (relation_obstacle_rational(m, w, want_gradient, g_out, ln_G)) return ln_G;
  }
  return relation_obstacle_logs<T, Pair>(m, w, want_gradient, g_out);
}

/// ln G_far = ln Π_R g_R at β̂ ≡ 1, the normalising constant of the normalised form.
template <class Pair>
double relation_far_value(const NavModel<Pair>& m, const NavWork<double>& w) noexcept {
  for (std::size_t p = 0; p < m.num_pairs; ++p) w.bh[p] = 1.0;
  return relation_obstacle<double>(m, w, false, nullptr);
}

/// The factor of one (robot, obstacle) pair in Ĝ: adds its logarithm to `ln` and, with
/// `want_gradient`, its gradient with respect to the robot's centre to (gx, gy).  Returns
/// false (nothing added) when the saturated factor is exactly 1 (gap ≥ d_s).  The caller
/// has checked that the pair is not in contact.
template <class T, class Pair>
bool obstacle_term(const NavModel<Pair>& m, const Pair& pr, const T* x, T& ln, T& gx, T& gy,
                   bool want_gradient) noexcept {
  using std::log;
  const std::size_t i = static_cast<std::size_t>(pr.i), o = static_cast<std::size_t>(pr.j);
  const T dx = x[2 * i] - T(m.obstacle_centre[2 * o]);
  const T dy = x[2 * i + 1] - T(m.obstacle_centre[2 * o + 1]);
  const T beta = dx * dx + dy * dy - T(pr.contact);
  T f, slope;  // the factor and ∂f/∂β
  if (m.kind == NavKind::Printed) {
    f = beta;
    slope = T(1);
  } else {
    const T z = beta / T(pr.beta_s);
    if (!(z < T(1))) return false;
    f = saturate(z);
    slope = saturate_slope(z) / T(pr.beta_s);
  }
  ln += log(f);
  if (want_gradient) {
    const T c = T(2) * slope / f;
    gx = c * dx;
    gy = c * dy;
  } else {
    gx = gy = T(0);
  }
  return true;
}

/// φ (and ∇φ into `grad` unless null) at x (2m coordinates) for the run's γ_ref
/// (reference_gamma).  `relation_g` (may be null) receives g_R per relation.
template <class T, class Pair>
NavValue<T> navigation(const NavModel<Pair>& m, const T* x, double gamma_ref, const NavWork<T>& w,
                       T* grad, T* relation_g = nullptr) noexcept {
  using std::exp;
  using std::log;
  const std::size_t robots = m.robots;
  const std::size_t n = 2 * robots;
  NavValue<T> out{T(1), false, 0u, T(0), T(0), T(0), T(0)};
  if (grad != nullptr) {
    for (std::size_t c = 0; c < n; ++c) grad[c] = T(0);
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!is_finite(x[c])) return out;
  }
  // Workspace: β_0i = (R_W − r_i)² − ‖x_i − c‖², or for a rectangle the four side
  // distances of the disk's centre shrunk by r_i (qx, qy: the lower ones, beta0: the product).
  for (std::size_t i = 0; i < robots; ++i) {
    if (m.rectangle) {
      const T r = T(m.radius[i]);
      const T l1 = x[2 * i] - T(m.x0) - r, l2 = T(m.x1) - r - x[2 * i];
      const T l3 = x[2 * i + 1] - T(m.y0) - r, l4 = T(m.y1) - r - x[2 * i + 1];
      if (!(l1 > T(0)) || !(l2 > T(0)) || !(l3 > T(0)) || !(l4 > T(0))) return out;
      w.qx[i] = l1;
      w.qy[i] = l3;
      w.beta0[i] = l1 * l2 * (l3 * l4);
      continue;
    }
    w.qx[i] = x[2 * i] - T(m.centre_x);
    w.qy[i] = x[2 * i + 1] - T(m.centre_y);
    w.beta0[i] = T(m.wall[i]) - (w.qx[i] * w.qx[i] + w.qy[i] * w.qy[i]);
    if (!(w.beta0[i] > T(0))) return out;
  }
  // Obstacles: contact is infeasible; the term itself is added with the workspace's.
  for (std::size_t q = 0; q < m.num_obstacle_pairs; ++q) {
    const auto& pr = m.obstacle_pairs[q];
    const std::size_t i = static_cast<std::size_t>(pr.i), o = static_cast<std::size_t>(pr.j);
    const T dx = x[2 * i] - T(m.obstacle_centre[2 * o]);
    const T dy = x[2 * i + 1] - T(m.obstacle_centre[2 * o + 1]);
    if (!(dx * dx + dy * dy - T(pr.contact) > T(0))) return out;
  }
  // Pairs: β_ij = ‖x_i − x_j‖² − (r_i + r_j)², saturated β̂ = σ(β/β_s) except Printed.
  // Pairwise keeps only the pairs closer than d_s (contact implies closeness), compacted
  // in their given order.
  const bool pairwise = m.kind == NavKind::Pairwise;
  std::size_t used = 0;
  for (std::size_t p = 0; p < m.num_pairs; ++p) {
    const auto& pr = m.pairs[p];
    const std::size_t i = static_cast<std::size_t>(pr.i), j = static_cast<std::size_t>(pr.j);
    const T dx = x[2 * i] - x[2 * j];
    const T dy = x[2 * i + 1] - x[2 * j + 1];
    if (pairwise && !(dx * dx + dy * dy < T(m.saturation_distance_sq))) continue;
    const T beta = dx * dx + dy * dy - T(pr.contact);
    if (!(beta > T(0))) return out;
    w.dx[used] = dx;
    w.dy[used] = dy;
    if (m.kind == NavKind::Printed) {
      w.bh[used] = beta;
      w.dbh[used] = T(1);
    } else {
      const T z = beta / T(pr.beta_s);
      w.bh[used] = saturate(z);
      w.dbh[used] = saturate_slope(z) / T(pr.beta_s);
    }
    if (pairwise) w.close[used] = static_cast<std::uint32_t>(p);
    ++used;
  }
  // Obstacle term.
  T ln_G = T(0);
  if (pairwise) {
    // ĝ_1(b) = b + λb/(b + 1), relative to ĝ_1(1): pairs beyond d_s contribute 0.
    const T lambda = T(m.lambda);
    for (std::size_t q = 0; q < used; ++q) {
      const T b = w.bh[q];
      const T bp1 = b + T(1);
      const T g = b + lambda * b / bp1;
      ln_G += log(g);
      if (grad != nullptr) w.weight[q] = (T(1) + lambda / (bp1 * bp1)) / g;
    }
    ln_G = ln_G - T(static_cast<double>(used) * m.pairwise_far);
    out.close_pairs = static_cast<std::uint32_t>(used);
  } else if (m.num_pairs > 0) {
    ln_G = relation_obstacle<T, Pair>(m, w, grad != nullptr, relation_g);
  }
  // Workspace term: ln β_0i (Printed) or ln w_i = ln β_0i − ln (R_W − r_i)² (for a
  // rectangle, minus ln of β_0i at the centre), then the obstacle terms.
  T ln_ws = T(0);
  for (std::size_t i = 0; i < robots; ++i) {
    ln_ws += log(w.beta0[i]);
    if (m.kind != NavKind::Printed) ln_ws -= T(m.ln_wall[i]);
  }
  for (std::size_t q = 0; q < m.num_obstacle_pairs; ++q) {
    T gx, gy;
    obstacle_term(m, m.obstacle_pairs[q], x, ln_ws, gx, gy, false);
  }
  // γ̂ = γ_d/γ_ref and ∇γ̂ = 2(x − g)/γ_ref.
  const double gref = m.kind == NavKind::Printed ? 1.0 : gamma_ref;
  T gamma = T(0);
  for (std::size_t i = 0; i < robots; ++i) {
    const T ex = x[2 * i] - T(m.goal[2 * i]);
    const T ey = x[2 * i + 1] - T(m.goal[2 * i + 1]);
    gamma += ex * ex + ey * ey;
    w.dgamma[2 * i] = T(2.0 / gref) * ex;
    w.dgamma[2 * i + 1] = T(2.0 / gref) * ey;
  }
  const T gamma_hat = gamma / T(gref);
  const T ln_G_hat = ln_G - T(m.ln_g_far) + ln_ws;
  const T k = T(m.k);
  out.feasible = true;
  out.ln_G = ln_G;
  out.ln_G_far = T(m.ln_g_far);
  out.ln_workspace = ln_ws;
  T sp = T(0);
  if (gamma_hat == T(0)) {
    out.phi = T(0);
    out.ln_gamma_hat = T(-std::numeric_limits<double>::infinity());
  } else {
    const T ln_gamma_hat = log(gamma_hat);
    out.ln_gamma_hat = ln_gamma_hat;
    sp = softplus(k * ln_gamma_hat - ln_G_hat);
    out.phi = exp(ln_gamma_hat - ln_G_hat / k - sp / k);
    if (out.phi > T(1)) out.phi = T(1);  // rounding only
  }
  if (grad == nullptr) return out;
  // ∇ln Ĝ = Σ_p W_p ∇β̂_p + Σ_i ∇ln β_0i.
  for (std::size_t c = 0; c < n; ++c) w.dlnG[c] = T(0);
  for (std::size_t q = 0; q < used; ++q) {
    const auto& pr = m.pairs[pairwise ? static_cast<std::size_t>(w.close[q]) : q];
    const std::size_t i = static_cast<std::size_t>(pr.i), j = static_cast<std::size_t>(pr.j);
    const T c = T(2) * w.weight[q] * w.dbh[q];
    const T gx = c * w.dx[q];
    const T gy = c * w.dy[q];
    w.dlnG[2 * i] += gx;
    w.dlnG[2 * i + 1] += gy;
    w.dlnG[2 * j] -= gx;
    w.dlnG[2 * j + 1] -= gy;
  }
  for (std::size_t i = 0; i < robots; ++i) {
    if (m.rectangle) {
      // ∇ln(l1 l2 l3 l4) = (1/l1 − 1/l2, 1/l3 − 1/l4); l2 = x1 − x0 − 2r − l1.
      const T r2 = T(2 * m.radius[i]);
      const T l1 = w.qx[i], l3 = w.qy[i];
      const T l2 = T(m.x1 - m.x0) - r2 - l1, l4 = T(m.y1 - m.y0) - r2 - l3;
      w.dlnG[2 * i] += T(1) / l1 - T(1) / l2;
      w.dlnG[2 * i + 1] += T(1) / l3 - T(1) / l4;
      continue;
    }
    const T c = T(-2) / w.beta0[i];
    w.dlnG[2 * i] += c * w.qx[i];
    w.dlnG[2 * i + 1] += c * w.qy[i];
  }
  for (std::size_t q = 0; q < m.num_obstacle_pairs; ++q) {
    const auto& pr = m.obstacle_pairs[q];
    T unused = T(0), gx, gy;
    if (obstacle_term(m, pr, x, unused, gx, gy, true)) {
      w.dlnG[2 * static_cast<std::size_t>(pr.i)] += gx;
      w.dlnG[2 * static_cast<std::size_t>(pr.i) + 1] += gy;
    }
  }
  const T factor = exp(-ln_G_hat / k - (T(1) + T(1) / k) * sp);
  for (std::size_t c = 0; c < n; ++c) {
    grad[c] = factor * (w.dgamma[c] - gamma_hat / k * w.dlnG[c]);
  }
  return out;
}

/// Fixed-size storage for NavWork (the generated headers keep it on the stack, except the
/// two per-relation arrays of NavScratch).
template <class T, std::size_t Robots, std::size_t Pairs>
struct NavArrays {
  std::array<T, Robots> qx{}, qy{}, beta0{};
  std::array<T, Pairs + 1> bh{}, dbh{}, dx{}, dy{}, weight{}, level_sum{}, kappa{};
  std::array<std::uint32_t, Pairs + 1> close{};
  std::array<T, 2 * Robots> dgamma{}, dlnG{};
  NavWork<T> work(T* b, T* part) noexcept {
    return {qx.data(),    qy.data(), beta0.data(),  bh.data(),     dbh.data(),
            dx.data(),    dy.data(), weight.data(), close.data(),  level_sum.data(),
            kappa.data(), b,         part,          dgamma.data(), dlnG.data()};
  }
};

// ============================================================================================
// 7. Secondary controllers and virtual timers (paper Sec. IV)

/// Per controller bit: [first, first + count) of the term and offset tables.
struct LinearRange {
  std::uint32_t first_term;
  std::uint32_t num_terms;
  std::uint32_t first_offset;
  std::uint32_t num_offsets;
};
/// A non-zero entry of A: row, column, value (row-major order within a controller).
struct LinearTerm {
  std::uint32_t row;
  std::uint32_t col;
  double value;
};
/// A non-zero entry of s_B·B.
struct LinearOffset {
  std::uint32_t row;
  double value;
};

/// u −= k(A x + s_B·B) for one linear controller; `ax` is scratch of n entries.
template <class T>
constexpr void add_linear_law(const LinearTerm* terms, std::size_t num_terms,
                              const LinearOffset* offsets, std::size_t num_offsets, double gain,
                              const T* x, T* u, T* ax, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) ax[d] = T(0);
  for (std::size_t k = 0; k < num_terms; ++k) {
    ax[terms[k].row] += T(terms[k].value) * x[terms[k].col];
  }
  for (std::size_t k = 0; k < num_offsets; ++k) ax[offsets[k].row] += T(offsets[k].value);
  for (std::size_t d = 0; d < n; ++d) u[d] -= T(gain) * ax[d];
}

/// The linear controllers of a task, indexed by controller bit.
struct SecondaryLaws {
  const LinearRange* ranges;
  const LinearTerm* terms;
  const LinearOffset* offsets;
  const double* gains;
  std::size_t num_controllers;
};

/// u2 = Σ over active controllers of −k(A x + s_B·B) (the signals of simultaneously
/// active controllers add); u and ax have n entries.
template <class T, class B>
constexpr void secondary_signal(const SecondaryLaws& s, const B& active, const T* x, T* u, T* ax,
                                std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) u[d] = T(0);
  for (std::size_t c = 0; c < s.num_controllers; ++c) {
    if (((active >> c) & 1u) == 0u) continue;
    const LinearRange& r = s.ranges[c];
    add_linear_law(s.terms + r.first_term, r.num_terms, s.offsets + r.first_offset, r.num_offsets,
                   s.gains[c], x, u, ax, n);
  }
}

/// ẋ of the virtual timer states: timer k runs (rate 1) while a controller of
/// `controller_bits[k]` is active.
template <class T, class BitsT>
constexpr void timer_rates(const BitsT* controller_bits, std::size_t timers, BitsT active,
                           T* rates) noexcept {
  for (std::size_t k = 0; k < timers; ++k) {
    rates[k] = (active & controller_bits[k]) != 0u ? T(1) : T(0);
  }
}

// ============================================================================================
// 9. Unicycles: near-identity (off-axis point) feedback linearisation
//
// A unicycle at centre c = (x, y) with heading θ moves by ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω.
// Its off-axis point p = c + ℓ(cos θ, sin θ) (ℓ > 0) moves by
//   ṗ = [cos θ  −ℓ sin θ; sin θ  ℓ cos θ] (v, ω),
// a matrix of determinant ℓ, so any velocity u wanted for p is produced exactly by
//   v = u · (cos θ, sin θ),  ω = u · (−sin θ, cos θ) / ℓ
// (Lawton, Young and Beard, "A decentralized approach to formation maneuvers", IEEE Trans.
// Robotics and Automation 19(6), 2003).  The holonomic law runs on the points; ltlc's
// docs/control.md, "Unicycle robots", gives the radius inflation that keeps the bodies apart
// and the effect of the limits.  (Section 9 precedes section 8 in this file.)

/// The commanded forward speed v and turn rate ω of one unicycle.
template <class T>
struct UnicycleCommand {
  T v;
  T omega;
};

/// p = c + ℓ(cos θ, sin θ): the point the holonomic law drives.
template <class T>
void off_axis_point(T x, T y, T theta, double offset, T* p) noexcept {
  using std::cos;
  using std::sin;
  p[0] = x + offset * cos(theta);
  p[1] = y + offset * sin(theta);
}

/// (v, ω) that give the off-axis point the velocity (ux, uy) at heading θ.
template <class T>
UnicycleCommand<T> unicycle_command(T ux, T uy, T theta, double offset) noexcept {
  using std::cos;
  using std::sin;
  const T c = cos(theta);
  const T s = sin(theta);
  return {ux * c + uy * s, (uy * c - ux * s) / offset};
}

/// The common factor σ ∈ (0, 1] by which a team scales every command so that each
/// |v_i| ≤ max_speed[i] and |ω_i| ≤ max_turn_rate[i] (+∞: no limit).  One factor for the
/// whole team keeps the direction of the stacked point velocity, so the saturated flow is a
/// time rescaling of the unsaturated one (docs/control.md, "Unicycle robots").
template <class T>
T unicycle_scale(const UnicycleCommand<T>* cmds, const double* max_speed,
                 const double* max_turn_rate, std::size_t n) noexcept {
  T sigma = T(1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const T av = cmds[i].v < T(0.0) ? -cmds[i].v : cmds[i].v;
    const T aw = cmds[i].omega < T(0.0) ? -cmds[i].omega : cmds[i].omega;
    if (av * sigma > T(max_speed[i])) sigma = T(max_speed[i]) / av;
    if (aw * sigma > T(max_turn_rate[i])) sigma = T(max_turn_rate[i]) / aw;
  }
  return sigma;
}

/// (ẋ, ẏ, θ̇) of the centre and heading under the command (v, ω).
template <class T>
void unicycle_rates(const UnicycleCommand<T>& cmd, T theta, T* rates) noexcept {
  using std::cos;
  using std::sin;
  rates[0] = cmd.v * cos(theta);
  rates[1] = cmd.v * sin(theta);
  rates[2] = cmd.omega;
}

// ============================================================================================
// 8. Observers: Boolean combinations of linear constraints Σ coeff·var + constant OP 0

enum class VariableKind : std::uint8_t {
  Coordinate,     ///< x[a]
  RobotDistance,  ///< ‖x_a − x_b‖ for the robots whose x coordinates are at a and b
  PointDistance,  ///< ‖x_a − (px, py)‖
  Timer,          ///< timers[a]
  /// Signed distance from x_a to the boundary of region b (ObserverRegion), negative
  /// inside: region_signed_distance.  `in(R, NAME)` is this term compared `<= 0`.
  RegionDistance,
};
enum class Comparison : std::uint8_t { Less, LessEqual, Greater, GreaterEqual };

struct ObserverTerm {
  double coefficient;
  VariableKind kind;
  std::uint32_t a;
  std::uint32_t b;
  double px;
  double py;
};
struct ObserverConstraint {
  double constant;
  std::uint32_t first_term;
  std::uint32_t num_terms;
  Comparison op;
};
/// One node of an observer in postfix order: a constraint (arg = its index), or ! (one
/// operand), & and | (arg = number of operands).
enum class ObserverOp : std::uint8_t { Constraint, Not, And, Or };
struct ObserverNode {
  ObserverOp op;
  std::uint32_t arg;
};
/// The nodes [first_node, first_node + num_nodes) of one observer (0 nodes: always false).
struct ObserverRange {
  std::uint32_t first_node;
  std::uint32_t num_nodes;
};

/// A named region the observers read (ltlc's docs/spec-language.md, "Regions"): a disk
/// (num_vertices 0: centre (cx, cy), radius) or a simple polygon, the vertices
/// [first_vertex, first_vertex + num_vertices) of the vertex table in order (either
/// orientation; cx, cy is then its centroid, for the record).
struct ObserverRegion {
  double cx;
  double cy;
  double radius;
  std::uint32_t first_vertex;
  std::uint32_t num_vertices;
};
struct ObserverVertex {
  double x;
  double y;
};

/// Signed Euclidean distance from (px, py) to the boundary of region r: negative inside,
/// 0 on the boundary, positive outside.  A polygon's is the distance to its nearest edge,
/// negated when the point is inside by the even-odd rule (a horizontal ray's crossings;
/// for a simple polygon the same as a non-zero winding number).
template <class T>
T region_signed_distance(const ObserverRegion& r, const ObserverVertex* vertices, const T& px,
                         const T& py) noexcept {
  using std::hypot;
  if (r.num_vertices == 0u) return hypot(px - T(r.cx), py - T(r.cy)) - T(r.radius);
  const ObserverVertex* v = vertices + r.first_vertex;
  const std::size_t n = r.num_vertices;
  T best = T(0);
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ax = v[j].x, ay = v[j].y, ex = v[i].x - ax, ey = v[i].y - ay;
    const double len2 = ex * ex + ey * ey;
    // The nearest point of the edge a + t·e, t clamped to [0, 1].
    T t = len2 > 0.0 ? ((px - T(ax)) * T(ex) + (py - T(ay)) * T(ey)) / T(len2) : T(0);
    if (t < T(0)) t = T(0);
    if (t > T(1)) t = T(1);
    const T d = hypot(px - (T(ax) + t * T(ex)), py - (T(ay) + t * T(ey)));
    if (i == 0 || d < best) best = d;
    if ((T(ay) > py) != (T(v[i].y) > py)) {
      const T cross = T(ax) + (py - T(ay)) * T(ex) / T(ey);
      if (px < cross) inside = !inside;
    }
  }
  return inside ? -best : best;
}

/// Kleene's three truth values.
enum class Truth : std::uint8_t { False, True, Unknown };

/// The value of one variable; `regions` and `vertices` are the region tables
/// (ObserverProgram).
template <class T>
T variable_value(const ObserverTerm& t, const T* x, const T* timers, const ObserverRegion* regions,
                 const ObserverVertex* vertices) noexcept {
  using std::hypot;
  switch (t.kind) {
    case VariableKind::Coordinate:
      return x[t.a];
    case VariableKind::RobotDistance:
      return hypot(x[t.a] - x[t.b], x[t.a + 1] - x[t.b + 1]);
    case VariableKind::PointDistance:
      return hypot(x[t.a] - T(t.px), x[t.a + 1] - T(t.py));
    case VariableKind::Timer:
      return timers[t.a];
    case VariableKind::RegionDistance:
      return region_signed_distance(regions[t.b], vertices, x[t.a], x[t.a + 1]);
  }
  return T(0);
}

/// Σ coeff·var + constant of a constraint.
template <class T>
T constraint_value(const ObserverConstraint& c, const ObserverTerm* terms, const T* x,
                   const T* timers, const ObserverRegion* regions,
                   const ObserverVertex* vertices) noexcept {
  T s = T(c.constant);
  for (std::size_t k = 0; k < c.num_terms; ++k) {
    const ObserverTerm& t = terms[static_cast<std::size_t>(c.first_term) + k];
    s += T(t.coefficient) * variable_value(t, x, timers, regions, vertices);
  }
  return s;
}

template <class T>
constexpr bool compare(const T& v, Comparison op) noexcept {
  switch (op) {
    case Comparison::Less:
      return v < T(0);
    case Comparison::LessEqual:
      return v <= T(0);
    case Comparison::Greater:
      return v > T(0);
    case Comparison::GreaterEqual:
      return v >= T(0);
  }
  return false;
}

/// Evaluates one observer's postfix nodes in Kleene logic with `leaf(constraint index)`
/// giving each constraint's truth; `stack` has `capacity` entries (ObserverProgram's
/// stack_size suffices).  A conjunction with a false operand is false and a disjunction
/// with a true one true, whatever the unknown operands.
template <class Leaf>
constexpr Truth evaluate_observer(const ObserverNode* nodes, std::size_t num_nodes, Leaf&& leaf,
                                  Truth* stack, std::size_t capacity) noexcept {
  if (num_nodes == 0) return Truth::False;
  std::size_t top = 0;
  for (std::size_t k = 0; k < num_nodes; ++k) {
    const ObserverNode& nd = nodes[k];
    switch (nd.op) {
      case ObserverOp::Constraint:
        if (top >= capacity) return Truth::Unknown;
        stack[top++] = leaf(static_cast<std::size_t>(nd.arg));
        break;
      case ObserverOp::Not:
        if (top < 1) return Truth::Unknown;
        if (stack[top - 1] != Truth::Unknown) {
          stack[top - 1] = stack[top - 1] == Truth::True ? Truth::False : Truth::True;
        }
        break;
      case ObserverOp::And:
      case ObserverOp::Or: {
        const std::size_t count = static_cast<std::size_t>(nd.arg);
        if (count > top) return Truth::Unknown;
        const Truth decisive = nd.op == ObserverOp::And ? Truth::False : Truth::True;
        bool decided = false, unknown = false;
        for (std::size_t q = top - count; q < top; ++q) {
          if (stack[q] == decisive) decided = true;
          if (stack[q] == Truth::Unknown) unknown = true;
        }
        top -= count;
        stack[top++] = decided   ? decisive
                       : unknown ? Truth::Unknown
                                 : (decisive == Truth::False ? Truth::True : Truth::False);
        break;
      }
    }
  }
  return top == 1 ? stack[0] : Truth::Unknown;
}

/// The observers of a task, one per observation bit.
struct ObserverProgram {
  const ObserverTerm* terms;
  const ObserverConstraint* constraints;
  const ObserverNode* nodes;
  const ObserverRange* observers;
  std::size_t num_observers;
  std::size_t stack_size;          ///< the largest stack one observer needs
  const ObserverRegion* regions;   ///< the regions RegionDistance terms read (term.b)
  const ObserverVertex* vertices;  ///< the polygon regions' vertices
};

/// Observer `i` at state x with timer values `timers` (two-valued).
template <class T>
bool observer_holds(const ObserverProgram& p, std::size_t i, const T* x, const T* timers,
                    Truth* stack) noexcept {
  const ObserverRange& r = p.observers[i];
  auto leaf = [&](std::size_t k) {
    const ObserverConstraint& c = p.constraints[k];
    return compare(constraint_value(c, p.terms, x, timers, p.regions, p.vertices), c.op)
               ? Truth::True
               : Truth::False;
  };
  return evaluate_observer(p.nodes + r.first_node, r.num_nodes, leaf, stack, p.stack_size) ==
         Truth::True;
}

/// The observation bits at a sampling instant: bit i = observer i holds.
template <class T, class B = Bits>
B observe_bits(const ObserverProgram& p, const T* x, const T* timers, Truth* stack) noexcept {
  B o = 0u;
  for (std::size_t i = 0; i < p.num_observers && i < bit_width_of<B>::value; ++i) {
    if (observer_holds(p, i, x, timers, stack)) o |= B(1u) << i;
  }
  return o;
}

}  // namespace runtime
}  // namespace ltlc

#endif  // LTLC_RUNTIME_H
