#pragma once
// The pendulum of pendulum.hpp made curved everywhere the exact Hessian looks, with the second
// derivatives of ocpgen::HasSecondDerivatives written by hand:
//   f1 = -a sin(theta) - b omega + (1 + g cos(theta)) torque    (a torque arm that varies)
//   r0 = 2 sin((theta - theta_ref) / 2)   (stage and terminal: zero at the reference, periodic)
//   r2 = (1 + e omega) torque             (effort that grows with speed)
// so the ODE, both residuals and the power row h1 = torque * omega all have second derivatives,
// with (x, u) cross terms.
#include <array>
#include <cmath>
#include <ocpgen/model.hpp>

#include "forward_from_jacobian.hpp"
#include "pendulum.hpp"

namespace ipopt_test_models {

template <ocpgen::IntegratorKind kind = ocpgen::IntegratorKind::explicit_rk4, int horizon = 40>
struct CurvedPendulum : Pendulum<kind, horizon> {
  using Base = Pendulum<kind, horizon>;
  static constexpr int nx = Base::nx, nu = Base::nu;
  static constexpr double a = Base::a, b = Base::b, g = 0.2, e = 0.1;

  static void ode(const double* x, const double* u, const double*, double* f) noexcept {
    f[0] = x[1];
    f[1] = -a * std::sin(x[0]) - b * x[1] + (1.0 + g * std::cos(x[0])) * u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0, Jx[1] = -a * std::cos(x[0]) - g * std::sin(x[0]) * u[0], Jx[2] = 1.0, Jx[3] = -b;
    Ju[0] = 0.0, Ju[1] = 1.0 + g * std::cos(x[0]);
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S, double* f,
                          double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<CurvedPendulum>(x, u, p, S, f, dS);
  }
  static void ode_hessian(const double* x, const double* u, const double*, const double* c,
                          double* H) noexcept {
    fill_symmetric(H, {c[1] * (a * std::sin(x[0]) - g * std::cos(x[0]) * u[0]), 0.0,
                       -c[1] * g * std::sin(x[0]), 0.0, 0.0, 0.0});
  }

  static void stage_residual(const double* x, const double* u, const double* p, double* r, double* Jx,
                             double* Ju) noexcept {
    const double half = 0.5 * (x[0] - p[0]);
    r[0] = 2.0 * std::sin(half), r[1] = x[1], r[2] = (1.0 + e * x[1]) * u[0];
    Jx[0] = std::cos(half), Jx[1] = 0.0, Jx[2] = 0.0;
    Jx[3] = 0.0, Jx[4] = 1.0, Jx[5] = e * u[0];
    Ju[0] = 0.0, Ju[1] = 0.0, Ju[2] = 1.0 + e * x[1];
  }
  static void stage_residual_hessian(const double* x, const double*, const double* p, const double* c,
                                     double* H) noexcept {
    fill_symmetric(H, {-0.5 * c[0] * std::sin(0.5 * (x[0] - p[0])), 0.0, 0.0, 0.0, c[2] * e, 0.0});
  }
  static void terminal_residual(const double* x, const double* p, double* r, double* Jx) noexcept {
    const double half = 0.5 * (x[0] - p[0]);
    r[0] = 2.0 * std::sin(half), r[1] = x[1];
    Jx[0] = std::cos(half), Jx[1] = 0.0, Jx[2] = 0.0, Jx[3] = 1.0;
  }
  static void terminal_residual_hessian(const double* x, const double* p, const double* c,
                                        double* H) noexcept {
    H[0] = -0.5 * c[0] * std::sin(0.5 * (x[0] - p[0])), H[1] = 0.0, H[2] = 0.0, H[3] = 0.0;
  }
  // h0 = omega (linear), h1 = torque * omega
  static void stage_constraint_hessian(const double*, const double*, const double*, const double* c,
                                       double* H) noexcept {
    fill_symmetric(H, {0.0, 0.0, 0.0, 0.0, c[1], 0.0});
  }
  // hN = cos(theta)
  static void terminal_constraint_hessian(const double* x, const double*, const double* c,
                                          double* H) noexcept {
    H[0] = -c[0] * std::cos(x[0]), H[1] = 0.0, H[2] = 0.0, H[3] = 0.0;
  }

 private:
  // The symmetric 3 x 3 matrix with lower triangle (H00, H10, H20, H11, H21, H22), column-major.
  static void fill_symmetric(double* H, const std::array<double, 6>& lower) noexcept {
    H[0] = lower[0], H[1] = lower[1], H[2] = lower[2];
    H[3] = lower[1], H[4] = lower[3], H[5] = lower[4];
    H[6] = lower[2], H[7] = lower[4], H[8] = lower[5];
  }
};

// The same model whose ODE Hessian misses the (theta, torque) cross term: the second-order
// checker must catch it.
template <ocpgen::IntegratorKind kind = ocpgen::IntegratorKind::explicit_rk4, int horizon = 40>
struct CurvedPendulumWithWrongHessian : CurvedPendulum<kind, horizon> {
  static void ode_hessian(const double* x, const double* u, const double* p, const double* c,
                          double* H) noexcept {
    CurvedPendulum<kind, horizon>::ode_hessian(x, u, p, c, H);
    H[2] = 0.0, H[6] = 0.0;
  }
};

}  // namespace ipopt_test_models
