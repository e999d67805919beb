#pragma once
// Random draws built only on std::mt19937_64's raw output, whose sequence the standard
// fixes. std::uniform_real_distribution and std::normal_distribution are not specified
// bit for bit, so runs would differ between standard libraries if we used them.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>

namespace libero::sim2d::detail {

// SplitMix64: derives independent subsystem seeds from the master seed.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The k-th seed derived from a master seed (one per subsystem).
inline std::uint64_t deriveSeed(std::uint64_t master, int k) {
  std::uint64_t s = master, out = 0;
  for (int i = 0; i <= k; ++i) out = splitmix64(s);
  return out;
}

// Uniform in [0, 1) with 53 random bits.
inline double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

inline bool chance(std::mt19937_64& g, double p) { return uniform(g) < p; }

// Two independent standard normal values (Box-Muller).
inline std::pair<double, double> normal2(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform(g);  // (0, 1]: log is finite
  const double u2 = uniform(g);
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(a), r * std::sin(a)};
}

inline double normal(std::mt19937_64& g) { return normal2(g).first; }

}  // namespace libero::sim2d::detail
