#pragma once
// The state the controller measures: the plant's state with Gaussian noise on position, velocity,
// attitude and body rates (the surface deflections and the thrust state are known exactly). The
// attitude noise is a small rotation of the body axes, R_measured = R Exp(delta) with delta a
// rotation vector in body axes, so the measured attitude stays orthonormal, as an attitude
// estimator's output would be; nothing needs re-orthonormalising before the controller sees it.
#include <cstdint>

#include "campaign_draw.hpp"
#include "portable_random.hpp"

namespace flight {

class MeasurementNoise {
 public:
  MeasurementNoise(std::uint64_t seed, NoiseSigmas sigmas) : random_(seed), sigmas_(sigmas) {}

  State measure(const State& x);

 private:
  PortableRandom random_;
  NoiseSigmas sigmas_;
};

}  // namespace flight
