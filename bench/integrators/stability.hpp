#pragma once
// Linear stability of a Runge-Kutta method on the aircraft: the largest amplification |R(h lambda)|
// over the decaying modes (Re lambda < 0) of df/dx at the envelope points, with
// R(z) = 1 + z b^T (I - z A)^-1 1 the method's stability function (Hairer & Wanner II, IV.3). Above
// 1, a mode that decays in the aircraft grows from step to step in the integrator: an explicit
// method past its stability limit.
#include <complex>
#include <vector>

#include "flight_envelope.hpp"

namespace ocpgen::bench {

struct Tableau {
  std::vector<std::vector<double>> A;
  std::vector<double> b;
};

// Eigenvalues of df/dx at each point (the model's dense Jacobian).
std::vector<std::complex<double>> jacobian_eigenvalues(const std::vector<EnvelopePoint>& points);

double max_amplification(const Tableau& method, double h, const std::vector<std::complex<double>>& eigenvalues);

}  // namespace ocpgen::bench
