#pragma once
// PartialCondensing: the forward sweep (block dynamics and rows) and the backward sweep (block
// cost) of partial_condensing.hpp.
#include "ocpgen/qp/partial_condensing.hpp"

namespace ocpgen::qp {

// Rows and dynamics of block blk, stage by stage along x_{k0+i} = Phi x_{k0} + Gam U + phi.
template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::condense_rows(const FullQp& qp, int blk,
                                                     CondensedQp& cqp) noexcept {
  const int k0 = blk * M;
  Phi_.setIdentity();
  Gam_.setZero();
  phi_.setZero();
  const auto first = detail::stage_rows(qp, k0);
  cqp.idxbx[blk] = first.idxbx;
  cqp.lbx[blk] = first.lbx;
  cqp.ubx[blk] = first.ubx;
  cqp.C[blk].setZero();
  cqp.D[blk].setZero();
  for (int i = 0; i < M; ++i) {
    block_stage_rows(qp, blk, i, cqp);
    propagate(detail::stage_dynamics(qp, k0 + i), i);
  }
  cqp.A[blk] = Phi_;
  cqp.B[blk] = Gam_;
  cqp.b[blk] = phi_;
}

// Stage i of block blk: its control box, its general rows (soft ones with their weights) and, for
// i > 0, its state box as general rows, all at the current (Phi, Gam, phi).
template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::block_stage_rows(const FullQp& qp, int blk, int i,
                                                        CondensedQp& cqp) const noexcept {
  const int k = blk * M + i;
  const auto rows = detail::stage_rows(qp, k);
  for (int j = 0; j < dm.nbu; ++j) {
    cqp.idxbu[blk](i * dm.nbu + j) = i * nu + rows.idxbu(j);
    cqp.lbu[blk](i * dm.nbu + j) = rows.lbu(j);
    cqp.ubu[blk](i * dm.nbu + j) = rows.ubu(j);
  }
  if constexpr (dm.ng > 0) {
    const int g0 = i * dm.ng;
    cqp.C[blk].template middleRows<dm.ng>(g0).noalias() = rows.C * Phi_;
    cqp.D[blk].template middleRows<dm.ng>(g0).noalias() = rows.C * Gam_;
    cqp.D[blk].template block<dm.ng, nu>(g0, i * nu) += rows.D;
    const Vec<dm.ng> Cphi = rows.C * phi_;
    cqp.lg[blk].template segment<dm.ng>(g0) = rows.lg - Cphi;
    cqp.ug[blk].template segment<dm.ng>(g0) = rows.ug - Cphi;
  }
  if constexpr (dm.ns > 0) {
    const auto soft = detail::soft_rows(qp, k);
    const int s0 = i * dm.ns;
    cqp.idxs[blk].template segment<dm.ns>(s0) = soft.idxs.array() + i * dm.ng;
    cqp.Zl[blk].template segment<dm.ns>(s0) = soft.Zl;
    cqp.Zu[blk].template segment<dm.ns>(s0) = soft.Zu;
    cqp.zl[blk].template segment<dm.ns>(s0) = soft.zl;
    cqp.zu[blk].template segment<dm.ns>(s0) = soft.zu;
  }
  if (i == 0) return;
  for (int j = 0; j < dm.nbx; ++j) {
    const int row = M * dm.ng + (i - 1) * dm.nbx + j, s = rows.idxbx(j);
    cqp.C[blk].row(row) = Phi_.row(s);
    cqp.D[blk].row(row) = Gam_.row(s);
    cqp.lg[blk](row) = rows.lbx(j) - phi_(s);
    cqp.ug[blk](row) = rows.ubx(j) - phi_(s);
  }
}

// (Phi, Gam, phi) one stage on. Gam's column blocks beyond stage i are still zero and skipped.
template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::propagate(const detail::StageDynamics<dm>& dyn,
                                                 int i) noexcept {
  for (int j = 0; j < i; ++j) {
    const MatS<nx, nu> G = dyn.A * Gam_.template middleCols<nu>(j * nu);
    Gam_.template middleCols<nu>(j * nu) = G;
  }
  Gam_.template middleCols<nu>(i * nu) = dyn.B;
  if (i == 0) {
    Phi_ = dyn.A;
  } else {
    const MatS<nx, nx> P = dyn.A * Phi_;
    Phi_ = P;
  }
  phi_ = dyn.A * phi_ + dyn.b;
}

// The cost of block blk by the backward recursion of its tail's value function: stage i's cost
// added to the tail of stages i + 1 .. M - 1 taken through x_{k0+i+1} = A x + B u_i + b.
template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::condense_cost(const FullQp& qp, int blk,
                                                     CondensedQp& cqp) noexcept {
  Guu_.setZero();
  Gux_.setZero();
  Gxx_.setZero();
  gU_.setZero();
  gx_.setZero();
  for (int i = M - 1; i >= 0; --i) {
    const int k = blk * M + i;
    if (i < M - 1) cost_through_dynamics(detail::stage_dynamics(qp, k), i);
    const auto c = detail::stage_cost(qp, k);
    Guu_.template block<nu, nu>(i * nu, i * nu) += c.R;
    Gux_.template middleRows<nu>(i * nu) += c.S;
    Gxx_ += c.Q;
    gU_.template segment<nu>(i * nu) += c.r;
    gx_ += c.q;
  }
  // the sweep's products are symmetric only up to rounding; the IPM reads whole matrices
  cqp.R[blk] = 0.5 * (Guu_ + Guu_.transpose());
  cqp.S[blk] = Gux_;
  cqp.Q[blk] = 0.5 * (Gxx_ + Gxx_.transpose());
  cqp.r[blk] = gU_;
  cqp.q[blk] = gx_;
}

// The tail's cost in (U, x_{k0+i+1}) rewritten in (U, x_{k0+i}) with x_{k0+i+1} = A x + B u_i + b:
// [Guu Gux; Gux' Gxx] <- T' [..] T, T = [I 0; B E_i A]. The rows of u_i in Guu and Gux are still
// zero (stage i's own cost comes after), so the cross terms land in them without overlap.
template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::cost_through_dynamics(const detail::StageDynamics<dm>& dyn,
                                                             int i) noexcept {
  const MatS<nx, nu> GB = Gxx_ * dyn.B;
  const MatS<nx, nx> GA = Gxx_ * dyn.A;
  const VecS<nx> h = Gxx_ * dyn.b + gx_;
  const MatS<nU, nu> W = Gux_ * dyn.B;
  Guu_.template middleCols<nu>(i * nu) += W;
  Guu_.template middleRows<nu>(i * nu) += W.transpose();
  Guu_.template block<nu, nu>(i * nu, i * nu).noalias() += dyn.B.transpose() * GB;
  gU_.noalias() += Gux_ * dyn.b;
  gU_.template segment<nu>(i * nu).noalias() += dyn.B.transpose() * h;
  const MatS<nU, nx> GuxA = Gux_ * dyn.A;
  Gux_ = GuxA;
  Gux_.template middleRows<nu>(i * nu).noalias() += dyn.B.transpose() * GA;
  Gxx_.noalias() = dyn.A.transpose() * GA;
  gx_.noalias() = dyn.A.transpose() * h;
}

template <Dims dm, int M, class Scalar>
void PartialCondensing<dm, M, Scalar>::copy_terminal(const FullQp& qp,
                                                     CondensedQp& cqp) const noexcept {
  constexpr int N = dm.N, Nc = cdm.N;
  const auto term = detail::terminal_cost(qp);
  cqp.Q[Nc] = term.Q;
  cqp.q[Nc] = term.q;
  cqp.idxbx[Nc] = qp.idxbx[N];
  cqp.lbx[Nc] = qp.lbx[N];
  cqp.ubx[Nc] = qp.ubx[N];
  cqp.CN = qp.CN;
  cqp.lgN = qp.lgN;
  cqp.ugN = qp.ugN;
  cqp.idxsN = qp.idxsN;
  cqp.ZlN = qp.ZlN;
  cqp.ZuN = qp.ZuN;
  cqp.zlN = qp.zlN;
  cqp.zuN = qp.zuN;
  cqp.x0 = qp.x0;
}

}  // namespace ocpgen::qp
