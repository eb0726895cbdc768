#pragma once
// Partial condensing of an OcpQp (Axehill 2015, "Controlling the level of sparsity in MPC";
// Frison et al. 2016, "Algorithms and methods for high-performance model predictive control",
// sec. 4; HPIPM's ocp_qp_part_cond): every block of M consecutive stages k0 = bM .. bM + M - 1
// becomes one stage of an OcpQp with N / M stages, whose state is x_{k0} and whose control stacks
// U = [u_{k0}; ..; u_{k0+M-1}]. Inside the block
//   x_{k0+i} = Phi_i x_{k0} + Gam_i U + phi_i,   Phi_0 = I, Gam_0 = 0, phi_0 = 0,
//   Phi_{i+1} = A Phi_i,  Gam_{i+1} = A Gam_i + B E_i,  phi_{i+1} = A phi_i + b   (E_i picks u_i),
// so the block's dynamics are (Phi_M, Gam_M, phi_M). Its rows, in this order:
//   control boxes   u_{k0+i}[idxbu] at i nbu + j, indices shifted by i nu;
//   general rows    C x_{k0+i} + D u_{k0+i} at i ng + j (their soft rows stay soft, same weights);
//   interior boxes  x_{k0+i}[idxbx] for i = 1..M-1, as general rows at M ng + (i - 1) nbx + j;
// the box of x_{k0} stays the stage's state box, and the terminal stage is kept as it is.
// The cost is condensed backward, by the Riccati-like recursion of the value function of the
// block's tail in (U, x_{k0+i}) (Frison et al. 2016, sec. 4.2): O(M nx^3 + M^2 nu nx^2) per block,
// without forming Gam_i' Q Gam_i for every i.
//
// Only the gather functions below (stage_dynamics, stage_cost, stage_rows, soft_rows,
// terminal_cost) read the fields of the full OcpQp, and only condense_cost / condense_rows /
// copy_terminal write the condensed one.
#include <Eigen/Core>

#include "ocpgen/qp/ocp_qp.hpp"

namespace ocpgen::qp {

// The condensed sizes. M must divide N: OcpQp's stages are uniform, and a short last block would
// need padding stages (see docs/qp.md, "Partial condensing").
template <Dims dm, int M>
constexpr Dims condensed_dims() {
  static_assert(M >= 1, "block size M >= 1");
  static_assert(dm.N % M == 0, "partial condensing: the block size M must divide the horizon N");
  return Dims{dm.N / M, dm.nx, M * dm.nu, dm.nbx, M * dm.nbu, M * dm.ng + (M - 1) * dm.nbx,
              dm.ngN, M * dm.ns, dm.nsN};
}

namespace detail {

// Gather functions: the one place each family of the full QP's fields is read.
template <Dims dm>
struct StageDynamics {
  const Mat<dm.nx, dm.nx>& A;
  const Mat<dm.nx, dm.nu>& B;
  const Vec<dm.nx>& b;
};
template <Dims dm>
StageDynamics<dm> stage_dynamics(const OcpQp<dm>& qp, int k) noexcept {
  return {qp.A[k], qp.B[k], qp.b[k]};
}

// Q is returned by value, unpacked from the QP's packed triangle.
template <Dims dm>
struct StageCost {
  Mat<dm.nx, dm.nx> Q;
  const Mat<dm.nu, dm.nx>& S;
  const Mat<dm.nu, dm.nu>& R;
  const Vec<dm.nx>& q;
  const Vec<dm.nu>& r;
};
template <Dims dm>
StageCost<dm> stage_cost(const OcpQp<dm>& qp, int k) noexcept {
  return {qp.Q[k].full(), qp.S[k], qp.R[k], qp.q[k], qp.r[k]};
}
template <Dims dm>
struct TerminalCost {
  Mat<dm.nx, dm.nx> Q;
  const Vec<dm.nx>& q;
};
template <Dims dm>
TerminalCost<dm> terminal_cost(const OcpQp<dm>& qp) noexcept {
  return {qp.Q[dm.N].full(), qp.q[dm.N]};
}

template <Dims dm>
struct StageRows {
  const IdxVec<dm.nbx>& idxbx;
  const Vec<dm.nbx>& lbx;
  const Vec<dm.nbx>& ubx;
  const IdxVec<dm.nbu>& idxbu;
  const Vec<dm.nbu>& lbu;
  const Vec<dm.nbu>& ubu;
  const Mat<dm.ng, dm.nx>& C;
  const Mat<dm.ng, dm.nu>& D;
  const Vec<dm.ng>& lg;
  const Vec<dm.ng>& ug;
};
template <Dims dm>
StageRows<dm> stage_rows(const OcpQp<dm>& qp, int k) noexcept {
  return {qp.idxbx[k], qp.lbx[k], qp.ubx[k], qp.idxbu[k], qp.lbu[k], qp.ubu[k],
          qp.C[k],     qp.D[k],   qp.lg[k],  qp.ug[k]};
}

template <int ns>
struct SoftRows {
  const IdxVec<ns>& idxs;
  const Vec<ns>& Zl;
  const Vec<ns>& Zu;
  const Vec<ns>& zl;
  const Vec<ns>& zu;
};
template <Dims dm>
SoftRows<dm.ns> soft_rows(const OcpQp<dm>& qp, int k) noexcept {
  return {qp.idxs[k], qp.Zl[k], qp.Zu[k], qp.zl[k], qp.zu[k]};
}

}  // namespace detail

// The condensing transform with its workspace (no allocation; keep it inside an owning object).
// Scalar is the type of the workspace; the QPs are OcpQp's own.
template <Dims dm, int M, class Scalar = double>
class PartialCondensing {
 public:
  static_assert(dm.precision == Precision::double_,
                "partial condensing is double only so far: its sizes and gathers do not carry Dims::precision");
  static constexpr Dims cdm = condensed_dims<dm, M>();
  static constexpr int nx = dm.nx, nu = dm.nu, nU = cdm.nu;
  using FullQp = OcpQp<dm>;
  using CondensedQp = OcpQp<cdm>;

  // cqp = the condensed form of qp (every field written).
  void condense(const FullQp& qp, CondensedQp& cqp) noexcept {
    for (int blk = 0; blk < cdm.N; ++blk) {
      condense_rows(qp, blk, cqp);
      condense_cost(qp, blk, cqp);
    }
    copy_terminal(qp, cqp);
  }

 private:
  template <int r, int c>
  using MatS = Eigen::Matrix<Scalar, r, c>;
  template <int r>
  using VecS = Eigen::Matrix<Scalar, r, 1>;

  void condense_rows(const FullQp& qp, int blk, CondensedQp& cqp) noexcept;
  void block_stage_rows(const FullQp& qp, int blk, int i, CondensedQp& cqp) const noexcept;
  void propagate(const detail::StageDynamics<dm>& dyn, int i) noexcept;
  void condense_cost(const FullQp& qp, int blk, CondensedQp& cqp) noexcept;
  void cost_through_dynamics(const detail::StageDynamics<dm>& dyn, int i) noexcept;
  void copy_terminal(const FullQp& qp, CondensedQp& cqp) const noexcept;

  // forward sweep: x_{k0+i} = Phi_ x_{k0} + Gam_ U + phi_
  MatS<nx, nx> Phi_;
  MatS<nx, nU> Gam_;
  VecS<nx> phi_;
  // backward sweep: the block tail's cost 1/2 [U; x]' [Guu Gux; Gux' Gxx] [U; x] + gU'U + gx'x
  MatS<nU, nU> Guu_;
  MatS<nU, nx> Gux_;
  MatS<nx, nx> Gxx_;
  VecS<nU> gU_;
  VecS<nx> gx_;
};

}  // namespace ocpgen::qp

#include "ocpgen/qp/partial_condensing_sweeps.hpp"
