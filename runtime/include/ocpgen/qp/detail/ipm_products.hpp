#pragma once
// RiccatiIpm: products with the stage Jacobian [B A; D C] read from the QP's blocks in place.

#include "ocpgen/qp/riccati_ipm_class.hpp"

namespace ocpgen::qp {

// [B A; D C] [u; x]: the dynamics rows, then the general rows of stage k, from the QP's blocks
// column by column (each entry sums over u, then x)
template <Dims dm>
auto RiccatiIpm<dm>::stage_product(const OcpQp<dm>& qp, int k, const VecU& u,
                                   const VecX& x) noexcept -> VecJ {
  VecJ Jz = VecJ::Zero();
  auto dyn = Jz.template head<nx>();
  for (int l = 0; l < nu; ++l) dyn += qp.B[k].col(l) * u(l);
  for (int l = 0; l < nx; ++l) dyn += qp.A[k].col(l) * x(l);
  if constexpr (dm.ng > 0) {
    auto gen = Jz.template tail<dm.ng>();
    for (int l = 0; l < nu; ++l) gen += qp.D[k].col(l) * u(l);
    for (int l = 0; l < nx; ++l) gen += qp.C[k].col(l) * x(l);
  }
  return Jz;
}

template <Dims dm>
void RiccatiIpm<dm>::jacobian_transposed(const OcpQp<dm>& qp, int k, const Scalar* y_dyn,
                                         const Scalar* y_g, Vec<nzp>& out) noexcept {
  linalg::gemv_transposed<nx, nu, nx, false>(qp.B[k].data(), y_dyn, out.data());
  linalg::gemv_transposed<nx, nx, nx, false>(qp.A[k].data(), y_dyn, out.data() + xo);
  if constexpr (dm.ng > 0) {
    if (y_g == nullptr) return;
    linalg::gemv_transposed<dm.ng, nu, dm.ng, true>(qp.D[k].data(), y_g, out.data());
    linalg::gemv_transposed<dm.ng, nx, dm.ng, true>(qp.C[k].data(), y_g, out.data() + xo);
  }
}

// The stacked rows [x[idxbx]; u[idxbu]; C x + D u] of stage k, given Jz = stage_product(k, u, x).
template <Dims dm>
typename RiccatiIpm<dm>::VecC RiccatiIpm<dm>::stage_rows(const OcpQp<dm>& qp, int k,
                                                         const VecX& x, const VecU& u,
                                                         const VecJ& Jz) const noexcept {
  VecC c;
  for (int i = 0; i < dm.nbx; ++i) c(i) = x(qp.idxbx[k](i));
  for (int i = 0; i < dm.nbu; ++i) c(dm.nbx + i) = u(qp.idxbu[k](i));
  if constexpr (dm.ng > 0) c.template tail<dm.ng>() = Jz.template segment<dm.ng>(nx);
  return c;
}

template <Dims dm>
typename RiccatiIpm<dm>::VecC RiccatiIpm<dm>::stage_rows(const OcpQp<dm>& qp, int k,
                                                         const VecX& x,
                                                         const VecU& u) const noexcept {
  return stage_rows(qp, k, x, u, stage_product(qp, k, u, x));
}

template <Dims dm>
typename RiccatiIpm<dm>::VecCN RiccatiIpm<dm>::terminal_rows(const OcpQp<dm>& qp,
                                                             const VecX& x) const noexcept {
  VecCN c;
  for (int i = 0; i < dm.nbx; ++i) c(i) = x(qp.idxbx[N](i));
  if constexpr (dm.ngN > 0) c.template tail<dm.ngN>().noalias() = qp.CN * x;
  return c;
}

}  // namespace ocpgen::qp
