#pragma once
// PartialCondensingIpm<dm, M>: RiccatiIpm on the partially condensed QP (partial_condensing.hpp),
// with RiccatiIpm's interface on the full QP: solve / options / stats / first_stage_gain, so that
// a caller holding either solver writes the same code. Each solve condenses the QP once, runs the
// interior-point method on N / M stages of M nu controls, and expands the solution (x, u, pi,
// every multiplier and slack) into the full layout. A warm start reads the full solution object,
// condensed into the condensed layout.
//
// The object holds the condensed QP, its solution and the condensed RiccatiIpm: about the size of
// the full QP and RiccatiIpm together. Keep it static or inside one owning object.
#include "ocpgen/qp/partial_condensing.hpp"
#include "ocpgen/qp/partial_condensing_expand.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp {

template <Dims dm, int M, class Scalar = double>
class PartialCondensingIpm {
 public:
  static constexpr Dims condensed = condensed_dims<dm, M>();
  static constexpr int nx = dm.nx, nu = dm.nu;

  // Status as RiccatiIpm's on the condensed QP (the condensed QP holds the same NaN, infinite
  // bound or inconsistent row as the full one); sol as RiccatiIpm documents it.
  Status solve(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept {
    condensing_.condense(qp, cqp_);
    if (ipm_.options().warm_start) detail::condense_solution<dm, M>(sol, csol_);
    const Status s = ipm_.solve(cqp_, csol_);
    detail::expand_solution<dm, M>(qp, csol_, sol);
    return s;
  }

  IpmOptions& options() noexcept { return ipm_.options(); }
  const IpmOptions& options() const noexcept { return ipm_.options(); }
  // The condensed solver's figures: iterations, and residuals of the condensed QP.
  const IpmStats& stats() const noexcept { return ipm_.stats(); }
  // du_0 = K dx_0: the first nu rows of the condensed first stage's gain (its controls are
  // [u_0; ..; u_{M-1}], its state x_0).
  Mat<nu, nx> first_stage_gain() const noexcept {
    return ipm_.first_stage_gain().template topRows<nu>();
  }
  const OcpQp<condensed>& condensed_qp() const noexcept { return cqp_; }

 private:
  PartialCondensing<dm, M, Scalar> condensing_;
  OcpQp<condensed> cqp_{};
  OcpQpSolution<condensed> csol_{};
  RiccatiIpm<condensed> ipm_{};
};

}  // namespace ocpgen::qp
