#pragma once
// A nonlinear OCP: swing a damped pendulum up with a torque too weak to lift it directly.
// State [theta, omega] (theta = 0 hangs down), control [torque], parameter [theta_ref].
//   theta'' = -a sin(theta) - b theta' + torque,  |torque| <= 3 < a: the optimum must swing.
// Stage rows: h0 = omega, soft in [-4.5, 4.5] (the fast swings the optimum makes pass it, so
// the optimum violates it and its slack is positive); h1 = torque * omega (power), hard in [-10, 10].
// Terminal row: cos(theta_N) <= -0.9, soft on its upper side only. State bound |omega| <= 8.
#include <array>
#include <cmath>
#include <limits>
#include <ocpgen/model.hpp>

#include "forward_from_jacobian.hpp"

namespace ipopt_test_models {

template <ocpgen::IntegratorKind kind = ocpgen::IntegratorKind::explicit_rk4, int horizon = 40>
struct Pendulum {
  static constexpr int nx = 2, nu = 1, np = 1, N = horizon;
  static constexpr int ny = 3, nyN = 2, nh = 2, nhN = 1, nbx = 1, nbu = 1, nsh = 1, nshN = 1;
  static constexpr double dt = 0.1;
  static constexpr ocpgen::IntegratorKind integrator = kind;
  static constexpr int integrator_stages = kind == ocpgen::IntegratorKind::explicit_rk4 ? 4 : 2;
  static constexpr int integrator_steps = 2;
  static constexpr int newton_iterations = 2;
  static constexpr std::array<int, nbx> idxbx{1};
  static constexpr std::array<int, nbu> idxbu{0};
  static constexpr std::array<int, nsh> idxsh{0};
  static constexpr std::array<int, nshN> idxshN{0};
  static constexpr std::array<double, np> default_parameters{3.141592653589793};
  static constexpr double a = 9.81, b = 0.1, omega_soft = 4.5, power_max = 10.0;
  static constexpr double inf = std::numeric_limits<double>::infinity();

  static void ode(const double* x, const double* u, const double*, double* f) noexcept {
    f[0] = x[1];
    f[1] = -a * std::sin(x[0]) - b * x[1] + u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0, Jx[1] = -a * std::cos(x[0]), Jx[2] = 1.0, Jx[3] = -b;
    Ju[0] = 0.0, Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S, double* f,
                          double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<Pendulum>(x, u, p, S, f, dS);
  }

  static void stage_residual(const double* x, const double* u, const double* p, double* r, double* Jx,
                             double* Ju) noexcept {
    r[0] = x[0] - p[0], r[1] = x[1], r[2] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[0] = 1.0, Jx[ny + 1] = 1.0;
    Ju[0] = 0.0, Ju[1] = 0.0, Ju[2] = 1.0;
  }
  static void stage_weights(const double*, double* w) noexcept {
    w[0] = 5.0 * dt, w[1] = 0.1 * dt, w[2] = 0.05 * dt;
  }
  static void terminal_residual(const double* x, const double* p, double* r, double* Jx) noexcept {
    r[0] = x[0] - p[0], r[1] = x[1];
    Jx[0] = 1.0, Jx[1] = 0.0, Jx[2] = 0.0, Jx[3] = 1.0;
  }
  static void terminal_weights(const double*, double* w) noexcept { w[0] = 50.0, w[1] = 5.0; }

  static void stage_constraint(const double* x, const double* u, const double*, double* h, double* Jx,
                               double* Ju) noexcept {
    h[0] = x[1];
    h[1] = u[0] * x[1];
    Jx[0] = 0.0, Jx[1] = 0.0, Jx[2] = 1.0, Jx[3] = u[0];
    Ju[0] = 0.0, Ju[1] = x[1];
  }
  static void stage_constraint_bounds(const double*, double* lh, double* uh) noexcept {
    lh[0] = -omega_soft, uh[0] = omega_soft;
    lh[1] = -power_max, uh[1] = power_max;
  }
  static void terminal_constraint(const double* x, const double*, double* h, double* Jx) noexcept {
    h[0] = std::cos(x[0]);
    Jx[0] = -std::sin(x[0]), Jx[1] = 0.0;
  }
  static void terminal_constraint_bounds(const double*, double* lh, double* uh) noexcept {
    lh[0] = -inf, uh[0] = -0.9;
  }
  static void state_bounds(const double*, double* lb, double* ub) noexcept { lb[0] = -8.0, ub[0] = 8.0; }
  static void control_bounds(const double*, double* lb, double* ub) noexcept { lb[0] = -3.0, ub[0] = 3.0; }
  static void stage_slack_weights(const double*, double* zl, double* zu, double* Zl, double* Zu) noexcept {
    zl[0] = 1.0, zu[0] = 1.0, Zl[0] = 10.0, Zu[0] = 10.0;
  }
  static void terminal_slack_weights(const double*, double* zl, double* zu, double* Zl, double* Zu) noexcept {
    zl[0] = 10.0, zu[0] = 10.0, Zl[0] = 100.0, Zu[0] = 100.0;
  }
};

// The same problem with a wrong derivative of the power row by the torque (2 omega instead of
// omega): Ipopt's derivative checker must catch it.
struct PendulumWithWrongJacobian : Pendulum<> {
  static void stage_constraint(const double* x, const double* u, const double* p, double* h, double* Jx,
                               double* Ju) noexcept {
    Pendulum<>::stage_constraint(x, u, p, h, Jx, Ju);
    Ju[1] = 2.0 * x[1];
  }
};

}  // namespace ipopt_test_models
