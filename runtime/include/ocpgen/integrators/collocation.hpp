#pragma once
// Implicit collocation (Radau IIA or Gauss-Legendre, s stages) over one shooting interval of
// M::integrator_steps equal steps, with exact sensitivities by the implicit function theorem.
//
// Per step, the unknowns are the stage derivatives K = (k_1..k_s) of the collocation equations
//   G(K, x) = k_i - f(x + h sum_l a_il k_l, u) = 0,   dG/dK = I - h [a_il fx(X_i)]   (the
//   "collocation
// matrix"). Newton uses a fixed number of simplified iterations (M::newton_iterations) started from
// the previous call's stage values (cold: from K = 0). After the iterations the collocation matrix is rebuilt at the
// final stages and factorised once; that one LU gives the IFT sensitivities of this step,
//   dK/d(x0,u) = (dG/dK)^-1 [fx(X_i) Sx, fx(X_i) Su + fu(X_i)],
// and serves as the simplified-Newton matrix of the next step (Quirynen et al., "Autogenerating
// microsecond solvers for nonlinear MPC", OCAM 2015, sec. 4). The first step of an interval
// factorises at its warm start. The same factorisations happen with and without sensitivities, so
// x_next does not depend on whether they were asked for.
#include <Eigen/Dense>
#include <array>

#include "ocpgen/integrators/all_finite.hpp"
#include "ocpgen/integrators/butcher_tableau.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M, IntegratorKind kind, int s>
class Collocation {
 public:
  static constexpr int nx = M::nx;
  static constexpr int nu = M::nu;
  static constexpr int nw = nx + nu;
  static constexpr int nK = s * nx;  // unknowns per step
  static constexpr int steps = M::integrator_steps;
  static constexpr ButcherTableau<s> tableau = CollocationTableau<kind, s>::value;
  static_assert(M::newton_iterations >= 1, "collocation needs at least one Newton iteration");

  // The stage derivatives of every step of the last successful call on one shooting interval.
  struct WarmStart {
    std::array<double, steps * nK> K{};
    bool valid = false;
    void reset() noexcept { valid = false; }
  };

  Status integrate(const double* x, const double* u, const double* p, double* x_next, double* Sx,
                   double* Su) noexcept {
    return integrate(warm_, x, u, p, x_next, Sx, Su);
  }

  // Sx (nx x nx) and Su (nx x nu) are column-major; pass nullptr for both to skip sensitivities.
  // On a non-finite result, or a Newton iteration that does not contract, the status is
  // numerical_failure and the warm start is dropped, so one bad call does not poison the next.
  Status integrate(WarmStart& warm, const double* x, const double* u, const double* p,
                   double* x_next, double* Sx, double* Su) noexcept {
    const bool sens = Sx != nullptr && Su != nullptr;
    for (int i = 0; i < nx; ++i) xk_(i) = x[i];
    if (sens) S_.setIdentity();  // [I 0]
    bool contracting = true;
    for (int step = 0; step < steps; ++step) {
      StageVector K(warm.K.data() + step * nK);
      // Cold start from K = 0 (every stage point at x_k): the first simplified-Newton step is then
      // one linearly implicit step, which damps the stiff modes. K_i = f(x_k) puts the stages many
      // roll time constants away and the iteration diverges (docs/integrators.md).
      if (!warm.valid) K.setZero();
      if (step == 0) factorise_at(K, u, p);
      double first = 0.0, last = 0.0;
      for (int it = 0; it < M::newton_iterations; ++it) {
        residual(K, u, p);
        dK_.col(0) = lu_.solve(G_);
        K -= dK_.col(0);
        last = dK_.col(0).template lpNorm<Eigen::Infinity>();
        if (it == 0) first = last;
      }
      // A simplified Newton iteration that does not contract (e.g. started from a stale warm
      // start far from the solution) gives a finite but wrong result: report it as a failure.
      contracting = contracting && (M::newton_iterations == 1 || !(last > 0.5 * first) ||
                                    last <= 1e-10 * (1.0 + K.template lpNorm<Eigen::Infinity>()));
      if (sens || step + 1 < steps) factorise_at(K, u, p);
      if (sens) {
        for (int i = 0; i < s; ++i) {
          rhs_.template middleRows<nx>(i * nx) = Jx_[i] * S_;
          rhs_.template block<nx, nu>(i * nx, nx) += Ju_[i];
        }
        dK_ = lu_.solve(rhs_);
        for (int i = 0; i < s; ++i) S_ += (h * tableau.b[i]) * dK_.template middleRows<nx>(i * nx);
      }
      for (int i = 0; i < s; ++i) xk_ += (h * tableau.b[i]) * K.template segment<nx>(i * nx);
    }
    for (int i = 0; i < nx; ++i) x_next[i] = xk_(i);
    bool finite =
        contracting && all_finite(xk_.data(), nx) && all_finite(warm.K.data(), steps * nK);
    if (sens) {
      for (int i = 0; i < nx * nx; ++i) Sx[i] = S_.data()[i];
      for (int i = 0; i < nx * nu; ++i) Su[i] = S_.data()[nx * nx + i];
      finite = finite && all_finite(S_.data(), nx * nw);
    }
    warm.valid = finite;
    return finite ? Status::success : Status::numerical_failure;
  }

  WarmStart& warm_start() noexcept { return warm_; }

 private:
  static constexpr double h = M::dt / steps;
  using StageVector = Eigen::Map<Eigen::Matrix<double, nK, 1>>;

  // X_i = xk + h sum_l a_il k_l
  void stage_point(const StageVector& K, int i) noexcept {
    Xi_ = xk_;
    for (int l = 0; l < s; ++l) Xi_ += (h * tableau.A[i][l]) * K.template segment<nx>(l * nx);
  }

  void residual(const StageVector& K, const double* u, const double* p) noexcept {
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      M::ode(Xi_.data(), u, p, f_.data());
      G_.template segment<nx>(i * nx) = K.template segment<nx>(i * nx) - f_;
    }
  }

  // Collocation matrix I - h [a_il fx(X_i)] at the stages K, and its LU; keeps fx, fu per stage.
  void factorise_at(const StageVector& K, const double* u, const double* p) noexcept {
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      M::ode_jacobian(Xi_.data(), u, p, f_.data(), Jx_[i].data(), Ju_[i].data());
      for (int l = 0; l < s; ++l) {
        jac_.template block<nx, nx>(i * nx, l * nx) = (-h * tableau.A[i][l]) * Jx_[i];
      }
    }
    jac_ += Eigen::Matrix<double, nK, nK>::Identity();
    lu_.compute(jac_);
  }

  WarmStart warm_;
  Eigen::Matrix<double, nx, 1> xk_, Xi_, f_;
  Eigen::Matrix<double, nx, nw> S_;
  Eigen::Matrix<double, nK, 1> G_;
  Eigen::Matrix<double, nK, nK> jac_;
  Eigen::PartialPivLU<Eigen::Matrix<double, nK, nK>> lu_;
  Eigen::Matrix<double, nK, nw> rhs_, dK_;
  std::array<Eigen::Matrix<double, nx, nx>, s> Jx_;
  std::array<Eigen::Matrix<double, nx, nu>, s> Ju_;
};

}  // namespace ocpgen
