#pragma once
/// \file
/// Counter-based random numbers: every draw is a pure function of (seed, stream, a, b),
/// so a value never depends on how many draws came before it, on which thread made
/// it, or in which order.  The noise of a closed-loop run (sample k, coordinate j) and
/// the inputs of sample i of a sweep (docs/sweep.md) are drawn this way; that is what
/// makes a sweep's outputs independent of the number of threads and a single sample
/// reproducible on its own.
///
/// The mixing function is SplitMix64's finaliser (Steele, Lea and Flood, "Fast
/// splittable pseudorandom number generators", OOPSLA 2014), applied to the words of
/// the key in turn; uniform doubles take the top 53 bits; normal draws use Box–Muller.

#include <cmath>
#include <cstdint>

namespace ltlc::control {

/// Independent uses of one seed.
enum class RandomStream : std::uint64_t {
  ObservationNoise = 1,
  Disturbance = 2,
  SamplingJitter = 3,
  SweepStart = 16,      ///< sampled start positions
  SweepParameter = 17,  ///< sampled --vary values
  SweepSeed = 18,       ///< the noise seed of a sweep's sample
  SweepHeading = 19,    ///< sampled start headings of unicycles
};

constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// 64 random bits for the key (seed, stream, a, b).
constexpr std::uint64_t random_bits(std::uint64_t seed, RandomStream stream, std::uint64_t a,
                                    std::uint64_t b = 0) {
  std::uint64_t h = mix64(seed);
  h = mix64(h ^ static_cast<std::uint64_t>(stream));
  h = mix64(h ^ a);
  return mix64(h ^ b);
}

/// Uniform in [0, 1).
constexpr double uniform01(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// Standard normal draw for the key (Box–Muller on two uniform draws of sub-keys 2b and
/// 2b+1; the first uniform is mapped to (0, 1] so the logarithm is finite).
inline double standard_normal(std::uint64_t seed, RandomStream stream, std::uint64_t a,
                              std::uint64_t b = 0) {
  const double u1 = 1.0 - uniform01(random_bits(seed, stream, a, 2 * b));
  const double u2 = uniform01(random_bits(seed, stream, a, 2 * b + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace ltlc::control
