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

template <OcpModel M>
Status integrate_converged(Integrator<M>& integrator, const double* x, const double* u, const double* p,
                           double* x_next, double* Sx, double* Su) {
  if constexpr (M::integrator != IntegratorKind::explicit_rk4) {
    constexpr int max_calls = 100;
    constexpr double relative_change = 1e-13;
    std::array<double, M::nx> previous{}, current{};
    bool settled = false;
    for (int call = 0; call < max_calls && !settled; ++call) {
      if (const Status s = integrator.integrate(x, u, p, current.data(), nullptr, nullptr);
          s != Status::success)
        return s;
      double change = 0.0, size = 1.0;
      for (int i = 0; i < M::nx; ++i) {
        change = std::max(change, std::abs(current[i] - previous[i]));
        size = std::max(size, std::abs(current[i]));
      }
      settled = call > 0 && change <= relative_change * size;
      previous = current;
    }
    if (!settled) return Status::max_iterations;
  }
  return integrator.integrate(x, u, p, x_next, Sx, Su);
}

}  // namespace ocpgen::reference
