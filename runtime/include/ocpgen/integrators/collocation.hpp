#pragma once
// Implicit collocation (Radau IIA or Gauss-Legendre, s stages) over one shooting interval of
// M::integrator_steps equal steps, with exact sensitivities by the implicit function theorem.
//
// Per step, the unknowns are the stage derivatives K = (k_1..k_s) of the collocation equations
//   G(K, x) = k_i - f(x + h sum_l a_il k_l, u) = 0,   dG/dK = I - h [a_il fx(X_i)]
// (the "collocation matrix"). Simplified Newton runs at least M::newton_iterations iterations,
// started from the previous call's stage values (cold: from K = 0 in the first step, from the
// previous step's stages after it), and goes on until the distance to the solution predicted from
// the observed contraction rate is below a tolerance (solve_stages below), so the result is the
// collocation solution to that tolerance whatever the start: the call history moves x_next by no
// more than the tolerance. After the iterations the collocation matrix is rebuilt at the final
// stages and factorised once; that one LU gives the IFT sensitivities of this step,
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
#include <type_traits>
#include <cmath>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/integrators/butcher_tableau.hpp"
#include "ocpgen/integrators/collocation_order.hpp"
#include "ocpgen/linalg/fixed_lu.hpp"
#include "ocpgen/integrators/stage_jacobian.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M, IntegratorKind kind, int s>
class Collocation {
 public:
  using Scalar = scalar_t<M>;
  static constexpr int nx = M::nx;
  static constexpr int nu = M::nu;
  static constexpr int nw = nx + nu;
  static constexpr int nK = s * nx;  // unknowns per step
  static constexpr int steps = M::integrator_steps;
  static constexpr ButcherTableau<s, Scalar> tableau = tableau_in<Scalar>(CollocationTableau<kind, s>::value);
  static_assert(M::newton_iterations >= 1, "collocation needs at least one Newton iteration");

  // The stage derivatives of every step of the last successful call on one shooting interval
  // (step by step, stage by stage: K[(step * s + i) * nx + r]).
  struct WarmStart {
    std::array<Scalar, steps * nK> K{};
    bool valid = false;
    void reset() noexcept { valid = false; }
  };

  Status integrate(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* x_next, Scalar* Sx,
                   Scalar* Su) noexcept {
    return integrate(warm_, x, u, p, x_next, Sx, Su);
  }

  // Sx (nx x nx) and Su (nx x nu) are column-major; pass nullptr for both to skip sensitivities.
  // On a non-finite result, or a Newton iteration that does not converge, the status is
  // numerical_failure and the warm start is dropped, so one bad call does not poison the next.
  Status integrate(WarmStart& warm, const Scalar* x, const Scalar* u, const Scalar* p,
                   Scalar* x_next, Scalar* Sx, Scalar* Su) noexcept {
    const bool sens = Sx != nullptr && Su != nullptr;
    for (int i = 0; i < nx; ++i) xk_[i] = x[i];
    if (sens) {  // S = [I 0]
      S_.fill(0.0);
      for (int i = 0; i < nx; ++i) S_[i * nw + i] = 1.0;
    }
    bool converged = true;
    newton_count_ = 0;
    for (int step = 0; step < steps; ++step) {
      Scalar* K = warm.K.data() + step * nK;
      // Cold start from K = 0 (every stage point at x_k): the first simplified-Newton step is then
      // one linearly implicit step, which damps the stiff modes. K_i = f(x_k) puts the stages many
      // roll time constants away and the iteration diverges (docs/integrators.md). The later
      // steps start from the stages of the step before, a far better guess on a smooth solution.
      if (!warm.valid) {
        if (step == 0) {
          std::fill(K, K + nK, 0.0);
        } else {
          std::copy(K - nK, K, K);
        }
      }
      if (step == 0) factorise_at(K, u, p);
      converged = converged && solve_stages(K, u, p);
      if (sens || step + 1 < steps) factorise_at(K, u, p);
      if (sens) sensitivity_step();
      for (int i = 0; i < s; ++i) {
        for (int r = 0; r < nx; ++r) xk_[r] += (h * tableau.b[i]) * K[i * nx + r];
      }
    }
    for (int i = 0; i < nx; ++i) x_next[i] = xk_[i];
    bool finite = converged && all_finite(xk_.data(), nx) && all_finite(warm.K.data(), steps * nK);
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

  // Simplified-Newton iterations of the last call, summed over its steps.
  int newton_count() const noexcept { return newton_count_; }

  // The Newton iteration stops when the predicted distance to the solution, in the largest stage
  // derivative, is below newton_tolerance * (1 + max |K|); it fails after max_newton_iterations.
  // In float 1e-5: the same distance above its rounding (about 100 units) as 1e-10 above double's.
  static constexpr Scalar newton_tolerance = std::is_same_v<Scalar, float> ? Scalar(1e-5) : Scalar(1e-10);
  static constexpr int max_newton_iterations = M::newton_iterations + 10;

 private:
  static constexpr Scalar h = M::dt / steps;
  // unknown_[i * nx + r]: the row of the LU that holds stage i of state r.
  static constexpr std::array<int, nK> unknown_ = collocation_unknown_order<M, s>();

  // Where entry k of fx at stage i goes in block (i, l) of the collocation matrix (column-major);
  // with a compile-time pattern, a table.
  static constexpr auto assembly_table_ = [] {
    if constexpr (HasOdeJacobianPattern<M>) {
      constexpr int count = static_cast<int>(M::ode_jacobian_x_row.size());
      const auto column = stage_jacobian_detail::columns_of<count>(M::ode_jacobian_x_col_start);
      std::array<int, s * s * count> index{};
      for (int i = 0; i < s; ++i) {
        for (int l = 0; l < s; ++l) {
          for (int k = 0; k < count; ++k) {
            index[(i * s + l) * count + k] =
                unknown_[i * nx + M::ode_jacobian_x_row[k]] + unknown_[l * nx + column[k]] * nK;
          }
        }
      }
      return index;
    } else {
      return std::array<int, 1>{};
    }
  }();
  static int assembly_index(const StageJacobian<M>& J, int i, int l, int k) noexcept {
    if constexpr (HasOdeJacobianPattern<M>) {
      return assembly_table_[(i * s + l) * J.x_count + k];
    } else {
      return unknown_[i * nx + J.x_row(k)] + unknown_[l * nx + J.x_col(k)] * nK;
    }
  }

  // Simplified Newton on the collocation equations of one step, with the LU in lu_ (at the step's
  // warm start or the previous step's stages). The stopping test is Hairer & Wanner's (Solving
  // ODEs II, sec. IV.8, eqs. 8.10-8.13): with the contraction rate theta = |dK_k| / |dK_k-1|, the
  // distance left to the solution is at most theta / (1 - theta) |dK_k|. A relative test on
  // theta alone (say theta < 1/2) is wrong near the solution: there the LU of the previous step's
  // stages contracts at 0.1 to 0.5 on the aircraft, and such a test rejects iterates that are
  // already within 1e-8 of the solution (docs/integrators.md, "History dependence"). A slow rate
  // (theta > 1/4) rebuilds the LU at the current stages once, after which convergence is fast.
  bool solve_stages(Scalar* K, const Scalar* u, const Scalar* p) noexcept {
    Scalar previous = 0.0;
    bool refreshed = false;
    for (int it = 0; it < max_newton_iterations; ++it) {
      residual(K, u, p);
      lu_.template solve_in_place<1>(dK_);
      Scalar step = 0.0, size = 0.0, sum = 0.0;  // the sum carries a NaN or Inf, max does not
      for (int j = 0; j < nK; ++j) {
        const Scalar d = dK_[unknown_[j]];
        K[j] -= d;
        step = std::max(step, std::abs(d));
        size = std::max(size, std::abs(K[j]));
        sum += std::abs(d);
      }
      ++newton_count_;
      if (!std::isfinite(sum)) return false;
      const Scalar tolerance = newton_tolerance * (1 + size);
      const Scalar theta = it > 0 ? step / previous : Scalar(1);
      previous = step;
      if (it + 1 < M::newton_iterations) continue;
      const bool settled = theta < 1 && theta * step <= (1 - theta) * tolerance;
      if (step <= tolerance || settled) return true;
      if (it > 0 && theta > Scalar(0.25)) {
        if (refreshed && theta >= 1) return false;  // diverging with a fresh LU
        if (!refreshed) {
          factorise_at(K, u, p);
          refreshed = true;
        }
      }
    }
    return false;
  }

  // X_i = xk + h sum_l a_il k_l
  void stage_point(const Scalar* K, int i) noexcept {
    Xi_ = xk_;
    for (int l = 0; l < s; ++l) {
      for (int r = 0; r < nx; ++r) Xi_[r] += (h * tableau.A[i][l]) * K[l * nx + r];
    }
  }

  // G(K) in the LU's unknown order, into dK_ (the Newton step is solved in place).
  void residual(const Scalar* K, const Scalar* u, const Scalar* p) noexcept {
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      M::ode(Xi_.data(), u, p, f_.data());
      for (int r = 0; r < nx; ++r) dK_[unknown_[i * nx + r]] = K[i * nx + r] - f_[r];
    }
  }

  // Collocation matrix I - h [a_il fx(X_i)] at the stages K, and its LU; keeps fx, fu per stage.
  void factorise_at(const Scalar* K, const Scalar* u, const Scalar* p) noexcept {
    lu_.clear();
    std::array<Scalar, nK * nK>& a = lu_.matrix();
    for (int i = 0; i < s; ++i) {
      stage_point(K, i);
      StageJacobian<M>& J = jacobian_[i];
      J.evaluate(Xi_.data(), u, p, f_.data());
      for (int l = 0; l < s; ++l) {
        const Scalar coefficient = -h * tableau.A[i][l];
        for (int k = 0; k < J.x_count; ++k) {
          a[assembly_index(J, i, l, k)] = coefficient * J.x_value(k);
        }
      }
    }
    for (int j = 0; j < nK; ++j) a[j + j * nK] += 1;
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
  static void axpy(Scalar alpha, const Scalar* x, Scalar* y) noexcept {
    for (int j = 0; j < nw; ++j) y[j] += alpha * x[j];
  }

  WarmStart warm_;
  int newton_count_ = 0;
  std::array<Scalar, nx> xk_{}, Xi_{}, f_{};
  std::array<Scalar, nx * nw> S_{};   // [Sx Su], row-major
  std::array<Scalar, nK> dK_{};       // Newton residual, then step, in the LU's order
  std::array<Scalar, nK * nw> rhs_{};  // IFT right-hand sides, then dK/d(x0,u), row-major
  FixedLu<nK, Scalar> lu_;
  std::array<StageJacobian<M>, s> jacobian_{};
};

}  // namespace ocpgen
