#pragma once
// The OcpQp written as one dense QP over z = [u_0, x_1, u_1, x_2, ..., u_{N-1}, x_N, slacks]
// (x_0 = x0 substituted), for the Ipopt reference (host test code):
//   minimise 1/2 z'H z + c'z + c0   s.t.  gl <= G z <= gu,  zl <= z <= zu.
// Constraint rows: the dynamics (equalities, N nx rows), then per stage the lower form
// C x + D u + sl >= lg and the upper form C x + D u - su <= ug of every general row.
#include <Eigen/Dense>
#include <limits>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp::test {

struct FullSpaceQp {
  Eigen::MatrixXd H, G;
  Eigen::VectorXd c, gl, gu, zl, zu;
  double c0 = 0.0;
};

template <Dims dm>
struct FullSpaceLayout {
  static constexpr int stride = dm.nu + dm.nx;
  static constexpr int n_primal = dm.N * stride;
  static constexpr int n = n_primal + 2 * dm.N * dm.ns + 2 * dm.nsN;
  static constexpr int m = dm.N * dm.nx + 2 * dm.N * dm.ng + 2 * dm.ngN;
  static int u(int k) { return k * stride; }
  static int x(int k) { return (k - 1) * stride + dm.nu; }  // k >= 1
  static int sl(int k) { return k < dm.N ? n_primal + 2 * k * dm.ns : n_primal + 2 * dm.N * dm.ns; }
  static int su(int k) { return sl(k) + (k < dm.N ? dm.ns : dm.nsN); }
  static int dyn(int k) { return k * dm.nx; }
  static int lower_row(int k) { return dm.N * dm.nx + 2 * k * dm.ng; }  // k = N gives the terminal rows
  static int upper_row(int k) { return lower_row(k) + (k < dm.N ? dm.ng : dm.ngN); }
};

namespace detail {
constexpr double ipopt_infinity = 1e20;
inline double finite_or(double v, double inf) { return std::isfinite(v) ? v : inf; }

// One stage's general rows lg - sl <= Cx x + Du u + offset <= ug + su into G.
template <class C, class Dm, class Lg, class Idx>
void add_general_rows(FullSpaceQp& f, int lower, int upper, int xcol, const C& Cx, int ucol,
                      const Dm& Du, const Eigen::VectorXd& offset, const Lg& lg, const Lg& ug,
                      const Idx& idxs, int slcol, int sucol) {
  for (int i = 0; i < Cx.rows(); ++i) {
    if (xcol >= 0) f.G.block(lower + i, xcol, 1, Cx.cols()) = Cx.row(i);
    if (xcol >= 0) f.G.block(upper + i, xcol, 1, Cx.cols()) = Cx.row(i);
    if (ucol >= 0) f.G.block(lower + i, ucol, 1, Du.cols()) = Du.row(i);
    if (ucol >= 0) f.G.block(upper + i, ucol, 1, Du.cols()) = Du.row(i);
    f.gl(lower + i) = finite_or(lg(i) - offset(i), -ipopt_infinity);
    f.gu(lower + i) = ipopt_infinity;
    f.gl(upper + i) = -ipopt_infinity;
    f.gu(upper + i) = finite_or(ug(i) - offset(i), ipopt_infinity);
  }
  for (int j = 0; j < idxs.size(); ++j) {
    f.G(lower + idxs(j), slcol + j) = 1.0;
    f.G(upper + idxs(j), sucol + j) = -1.0;
    f.zl(slcol + j) = f.zl(sucol + j) = 0.0;
    f.zu(slcol + j) = std::isfinite(lg(idxs(j))) ? ipopt_infinity : 0.0;
    f.zu(sucol + j) = std::isfinite(ug(idxs(j))) ? ipopt_infinity : 0.0;
  }
}

// The bounds of a box on the variables from column `first` (idx: which of them), infinite where
// absent.
template <class Idx, class Lower, class Upper>
void add_box(FullSpaceQp& f, int first, const Idx& idx, const Lower& lower, const Upper& upper) {
  for (int i = 0; i < idx.size(); ++i) {
    f.zl(first + idx(i)) = finite_or(lower(i), -ipopt_infinity);
    f.zu(first + idx(i)) = finite_or(upper(i), ipopt_infinity);
  }
}

// The soft rows' slack penalties: diagonal Hessian Z and gradient z on the columns of sl and su.
template <class V>
void add_slack_cost(FullSpaceQp& f, int sl, int su, const V& Zl, const V& Zu, const V& zl, const V& zu) {
  for (int j = 0; j < Zl.size(); ++j) {
    f.H(sl + j, sl + j) = Zl(j);
    f.H(su + j, su + j) = Zu(j);
    f.c(sl + j) = zl(j);
    f.c(su + j) = zu(j);
  }
}
}  // namespace detail

template <Dims dm>
FullSpaceQp to_full_space(const OcpQp<dm>& qp) {
  using L = FullSpaceLayout<dm>;
  constexpr double inf = detail::ipopt_infinity;
  FullSpaceQp f;
  f.H = Eigen::MatrixXd::Zero(L::n, L::n);
  f.G = Eigen::MatrixXd::Zero(L::m, L::n);
  f.c = Eigen::VectorXd::Zero(L::n);
  f.gl = f.gu = Eigen::VectorXd::Zero(L::m);
  f.zl = Eigen::VectorXd::Constant(L::n, -inf);
  f.zu = Eigen::VectorXd::Constant(L::n, inf);
  const Eigen::VectorXd x0 = qp.x0;
  f.c0 = 0.5 * x0.dot(qp.Q[0] * x0) + qp.q[0].dot(x0);
  for (int k = 0; k < dm.N; ++k) {
    const int u = L::u(k), xn = L::x(k + 1);
    f.H.block(u, u, dm.nu, dm.nu) = qp.R[k];
    f.c.segment(u, dm.nu) = qp.r[k];
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(dm.ng);
    if (k == 0) {
      f.c.segment(u, dm.nu) += qp.S[0] * x0;
      offset = qp.C[0] * x0;
    } else {
      const int x = L::x(k);
      f.H.block(x, x, dm.nx, dm.nx) = qp.Q[k].full();
      f.H.block(u, x, dm.nu, dm.nx) = qp.S[k];
      f.H.block(x, u, dm.nx, dm.nu) = qp.S[k].transpose();
      f.c.segment(x, dm.nx) = qp.q[k];
      f.G.block(L::dyn(k), x, dm.nx, dm.nx) = -qp.A[k];
      detail::add_box(f, x, qp.idxbx[k], qp.lbx[k], qp.ubx[k]);
    }
    detail::add_box(f, u, qp.idxbu[k], qp.lbu[k], qp.ubu[k]);
    f.G.block(L::dyn(k), xn, dm.nx, dm.nx).setIdentity();
    f.G.block(L::dyn(k), u, dm.nx, dm.nu) = -qp.B[k];
    Eigen::VectorXd rhs = qp.b[k];
    if (k == 0) rhs += qp.A[0] * x0;
    f.gl.segment(L::dyn(k), dm.nx) = f.gu.segment(L::dyn(k), dm.nx) = rhs;
    detail::add_general_rows(f, L::lower_row(k), L::upper_row(k), k == 0 ? -1 : L::x(k), qp.C[k], u,
                             qp.D[k], offset, qp.lg[k], qp.ug[k], qp.idxs[k], L::sl(k), L::su(k));
    detail::add_slack_cost(f, L::sl(k), L::su(k), qp.Zl[k], qp.Zu[k], qp.zl[k], qp.zu[k]);
  }
  const int x = L::x(dm.N);
  f.H.block(x, x, dm.nx, dm.nx) = qp.Q[dm.N].full();
  f.c.segment(x, dm.nx) = qp.q[dm.N];
  detail::add_box(f, x, qp.idxbx[dm.N], qp.lbx[dm.N], qp.ubx[dm.N]);
  const Eigen::MatrixXd no_u = Eigen::MatrixXd::Zero(dm.ngN, 0);
  detail::add_general_rows(f, L::lower_row(dm.N), L::upper_row(dm.N), x, qp.CN, -1, no_u,
                           Eigen::VectorXd::Zero(dm.ngN), qp.lgN, qp.ugN, qp.idxsN, L::sl(dm.N),
                           L::su(dm.N));
  detail::add_slack_cost(f, L::sl(dm.N), L::su(dm.N), qp.ZlN, qp.ZuN, qp.zlN, qp.zuN);
  return f;
}

}  // namespace ocpgen::qp::test
