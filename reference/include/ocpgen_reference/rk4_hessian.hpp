#pragma once
// The exact Hessian d2(lambda' Phi)/dz2, z = (x, u), of the runtime's RK4 map Phi
// (ocpgen/integrators/erk4.hpp: M::integrator_steps steps of M::dt / steps, stage points
// x + c_i h k_{i-1}, weights 1/6, 1/3, 1/3, 1/6, u constant over the interval).
//
// Forward over adjoint: the forward sweep repeats erk4.hpp's stages with their sensitivities
// dX_i/dz (ode_forward); the reverse sweep runs the discrete adjoint of those very stages,
//   a_i = b_i h xbar + c_{i+1} h fx(X_{i+1})' a_{i+1},   xbar <- xbar + sum_i fx(X_i)' a_i,
// and each stage adds its curvature (stage_curvature.hpp). So this is the Hessian of the discrete
// map the NLP uses, not of the ODE's flow.
#include <Eigen/Dense>
#include <array>
#include <ocpgen/model.hpp>
#include <ocpgen_reference/stage_curvature.hpp>

namespace ocpgen::reference {

template <OcpModel M>
requires HasSecondDerivatives<M>
class Rk4Hessian {
  static_assert(M::integrator == IntegratorKind::explicit_rk4);

 public:
  static constexpr int nx = M::nx, nu = M::nu, nz = nx + nu, steps = M::integrator_steps;
  using Vector = Eigen::Matrix<double, nx, 1>;
  using Sensitivity = Eigen::Matrix<double, nx, nz>;
  using Block = Eigen::Matrix<double, nz, nz>;

  // H += d2(lambda' Phi(x, u, p))/dz2. Returns false on a non-finite stage.
  bool add(const double* x, const double* u, const double* p, const double* lambda, Block& H) {
    forward(x, u, p);
    Vector xbar = Eigen::Map<const Vector>(lambda);
    for (int step = steps - 1; step >= 0; --step) {
      std::array<Vector, 4> a;
      for (int i = 0; i < 4; ++i) a[i] = (b[i] * h) * xbar;
      Vector xbar_start = xbar;
      for (int i = 3; i >= 0; --i) {
        const StagePoint& point = points_[step * 4 + i];
        const Vector Xbar = point.fx.transpose() * a[i];
        if (i > 0) a[i - 1] += (c[i] * h) * Xbar;
        xbar_start += Xbar;
        add_stage_curvature<M>(point.X.data(), u, p, a[i], point.dX, H);
      }
      xbar = xbar_start;
    }
    return H.allFinite();
  }

 private:
  static constexpr double h = M::dt / steps;
  static constexpr std::array<double, 4> c{0.0, 0.5, 0.5, 1.0};
  static constexpr std::array<double, 4> b{1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

  struct StagePoint {
    Vector X;
    Sensitivity dX;                    // dX/dz
    Eigen::Matrix<double, nx, nx> fx;  // df/dx at X
  };

  // erk4.hpp's stages, keeping every stage point, its sensitivity and fx there.
  void forward(const double* x, const double* u, const double* p) {
    Vector xk = Eigen::Map<const Vector>(x), k = Vector::Zero(), f;
    Sensitivity S = Sensitivity::Zero(), dK = Sensitivity::Zero();
    S.template leftCols<nx>().setIdentity();
    Eigen::Matrix<double, nx, nu> fu;
    for (int step = 0; step < steps; ++step) {
      Vector x_sum = xk;
      Sensitivity S_sum = S;
      for (int i = 0; i < 4; ++i) {
        StagePoint& point = points_[step * 4 + i];
        point.X = i == 0 ? xk : Vector(xk + (c[i] * h) * k);
        point.dX = i == 0 ? S : Sensitivity(S + (c[i] * h) * dK);
        M::ode_forward(point.X.data(), u, p, point.dX.data(), k.data(), dK.data());
        M::ode_jacobian(point.X.data(), u, p, f.data(), point.fx.data(), fu.data());
        x_sum += (b[i] * h) * k;
        S_sum += (b[i] * h) * dK;
      }
      xk = x_sum;
      S = S_sum;
    }
  }

  std::array<StagePoint, 4 * steps> points_{};
};

}  // namespace ocpgen::reference
