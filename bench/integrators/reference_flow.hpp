#pragma once
// The reference each integrator is measured against: the exact flow of the aircraft ODE over one
// shooting interval, with its sensitivities, by Boost.Odeint's adaptive Dormand-Prince 5(4) on the
// state and the variational equations together (absolute and relative tolerance 1e-11).
#include <array>

#include "flight_envelope.hpp"

namespace ocpgen::bench {

struct Flow {
  std::array<double, nx> x_next;
  std::array<double, nx * nx> Sx;  // column-major
  std::array<double, nx * nu> Su;
  int steps;                       // accepted steps of the adaptive method
};

Flow reference_flow(const EnvelopePoint& point, double dt);

}  // namespace ocpgen::bench
