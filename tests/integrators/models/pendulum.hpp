#pragma once
// An inverted pendulum, theta measured from upright: theta'' = a sin(theta) - d theta' + u.
// Nonlinear, open-loop unstable; used for sensitivities, SQP and closed-loop tests.
// Parameters p = [theta_ref, u_max, a]. Cost: dt * (10 (theta-theta_ref)^2 + omega^2 + 0.1 u^2)/2,
// terminal 10x. |u| <= u_max; |omega| <= 6 at the nodes; one soft path row omega^2 + 0.1 u^2 <= 9.
#include <array>
#include <cmath>

#include "forward_from_jacobian.hpp"
#include "ocpgen/model.hpp"

namespace test_models {

template <ocpgen::IntegratorKind kind = ocpgen::IntegratorKind::explicit_rk4, int stages = 4,
          int steps = 2, int newton = 2, int horizon = 20>
struct Pendulum {
  static constexpr int nx = 2, nu = 1, np = 3, N = horizon;
  static constexpr int ny = 3, nyN = 2, nh = 1, nhN = 0, nbx = 1, nbu = 1, nsh = 1, nshN = 0;
  static constexpr double dt = 0.05;
  static constexpr ocpgen::IntegratorKind integrator = kind;
  static constexpr int integrator_stages = stages;
  static constexpr int integrator_steps = steps;
  static constexpr int newton_iterations = newton;
  static constexpr std::array<int, nbx> idxbx{1};
  static constexpr std::array<int, nbu> idxbu{0};
  static constexpr std::array<int, nsh> idxsh{0};
  static constexpr std::array<int, nshN> idxshN{};
  static constexpr std::array<double, np> default_parameters{0.0, 8.0, 10.0};
  static constexpr double damping = 0.2;

  static void ode(const double* x, const double* u, const double* p, double* f) noexcept {
    f[0] = x[1];
    f[1] = p[2] * std::sin(x[0]) - damping * x[1] + u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0;                    // df0/dx0
    Jx[1] = p[2] * std::cos(x[0]);  // df1/dx0
    Jx[2] = 1.0;                    // df0/dx1
    Jx[3] = -damping;               // df1/dx1
    Ju[0] = 0.0;
    Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S,
                          double* f, double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<Pendulum>(x, u, p, S, f, dS);
  }

  static void stage_residual(const double* x, const double* u, const double* p, double* r,
                             double* Jx, double* Ju) noexcept {
    r[0] = x[0] - p[0];
    r[1] = x[1];
    r[2] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[0] = 1.0;       // dr0/dx0
    Jx[ny + 1] = 1.0;  // dr1/dx1
    Ju[0] = 0.0;
    Ju[1] = 0.0;
    Ju[2] = 1.0;
  }
  static void stage_weights(const double*, double* w) noexcept {
    w[0] = 10.0 * dt;
    w[1] = 1.0 * dt;
    w[2] = 0.1 * dt;
  }
  static void terminal_residual(const double* x, const double* p, double* r, double* Jx) noexcept {
    r[0] = x[0] - p[0];
    r[1] = x[1];
    Jx[0] = 1.0;
    Jx[1] = 0.0;
    Jx[2] = 0.0;
    Jx[3] = 1.0;
  }
  static void terminal_weights(const double*, double* w) noexcept {
    w[0] = 100.0 * dt;
    w[1] = 10.0 * dt;
  }

  static void stage_constraint(const double* x, const double* u, const double*, double* h,
                               double* Jx, double* Ju) noexcept {
    h[0] = x[1] * x[1] + 0.1 * u[0] * u[0];
    Jx[0] = 0.0;
    Jx[1] = 2.0 * x[1];
    Ju[0] = 0.2 * u[0];
  }
  static void stage_constraint_bounds(const double*, double* lh, double* uh) noexcept {
    lh[0] = -INFINITY;
    uh[0] = 9.0;
  }
  static void terminal_constraint(const double*, const double*, double*, double*) noexcept {}
  static void terminal_constraint_bounds(const double*, double*, double*) noexcept {}

  static void state_bounds(const double*, double* lb, double* ub) noexcept {
    lb[0] = -6.0;
    ub[0] = 6.0;
  }
  static void control_bounds(const double* p, double* lb, double* ub) noexcept {
    lb[0] = -p[1];
    ub[0] = p[1];
  }
  static void stage_slack_weights(const double*, double* zl, double* zu, double* Zl,
                                  double* Zu) noexcept {
    zl[0] = 10.0;
    zu[0] = 10.0;
    Zl[0] = 1.0;
    Zu[0] = 1.0;
  }
  static void terminal_slack_weights(const double*, double*, double*, double*, double*) noexcept {}
};

}  // namespace test_models
