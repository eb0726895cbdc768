#pragma once
// A forced harmonic oscillator x1' = x2, x2' = -w^2 x1 + u with a quadratic tracking cost and no
// constraints: a linear-quadratic problem (RTI from any guess equals the exact MPC solution), and
// an ODE with a closed-form solution (integrator orders). Parameters p = [w, x1_ref].
#include <array>
#include <cmath>

#include "forward_from_jacobian.hpp"
#include "without_constraints.hpp"
#include "ocpgen/model.hpp"

namespace test_models {

template <ocpgen::IntegratorKind kind = ocpgen::IntegratorKind::explicit_rk4, int stages = 4,
          int steps = 2, int newton = 1, int horizon = 10>
struct Oscillator : ocpgen::testing::WithoutConstraints {
  static constexpr int nx = 2, nu = 1, np = 2, N = horizon;
  static constexpr int ny = 3, nyN = 2, nh = 0, nhN = 0, nbx = 0, nbu = 0, nsh = 0, nshN = 0;
  static constexpr double dt = 0.2;
  static constexpr ocpgen::IntegratorKind integrator = kind;
  static constexpr int integrator_stages = stages;
  static constexpr int integrator_steps = steps;
  static constexpr int newton_iterations = newton;
  static constexpr std::array<int, nbx> idxbx{};
  static constexpr std::array<int, nbu> idxbu{};
  static constexpr std::array<int, nsh> idxsh{};
  static constexpr std::array<int, nshN> idxshN{};
  static constexpr std::array<double, np> default_parameters{1.0, 0.5};

  // The exact flow over time t with constant u (y = x1 - u/w^2 oscillates freely).
  static std::array<double, 2> exact_flow(const std::array<double, 2>& x, double u, double w,
                                          double t) {
    const double y0 = x[0] - u / (w * w);
    const double c = std::cos(w * t), s = std::sin(w * t);
    return {u / (w * w) + y0 * c + x[1] / w * s, -y0 * w * s + x[1] * c};
  }

  static void ode(const double* x, const double* u, const double* p, double* f) noexcept {
    f[0] = x[1];
    f[1] = -p[0] * p[0] * x[0] + u[0];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = 0.0;
    Jx[1] = -p[0] * p[0];
    Jx[2] = 1.0;
    Jx[3] = 0.0;
    Ju[0] = 0.0;
    Ju[1] = 1.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S,
                          double* f, double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<Oscillator>(x, u, p, S, f, dS);
  }

  static void stage_residual(const double* x, const double* u, const double* p, double* r,
                             double* Jx, double* Ju) noexcept {
    r[0] = x[0] - p[1];
    r[1] = x[1];
    r[2] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[0] = 1.0;
    Jx[ny + 1] = 1.0;
    Ju[0] = 0.0;
    Ju[1] = 0.0;
    Ju[2] = 1.0;
  }
  static void stage_weights(const double*, double* w) noexcept {
    w[0] = 2.0 * dt;
    w[1] = 0.5 * dt;
    w[2] = 0.3 * dt;
  }
  static void terminal_residual(const double* x, const double* p, double* r, double* Jx) noexcept {
    r[0] = x[0] - p[1];
    r[1] = x[1];
    Jx[0] = 1.0;
    Jx[1] = 0.0;
    Jx[2] = 0.0;
    Jx[3] = 1.0;
  }
  static void terminal_weights(const double*, double* w) noexcept {
    w[0] = 5.0;
    w[1] = 1.0;
  }
};

}  // namespace test_models
