// Deterministic random numbers with a fixed algorithm.
//
// std:: distributions are implementation-defined, so every random draw in foresight goes through
// this class: the same seed gives the same numbers on every platform and build.
#ifndef FORESIGHT_CORE_RNG_H_
#define FORESIGHT_CORE_RNG_H_

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace foresight {

// SplitMix64 step; also used to derive seeds from several integers.
inline std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Mixes a list of integers (e.g. sweep seed, task index, episode) into one seed.
inline std::uint64_t SeedFor(std::initializer_list<std::uint64_t> parts) {
  std::uint64_t state = 0x5EED5EED5EED5EEDULL;
  std::uint64_t out = 0;
  for (std::uint64_t p : parts) {
    state ^= p + 0x9E3779B97F4A7C15ULL + (state << 6) + (state >> 2);
    out = SplitMix64(state);
  }
  return out;
}

// xoshiro256** generator. Not thread-safe: give each thread its own instance.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& word : s_) word = SplitMix64(sm);
  }

  std::uint64_t NextU64() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n); n > 0.
  std::uint64_t Below(std::uint64_t n) { return NextU64() % n; }
  // Standard normal by Box-Muller (one value per call; the pair's second half is dropped so
  // the stream does not depend on call history).
  double Normal() {
    double u1 = Uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace foresight

#endif  // FORESIGHT_CORE_RNG_H_
