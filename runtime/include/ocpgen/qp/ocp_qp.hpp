#pragma once
// Stage-wise optimal-control QP with sizes fixed at compile time, in HPIPM's convention
// (Frison & Diehl 2020): 1/2 in front of the quadratic terms, x_0 fixed (initial-value embedding).
//
//   minimise  sum_{k<N} 1/2 x'Q x + u'S x + 1/2 u'R u + q'x + r'u  +  1/2 x_N'Q_N x_N + q_N'x_N
//             + sum over soft rows of 1/2 Zl sl^2 + zl sl + 1/2 Zu su^2 + zu su
//   s.t.      x_{k+1} = A_k x_k + B_k u_k + b_k          k = 0..N-1,  x_0 = x0
//             lbx_k <= x_k[idxbx_k] <= ubx_k             k = 1..N (stage 0 is fixed by x0)
//             lbu_k <= u_k[idxbu_k] <= ubu_k             k = 0..N-1
//             lg_k - sl <= C_k x_k + D_k u_k <= ug_k + su k = 0..N-1 (sl, su only on rows idxs_k)
//             lgN - slN <= CN x_N <= ugN + suN            (slN, suN only on rows idxsN)
//             sl, su >= 0
// Bounds may be +-infinity (that side is then absent). A soft box is written as a general row.
//
// These objects are large (hundreds of KB for the aircraft sizes): keep them static or inside one
// owning object, never on a small stack.
#include <Eigen/Core>
#include <array>
#include <type_traits>

#include "ocpgen/linalg/packed_symmetric.hpp"

namespace ocpgen::qp {

// Structural type, so that it can be a template parameter: OcpQp<Dims{20, 22, 4, ...}>.
struct Dims {
  int N;    // horizon (number of intervals)
  int nx;   // states
  int nu;   // controls
  int nbx;  // state box rows per stage (stages 1..N)
  int nbu;  // control box rows per stage (stages 0..N-1)
  int ng;   // general rows per stage k < N
  int ngN;  // general rows at stage N
  int ns;   // soft general rows per stage k < N
  int nsN;  // soft general rows at stage N
};

template <int rows, int cols>
using Mat = Eigen::Matrix<double, rows, cols>;
template <int rows>
using Vec = Eigen::Matrix<double, rows, 1>;
template <int rows>
using IdxVec = Eigen::Matrix<int, rows, 1>;

template <Dims dm>
struct OcpQp {
  static constexpr Dims dims = dm;
  static_assert(dm.N >= 1 && dm.nx >= 1 && dm.nu >= 1, "OcpQp needs N, nx, nu >= 1");
  static_assert(dm.ns <= dm.ng && dm.nsN <= dm.ngN, "soft rows are a subset of the general rows");

  // dynamics, k = 0..N-1
  std::array<Mat<dm.nx, dm.nx>, dm.N> A;
  std::array<Mat<dm.nx, dm.nu>, dm.N> B;
  std::array<Vec<dm.nx>, dm.N> b;
  // cost: Q, q at k = 0..N; S, R, r at k = 0..N-1. Q is symmetric and kept as its packed lower
  // triangle (linalg/packed_symmetric.hpp: Q[k](i, j) reads and writes the one entry of (i, j) and
  // (j, i); Q[k].full() is the full matrix), 253 instead of 484 numbers for nx = 22
  std::array<linalg::PackedSymmetric<dm.nx>, dm.N + 1> Q;
  std::array<Mat<dm.nu, dm.nx>, dm.N> S;
  std::array<Mat<dm.nu, dm.nu>, dm.N> R;
  std::array<Vec<dm.nx>, dm.N + 1> q;
  std::array<Vec<dm.nu>, dm.N> r;
  // state boxes, indexed k = 0..N; entry 0 is ignored (x_0 = x0)
  std::array<IdxVec<dm.nbx>, dm.N + 1> idxbx;
  std::array<Vec<dm.nbx>, dm.N + 1> lbx;
  std::array<Vec<dm.nbx>, dm.N + 1> ubx;
  // control boxes, k = 0..N-1
  std::array<IdxVec<dm.nbu>, dm.N> idxbu;
  std::array<Vec<dm.nbu>, dm.N> lbu;
  std::array<Vec<dm.nbu>, dm.N> ubu;
  // general rows, k = 0..N-1, and at N
  std::array<Mat<dm.ng, dm.nx>, dm.N> C;
  std::array<Mat<dm.ng, dm.nu>, dm.N> D;
  std::array<Vec<dm.ng>, dm.N> lg;
  std::array<Vec<dm.ng>, dm.N> ug;
  Mat<dm.ngN, dm.nx> CN;
  Vec<dm.ngN> lgN;
  Vec<dm.ngN> ugN;
  // soft rows: indices into the general rows of the stage (0-based), and their slack weights
  std::array<IdxVec<dm.ns>, dm.N> idxs;
  std::array<Vec<dm.ns>, dm.N> Zl;
  std::array<Vec<dm.ns>, dm.N> Zu;
  std::array<Vec<dm.ns>, dm.N> zl;
  std::array<Vec<dm.ns>, dm.N> zu;
  IdxVec<dm.nsN> idxsN;
  Vec<dm.nsN> ZlN;
  Vec<dm.nsN> ZuN;
  Vec<dm.nsN> zlN;
  Vec<dm.nsN> zuN;
  // initial state
  Vec<dm.nx> x0;
};

// Primal-dual solution. Multipliers are >= 0 and enter the Lagrangian as
//   L = cost + sum_k pi_k'(A_k x_k + B_k u_k + b_k - x_{k+1})
//       + lam_u'(c - ub - su) + lam_l'(lb - sl - c) - lam_sl'sl - lam_su'su,
// so stationarity in x_k reads Q x + S'u + q + A_k'pi_k - pi_{k-1} + J'(lam_u - lam_l) = 0.
// Multipliers of an infinite bound are 0; slacks of a side with an infinite bound are 0.
template <Dims dm>
struct OcpQpSolution {
  static constexpr Dims dims = dm;
  std::array<Vec<dm.nx>, dm.N + 1> x;
  std::array<Vec<dm.nu>, dm.N> u;
  std::array<Vec<dm.nx>, dm.N> pi;  // multiplier of x_{k+1} = A_k x_k + B_k u_k + b_k
  std::array<Vec<dm.nbx>, dm.N + 1> lam_lbx;  // entry 0 is 0 (stage 0 is fixed)
  std::array<Vec<dm.nbx>, dm.N + 1> lam_ubx;
  std::array<Vec<dm.nbu>, dm.N> lam_lbu;
  std::array<Vec<dm.nbu>, dm.N> lam_ubu;
  std::array<Vec<dm.ng>, dm.N> lam_lg;
  std::array<Vec<dm.ng>, dm.N> lam_ug;
  Vec<dm.ngN> lam_lgN;
  Vec<dm.ngN> lam_ugN;
  std::array<Vec<dm.ns>, dm.N> sl;  // slack of soft row idxs[k][j]
  std::array<Vec<dm.ns>, dm.N> su;
  std::array<Vec<dm.ns>, dm.N> lam_sl;  // multiplier of sl >= 0
  std::array<Vec<dm.ns>, dm.N> lam_su;
  Vec<dm.nsN> slN;
  Vec<dm.nsN> suN;
  Vec<dm.nsN> lam_slN;
  Vec<dm.nsN> lam_suN;
  double objective = 0.0;  // QP objective at (x, u, sl, su), stage-0 terms in x0 included
};

// The field visitor: for_each_field(qp, f) calls f(FieldTag, field) for every Eigen object of an
// OcpQp or OcpQpSolution, stage by stage (k = 0..N-1, then the terminal stage N). The terminal
// twins (CN, lgN, ..., lam_lgN, slN, ...) are visited under the stage fields' names ("C", "lg",
// "lam_lg", "sl") with stage N, so that code over all fields (copies, finiteness checks, zeroing,
// loaders) is written once for every stage. The twins stay as members because the terminal
// stage's sizes differ (no controls, ngN rows): uniform arrays of N + 1 stages would hold an unused
// B, D, S, R and b at N in every copy of the QP.
enum class FieldRole {
  data,     // finite numbers
  bound,    // lower or upper bounds: +-inf allowed (that side is absent), NaN not
  index,    // row or state/control indices
  ignored,  // the state boxes of stage 0 (x_0 is fixed by x0)
};

struct FieldTag {
  const char* name;
  int stage;  // x0 and the stage-0 fields: 0; the terminal fields: N
  FieldRole role;
};

namespace detail {

template <class Qp, class F>
void visit_qp_fields(Qp& qp, F& f) {
  constexpr int N = std::remove_const_t<Qp>::dims.N;
  using R = FieldRole;
  f(FieldTag{"x0", 0, R::data}, qp.x0);
  for (int k = 0; k <= N; ++k) {
    const R box = k == 0 ? R::ignored : R::bound, index = k == 0 ? R::ignored : R::index;
    if (k < N) {
      f(FieldTag{"A", k, R::data}, qp.A[k]);
      f(FieldTag{"B", k, R::data}, qp.B[k]);
      f(FieldTag{"b", k, R::data}, qp.b[k]);
    }
    f(FieldTag{"Q", k, R::data}, qp.Q[k]);
    if (k < N) {
      f(FieldTag{"S", k, R::data}, qp.S[k]);
      f(FieldTag{"R", k, R::data}, qp.R[k]);
    }
    f(FieldTag{"q", k, R::data}, qp.q[k]);
    if (k < N) f(FieldTag{"r", k, R::data}, qp.r[k]);
    f(FieldTag{"idxbx", k, index}, qp.idxbx[k]);
    f(FieldTag{"lbx", k, box}, qp.lbx[k]);
    f(FieldTag{"ubx", k, box}, qp.ubx[k]);
    if (k == N) break;
    f(FieldTag{"idxbu", k, R::index}, qp.idxbu[k]);
    f(FieldTag{"lbu", k, R::bound}, qp.lbu[k]);
    f(FieldTag{"ubu", k, R::bound}, qp.ubu[k]);
    f(FieldTag{"C", k, R::data}, qp.C[k]);
    f(FieldTag{"D", k, R::data}, qp.D[k]);
    f(FieldTag{"lg", k, R::bound}, qp.lg[k]);
    f(FieldTag{"ug", k, R::bound}, qp.ug[k]);
    f(FieldTag{"idxs", k, R::index}, qp.idxs[k]);
    f(FieldTag{"Zl", k, R::data}, qp.Zl[k]);
    f(FieldTag{"Zu", k, R::data}, qp.Zu[k]);
    f(FieldTag{"zl", k, R::data}, qp.zl[k]);
    f(FieldTag{"zu", k, R::data}, qp.zu[k]);
  }
  f(FieldTag{"C", N, R::data}, qp.CN);
  f(FieldTag{"lg", N, R::bound}, qp.lgN);
  f(FieldTag{"ug", N, R::bound}, qp.ugN);
  f(FieldTag{"idxs", N, R::index}, qp.idxsN);
  f(FieldTag{"Zl", N, R::data}, qp.ZlN);
  f(FieldTag{"Zu", N, R::data}, qp.ZuN);
  f(FieldTag{"zl", N, R::data}, qp.zlN);
  f(FieldTag{"zu", N, R::data}, qp.zuN);
}

template <class Sol, class F>
void visit_solution_fields(Sol& s, F& f) {
  constexpr int N = std::remove_const_t<Sol>::dims.N;
  constexpr FieldRole d = FieldRole::data;
  for (int k = 0; k <= N; ++k) {
    f(FieldTag{"x", k, d}, s.x[k]);
    f(FieldTag{"lam_lbx", k, d}, s.lam_lbx[k]);
    f(FieldTag{"lam_ubx", k, d}, s.lam_ubx[k]);
    if (k == N) break;
    f(FieldTag{"u", k, d}, s.u[k]);
    f(FieldTag{"pi", k, d}, s.pi[k]);
    f(FieldTag{"lam_lbu", k, d}, s.lam_lbu[k]);
    f(FieldTag{"lam_ubu", k, d}, s.lam_ubu[k]);
    f(FieldTag{"lam_lg", k, d}, s.lam_lg[k]);
    f(FieldTag{"lam_ug", k, d}, s.lam_ug[k]);
    f(FieldTag{"sl", k, d}, s.sl[k]);
    f(FieldTag{"su", k, d}, s.su[k]);
    f(FieldTag{"lam_sl", k, d}, s.lam_sl[k]);
    f(FieldTag{"lam_su", k, d}, s.lam_su[k]);
  }
  f(FieldTag{"lam_lg", N, d}, s.lam_lgN);
  f(FieldTag{"lam_ug", N, d}, s.lam_ugN);
  f(FieldTag{"sl", N, d}, s.slN);
  f(FieldTag{"su", N, d}, s.suN);
  f(FieldTag{"lam_sl", N, d}, s.lam_slN);
  f(FieldTag{"lam_su", N, d}, s.lam_suN);
}

}  // namespace detail

template <Dims dm, class F>
void for_each_field(OcpQp<dm>& qp, F&& f) {
  detail::visit_qp_fields(qp, f);
}
template <Dims dm, class F>
void for_each_field(const OcpQp<dm>& qp, F&& f) {
  detail::visit_qp_fields(qp, f);
}
template <Dims dm, class F>
void for_each_field(OcpQpSolution<dm>& s, F&& f) {
  detail::visit_solution_fields(s, f);
}
template <Dims dm, class F>
void for_each_field(const OcpQpSolution<dm>& s, F&& f) {
  detail::visit_solution_fields(s, f);
}

}  // namespace ocpgen::qp
