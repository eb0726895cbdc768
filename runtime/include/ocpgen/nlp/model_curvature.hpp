#pragma once
// HessianMode::exact's terms beyond the path rows' curvature (hessian.hpp): the residuals' second
// derivatives sum_i w_i r_i d2r_i/dz2 (the generated *_residual_hessian with c = w .* r) and the
// dynamics' d2(pi_k' Phi_k)/dz2 with the iterate's pi_k (qp/ocp_qp.hpp: the Lagrangian has
// + pi_k' (Phi_k - x_{k+1})). The dynamics term is the one that matters on the aircraft's
// obstacle case: the obstacle's L1 weight flows into the costates, and without the term the
// Gauss-Newton iteration at Ipopt's optimum expands every step by 2.1 (docs/reference.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

#include "ocpgen/integrators/all_finite.hpp"
#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/integrators/settled.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::nlp {

// H = d2(pi' Phi)/dz2 at z = (x, u), Phi the settled interval map, by central differences of its
// sensitivities: column j is ([A B](z + h_j e_j) - [A B](z - h_j e_j))' pi / (2 h_j), symmetrised,
// h_j = 6e-6 max(1, |z_j|) (the cube root of the machine epsilon: truncation h^2 against the
// rounding of the differenced sensitivities, ~1e-13 / h). Each point is settled from a copy of
// the interval's warm start, so the iterate's own is not moved. False if an integration fails.
template <OcpModel M>
bool dynamics_curvature(Integrator<M>& integrator, const typename Integrator<M>::WarmStart& warm, const double* x,
                        const double* u, const double* p, const qp::Vec<M::nx>& pi,
                        qp::Mat<M::nx + M::nu, M::nx + M::nu>& H) noexcept {
  constexpr int nx = M::nx, nw = M::nx + M::nu;
  std::array<double, nw> z{};
  std::copy(x, x + nx, z.begin());
  std::copy(u, u + M::nu, z.begin() + nx);
  std::array<double, nx> x_next{};
  qp::Mat<nx, nx> A;
  qp::Mat<nx, M::nu> B;
  H.setZero();
  for (int j = 0; j < nw; ++j) {
    const double h = 6e-6 * std::max(1.0, std::abs(z[j]));
    for (const double side : {1.0, -1.0}) {
      std::array<double, nw> zj = z;
      zj[j] += side * h;
      typename Integrator<M>::WarmStart w = warm;
      if (integrate_settled<M>(integrator, w, zj.data(), zj.data() + nx, p, x_next.data()) != Status::success ||
          integrator.integrate(w, zj.data(), zj.data() + nx, p, x_next.data(), A.data(), B.data()) != Status::success)
        return false;
      H.col(j).template head<nx>() += (side / (2.0 * h)) * (A.transpose() * pi);
      H.col(j).template tail<M::nu>() += (side / (2.0 * h)) * (B.transpose() * pi);
    }
  }
  H = 0.5 * (H + H.transpose()).eval();
  return true;
}

// Adds both terms to the QP's node blocks at the iterate (x, u, p) with its costates. False if an
// integration fails or a term is not finite (the blocks are then partly changed).
template <OcpModel M, class Qp, class Sol, class Warm, class X, class U, class P>
bool add_model_curvature(Qp& qp, const Sol& duals, Integrator<M>& integrator, const Warm& warm, const X& x,
                         const U& u, const P& p) noexcept {
  if constexpr (HasSecondDerivatives<M>) {
    constexpr int nx = M::nx, nu = M::nu, nw = nx + nu;
    qp::Vec<M::ny> r, w, c;
    qp::Mat<M::ny, nx> Jrx;
    qp::Mat<M::ny, nu> Jru;
    qp::Mat<nw, nw> H, Hr;
    for (int k = 0; k < M::N; ++k) {
      M::stage_residual(x[k].data(), u[k].data(), p[k].data(), r.data(), Jrx.data(), Jru.data());
      M::stage_weights(p[k].data(), w.data());
      c = (w.array() * r.array()).matrix();
      M::stage_residual_hessian(x[k].data(), u[k].data(), p[k].data(), c.data(), Hr.data());
      if (!dynamics_curvature<M>(integrator, warm[k], x[k].data(), u[k].data(), p[k].data(), duals.pi[k], H))
        return false;
      H += Hr;
      if (!all_finite(H.data(), nw * nw)) return false;
      qp.Q[k] += H.template topLeftCorner<nx, nx>();
      qp.S[k] += H.template bottomLeftCorner<nu, nx>();
      qp.R[k] += H.template bottomRightCorner<nu, nu>();
    }
    qp::Vec<M::nyN> rN, wN, cN;
    qp::Mat<M::nyN, nx> JrN;
    qp::Mat<nx, nx> HN;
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
