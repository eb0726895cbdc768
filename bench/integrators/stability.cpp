#include "stability.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "aircraft_test_model.hpp"

namespace ocpgen::bench {

using Model = aircraft_test::Model;

std::vector<std::complex<double>> jacobian_eigenvalues(const std::vector<EnvelopePoint>& points) {
  std::vector<std::complex<double>> all;
  const std::array<double, Model::np> p = Model::default_parameters;
  for (const EnvelopePoint& pt : points) {
    Eigen::Matrix<double, nx, 1> f;
    Eigen::Matrix<double, nx, nx> Jx;
    Eigen::Matrix<double, nx, nu> Ju;
    Model::ode_jacobian(pt.x.data(), pt.u.data(), p.data(), f.data(), Jx.data(), Ju.data());
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(Jx);
    for (int i = 0; i < nx; ++i) all.push_back(eig.eigenvalues()(i));
  }
  return all;
}

double max_amplification(const Tableau& method, double h, const std::vector<std::complex<double>>& eigenvalues) {
  const int s = static_cast<int>(method.b.size());
  Eigen::MatrixXcd A(s, s);
  Eigen::VectorXcd b(s);
  for (int i = 0; i < s; ++i) {
    b(i) = method.b[static_cast<std::size_t>(i)];
    for (int j = 0; j < s; ++j) A(i, j) = method.A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  double worst = 0.0;
  for (const std::complex<double> lambda : eigenvalues) {
    if (!(lambda.real() < 0.0)) continue;
    const std::complex<double> z = h * lambda;
    const Eigen::MatrixXcd M = Eigen::MatrixXcd::Identity(s, s) - z * A;
    const std::complex<double> R = 1.0 + z * b.dot(M.partialPivLu().solve(Eigen::VectorXcd::Ones(s)));
    worst = std::max(worst, std::abs(R));
  }
  return worst;
}

}  // namespace ocpgen::bench
