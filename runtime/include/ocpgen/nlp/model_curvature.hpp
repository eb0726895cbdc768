#pragma once
// HessianMode::exact's terms beyond the path rows' curvature (hessian.hpp): the residuals' second
// derivatives sum_i w_i r_i d2r_i/dz2 (the generated *_residual_hessian with c = w .* r) and the
// dynamics' d2(pi_k' Phi_k)/dz2 with the iterate's pi_k (qp/ocp_qp.hpp: the Lagrangian has
// + pi_k' (Phi_k - x_{k+1})). The dynamics term is the one that matters on the aircraft's
// obstacle case: the obstacle's L1 weight flows into the costates, and without the term the
// Gauss-Newton iteration at Ipopt's optimum expands every step by 2.1 (docs/reference.md).
#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/integrators/second_derivatives.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

// Adds both terms to the QP's node blocks at the iterate (x, u, p) with its costates. False if an
// integration fails or a term is not finite (the blocks are then partly changed).
template <OcpModel M, class Qp, class Sol, class Warm, class X, class U, class P>
bool add_model_curvature(Qp& qp, const Sol& duals, Integrator<M>& integrator, const Warm& warm, const X& x,
                         const U& u, const P& p) noexcept {
  if constexpr (HasSecondDerivatives<M>) {
    using Scalar = scalar_t<M>;
    constexpr int nx = M::nx, nu = M::nu, nw = nx + nu;
    qp::Vec<M::ny, Scalar> r, w, c;
    qp::Mat<M::ny, nx, Scalar> Jrx;
    qp::Mat<M::ny, nu, Scalar> Jru;
    qp::Mat<nw, nw, Scalar> H, Hr;
    for (int k = 0; k < M::N; ++k) {
      M::stage_residual(x[k].data(), u[k].data(), p[k].data(), r.data(), Jrx.data(), Jru.data());
      M::stage_weights(p[k].data(), w.data());
      c = (w.array() * r.array()).matrix();
      M::stage_residual_hessian(x[k].data(), u[k].data(), p[k].data(), c.data(), Hr.data());
      // exact (integrators/second_derivatives.hpp), settled from a copy of the interval's warm
      // start so that the iterate's own is not moved
      typename Integrator<M>::WarmStart w = warm[k];
      H.setZero();
      if (!add_dynamics_hessian<M>(integrator, w, x[k].data(), u[k].data(), p[k].data(), duals.pi[k].data(), H))
        return false;
      H += Hr;
      if (!all_finite(H.data(), nw * nw)) return false;
      qp.Q[k] += H.template topLeftCorner<nx, nx>();
      qp.S[k] += H.template bottomLeftCorner<nu, nx>();
      qp.R[k] += H.template bottomRightCorner<nu, nu>();
    }
    qp::Vec<M::nyN, Scalar> rN, wN, cN;
    qp::Mat<M::nyN, nx, Scalar> JrN;
    qp::Mat<nx, nx, Scalar> HN;
    M::terminal_residual(x[M::N].data(), p[M::N].data(), rN.data(), JrN.data());
    M::terminal_weights(p[M::N].data(), wN.data());
    cN = (wN.array() * rN.array()).matrix();
    M::terminal_residual_hessian(x[M::N].data(), p[M::N].data(), cN.data(), HN.data());
    if (!all_finite(HN.data(), nx * nx)) return false;
    qp.Q[M::N] += HN;
    return true;
  } else {
    return false;
  }
}

}  // namespace ocpgen::nlp
