#pragma once
// Random numbers that are the same on every platform and standard library: std::mt19937_64's
// output sequence is fixed by the standard, but std::uniform_real_distribution and
// std::normal_distribution are not, so the distributions are our own.
#include <cmath>
#include <cstdint>
#include <random>

#include "airframe.hpp"

namespace flight {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t bits() { return engine_(); }

  // Uniform on [0, 1): the top 53 bits of one draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal by the Box-Muller transform (both uniforms from this engine, u1 in (0, 1]).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * airframe::pi * u2);
  }

  // Uniform on the unit sphere (Marsaglia's normal-vector method).
  Vec3 direction() {
    for (;;) {
      const Vec3 v{normal(), normal(), normal()};
      const double n = std::hypot(v[0], v[1], v[2]);
      if (n > 1e-12) return {v[0] / n, v[1] / n, v[2] / n};
    }
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace flight
