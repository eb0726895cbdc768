#pragma once
// A linear-quadratic OCP: the double integrator p'' = u with quadratic state and control costs and
// no constraints. Its exact discretisation is A = [1 dt; 0 1], B = [dt^2/2; dt], which RK4 and
// two-stage collocation reproduce exactly (the solution is quadratic in t for constant u), so the
// optimum follows from the discrete Riccati recursion whatever the integrator.
// Parameters: the weights q_pos, q_vel, r (stage weights are these times dt; terminal = q).
#include <array>
#include <ocpgen/model.hpp>

#include "forward_from_jacobian.hpp"
#include "without_constraints.hpp"

namespace ipopt_test_models {

template <ocpgen::IntegratorKind kind>
struct DoubleIntegrator : ocpgen::testing::WithoutConstraints {
  static constexpr int nx = 2, nu = 1, np = 3, N = 20;
  static constexpr int ny = 3, nyN = 2, nh = 0, nhN = 0, nbx = 0, nbu = 0, nsh = 0, nshN = 0;
  static constexpr double dt = 0.1;
  static constexpr ocpgen::IntegratorKind integrator = kind;
  static constexpr int integrator_stages = kind == ocpgen::IntegratorKind::explicit_rk4 ? 4 : 2;
  static constexpr int integrator_steps = 2;
  static constexpr int newton_iterations = 1;
  static constexpr std::array<int, 0> idxbx{}, idxbu{}, idxsh{}, idxshN{};
  static constexpr std::array<double, np> default_parameters{1.0, 0.5, 0.1};

  static void ode(const double* x, const double* u, const double*, double* f) noexcept {
    f[0] = x[1];
    f[1] = u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0, Jx[1] = 0.0, Jx[2] = 1.0, Jx[3] = 0.0;
    Ju[0] = 0.0, Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S, double* f,
                          double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<DoubleIntegrator>(x, u, p, S, f, dS);
  }

  static void stage_residual(const double* x, const double* u, const double*, double* r, double* Jx,
                             double* Ju) noexcept {
    r[0] = x[0], r[1] = x[1], r[2] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[0] = 1.0, Jx[ny + 1] = 1.0;
    Ju[0] = 0.0, Ju[1] = 0.0, Ju[2] = 1.0;
  }
  static void stage_weights(const double* p, double* w) noexcept {
    for (int i = 0; i < ny; ++i) w[i] = p[i] * dt;
  }
  static void terminal_residual(const double* x, const double*, double* r, double* Jx) noexcept {
    r[0] = x[0], r[1] = x[1];
    Jx[0] = 1.0, Jx[1] = 0.0, Jx[2] = 0.0, Jx[3] = 1.0;
  }
  static void terminal_weights(const double* p, double* w) noexcept { w[0] = p[0], w[1] = p[1]; }

};

}  // namespace ipopt_test_models
