#pragma once
// RiccatiIpm: the backward Riccati factorisation of the condensed Newton matrix.

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

// Barrier weights of the boxes of stage k added to the diagonal of its stacked Hessian (no
// selection matrices).
template <Dims dm>
void RiccatiIpm<dm>::add_box_weights(const OcpQp<dm>& qp, int k, Mat<nzp, nz>& H) const noexcept {
  const auto& w = ineq_[k].w;
  for (int i = 0; i < dm.nbu; ++i) H(qp.idxbu[k](i), qp.idxbu[k](i)) += w(dm.nbx + i);
  if (k == 0) return;
  for (int i = 0; i < dm.nbx; ++i) H(xo + qp.idxbx[k](i), nu + qp.idxbx[k](i)) += w(i);
}

// Stage k's data in the layout of nzp: Jt_ = [B A; D C]' and H_ = [R S; S' Q] (their zero rows
// stay zero).
template <Dims dm>
void RiccatiIpm<dm>::load_stage(const OcpQp<dm>& qp, int k) noexcept {
  Jt_.template topLeftCorner<nu, nx>() = qp.B[k].transpose();
  Jt_.template block<nx, nx>(xo, 0) = qp.A[k].transpose();
  if constexpr (dm.ng > 0) {
    Jt_.template block<nu, dm.ng>(0, nx) = qp.D[k].transpose();
    Jt_.template block<nx, dm.ng>(xo, nx) = qp.C[k].transpose();
  }
  H_.template topRows<nu>() << qp.R[k], qp.S[k];
  H_.template block<nx, nu>(xo, 0) = qp.S[k].transpose();
  qp.Q[k].template unpack<nzp>(H_.data() + xo + nzp * nu);
}

// P_N = Q_N + C_N' diag(w) C_N + box weights, into Pw_ (its padding rows stay zero) and packed.
template <Dims dm>
void RiccatiIpm<dm>::terminal_cost_matrix(const OcpQp<dm>& qp) noexcept {
  const auto& w = ineqN_.w;
  auto P = Pw_.template topRows<nx>();
  qp.Q[N].template unpack<nxp>(Pw_.data());
  if constexpr (dm.ngN > 0) {
    const Mat<dm.ngN, nx> WC = w.template tail<dm.ngN>().asDiagonal() * qp.CN;
    // lazy: the general product's packing set-up costs more than the 22 x 7 x 22 arithmetic
    P.noalias() += qp.CN.transpose().lazyProduct(WC);
  }
  for (int i = 0; i < dm.nbx; ++i) P(qp.idxbx[N](i), qp.idxbx[N](i)) += w(i);
  Pnext_[N - 1].template pack<nxp>(Pw_.data());
}

// Backward Riccati factorisation of the condensed Newton matrix (depends on the weights w only):
// H = [R S; S' Q] + [B A]' P [B A] + [D C]' diag(w) [D C] + box weights (lower triangle only),
// the two products as one, Jt [P [B A]; diag(w) [D C]]; K = -H_uu^{-1} H_xu', P = H_xx + H_xu K,
// mirrored to full storage in Pw_ for the next stage's product and packed for the sweeps.
template <Dims dm>
bool RiccatiIpm<dm>::factorise(const OcpQp<dm>& qp) noexcept {
  terminal_cost_matrix(qp);
  static_assert(xo + nxp == nzp, "H_xu and H_xx are read with nxp rows from row xo");
  // rows 0..nx-1: P_{k+1} [B A] (written with nxp rows: the padding rows of P are zero, and the
  // rows beyond nx are overwritten by diag(w) [D C] next); [B A] is read transposed from Jt, its
  // B and A read in place
  auto& PBA_WDC = PBA_WDC_;
  auto& H = H_;
  // their zero rows stay zero (a NaN from a failed solve must not survive in them)
  H.setZero();
  Jt_.setZero();
  for (int k = N - 1; k >= 0; --k) {
    Vec<nxp> Pe;
    linalg::gemv<nxp, nx, nxp, false>(Pw_.data(), e_[k].data(), Pe.data());
    Pe_[k] = Pe.template head<nx>();
    linalg::gemm<nxp, nx, nu, nxp, nx, nxg, false, false, false>(Pw_.data(), qp.B[k].data(),
                                                                 PBA_WDC.data());
    linalg::gemm<nxp, nx, nx, nxp, nx, nxg, false, false, false>(
        Pw_.data(), qp.A[k].data(), PBA_WDC.data() + nxg * nu);
    if constexpr (dm.ng > 0) {
      const auto wg = ineq_[k].w.template tail<dm.ng>();
      for (int j = 0; j < nu; ++j)
        PBA_WDC.col(j).template segment<dm.ng>(nx) = wg.cwiseProduct(qp.D[k].col(j));
      for (int j = 0; j < nx; ++j)
        PBA_WDC.col(nu + j).template segment<dm.ng>(nx) = wg.cwiseProduct(qp.C[k].col(j));
    }
    // the u columns whole, the x columns as a lower triangle from row xo, onto [R S; S' Q]
    load_stage(qp, k);
    linalg::gemm<nzp, nj, nu, nzp, nxg, nzp, false, false, true, nzp>(
        Jt_.data(), PBA_WDC.data(), H.data(), H.data());
    linalg::gemm<nxp, nj, nx, nzp, nxg, nzp, true, false, true, nzp>(
        Jt_.data() + xo, PBA_WDC.data() + nxg * nu, H.data() + xo + nzp * nu,
        H.data() + xo + nzp * nu);
    add_box_weights(qp, k, H);
    const double shift = linalg::cholesky_shifted<nu>(H.template topLeftCorner<nu, nu>(), Lr_[k]);
    if (shift < 0.0) return false;
    if (shift > 0.0) ++stats_.shifted_factorisations;
    // K' = -H_xu H_uu^{-1}; rows xo .. xo + nxp of H: H_xu, then zero padding
    Kt_[k] = -H.template block<nxp, nu>(xo, 0);
    linalg::cholesky_solve_right(Lr_[k], Kt_[k]);
    if (k == 0) break;
    Mat<nxp, nx>& P = Pw_;
    linalg::gemm<nxp, nu, nx, nzp, nxp, nxp, true, true, true, nzp>(
        H.data() + xo, Kt_[k].data(), H.data() + xo + nzp * nu, P.data());
    for (int j = 1; j < nx; ++j)
      for (int i = 0; i < j; ++i) P(i, j) = P(j, i);
    Pnext_[k - 1].template pack<nxp>(P.data());
  }
  return true;
}

}  // namespace ocpgen::qp
