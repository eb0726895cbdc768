#pragma once
// ocpgen::Integrator<M>: the integrator M::integrator names, over one shooting interval of length
// M::dt in M::integrator_steps steps. Every choice offers the same interface:
//   Status integrate(const double* x, const double* u, const double* p,
//                    double* x_next, double* Sx, double* Su) noexcept      (own warm start)
//   Status integrate(WarmStart& w, x, u, p, x_next, Sx, Su) noexcept     (caller-held warm start)
// so the RTI driver keeps one WarmStart per interval and one integrator workspace in total.
#include <type_traits>

#include "ocpgen/integrators/collocation.hpp"
#include "ocpgen/integrators/erk4.hpp"
#include "ocpgen/model.hpp"

namespace ocpgen {

template <OcpModel M>
using Integrator = std::conditional_t<M::integrator == IntegratorKind::explicit_rk4, Erk4<M>,
                                      Collocation<M, M::integrator, M::integrator_stages>>;

}  // namespace ocpgen
