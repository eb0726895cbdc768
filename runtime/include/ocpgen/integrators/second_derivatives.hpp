#pragma once
// The exact second derivatives of one shooting interval: H += d2(lambda' Phi)/dz2, z = (x, u), of
// the integrator's own discrete map Phi (not of the ODE's flow), heap-free.
//
// Phi is built from linear combinations and evaluations K = f(X, u) at stage points X(z).
// Differentiating lambda' Phi(z) twice, the linear steps add nothing and every evaluation adds
// T' d2(a' f)/d(X,u)2 T, with a the adjoint of its output (d(lambda' Phi)/dK) and T = [dX/dz; 0 I]
// the forward sensitivity of its input: the second-order adjoint, forward over reverse
// (Griewank & Walther, "Evaluating Derivatives", 2nd ed., on second-order adjoints).
// - RK4 (erk4.hpp): the forward sweep repeats the stages with their sensitivities, the reverse
//   sweep runs the discrete adjoint a_i = b_i h xbar + c_{i+1} h fx(X_{i+1})' a_{i+1}.
// - Collocation (collocation.hpp), at converged stages (settled.hpp): per step
//   G(K, x_s, u) = k_i - f(X_i, u) = 0, X_i = x_s + h sum_l a_il k_l, x_{s+1} = x_s + h sum_i b_i k_i;
//   by the implicit function theorem the adjoint of the collocation equations is
//   (dG/dK)' nu = h (b (x) lambda_{s+1}), lambda_s = lambda_{s+1} + sum_i fx(X_i)' nu_i, and
//   dK/dz = (dG/dK)^-1 [fx(X_i) S + [0 fu(X_i)]] is the integrator's IFT sensitivity.
// The per-step data (stage points, their sensitivities, fx, the LU of dG/dK) is on the stack:
// ~130 KB for the aircraft (nx 22, 2 stages, 3 steps); only the SQP's exact Hessian calls this.
#include <Eigen/Dense>
#include <array>

#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/integrators/settled.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

namespace integrator_detail {

template <OcpModel M>
using Block = Eigen::Matrix<scalar_t<M>, M::nx + M::nu, M::nx + M::nu>;
template <OcpModel M>
using StateVec = Eigen::Matrix<scalar_t<M>, M::nx, 1>;
template <OcpModel M>
using Sensitivity = Eigen::Matrix<scalar_t<M>, M::nx, M::nx + M::nu>;

// One evaluation's term T' d2(a' f)/d(X,u)2 T.
template <OcpModel M>
  requires HasSecondDerivatives<M>
void add_stage_curvature(const scalar_t<M>* X, const scalar_t<M>* u, const scalar_t<M>* p, const StateVec<M>& a,
                         const Sensitivity<M>& dX, Block<M>& H) noexcept {
  constexpr int nx = M::nx, nu = M::nu;
  Block<M> f_zz, T = Block<M>::Zero();
  M::ode_hessian(X, u, p, a.data(), f_zz.data());
  T.template topRows<nx>() = dX;
  T.template bottomRightCorner<nu, nu>().setIdentity();
  H.noalias() += T.transpose() * f_zz * T;
}

template <OcpModel M>
  requires HasSecondDerivatives<M>
bool add_erk4_hessian(const scalar_t<M>* x, const scalar_t<M>* u, const scalar_t<M>* p, const scalar_t<M>* lambda, Block<M>& H) noexcept {
  constexpr int nx = M::nx, nu = M::nu, steps = M::integrator_steps;
  constexpr scalar_t<M> h = M::dt / steps;
  constexpr std::array<scalar_t<M>, 4> c{0.0, 0.5, 0.5, 1.0};
  constexpr std::array<scalar_t<M>, 4> b{1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  struct StagePoint {
    StateVec<M> X;
    Sensitivity<M> dX;
    Eigen::Matrix<scalar_t<M>, nx, nx> fx;
  };
  std::array<StagePoint, 4 * steps> points;
  StateVec<M> xk = Eigen::Map<const StateVec<M>>(x), k = StateVec<M>::Zero(), f;
  Sensitivity<M> S = Sensitivity<M>::Zero(), dK = Sensitivity<M>::Zero();
  S.template leftCols<nx>().setIdentity();
  Eigen::Matrix<scalar_t<M>, nx, nu> fu;
  for (int step = 0; step < steps; ++step) {  // erk4.hpp's stages, each point kept
    StateVec<M> x_sum = xk;
    Sensitivity<M> S_sum = S;
    for (int i = 0; i < 4; ++i) {
      StagePoint& pt = points[step * 4 + i];
      pt.X = i == 0 ? xk : StateVec<M>(xk + (c[i] * h) * k);
      pt.dX = i == 0 ? S : Sensitivity<M>(S + (c[i] * h) * dK);
      M::ode_forward(pt.X.data(), u, p, pt.dX.data(), k.data(), dK.data());
      M::ode_jacobian(pt.X.data(), u, p, f.data(), pt.fx.data(), fu.data());
      x_sum += (b[i] * h) * k;
      S_sum += (b[i] * h) * dK;
    }
    xk = x_sum;
    S = S_sum;
  }
  StateVec<M> xbar = Eigen::Map<const StateVec<M>>(lambda);
  for (int step = steps - 1; step >= 0; --step) {
    std::array<StateVec<M>, 4> a;
    for (int i = 0; i < 4; ++i) a[i] = (b[i] * h) * xbar;
    StateVec<M> xbar_start = xbar;
    for (int i = 3; i >= 0; --i) {
      const StagePoint& pt = points[step * 4 + i];
      const StateVec<M> Xbar = pt.fx.transpose() * a[i];
      if (i > 0) a[i - 1] += (c[i] * h) * Xbar;
      xbar_start += Xbar;
      add_stage_curvature<M>(pt.X.data(), u, p, a[i], pt.dX, H);
    }
    xbar = xbar_start;
  }
  return H.allFinite();
}

// One collocation step's data at converged stage derivatives.
template <OcpModel M>
struct CollocationStep {
  static constexpr int nx = M::nx, s = M::integrator_stages, nK = s * nx;
  std::array<StateVec<M>, s> X;
  std::array<Sensitivity<M>, s> dX;  // dX_i/dz
  std::array<Eigen::Matrix<scalar_t<M>, nx, nx>, s> fx;
  Eigen::PartialPivLU<Eigen::Matrix<scalar_t<M>, nK, nK>> lu;  // of dG/dK

  // Stage points, fx, dG/dK and the IFT sensitivities from the step's K, the start x_s and its
  // sensitivity S (both advanced to the step's end).
  void forward(const scalar_t<M>* K, const scalar_t<M>* u, const scalar_t<M>* p, StateVec<M>& xs, Sensitivity<M>& S) noexcept {
    constexpr int nu = M::nu, nz = nx + nu;
    constexpr scalar_t<M> h = M::dt / M::integrator_steps;
    constexpr auto tableau = Integrator<M>::tableau;
    const auto k_of = [&](int l) { return Eigen::Map<const StateVec<M>>(K + l * nx); };
    Eigen::Matrix<scalar_t<M>, nK, nK> dG = Eigen::Matrix<scalar_t<M>, nK, nK>::Identity();
    Eigen::Matrix<scalar_t<M>, nK, nz> rhs;
    StateVec<M> f;
    Eigen::Matrix<scalar_t<M>, nx, nu> fu;
    for (int i = 0; i < s; ++i) {
      X[i] = xs;
      for (int l = 0; l < s; ++l) X[i] += (h * tableau.A[i][l]) * k_of(l);
      M::ode_jacobian(X[i].data(), u, p, f.data(), fx[i].data(), fu.data());
      for (int l = 0; l < s; ++l) dG.template block<nx, nx>(i * nx, l * nx) -= (h * tableau.A[i][l]) * fx[i];
      rhs.template middleRows<nx>(i * nx) = fx[i] * S;
      rhs.template block<nx, nu>(i * nx, nx) += fu;
    }
    lu.compute(dG);
    const Eigen::Matrix<scalar_t<M>, nK, nz> dK = lu.solve(rhs);
    for (int i = 0; i < s; ++i) {
      dX[i] = S;
      for (int l = 0; l < s; ++l) dX[i] += (h * tableau.A[i][l]) * dK.template middleRows<nx>(l * nx);
    }
    for (int i = 0; i < s; ++i) {
      xs += (h * tableau.b[i]) * k_of(i);
      S += (h * tableau.b[i]) * dK.template middleRows<nx>(i * nx);
    }
  }
};

// At the converged stage derivatives K (collocation.hpp's warm start of a settled call).
template <OcpModel M>
  requires HasSecondDerivatives<M>
bool add_collocation_hessian(const scalar_t<M>* K, const scalar_t<M>* x, const scalar_t<M>* u, const scalar_t<M>* p,
                             const scalar_t<M>* lambda, Block<M>& H) noexcept {
  constexpr int nx = M::nx, s = M::integrator_stages, nK = s * nx, steps = M::integrator_steps;
  constexpr scalar_t<M> h = M::dt / steps;
  constexpr auto tableau = Integrator<M>::tableau;
  std::array<CollocationStep<M>, steps> st;
  StateVec<M> xs = Eigen::Map<const StateVec<M>>(x);
  Sensitivity<M> S = Sensitivity<M>::Zero();
  S.template leftCols<nx>().setIdentity();
  for (int step = 0; step < steps; ++step) st[step].forward(K + step * nK, u, p, xs, S);
  StateVec<M> lambda_step = Eigen::Map<const StateVec<M>>(lambda);
  for (int step = steps - 1; step >= 0; --step) {
    Eigen::Matrix<scalar_t<M>, nK, 1> rhs;
    for (int i = 0; i < s; ++i) rhs.template segment<nx>(i * nx) = (h * tableau.b[i]) * lambda_step;
    const Eigen::Matrix<scalar_t<M>, nK, 1> nu_all = st[step].lu.transpose().solve(rhs);
    for (int i = 0; i < s; ++i) {
      const StateVec<M> nu_i = nu_all.template segment<nx>(i * nx);
      lambda_step += st[step].fx[i].transpose() * nu_i;
      add_stage_curvature<M>(st[step].X[i].data(), u, p, nu_i, st[step].dX[i], H);
    }
  }
  return H.allFinite();
}

}  // namespace integrator_detail

// H += d2(lambda' Phi(x, u, p))/dz2 on one interval, Phi the settled map: a collocation
// integrator first settles from `warm` (moved to the converged stages). H is (nx+nu)^2,
// column-major. False if the settling fails or a value is not finite.
template <OcpModel M>
  requires HasSecondDerivatives<M>
bool add_dynamics_hessian(Integrator<M>& integrator, typename Integrator<M>::WarmStart& warm, const scalar_t<M>* x,
                          const scalar_t<M>* u, const scalar_t<M>* p, const scalar_t<M>* lambda,
                          integrator_detail::Block<M>& H) noexcept {
  if constexpr (M::integrator == IntegratorKind::explicit_rk4) {
    return integrator_detail::add_erk4_hessian<M>(x, u, p, lambda, H);
  } else {
    std::array<scalar_t<M>, M::nx> x_next{};
    if (integrate_settled<M>(integrator, warm, x, u, p, x_next.data()) != Status::success) return false;
    return integrator_detail::add_collocation_hessian<M>(warm.K.data(), x, u, p, lambda, H);
  }
}

}  // namespace ocpgen
