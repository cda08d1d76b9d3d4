// ---- The task's API over its tables (docs/codegen.md, "The generated API") ----
// This part is the same for every task: `ltlc codegen` copies it verbatim after the tables
// and constants above, and everything task-specific comes from them.  The arithmetic is
// ltlc::runtime's (the same code ltlc's simulator runs).

using ltlc::runtime::pack_bits;
using ltlc::runtime::popcount;
using Status = ltlc::runtime::StepStatus;
using LinearRange = ltlc::runtime::LinearRange;
using LinearTerm = ltlc::runtime::LinearTerm;
using LinearOffset = ltlc::runtime::LinearOffset;
using ObserverTerm = ltlc::runtime::ObserverTerm;
using ObserverConstraint = ltlc::runtime::ObserverConstraint;
using ObserverNode = ltlc::runtime::ObserverNode;
using ObserverRange = ltlc::runtime::ObserverRange;

inline constexpr std::size_t kTableBytes =
    sizeof(kRows) + sizeof(kCells) + sizeof(kChoices) + sizeof(kCubes) + sizeof(kInitialStates) +
    (kDwellSamples > 1u ? sizeof(kDwellCells) + sizeof(kDwellCubes) : 0u);

/// Structural invariants of the tables, checked at compile time.
constexpr bool tables_consistent() noexcept {
  if (kRows.size() != kNumStates) return false;
  for (std::size_t s = 0; s < kNumStates; ++s) {
    const std::size_t cells = std::size_t{1} << popcount(kRows[s].reads);
    if (kRows[s].first_cell + cells > kCells.size()) return false;
  }
  for (const Cell& c : kCells) {
    if (c.num_choices != 0u && c.first_choice + c.num_choices > kChoices.size()) return false;
    if (c.num_cubes != 0u && c.first_cube + c.num_cubes > kCubes.size()) return false;
  }
  if (kDwellSamples > 1u) {
    if (kDwellCells.size() != kCells.size()) return false;
    for (const DwellSpan& c : kDwellCells) {
      if (c.num != 0u && c.first + c.num > kDwellCubes.size()) return false;
    }
  }
  for (const Choice& c : kChoices) {
    if (c.next >= kNumStates && kChoices.size() > 1u) return false;
  }
  if (kNumInitialStates > kInitialStates.size()) return false;
  for (std::size_t c = 0; c < kNumControllers; ++c) {
    const LinearRange& r = kLinearRanges[c];
    if (r.first_term + r.num_terms > kLinearTerms.size()) return false;
    if (r.first_offset + r.num_offsets > kLinearOffsets.size()) return false;
  }
  for (const LinearTerm& t : kLinearTerms) {
    if (t.row >= kDimension || t.col >= kDimension) return false;
  }
  for (const ObserverRange& r : kObservers) {
    if (r.first_node + r.num_nodes > kObserverNodes.size()) return false;
  }
  for (const ltlc::runtime::ObserverRegion& r : kObserverRegions) {
    if (r.num_vertices != 0u &&
        (r.num_vertices < 3u || r.first_vertex + r.num_vertices > kObserverVertices.size()))
      return false;
  }
  for (const ObserverTerm& t : kObserverTerms) {
    if (t.kind == ltlc::runtime::VariableKind::RegionDistance && t.b >= kObserverRegions.size())
      return false;
  }
  return true;
}
static_assert(tables_consistent(), "ltlc: inconsistent generated tables");

// ---- Discrete part: Δ (paper Sec. III) ----

inline constexpr ltlc::runtime::DeltaTables<Row, Cell, Choice, Cube, State, Bits> kDelta{
    kRows.data(),  kNumStates,           kCells.data(),      kChoices.data(), kCubes.data(),
    kInitialStates.data(), kNumInitialStates, kAllControllers, kStickyPolicy};
/// The minimum dwell (ltlc's docs/synthesis.md, "Minimum dwell"; kDwellSamples 0: none).
inline constexpr ltlc::runtime::DwellTables<DwellSpan, DwellCube> kDwell{
    kDwellSamples > 1u ? kDwellCells.data() : nullptr, kDwellCubes.data(), kDwellSamples};

struct StepResult {
  State next;          // the state after this sample
  Bits controllers;    // the controller vector to apply
  Bits free;           // controllers the taken label leaves free
  std::uint32_t edge;  // edge of the pruned automaton (for traces)
  Status status;
};

constexpr StepResult to_step_result(const ltlc::runtime::BasicStepResult<Bits>& r) noexcept {
  return {static_cast<State>(r.next), r.controllers, r.free, r.edge, r.status};
}

/// Δ(current, observations) given the vector `current_vector` now applied: the same answer
/// as ltlc's synthesis::step.  On failure `next` is `current` and `controllers` is
/// `current_vector`.
constexpr StepResult step(State current, Bits observations, Bits current_vector) noexcept {
  return to_step_result(ltlc::runtime::step(kDelta, static_cast<std::uint32_t>(current),
                                            observations, current_vector));
}

/// docs/errata.md E6 "lookahead": the controllers step `r` leaves free take the values
/// Δ(r.next, observations) gives them (synthesis::apply_lookahead).
constexpr Bits apply_lookahead(const StepResult& r, Bits observations) noexcept {
  const ltlc::runtime::BasicStepResult<Bits> raw{static_cast<std::uint32_t>(r.next),
                                                 r.controllers, r.free, r.edge, r.status};
  return ltlc::runtime::apply_lookahead(kDelta, raw, observations);
}

struct InitialState {
  State state;
  bool found;  // false: no initial state has an activatable label (S_{0,f} is empty)
};

/// Paper S_{0,f}: the first initial state for which some label can be activated under the
/// initial observations.
constexpr InitialState choose_initial(Bits observations) noexcept {
  const ltlc::runtime::InitialChoice c = ltlc::runtime::choose_initial(kDelta, observations);
  return {static_cast<State>(c.state), c.found};
}

/// The supervisor of one run: trivially copyable, no allocation.  The first step() chooses
/// s0 from its observations (S_{0,f}) and then applies Δ(s0, O0), with the all-off vector
/// as the current one; every step() is one sampling instant t_k = k·kSamplePeriod.
class Controller {
 public:
  constexpr Controller() noexcept = default;
  constexpr void reset() noexcept {
    s_ = ltlc::runtime::BasicSupervisorState<Bits>{};
    d_ = ltlc::runtime::DwellState{};
  }
  constexpr StepResult step(Bits observations) noexcept {
    return to_step_result(
        ltlc::runtime::supervise(kDelta, kDwell, s_, d_, observations, kLookahead));
  }
  constexpr State state() const noexcept { return static_cast<State>(s_.state); }
  constexpr Bits controllers() const noexcept { return s_.controllers; }
  constexpr bool started() const noexcept { return s_.started; }

 private:
  ltlc::runtime::BasicSupervisorState<Bits> s_{};
  ltlc::runtime::DwellState d_{};
};
static_assert(std::is_trivially_copyable<Controller>::value, "ltlc: Controller");

// ---- Continuous part (paper Sec. IV): φ, ∇φ, blending, fading, secondary laws ----

inline constexpr ltlc::runtime::NavModel<Pair> kNav{
    kNavKind,           kNumRobots,         kWorkspaceCenterX,     kWorkspaceCenterY,
    kGoal.data(),       kWall.data(),       kLnWall.data(),        kNavK,
    kNavLambda,         kNavInvH,           kSaturationDistanceSq, kLnGFar,
    kPairwiseFar,       kPairs.data(),      kNumPairs,             kRelationLevel.data(),
    kRelationLow.data(), kLevelSize.data(), kNumRelations,         kObstaclePairs.data(),
    kNumObstaclePairs,  kObstacleCentre.data(), kWorkspaceRectangle, kWorkspaceX0,
    kWorkspaceY0,       kWorkspaceX1,       kWorkspaceY1,          kRobotRadius.data()};

template <class T>
struct NavResult {
  T phi;                           // φ in [0, 1]; 1 outside the free space
  std::array<T, kDimension> grad;  // ∇φ (0 outside the free space)
  bool feasible;                   // false: contact, outside W, or a non-finite input
};

/// The two per-relation work arrays of navigation(); pass one explicitly (e.g. static) to
/// keep large teams off the stack: sizeof = 2·(kNumRelations + 1)·sizeof(T).
template <class T>
struct NavScratch {
  std::array<T, kNumRelations + 1> b;     // b_R
  std::array<T, kNumRelations + 1> part;  // (∂g/∂b)/g − τ_R/b_R
};

/// γ_ref of a run from its start x0: γ_d(x0) = Σ_i ‖x0_i − g_i‖², so that γ̂(x0) = 1
/// (1 for the printed form, or when x0 is the goal).  Compute it once per run, from the
/// run's own start.
template <class T = Scalar>
constexpr double reference_gamma(const std::array<T, kDimension>& x0) noexcept {
  return ltlc::runtime::reference_gamma(
      kNavKind, ltlc::runtime::goal_distance_squared(kGoal.data(), x0.data(), kNumRobots));
}

/// φ and ∇φ at x for a run whose γ_ref is `gamma_ref` (reference_gamma of its start).
template <class T = Scalar>
NavResult<T> navigation(const std::array<T, kDimension>& x, double gamma_ref,
                        NavScratch<T>& scratch) noexcept {
  ltlc::runtime::NavArrays<T, kNumRobots, kNumPairs> arrays;
  NavResult<T> out{T(1), {}, false};
  const ltlc::runtime::NavValue<T> v = ltlc::runtime::navigation<T>(
      kNav, x.data(), gamma_ref, arrays.work(scratch.b.data(), scratch.part.data()),
      out.grad.data());
  out.phi = v.phi;
  out.feasible = v.feasible;
  return out;
}

/// The same with the scratch arrays on the stack (sizeof(NavScratch<T>) bytes).
template <class T = Scalar>
NavResult<T> navigation(const std::array<T, kDimension>& x, double gamma_ref) noexcept {
  NavScratch<T> scratch{};
  return navigation<T>(x, gamma_ref, scratch);
}

template <class T>
using BlendWeights = ltlc::runtime::BlendWeights<T>;

/// β of eq. (5): c1, c2±, the guarded c2+·c3 (docs/errata.md E11).
template <class T = Scalar>
constexpr BlendWeights<T> blend_weights(const std::array<T, kDimension>& grad_phi,
                                        const std::array<T, kDimension>& u2) noexcept {
  return ltlc::runtime::blend_weights<T>(grad_phi.data(), u2.data(), kDimension, kGain, kEps1,
                                         kEps2);
}

/// u = −k1∇φ + β·u2 (eq. 7 with u2 = u2*, the faded secondary signal).
template <class T = Scalar>
constexpr std::array<T, kDimension> global_control(const std::array<T, kDimension>& grad_phi,
                                                 const std::array<T, kDimension>& u2,
                                                 BlendWeights<T>* weights = nullptr) noexcept {
  const BlendWeights<T> bw = blend_weights<T>(grad_phi, u2);
  if (weights != nullptr) *weights = bw;
  std::array<T, kDimension> u{};
  ltlc::runtime::global_control<T>(grad_phi.data(), u2.data(), kDimension, kGain, bw.beta,
                                   u.data());
  return u;
}

/// u = −k1·σ·∇φ + β·u2 with the far-field gain σ ≥ 1 (docs/navigation.md, "The flat far
/// field"; σ = 1 unless u2 = 0 or φ > kFarFieldPhi, and k1‖∇φ‖ < kFarFieldRate·‖x − g‖) at
/// the robots' positions x with φ = phi: the law the closed loop of ltlc simulate applies.
/// β is that of k1.
template <class T = Scalar>
constexpr std::array<T, kDimension> global_control(const std::array<T, kDimension>& x, T phi,
                                                 const std::array<T, kDimension>& grad_phi,
                                                 const std::array<T, kDimension>& u2,
                                                 BlendWeights<T>* weights = nullptr) noexcept {
  using std::sqrt;
  const BlendWeights<T> bw = blend_weights<T>(grad_phi, u2);
  if (weights != nullptr) *weights = bw;
  T g2 = T(0), d2 = T(0);
  bool global_only = true;
  for (std::size_t c = 0; c < kDimension; ++c) {
    g2 += grad_phi[c] * grad_phi[c];
    d2 += (x[c] - T(kGoal[c])) * (x[c] - T(kGoal[c]));
    global_only = global_only && u2[c] == T(0);
  }
  const T sigma = ltlc::runtime::far_field_gain<T>(phi, sqrt(g2), sqrt(d2), global_only, kGain,
                                                   kFarFieldRate, kFarFieldPhi);
  // k1·σ: a scalar gain, so the blend's bound on φ̇ still holds (σ ≥ 1).
  const T gain = T(kGain) * sigma;
  std::array<T, kDimension> u{};
  for (std::size_t c = 0; c < kDimension; ++c) {
    u[c] = -gain * grad_phi[c];
    if (bw.beta != T(0)) u[c] += bw.beta * u2[c];
  }
  return u;
}

/// Corrected eq. (6) (docs/errata.md E12): u2*(τ) = (1 − τ/ε3)·u⁻ + (τ/ε3)·u2 on [0, ε3],
/// u2 after.
template <class T = Scalar>
constexpr std::array<T, kDimension> fade(T tau, const std::array<T, kDimension>& u_minus,
                                       const std::array<T, kDimension>& u2) noexcept {
  std::array<T, kDimension> out{};
  ltlc::runtime::fade<T>(tau, kEps3, u_minus.data(), u2.data(), out.data(), kDimension);
  return out;
}

/// Tracks t_Tr and u⁻ (docs/errata.md E12): a fade starts when the *set of active
/// controllers* changes, from the u2* applied just before the change.  The first
/// set_active() only records the set.
template <class T = Scalar>
class Fader : public ltlc::runtime::Fader<T, std::array<T, kDimension>, Bits> {
  using Base = ltlc::runtime::Fader<T, std::array<T, kDimension>, Bits>;

 public:
  constexpr Fader() noexcept : Base(kEps3) {}
  constexpr std::array<T, kDimension> apply(T t, const std::array<T, kDimension>& u2) const noexcept {
    std::array<T, kDimension> out{};
    Base::apply(t, u2.data(), out.data(), kDimension);
    return out;
  }
};

inline constexpr ltlc::runtime::SecondaryLaws kSecondary{
    kLinearRanges.data(), kLinearTerms.data(), kLinearOffsets.data(), kLinearGain.data(),
    kNumControllers};

/// u2 = Σ over active controllers of −k(A x + s_B·B) (paper Sec. IV: the signals of
/// simultaneously active controllers add).
template <class T = Scalar>
constexpr std::array<T, kDimension> secondary(Bits active,
                                            const std::array<T, kDimension>& x) noexcept {
  std::array<T, kDimension> u{}, ax{};
  ltlc::runtime::secondary_signal<T>(kSecondary, active, x.data(), u.data(), ax.data(),
                                     kDimension);
  return u;
}

/// ẋ of the virtual timers (paper Sec. IV): timer k (kTimerNames[k]) runs at rate 1 while
/// its controller is active.
template <class T = Scalar>
constexpr std::array<T, kNumTimers> timer_rates(Bits active) noexcept {
  std::array<T, kNumTimers> r{};
  ltlc::runtime::timer_rates<T, Bits>(kTimerControllerBit.data(), kNumTimers, active, r.data());
  return r;
}

/// Advances the timers by dt with the controller set `active` held (zero-order hold between
/// samples, as in ltlc's closed loop).
template <class T = Scalar>
constexpr void advance_timers(std::array<T, kNumTimers>& timers, Bits active, T dt) noexcept {
  const std::array<T, kNumTimers> r = timer_rates<T>(active);
  for (std::size_t k = 0; k < kNumTimers; ++k) timers[k] += r[k] * dt;
}

inline constexpr ltlc::runtime::ObserverProgram kObserverProgram{
    kObserverTerms.data(),   kObserverConstraints.data(),
    kObserverNodes.data(),   kObservers.data(),
    kNumObservations,        kObserverStackSize,
    kObserverRegions.data(), kObserverVertices.data()};

/// The observation bits at a sampling instant: bit i = observation i holds in state x with
/// the virtual timers `timers` (kTimerNames; they start at 0 and advance_timers() drives
/// them).
template <class T = Scalar>
Bits observe(const std::array<T, kDimension>& x, const std::array<T, kNumTimers>& timers) noexcept {
  std::array<ltlc::runtime::Truth, kObserverStackSize> stack{};
  return ltlc::runtime::observe_bits<T, Bits>(kObserverProgram, x.data(), timers.data(),
                                              stack.data());
}

/// The same for a task whose observers read no timer (kNumTimers == 0); a task with timers
/// must pass them, so this overload does not compile for it.
template <class T = Scalar, std::size_t Timers = kNumTimers>
Bits observe(const std::array<T, kDimension>& x) noexcept {
  static_assert(Timers == 0,
                "ltlc: this task's observers read virtual timers: call observe(x, timers)");
  return observe<T>(x, std::array<T, kNumTimers>{});
}
