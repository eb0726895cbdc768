#pragma once
// Random OcpQp instances that are feasible by construction (test code): a random input sequence is
// simulated, and every hard bound is placed around that trajectory, so it stays strictly feasible
// while the random linear cost pushes the optimum onto many bounds.
#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp::test {

struct RandomQpShape {
  double bound_width_min = 0.05, bound_width_max = 1.0;  // distance of each bound to the trajectory
  double infinite_side = 0.2;       // probability that one side of a bound is absent
  double linear_cost = 3.0;         // scale of q, r (larger: more active bounds)
  double l1_weight_max = 1.0;       // soft rows: z in [0.01, max] (small: slacks become active)
  bool singular_hessian = false;    // [Q S'; S R] of rank nu (Q only PSD)
};

template <Dims dm>
class RandomOcpQp {
 public:
  explicit RandomOcpQp(unsigned seed) : rng_(seed) {}

  void fill(OcpQp<dm>& qp, const RandomQpShape& shape) {
    qp.x0 = normal<dm.nx, 1>();
    std::array<Vec<dm.nx>, dm.N + 1> x;
    std::array<Vec<dm.nu>, dm.N> u;
    x[0] = qp.x0;
    for (int k = 0; k < dm.N; ++k) {
      qp.A[k] = Mat<dm.nx, dm.nx>::Identity() + 0.3 * normal<dm.nx, dm.nx>() / std::sqrt(dm.nx);
      qp.B[k] = normal<dm.nx, dm.nu>();
      qp.b[k] = 0.1 * normal<dm.nx, 1>();
      u[k] = 0.5 * normal<dm.nu, 1>();
      x[k + 1] = qp.A[k] * x[k] + qp.B[k] * u[k] + qp.b[k];
    }
    for (int k = 0; k <= dm.N; ++k) {
      constexpr int nz = dm.nx + dm.nu;
      const int rank = shape.singular_hessian ? dm.nu : nz;
      Eigen::MatrixXd L = Eigen::MatrixXd::Zero(nz, nz);
      L.leftCols(rank) = normal_dynamic(nz, rank);
      Eigen::MatrixXd H = L * L.transpose() / nz;
      H.bottomRightCorner(dm.nu, dm.nu) += 0.1 * Eigen::MatrixXd::Identity(dm.nu, dm.nu);
      if (!shape.singular_hessian) H.topLeftCorner(dm.nx, dm.nx) += 0.1 * Eigen::MatrixXd::Identity(dm.nx, dm.nx);
      qp.Q[k] = H.topLeftCorner(dm.nx, dm.nx);
      qp.q[k] = shape.linear_cost * normal<dm.nx, 1>();
      if (k > 0) boxes(qp.idxbx[k], qp.lbx[k], qp.ubx[k], x[k], shape);
      else qp.idxbx[0].setZero(), qp.lbx[0].setZero(), qp.ubx[0].setZero();
      if (k == dm.N) break;
      qp.S[k] = H.bottomLeftCorner(dm.nu, dm.nx);
      qp.R[k] = H.bottomRightCorner(dm.nu, dm.nu);
      qp.r[k] = shape.linear_cost * normal<dm.nu, 1>();
      boxes(qp.idxbu[k], qp.lbu[k], qp.ubu[k], u[k], shape);
      qp.C[k] = normal<dm.ng, dm.nx>();
      qp.D[k] = normal<dm.ng, dm.nu>();
      rows(qp.lg[k], qp.ug[k], Eigen::MatrixXd(qp.C[k]) * Eigen::VectorXd(x[k]) + Eigen::MatrixXd(qp.D[k]) * Eigen::VectorXd(u[k]), shape);
      soft(qp.idxs[k], qp.Zl[k], qp.Zu[k], qp.zl[k], qp.zu[k], dm.ng, shape);
    }
    qp.CN = normal<dm.ngN, dm.nx>();
    rows(qp.lgN, qp.ugN, Eigen::MatrixXd(qp.CN) * Eigen::VectorXd(x[dm.N]), shape);
    soft(qp.idxsN, qp.ZlN, qp.ZuN, qp.zlN, qp.zuN, dm.ngN, shape);
  }

 private:
  template <int r, int c>
  Mat<r, c> normal() {
    Mat<r, c> m;
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = gauss_(rng_);
    return m;
  }
  Eigen::MatrixXd normal_dynamic(int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = gauss_(rng_);
    return m;
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::vector<int> shuffled(int n) {
    std::vector<int> p(static_cast<std::size_t>(n));
    std::iota(p.begin(), p.end(), 0);
    std::shuffle(p.begin(), p.end(), rng_);
    return p;
  }
  template <class V>
  void around(V& lb, V& ub, const Eigen::VectorXd& value, const RandomQpShape& shape) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < lb.size(); ++i) {
      lb(i) = value(i) - uniform(shape.bound_width_min, shape.bound_width_max);
      ub(i) = value(i) + uniform(shape.bound_width_min, shape.bound_width_max);
      const double side = uniform(0.0, 1.0);
      if (side < 0.5 * shape.infinite_side) lb(i) = -inf;
      else if (side < shape.infinite_side) ub(i) = inf;
    }
  }
  template <class I, class V, class X>
  void boxes(I& idx, V& lb, V& ub, const X& value, const RandomQpShape& shape) {
    const std::vector<int> p = shuffled(static_cast<int>(value.size()));
    Eigen::VectorXd v(idx.size());
    for (int i = 0; i < idx.size(); ++i) idx(i) = p[static_cast<std::size_t>(i)], v(i) = value(idx(i));
    around(lb, ub, v, shape);
  }
  template <class V, class C>
  void rows(V& lg, V& ug, const C& value, const RandomQpShape& shape) {
    around(lg, ug, Eigen::VectorXd(value), shape);
  }
  template <class I, class W>
  void soft(I& idx, W& Zl, W& Zu, W& zl, W& zu, int ng, const RandomQpShape& shape) {
    const std::vector<int> p = shuffled(ng);
    for (int j = 0; j < idx.size(); ++j) {
      idx(j) = p[static_cast<std::size_t>(j)];
      // some slacks pure L1 (Z = 0): the slack is then determined by its bound alone
      Zl(j) = uniform(0.0, 1.0) < 0.3 ? 0.0 : uniform(0.1, 2.0);
      Zu(j) = uniform(0.0, 1.0) < 0.3 ? 0.0 : uniform(0.1, 2.0);
      zl(j) = uniform(0.01, shape.l1_weight_max);
      zu(j) = uniform(0.01, shape.l1_weight_max);
    }
  }

  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace ocpgen::qp::test
