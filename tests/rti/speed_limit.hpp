#pragma once
// A double integrator (position p, speed v, acceleration u) asked to track a speed v_ref beyond a
// soft speed limit v^2 <= 1: at the optimum the row is beyond its limit and its multiplier sits at
// the L1 weight W (plus the small L2 part), as the aircraft's envelope rows in the U-turn. The
// Lagrangian's curvature in v is then w_v + 2 W against Gauss-Newton's w_v: with W = w_v the
// Gauss-Newton step overshoots threefold (iteration factor -2) and only the line search's damping
// holds it. The row also has a lower bound -1 that never binds, so a (bad) lower multiplier is
// expressible. Dynamics and residuals are linear: with the curvature the QP's Hessian is the
// Lagrangian's exactly. Parameters p = [v_ref, W]. Provides HasSecondDerivatives.
#include <array>
#include <cmath>

#include "forward_from_jacobian.hpp"
#include "ocpgen/model.hpp"

namespace test_models {

struct SpeedLimit {
  static constexpr int nx = 2, nu = 1, np = 2, N = 20;
  static constexpr int ny = 2, nyN = 1, nh = 1, nhN = 0, nbx = 1, nbu = 1, nsh = 1, nshN = 0;
  static constexpr double dt = 0.1;
  static constexpr ocpgen::IntegratorKind integrator = ocpgen::IntegratorKind::explicit_rk4;
  static constexpr int integrator_stages = 4;
  static constexpr int integrator_steps = 1;
  static constexpr int newton_iterations = 0;
  static constexpr std::array<int, nbx> idxbx{1};
  static constexpr std::array<int, nbu> idxbu{0};
  static constexpr std::array<int, nsh> idxsh{0};
  static constexpr std::array<int, nshN> idxshN{};
  static constexpr std::array<double, np> default_parameters{4.0, 1.0};
  static constexpr double w_v = 1.0, w_u = 0.01, slack_l2 = 0.01;

  static void ode(const double* x, const double* u, const double*, double* f) noexcept {
    f[0] = x[1];
    f[1] = u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0;
    Jx[1] = 0.0;
    Jx[2] = 1.0;  // df0/dx1
    Jx[3] = 0.0;
    Ju[0] = 0.0;
    Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S,
                          double* f, double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<SpeedLimit>(x, u, p, S, f, dS);
  }

  // r = (v - v_ref, u), weights (w_v, w_u); terminal v - v_ref with w_v
  static void stage_residual(const double* x, const double* u, const double* p, double* r,
                             double* Jx, double* Ju) noexcept {
    r[0] = x[1] - p[0];
    r[1] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[ny] = 1.0;  // dr0/dv
    Ju[0] = 0.0;
    Ju[1] = 1.0;
  }
  static void stage_weights(const double*, double* w) noexcept {
    w[0] = w_v;
    w[1] = w_u;
  }
  static void terminal_residual(const double* x, const double* p, double* r, double* Jx) noexcept {
    r[0] = x[1] - p[0];
    Jx[0] = 0.0;
    Jx[1] = 1.0;
  }
  static void terminal_weights(const double*, double* w) noexcept { w[0] = w_v; }

  static void stage_constraint(const double* x, const double*, const double*, double* h,
                               double* Jx, double* Ju) noexcept {
    h[0] = x[1] * x[1];
    Jx[0] = 0.0;
    Jx[1] = 2.0 * x[1];
    Ju[0] = 0.0;
  }
  static void stage_constraint_bounds(const double*, double* lh, double* uh) noexcept {
    lh[0] = -1.0;
    uh[0] = 1.0;
  }
  static void terminal_constraint(const double*, const double*, double*, double*) noexcept {}
  static void terminal_constraint_bounds(const double*, double*, double*) noexcept {}

  static void state_bounds(const double*, double* lb, double* ub) noexcept {
    lb[0] = -10.0;
    ub[0] = 10.0;
  }
  static void control_bounds(const double*, double* lb, double* ub) noexcept {
    lb[0] = -100.0;
    ub[0] = 100.0;
  }
  static void stage_slack_weights(const double* p, double* zl, double* zu, double* Zl,
                                  double* Zu) noexcept {
    zl[0] = p[1];
    zu[0] = p[1];
    Zl[0] = slack_l2;
    Zu[0] = slack_l2;
  }
  static void terminal_slack_weights(const double*, double*, double*, double*, double*) noexcept {}

  // Second derivatives, z = [p, v, u] (column-major, both triangles): only h = v^2 and nothing
  // else is curved.
  static void ode_hessian(const double*, const double*, const double*, const double*, double* H) noexcept {
    for (int i = 0; i < (nx + nu) * (nx + nu); ++i) H[i] = 0.0;
  }
  static void stage_residual_hessian(const double*, const double*, const double*, const double*,
                                     double* H) noexcept {
    for (int i = 0; i < (nx + nu) * (nx + nu); ++i) H[i] = 0.0;
  }
  static void stage_constraint_hessian(const double*, const double*, const double*, const double* c,
                                       double* H) noexcept {
    for (int i = 0; i < (nx + nu) * (nx + nu); ++i) H[i] = 0.0;
    H[1 * (nx + nu) + 1] = 2.0 * c[0];
  }
  static void terminal_residual_hessian(const double*, const double*, const double*, double* H) noexcept {
    for (int i = 0; i < nx * nx; ++i) H[i] = 0.0;
  }
  static void terminal_constraint_hessian(const double*, const double*, const double*, double* H) noexcept {
    for (int i = 0; i < nx * nx; ++i) H[i] = 0.0;
  }
};

}  // namespace test_models
