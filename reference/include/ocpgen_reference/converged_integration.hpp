#pragma once
// One shooting interval of the runtime integrator as a function of (x, u, p) alone, with its
// sensitivities: the exact collocation map, the NLP whose solution is also the fixed point of the
// runtime's full SQP on the settled map (there the warm starts converge along with the iterates).
#include <array>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/integrators/settled.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen/status.hpp>

namespace ocpgen::reference {

// The settling (ocpgen/integrators/settled.hpp, up to 100 calls here) then one call for the
// sensitivities at the settled stages. Measured: the finite-difference Hessian's points z +- h e_j
// on the U-turn (node 12, e3_y) failed from the warm start of the neighbouring point and settle
// cold, so Ipopt no longer stops at Invalid_Number_Detected there.
template <OcpModel M>
Status integrate_converged(Integrator<M>& integrator, const double* x, const double* u, const double* p,
                           double* x_next, double* Sx, double* Su) {
  if constexpr (M::integrator != IntegratorKind::explicit_rk4) {
    std::array<double, M::nx> settled{};
    const Status s = integrate_settled<M>(integrator, integrator.warm_start(), x, u, p, settled.data(), 100);
    if (s != Status::success) return s;
  }
  return integrator.integrate(x, u, p, x_next, Sx, Su);
}

}  // namespace ocpgen::reference
