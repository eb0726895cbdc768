#pragma once
// A stiff linear system: a slow mode x1' = -x1 + u and a fast mode x2' = -lambda x2 with
// lambda = p[0] (default 1e4, so h lambda >> 1 for any reasonable step). Radau IIA damps the fast
// mode in one step (L-stable), Gauss-Legendre carries it along with |R(-inf)| = 1.
#include <array>

#include "forward_from_jacobian.hpp"
#include "without_constraints.hpp"
#include "ocpgen/model.hpp"

namespace test_models {

template <ocpgen::IntegratorKind kind, int stages, int steps = 1, int newton = 1>
struct StiffLinear : ocpgen::testing::WithoutConstraints {
  static constexpr int nx = 2, nu = 1, np = 1, N = 5;
  static constexpr int ny = 3, nyN = 2, nh = 0, nhN = 0, nbx = 0, nbu = 0, nsh = 0, nshN = 0;
  static constexpr double dt = 0.5;
  static constexpr ocpgen::IntegratorKind integrator = kind;
  static constexpr int integrator_stages = stages;
  static constexpr int integrator_steps = steps;
  static constexpr int newton_iterations = newton;
  static constexpr std::array<int, nbx> idxbx{};
  static constexpr std::array<int, nbu> idxbu{};
  static constexpr std::array<int, nsh> idxsh{};
  static constexpr std::array<int, nshN> idxshN{};
  static constexpr std::array<double, np> default_parameters{1e4};

  static void ode(const double* x, const double* u, const double* p, double* f) noexcept {
    f[0] = -x[0] + u[0];
    f[1] = -p[0] * x[1];
  }
  static void ode_jacobian(const double* x, const double* u, const double* p, double* f, double* Jx,
                           double* Ju) noexcept {
    ode(x, u, p, f);
    Jx[0] = -1.0;
    Jx[1] = 0.0;
    Jx[2] = 0.0;
    Jx[3] = -p[0];
    Ju[0] = 1.0;
    Ju[1] = 0.0;
  }
  static void ode_forward(const double* x, const double* u, const double* p, const double* S,
                          double* f, double* dS) noexcept {
    ocpgen::testing::forward_through_jacobian<StiffLinear>(x, u, p, S, f, dS);
  }
  static void stage_residual(const double* x, const double* u, const double*, double* r, double* Jx,
                             double* Ju) noexcept {
    r[0] = x[0];
    r[1] = x[1];
    r[2] = u[0];
    for (int i = 0; i < ny * nx; ++i) Jx[i] = 0.0;
    Jx[0] = 1.0;
    Jx[ny + 1] = 1.0;
    Ju[0] = 0.0;
    Ju[1] = 0.0;
    Ju[2] = 1.0;
  }
  static void stage_weights(const double*, double* w) noexcept { w[0] = w[1] = w[2] = dt; }
  static void terminal_residual(const double* x, const double*, double* r, double* Jx) noexcept {
    r[0] = x[0];
    r[1] = x[1];
    Jx[0] = 1.0;
    Jx[1] = 0.0;
    Jx[2] = 0.0;
    Jx[3] = 1.0;
  }
  static void terminal_weights(const double*, double* w) noexcept { w[0] = w[1] = 1.0; }
};

}  // namespace test_models
