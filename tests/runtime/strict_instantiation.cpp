// Built (not run) by tests/runtime/CMakeLists.txt with the strict flags of generated code:
// every runtime template instantiated for float and double, so that a warning in any of
// them fails the build.
#include "runtime/ltlc_runtime.h"

namespace rt = ltlc::runtime;
// The generated headers' vector type for tasks of at most 64 observations and controllers.
using Bits = std::uint64_t;

namespace {

struct Row {
  Bits reads;
  std::uint8_t first_cell;
};
struct Cell {
  std::uint8_t first_choice, num_choices, first_cube, num_cubes;
};
struct Choice {
  Bits controllers, free;
  std::uint8_t next;
  std::uint16_t edge;
};
struct Cube {
  Bits mask, value;
  std::uint8_t next;
  std::uint16_t edge;
};
enum class State : std::uint8_t { S0, S1 };

constexpr std::array<Row, 2> kRows{{{0b1u, 0u}, {0u, 2u}}};
constexpr std::array<Cell, 3> kCells{{{0u, 1u, 0u, 1u}, {1u, 1u, 1u, 1u}, {2u, 1u, 2u, 1u}}};
constexpr std::array<Choice, 3> kChoices{
    {{0b1u, 0u, 0u, 0u}, {0u, 0b1u, 1u, 1u}, {0b1u, 0u, 1u, 2u}}};
constexpr std::array<Cube, 3> kCubes{
    {{0b1u, 0b1u, 0u, 0u}, {0u, 0u, 1u, 1u}, {0b1u, 0b1u, 1u, 2u}}};
constexpr std::array<State, 1> kInitial{{State::S0}};
constexpr rt::DeltaTables<Row, Cell, Choice, Cube, State, Bits> kDelta{
    kRows.data(), 2,    kCells.data(), kChoices.data(), kCubes.data(), kInitial.data(), 1,
    0b1u,         false};
constexpr rt::BasicStepResult<Bits> kFirst = rt::step(kDelta, 0u, 0u, 0u);
static_assert(kFirst.status == rt::StepStatus::Ok && kFirst.controllers == 0b1u, "constexpr step");
static_assert(rt::choose_initial(kDelta, 1u).found, "constexpr choose_initial");

constexpr std::array<rt::NavPair<std::uint8_t>, 1> kPairs{{{0u, 1u, 0.04, 0.05}}};
constexpr std::array<double, 4> kGoal{{0.5, 0.0, -0.5, 0.0}};
constexpr std::array<rt::NavPair<std::uint8_t>, 2> kObstaclePairs{
    {{0u, 0u, 0.0225, 0.0675}, {1u, 0u, 0.0225, 0.0675}}};
constexpr std::array<double, 2> kObstacleCentre{{0.0, 0.6}};
constexpr std::array<double, 2> kRadius{{0.05, 0.05}};
constexpr std::array<double, 2> kWall{{1.0, 1.0}};
constexpr std::array<double, 2> kLnWall{{0.0, 0.0}};
constexpr std::array<std::uint8_t, 2> kLevel{{0u, 1u}};
constexpr std::array<std::uint8_t, 2> kLow{{0u, 0u}};
constexpr std::array<std::uint32_t, 2> kLevelSize{{1u, 1u}};

template <class T>
T exercise(rt::NavKind kind, bool rectangle) {
  const rt::NavModel<rt::NavPair<std::uint8_t>> m{kind,
                                                  2,
                                                  0.0,
                                                  0.0,
                                                  kGoal.data(),
                                                  kWall.data(),
                                                  kLnWall.data(),
                                                  4.0,
                                                  1.0,
                                                  2.0,
                                                  0.09,
                                                  0.0,
                                                  0.4,
                                                  kPairs.data(),
                                                  1,
                                                  kLevel.data(),
                                                  kLow.data(),
                                                  kLevelSize.data(),
                                                  1,
                                                  kObstaclePairs.data(),
                                                  2,
                                                  kObstacleCentre.data(),
                                                  rectangle,
                                                  -1.0,
                                                  -1.0,
                                                  1.0,
                                                  1.0,
                                                  kRadius.data()};
  rt::NavArrays<T, 2, 1> arrays;
  std::array<T, 2> b{}, part{};
  const std::array<T, 4> x{{T(-0.2), T(0.1), T(0.3), T(-0.1)}};
  std::array<T, 4> grad{}, u2{{T(0.1), T(0), T(0), T(0)}}, u{}, ax{};
  const rt::NavValue<T> v =
      rt::navigation<T>(m, x.data(), 1.0, arrays.work(b.data(), part.data()), grad.data());
  const rt::BlendWeights<T> w = rt::blend_weights<T>(grad.data(), u2.data(), 4, 2.0, 0.01, 1e-3);
  rt::global_control<T>(grad.data(), u2.data(), 4, 2.0, w.beta, u.data());
  rt::Fader<T, std::array<T, 4>> fader(0.5);
  fader.set_active(1u, T(0), u2);
  fader.set_active(0u, T(0.1), u2);
  fader.apply(T(0.2), u2.data(), u2.data(), 4);
  const std::array<rt::LinearRange, 1> ranges{{{0u, 1u, 0u, 1u}}};
  const std::array<rt::LinearTerm, 1> terms{{{0u, 0u, 1.0}}};
  const std::array<rt::LinearOffset, 1> offsets{{{0u, -0.5}}};
  const std::array<double, 1> gains{{6.0}};
  const rt::SecondaryLaws laws{ranges.data(), terms.data(), offsets.data(), gains.data(), 1};
  rt::secondary_signal<T>(laws, 1u, x.data(), u2.data(), ax.data(), 4);
  const std::array<Bits, 1> timer_bits{{1u}};
  std::array<T, 1> rates{};
  rt::timer_rates<T, Bits>(timer_bits.data(), 1, 1u, rates.data());
  const std::array<rt::ObserverTerm, 3> oterms{
      {{1.0, rt::VariableKind::RobotDistance, 0u, 2u, 0.0, 0.0},
       {-1.0, rt::VariableKind::Timer, 0u, 0u, 0.0, 0.0},
       {1.0, rt::VariableKind::RegionDistance, 2u, 1u, 0.0, 0.0}}};
  const std::array<rt::ObserverRegion, 2> regions{
      {{0.0, 0.0, 0.5, 0u, 0u}, {0.5, 0.5, 0.0, 0u, 3u}}};
  const std::array<rt::ObserverVertex, 3> vertices{{{0.0, 0.0}, {1.5, 0.0}, {0.0, 1.5}}};
  const std::array<rt::ObserverConstraint, 3> cons{{{-0.3, 0u, 1u, rt::Comparison::Greater},
                                                    {2.0, 1u, 1u, rt::Comparison::LessEqual},
                                                    {0.0, 2u, 1u, rt::Comparison::LessEqual}}};
  const std::array<rt::ObserverNode, 5> nodes{{{rt::ObserverOp::Constraint, 0u},
                                               {rt::ObserverOp::Not, 0u},
                                               {rt::ObserverOp::Constraint, 1u},
                                               {rt::ObserverOp::Constraint, 2u},
                                               {rt::ObserverOp::Or, 3u}}};
  const std::array<rt::ObserverRange, 1> observers{{{0u, 5u}}};
  const rt::ObserverProgram program{
      oterms.data(),  cons.data(),    nodes.data(), observers.data(), 1, 3,
      regions.data(), vertices.data()};
  std::array<rt::Truth, 2> stack{};
  const Bits o = rt::observe_bits<T, Bits>(program, x.data(), rates.data(), stack.data());
  return v.phi + u[0] + u2[0] + rates[0] + T(static_cast<float>(o)) +
         T(rt::goal_distance_squared(kGoal.data(), x.data(), 2));
}

}  // namespace

float runtime_strict_float() {
  return exercise<float>(rt::NavKind::Normalised, false) +
         exercise<float>(rt::NavKind::Printed, true) +
         exercise<float>(rt::NavKind::Pairwise, false);
}
double runtime_strict_double() {
  return exercise<double>(rt::NavKind::Normalised, true) +
         exercise<double>(rt::NavKind::Printed, false) +
         exercise<double>(rt::NavKind::Pairwise, true);
}

// WideBits (the vectors of tasks with more than 64 observations or controllers) under the
// same flags, in constant expressions.
namespace {
using W2 = rt::WideBits<2>;
constexpr W2 kLow100 = rt::low_bits<W2>(100);
static_assert(rt::popcount(kLow100) == 100u, "WideBits popcount");
static_assert(rt::lowest_bit(W2(1u) << 70) == 70u, "WideBits shift");
// Bits 60..99 selected: bit 90 packs to bit 30 (across the word boundary).
constexpr W2 kMid = kLow100 & ~rt::low_bits<W2>(60);
static_assert(rt::pack_bits(W2(1u) << 90, kMid) == std::uint64_t{1} << 30, "WideBits pack");
static_assert(rt::unpack_bits(std::uint64_t{1} << 30, kMid) == (W2(1u) << 90), "WideBits unpack");
static_assert(W2::from_words(0u, 1u) == (W2(1u) << 64) && (W2(0u) - 1u) == ~W2(0u),
              "WideBits words and borrow");
}  // namespace
