#pragma once
// The exact Hessian of node k's part of the Lagrangian obj_factor f + lambda' g with respect to
// z = (x_k, u_k) (z = x_N at the terminal node), from the model's second derivatives
// (ocpgen::HasSecondDerivatives) and the integrator's second-order adjoint:
//   H_k = obj_factor (Jr' W Jr + d2((W r)' r)/dz2) + d2(mu_k' h)/dz2 + d2(pi_{k+1}' Phi)/dz2
// (the Gauss-Newton term plus the residuals' curvature, the path rows with mu_k = both multipliers
// of a soft row summed, the continuity rows with their multipliers pi_{k+1}). The slacks enter
// linearly except their own quadratic penalty, which lagrangian_hessian.hpp adds.
#include <Eigen/Dense>
#include <array>
#include <ocpgen/model.hpp>
#include <memory>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/integrators/second_derivatives.hpp>
#include <ocpgen_reference/converged_integration.hpp>
#include <ocpgen_reference/solution.hpp>
#include <type_traits>
#include <variant>

namespace ocpgen::reference {

template <OcpModel M>
requires HasSecondDerivatives<M>
class ExactNodeHessian {
 public:
  static constexpr int nx = M::nx, nu = M::nu, nz = nx + nu, N = M::N;
  static constexpr int ny = M::ny, nyN = M::nyN, nh = M::nh, nhN = M::nhN;
  // One integrator per shooting interval, so each keeps its own warm start.
  explicit ExactNodeHessian(const Parameters<M>& params)
      : params_(params), integrators_(std::make_unique<Integrator<M>[]>(N)) {}

  // Node k < N at z = (x_k, u_k); block is nz x nz, column-major.
  bool stage(int k, const double* z, double obj_factor, const std::array<double, nh>& mu, const double* pi,
             std::array<double, nz * nz>& block) {
    const double* x = z;
    const double* u = z + nx;
    const double* p = params_[k].data();
    Eigen::Map<Eigen::Matrix<double, nz, nz>> H(block.data());
    H.setZero();
    if (obj_factor != 0.0) {
      std::array<double, ny> r{}, weights{};
      Eigen::Matrix<double, ny, nz> Jr;
      M::stage_residual(x, u, p, r.data(), Jr.data(), Jr.data() + ny * nx);
      M::stage_weights(p, weights.data());
      H += obj_factor * least_squares_hessian<ny, nz>(r, weights, Jr, [&](const double* c, double* out) {
             M::stage_residual_hessian(x, u, p, c, out);
           });
    }
    if constexpr (nh > 0) {
      Eigen::Matrix<double, nz, nz> Hh;
      M::stage_constraint_hessian(x, u, p, mu.data(), Hh.data());
      H += Hh;
    }
    Eigen::Matrix<double, nz, nz> Hphi = Eigen::Matrix<double, nz, nz>::Zero();
    const bool finite = add_dynamics_hessian(k, x, u, p, pi, Hphi);
    H += Hphi;
    return finite && H.allFinite();
  }

  // The terminal node at x_N; block is nx x nx, column-major.
  bool terminal(const double* x, double obj_factor, const std::array<double, nhN>& mu,
                std::array<double, nx * nx>& block) const {
    const double* p = params_[N].data();
    Eigen::Map<Eigen::Matrix<double, nx, nx>> H(block.data());
    H.setZero();
    if (obj_factor != 0.0) {
      std::array<double, nyN> r{}, weights{};
      Eigen::Matrix<double, nyN, nx> Jr;
      M::terminal_residual(x, p, r.data(), Jr.data());
      M::terminal_weights(p, weights.data());
      H += obj_factor * least_squares_hessian<nyN, nx>(r, weights, Jr, [&](const double* c, double* out) {
             M::terminal_residual_hessian(x, p, c, out);
           });
    }
    if constexpr (nhN > 0) {
      Eigen::Matrix<double, nx, nx> Hh;
      M::terminal_constraint_hessian(x, p, mu.data(), Hh.data());
      H += Hh;
    }
    return H.allFinite();
  }

 private:
  // The runtime's exact d2(pi' Phi)/dz2 (ocpgen/integrators/second_derivatives.hpp), a collocation
  // map's at the stages the reference settles to (converged_integration.hpp).
  bool add_dynamics_hessian(int k, const double* x, const double* u, const double* p, const double* pi,
                            Eigen::Matrix<double, nz, nz>& H) {
    if constexpr (M::integrator == IntegratorKind::explicit_rk4) {
      return integrator_detail::add_erk4_hessian<M>(x, u, p, pi, H);
    } else {
      Integrator<M>& integrator = integrators_[k];
      std::array<double, nx> x_next{};
      if (integrate_converged<M>(integrator, x, u, p, x_next.data(), nullptr, nullptr) != Status::success)
        return false;
      return integrator_detail::add_collocation_hessian<M>(integrator.warm_start().K.data(), x, u, p, pi, H);
    }
  }

  // d2/dz2 of 1/2 sum_i w_i r_i^2 = Jr' W Jr + d2(c' r)/dz2 with c = W r.
  template <int rows, int n, class ResidualHessian>
  static Eigen::Matrix<double, n, n> least_squares_hessian(const std::array<double, rows>& r,
                                                           const std::array<double, rows>& weights,
                                                           const Eigen::Matrix<double, rows, n>& Jr,
                                                           ResidualHessian residual_hessian) {
    Eigen::Matrix<double, n, n> H = Eigen::Matrix<double, n, n>::Zero();
    if constexpr (rows > 0) {
      std::array<double, rows> c{};
      for (int i = 0; i < rows; ++i) c[i] = weights[i] * r[i];
      residual_hessian(c.data(), H.data());
      const Eigen::Map<const Eigen::Matrix<double, rows, 1>> w(weights.data());
      H.noalias() += Jr.transpose() * w.asDiagonal() * Jr;
    }
    return H;
  }

  const Parameters<M>& params_;
  std::unique_ptr<Integrator<M>[]> integrators_;
};

// ExactNodeHessian<M> where M has second derivatives, else nothing (names the type lazily, so
// models without them still compile the finite-difference Hessian).
template <OcpModel M>
struct ExactNodeHessianFor {
  using type = std::monostate;
};
template <OcpModel M>
requires HasSecondDerivatives<M>
struct ExactNodeHessianFor<M> {
  using type = ExactNodeHessian<M>;
};

}  // namespace ocpgen::reference
