#pragma once
// An ocpgen OcpQp in HPIPM's stage-wise layout (column-major arrays per stage), x_0 eliminated as
// ocpgen does: stage 0 has no state, its dynamics, cost and rows take x0 into their constants.
// Infinite bounds become masks (HPIPM's *_mask setters), soft rows its idxs_rev lists.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::bench::hpipm {

using Values = std::vector<double>;

struct Stage {
  int nx = 0, nu = 0, nbx = 0, nbu = 0, ng = 0, ns = 0;
  Values A, B, b, Q, S, R, q, r, C, D;
  std::vector<int> idxbx, idxbu, idxs_rev;
  Values lbx, ubx, lbu, ubu, lg, ug;                        // 0 where infinite
  Values lbx_mask, ubx_mask, lbu_mask, ubu_mask, lg_mask, ug_mask;  // 1 where finite
  Values Zl, Zu, zl, zu, lls, lus;
};

struct Problem {
  std::vector<Stage> stages;  // 0..N
  int N() const { return static_cast<int>(stages.size()) - 1; }
};

template <class M>
Values values(const M& m) {
  const Eigen::MatrixXd dense = m.template cast<double>();
  return Values(dense.data(), dense.data() + dense.size());
}

// A bound's finite value (0 if infinite) and its mask.
template <class V>
void bound(const V& v, Values& value, Values& mask) {
  value = values(v);
  mask.assign(value.size(), 1.0);
  for (std::size_t i = 0; i < value.size(); ++i)
    if (!std::isfinite(value[i])) value[i] = mask[i] = 0.0;
}

template <class Idx>
std::vector<int> indices(const Idx& idx) {
  return std::vector<int>(idx.data(), idx.data() + idx.size());
}

// idxs_rev: for each of the stage's [boxes; general rows], its slack or -1.
template <class Idx>
std::vector<int> reverse_soft_index(int boxes, int ng, const Idx& idxs) {
  std::vector<int> rev(static_cast<std::size_t>(boxes + ng), -1);
  for (int j = 0; j < idxs.size(); ++j) rev[static_cast<std::size_t>(boxes + idxs(j))] = j;
  return rev;
}

template <class V>
void slack_weights(Stage& s, const V& Zl, const V& Zu, const V& zl, const V& zu) {
  s.Zl = values(Zl), s.Zu = values(Zu), s.zl = values(zl), s.zu = values(zu);
  s.lls.assign(s.Zl.size(), 0.0);
  s.lus.assign(s.Zl.size(), 0.0);
}

// Stage k < N; the state parts only for k > 0, stage 0's constants shifted by x0.
template <qp::Dims dm>
Stage control_stage(const qp::OcpQp<dm>& p, int k) {
  Stage s;
  s.nx = k == 0 ? 0 : dm.nx, s.nu = dm.nu, s.nbx = k == 0 ? 0 : dm.nbx, s.nbu = dm.nbu, s.ng = dm.ng, s.ns = dm.ns;
  const Eigen::VectorXd x0 = p.x0.template cast<double>();
  Eigen::VectorXd b = p.b[k].template cast<double>(), r = p.r[k].template cast<double>();
  Eigen::VectorXd lg = p.lg[k].template cast<double>(), ug = p.ug[k].template cast<double>();
  if (k == 0) {
    b += p.A[0].template cast<double>() * x0;
    r += p.S[0].template cast<double>() * x0;
    lg -= p.C[0].template cast<double>() * x0;
    ug -= p.C[0].template cast<double>() * x0;
  } else {
    s.A = values(p.A[k]), s.S = values(p.S[k]), s.C = values(p.C[k]);
    s.Q = values(p.Q[k].full()), s.q = values(p.q[k]);
    s.idxbx = indices(p.idxbx[k]);
    bound(p.lbx[k], s.lbx, s.lbx_mask), bound(p.ubx[k], s.ubx, s.ubx_mask);
  }
  s.B = values(p.B[k]), s.b = values(b), s.R = values(p.R[k]), s.r = values(r), s.D = values(p.D[k]);
  s.idxbu = indices(p.idxbu[k]);
  bound(p.lbu[k], s.lbu, s.lbu_mask), bound(p.ubu[k], s.ubu, s.ubu_mask);
  bound(lg, s.lg, s.lg_mask), bound(ug, s.ug, s.ug_mask);
  s.idxs_rev = reverse_soft_index(s.nbu + s.nbx, dm.ng, p.idxs[k]);
  slack_weights(s, p.Zl[k], p.Zu[k], p.zl[k], p.zu[k]);
  return s;
}

template <qp::Dims dm>
Stage terminal_stage(const qp::OcpQp<dm>& p) {
  Stage s;
  s.nx = dm.nx, s.nbx = dm.nbx, s.ng = dm.ngN, s.ns = dm.nsN;
  s.Q = values(p.Q[dm.N].full()), s.q = values(p.q[dm.N]), s.C = values(p.CN);
  s.idxbx = indices(p.idxbx[dm.N]);
  bound(p.lbx[dm.N], s.lbx, s.lbx_mask), bound(p.ubx[dm.N], s.ubx, s.ubx_mask);
  bound(p.lgN, s.lg, s.lg_mask), bound(p.ugN, s.ug, s.ug_mask);
  s.idxs_rev = reverse_soft_index(s.nbx, dm.ngN, p.idxsN);
  slack_weights(s, p.ZlN, p.ZuN, p.zlN, p.zuN);
  return s;
}

template <qp::Dims dm>
Problem problem(const qp::OcpQp<dm>& p) {
  Problem h;
  for (int k = 0; k < dm.N; ++k) h.stages.push_back(control_stage(p, k));
  h.stages.push_back(terminal_stage(p));
  return h;
}

}  // namespace ocpgen::bench::hpipm
