#pragma once
// Implicit collocation (Radau IIA or Gauss-Legendre, s stages) over one shooting interval of
// M::integrator_steps equal steps, with exact sensitivities by the implicit function theorem.
//
// Per step, the unknowns are the stage derivatives K = (k_1..k_s) of the collocation equations
//   G(K, x) = k_i - f(x + h sum_l a_il k_l, u) = 0,   dG/dK = I - h [a_il fx(X_i)]
// (the "collocation matrix"). Newton uses a fixed number of simplified iterations
// (M::newton_iterations) started from the previous call's stage values (cold: from K = 0). After
// the iterations the collocation matrix is rebuilt at the final stages and factorised once; that
// one LU gives the IFT sensitivities of this step,
//   dK/d(x0,u) = (dG/dK)^-1 [fx(X_i) Sx, fx(X_i) Su + fu(X_i)],
// and serves as the simplified-Newton matrix of the next step (Quirynen et al., "Autogenerating
// microsecond solvers for nonlinear MPC", OCAM 2015, sec. 4). The first step of an interval
// factorises at its warm start. The same factorisations happen with and without sensitivities, so
// x_next does not depend on whether they were asked for.
//
// Cost: the collocation matrix has the sparsity of fx in every block. It is assembled from the
// nonzeros of fx only (stage_jacobian.hpp), in the unknown order of collocation_order.hpp (little
// fill-in), and factorised by FixedLu, which skips exact zeros; fx S is formed from the nonzeros
// of fx, and the sensitivities are kept row-major so that every row operation runs over nx + nu
// contiguous entries (docs/integrators.md, "Where the time goes").
#include <algorithm>
#include <array>
#include <cmath>

#include "ocpgen/integrators/all_finite.hpp"
#include "ocpgen/integrators/butcher_tableau.hpp"
#include "ocpgen/integrators/collocation_order.hpp"
#include "ocpgen/integrators/fixed_lu.hpp"
#include "ocpgen/integrators/stage_jacobian.hpp"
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

  // The stage derivatives of every step of the last successful call on one shooting interval
  // (step by step, stage by stage: K[(step * s + i) * nx + r]).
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
    for (int i = 0; i < nx; ++i) xk_[i] = x[i];
    if (sens) {  // S = [I 0]
      S_.fill(0.0);
      for (int i = 0; i < nx; ++i) S_[i * nw + i] = 1.0;
    }
    bool contracting = true;
    for (int step = 0; step < steps; ++step) {
      double* K = warm.K.data() + step * nK;
      // Cold start from K = 0 (every stage point at x_k): the first simplified-Newton step is then
      // one linearly implicit step, which damps the stiff modes. K_i = f(x_k) puts the stages many
      // roll time constants away and the iteration diverges (docs/integrators.md).
      if (!warm.valid) std::fill(K, K + nK, 0.0);
      if (step == 0) factorise_at(K, u, p);
      double first = 0.0, last = 0.0;
      for (int it = 0; it < M::newton_iterations; ++it) {
        residual(K, u, p);
        lu_.template solve_in_place<1>(dK_);
        last = 0.0;
        for (int j = 0; j < nK; ++j) {
          const double d = dK_[unknown_[j]];
          K[j] -= d;
          last = std::max(last, std::abs(d));
        }
        if (it == 0) first = last;
      }
      double K_size = 0.0;
      for (int j = 0; j < nK; ++j) K_size = std::max(K_size, std::abs(K[j]));
      // A simplified Newton iteration that does not contract (e.g. started from a stale warm
      // start far from the solution) gives a finite but wrong result: report it as a failure.
      contracting = contracting && (M::newton_iterations == 1 || !(last > 0.5 * first) ||
                                    last <= 1e-10 * (1.0 + K_size));
      if (sens || step + 1 < steps) factorise_at(K, u, p);
      if (sens) sensitivity_step();
      for (int i = 0; i < s; ++i) {
        for (int r = 0; r < nx; ++r) xk_[r] += (h * tableau.b[i]) * K[i * nx + r];
      }
    }
    for (int i = 0; i < nx; ++i) x_next[i] = xk_[i];
    bool finite = contracting && all_finite(xk_.data(), nx) && all_finite(warm.K.data(), steps * nK);
    if (sens) {
      for (int c = 0; c < nx; ++c) {
        for (int r = 0; r < nx; ++r) Sx[r + c * nx] = S_[r * nw + c];
      }
      for (int c = 0; c < nu; ++c) {
        for (int r = 0; r < nx; ++r) Su[r + c * nx] = S_[r * nw + nx + c];
      }
      finite = finite && all_finite(S_.data(), nx * nw);
    }
    warm.valid = finite;
    return finite ? Status::success : Status::numerical_failure;
  }

  WarmStart& warm_start() noexcept { return warm_; }

 private:
  static constexpr double h = M::dt / steps;
  // unknown_[i * nx + r]: the row of the LU that holds stage i of state r.
  static constexpr std::array<int, nK> unknown_ = collocation_unknown_order<M, s>();

  // X_i = xk + h sum_l a_il k_l
  void stage_point(const double* K, int i) noexcept {
    Xi_ = xk_;
    for (int l = 0; l < s; ++l) {
      for (int r = 0; r < nx; ++r) Xi_[r] += (h * tableau.A[i][l]) * K[l * nx + r];
    }
  }

  // G(K) in the LU's unknown order, into dK_ (the Newton step is solved in place).
  void residual(const double* K, const double* u, const double* p) noexcept {
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      M::ode(Xi_.data(), u, p, f_.data());
      for (int r = 0; r < nx; ++r) dK_[unknown_[i * nx + r]] = K[i * nx + r] - f_[r];
    }
  }

  // Collocation matrix I - h [a_il fx(X_i)] at the stages K, and its LU; keeps fx, fu per stage.
  void factorise_at(const double* K, const double* u, const double* p) noexcept {
    lu_.clear();
    std::array<double, nK * nK>& a = lu_.matrix();
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      StageJacobian<M>& J = jacobian_[i];
      J.evaluate(Xi_.data(), u, p, f_.data());
      for (int l = 0; l < s; ++l) {
        const double coefficient = -h * tableau.A[i][l];
        for (int k = 0; k < J.x_count; ++k) {
          a[unknown_[i * nx + J.x_row(k)] + unknown_[l * nx + J.x_col(k)] * nK] = coefficient * J.x_value(k);
        }
      }
    }
    for (int j = 0; j < nK; ++j) a[j + j * nK] += 1.0;
    lu_.factorise();
  }

  // dK = (dG/dK)^-1 [fx(X_i) S + [0 fu(X_i)]] at this step's final stages, S += h sum_i b_i dK_i.
  void sensitivity_step() noexcept {
    rhs_.fill(0.0);
    for (int i = 0; i < s; ++i) {
      const StageJacobian<M>& J = jacobian_[i];
      for (int k = 0; k < J.x_count; ++k) {
        axpy(J.x_value(k), &S_[J.x_col(k) * nw], &rhs_[unknown_[i * nx + J.x_row(k)] * nw]);
      }
      for (int k = 0; k < J.u_count; ++k) {
        rhs_[unknown_[i * nx + J.u_row(k)] * nw + nx + J.u_col(k)] += J.u_value(k);
      }
    }
    lu_.template solve_in_place<nw>(rhs_);
    for (int i = 0; i < s; ++i) {
      for (int r = 0; r < nx; ++r) axpy(h * tableau.b[i], &rhs_[unknown_[i * nx + r] * nw], &S_[r * nw]);
    }
  }

  // y += alpha x over one row of nw sensitivity columns
  static void axpy(double alpha, const double* x, double* y) noexcept {
    for (int j = 0; j < nw; ++j) y[j] += alpha * x[j];
  }

  WarmStart warm_;
  std::array<double, nx> xk_{}, Xi_{}, f_{};
  std::array<double, nx * nw> S_{};   // [Sx Su], row-major
  std::array<double, nK> dK_{};       // Newton residual, then step, in the LU's order
  std::array<double, nK * nw> rhs_{};  // IFT right-hand sides, then dK/d(x0,u), row-major
  FixedLu<nK> lu_;
  std::array<StageJacobian<M>, s> jacobian_{};
};

}  // namespace ocpgen
