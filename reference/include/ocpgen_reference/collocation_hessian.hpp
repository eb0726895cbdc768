#pragma once
// The exact Hessian d2(lambda' Phi)/dz2, z = (x, u), of the runtime's collocation map Phi
// (ocpgen/integrators/collocation.hpp, Radau IIA or Gauss-Legendre), by the implicit function
// theorem, at the converged stage derivatives K of every step (the reference settles the Newton
// iteration, converged_integration.hpp, so Phi is the exact collocation map).
//
// Per step, G(K, x_s, u) = k_i - f(X_i, u) = 0 with X_i = x_s + h sum_l a_il k_l, and
// x_{s+1} = x_s + h sum_i b_i k_i. With the Lagrangian lambda' x_S - sum nu_i' G_i, stationarity in
// K gives the adjoint of the collocation equations,
//   (dG/dK)' nu = h (b (x) lambda_{s+1}),   lambda_s = lambda_{s+1} + sum_i fx(X_i)' nu_i,
// and the Hessian of the reduced function is that of the Lagrangian along dK/dz: only the
// evaluations f(X_i, u) are nonlinear, so each stage point adds T' d2(nu_i' f) T with
// T = [dX_i/dz; 0 I] (stage_curvature.hpp); dK/dz = (dG/dK)^-1 [fx(X_i) S + [0 fu(X_i)]] is the
// integrator's own IFT sensitivity, chained over the steps.
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen_reference/converged_integration.hpp>
#include <ocpgen_reference/stage_curvature.hpp>
#include <vector>

namespace ocpgen::reference {

template <OcpModel M>
requires HasSecondDerivatives<M>
class CollocationHessian {
  static_assert(M::integrator != IntegratorKind::explicit_rk4);

 public:
  static constexpr int nx = M::nx, nu = M::nu, nz = nx + nu, steps = M::integrator_steps;
  static constexpr int s = M::integrator_stages, nK = s * nx;
  using Vector = Eigen::Matrix<double, nx, 1>;
  using Sensitivity = Eigen::Matrix<double, nx, nz>;
  using Block = Eigen::Matrix<double, nz, nz>;

  // One integrator per shooting interval, so each keeps its own warm start.
  explicit CollocationHessian(int intervals) : integrators_(std::make_unique<Integrator<M>[]>(intervals)) {}

  // H += d2(lambda' Phi(x, u, p))/dz2 on shooting interval k. Returns false if the collocation
  // equations do not settle or a value is not finite.
  bool add(int k, const double* x, const double* u, const double* p, const double* lambda, Block& H) {
    Integrator<M>& integrator = integrators_[k];
    std::array<double, nx> x_next{};
    if (integrate_converged<M>(integrator, x, u, p, x_next.data(), nullptr, nullptr) != Status::success)
      return false;
    forward(x, u, p, integrator.warm_start().K.data());
    Vector lambda_step = Eigen::Map<const Vector>(lambda);
    for (int step = steps - 1; step >= 0; --step) {
      const Step& st = steps_[step];
      Eigen::Matrix<double, nK, 1> rhs;
      for (int i = 0; i < s; ++i) rhs.template segment<nx>(i * nx) = (h * tableau.b[i]) * lambda_step;
      const Eigen::Matrix<double, nK, 1> nu_all = st.lu.transpose().solve(rhs);
      for (int i = 0; i < s; ++i) {
        const Vector nu_i = nu_all.template segment<nx>(i * nx);
        lambda_step += st.fx[i].transpose() * nu_i;
        add_stage_curvature<M>(st.X[i].data(), u, p, nu_i, st.dX[i], H);
      }
    }
    return H.allFinite();
  }

 private:
  static constexpr double h = M::dt / steps;
  static constexpr auto tableau = Integrator<M>::tableau;

  struct Step {
    std::array<Vector, s> X;
    std::array<Sensitivity, s> dX;  // dX_i/dz
    std::array<Eigen::Matrix<double, nx, nx>, s> fx;
    Eigen::PartialPivLU<Eigen::Matrix<double, nK, nK>> lu;  // of dG/dK
  };

  // Stage points, fx there, dG/dK and the IFT sensitivities of every step, from the stage
  // derivatives K[(step * s + i) * nx + r] (collocation.hpp's warm start).
  void forward(const double* x, const double* u, const double* p, const double* K) {
    Vector xs = Eigen::Map<const Vector>(x), f;
    Sensitivity S = Sensitivity::Zero();
    S.template leftCols<nx>().setIdentity();
    Eigen::Matrix<double, nx, nu> fu;
    for (int step = 0; step < steps; ++step) {
      Step& st = steps_[step];
      const double* Ks = K + step * nK;
      const auto k_of = [&](int l) { return Eigen::Map<const Vector>(Ks + l * nx); };
      Eigen::Matrix<double, nK, nK> dG = Eigen::Matrix<double, nK, nK>::Identity();
      Eigen::Matrix<double, nK, nz> rhs;
      for (int i = 0; i < s; ++i) {
        st.X[i] = xs;
        for (int l = 0; l < s; ++l) st.X[i] += (h * tableau.A[i][l]) * k_of(l);
        M::ode_jacobian(st.X[i].data(), u, p, f.data(), st.fx[i].data(), fu.data());
        for (int l = 0; l < s; ++l)
          dG.template block<nx, nx>(i * nx, l * nx) -= (h * tableau.A[i][l]) * st.fx[i];
        rhs.template middleRows<nx>(i * nx) = st.fx[i] * S;
        rhs.template block<nx, nu>(i * nx, nx) += fu;
      }
      st.lu.compute(dG);
      const Eigen::Matrix<double, nK, nz> dK = st.lu.solve(rhs);
      for (int i = 0; i < s; ++i) {
        st.dX[i] = S;
        for (int l = 0; l < s; ++l) st.dX[i] += (h * tableau.A[i][l]) * dK.template middleRows<nx>(l * nx);
      }
      for (int i = 0; i < s; ++i) {
        xs += (h * tableau.b[i]) * k_of(i);
        S += (h * tableau.b[i]) * dK.template middleRows<nx>(i * nx);
      }
    }
  }

  std::unique_ptr<Integrator<M>[]> integrators_;
  std::array<Step, steps> steps_{};
};

}  // namespace ocpgen::reference
