#pragma once
// One shooting interval of the runtime integrator as a function of (x, u, p) alone.
//
// A collocation integrator runs a fixed number of Newton iterations from its warm start, so a single
// call depends on the call history. Repeating the call until x_next settles solves the collocation
// equations, which makes Phi the exact collocation map: the NLP whose solution is also the fixed
// point of the RTI solver's full SQP (there the warm starts converge along with the iterates).
// An explicit integrator needs one call.
#include <algorithm>
#include <array>
#include <cmath>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen/status.hpp>

namespace ocpgen::reference {

// A collocation call whose Newton iteration does not contract from the warm start fails and drops
// that warm start (docs/rti.md); the settling is then started once more, cold. Measured: the
// finite-difference Hessian's points z +- h e_j on the U-turn (node 12, e3_y) failed from the warm
// start of the neighbouring point and settle cold, so Ipopt no longer stops at
// Invalid_Number_Detected there.
template <OcpModel M>
Status integrate_converged(Integrator<M>& integrator, const double* x, const double* u, const double* p,
                           double* x_next, double* Sx, double* Su) {
  if constexpr (M::integrator != IntegratorKind::explicit_rk4) {
    constexpr int max_calls = 100;
    constexpr double relative_change = 1e-13;
    const auto settle = [&]() {
      std::array<double, M::nx> previous{}, current{};
      for (int call = 0; call < max_calls; ++call) {
        if (const Status s = integrator.integrate(x, u, p, current.data(), nullptr, nullptr); s != Status::success)
          return s;
        double change = 0.0, size = 1.0;
        for (int i = 0; i < M::nx; ++i) {
          change = std::max(change, std::abs(current[i] - previous[i]));
          size = std::max(size, std::abs(current[i]));
        }
        if (call > 0 && change <= relative_change * size) return Status::success;
        previous = current;
      }
      return Status::max_iterations;
    };
    Status s = settle();
    if (s == Status::numerical_failure) s = settle();
    if (s != Status::success) return s;
  }
  return integrator.integrate(x, u, p, x_next, Sx, Su);
}

}  // namespace ocpgen::reference
