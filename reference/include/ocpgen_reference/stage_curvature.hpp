#pragma once
// The second-order term one ODE evaluation contributes to the Hessian of a scalar computed through
// an integrator.
//
// An integrator's output is built from linear combinations and evaluations K = f(X, u) at stage
// points X(z), z = (x, u). Differentiating a scalar lambda' Phi(z) twice, the linear steps add
// nothing and every evaluation adds T' d2(a' f)/d(X,u)2 T, with a the adjoint of its output K
// (the first-order adjoint, d(lambda' Phi)/dK) and T = [dX/dz; 0 I] the forward sensitivity of its
// input: the second-order adjoint of the whole computation, accumulated by elementary function
// (Griewank & Walther, "Evaluating Derivatives", 2nd ed., on second-order adjoints). Both halves
// come from one forward sweep (X, dX/dz) and one reverse sweep (a).
#include <Eigen/Dense>
#include <ocpgen/model.hpp>

namespace ocpgen::reference {

template <OcpModel M>
requires HasSecondDerivatives<M>
void add_stage_curvature(const double* X, const double* u, const double* p,
                         const Eigen::Matrix<double, M::nx, 1>& a,
                         const Eigen::Matrix<double, M::nx, M::nx + M::nu>& dX,
                         Eigen::Matrix<double, M::nx + M::nu, M::nx + M::nu>& H) {
  constexpr int nx = M::nx, nu = M::nu, nz = nx + nu;
  Eigen::Matrix<double, nz, nz> f_zz, T = Eigen::Matrix<double, nz, nz>::Zero();
  M::ode_hessian(X, u, p, a.data(), f_zz.data());
  T.template topRows<nx>() = dX;
  T.template bottomRightCorner<nu, nu>().setIdentity();
  H.noalias() += T.transpose() * f_zz * T;
}

}  // namespace ocpgen::reference
