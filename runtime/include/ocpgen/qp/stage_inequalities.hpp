#pragma once
// The inequalities of one stage inside the interior-point method: the stacked rows
// c = [x[idxbx]; u[idxbu]; C x + D u], their slack variables t, multipliers lam and the soft-row
// slacks sl, su. It knows nothing about x and u: the solver hands it c (and the step of c) and
// receives the diagonal weights w and the gradient terms gamma of the condensed Newton system.
//
// Each present bound is one inequality in HPIPM form (Frison & Diehl 2020, sec. 3):
//   lower  c - lb + sl - tl = 0,  upper  ub - c + su - tu = 0,  tl, tu, sl, su >= 0,
//   lam .* t = sigma mu (perturbed complementarity; Nocedal & Wright 14.2).
// Eliminating dt, dlam and then the soft slacks row by row (their Hessian is diagonal) leaves
//   (H + J' diag(w) J) dz + dyn' pi = -(grad f + J' gamma),
// with J = dc/dz; gamma already holds the multiplier term lam_u - lam_l.
// Absent sides (infinite bounds, the x-box of stage 0) carry mask 0 and stay out of every sum.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "ocpgen/qp/stacked_rows.hpp"

namespace ocpgen::qp {

// The soft-row weights of one stage (the QP's Zl, Zu, zl, zu), read in place.
template <int ns, class Scalar = double>
struct SlackWeights {
  using VecS = Eigen::Matrix<Scalar, ns, 1>;
  const VecS& Zl;
  const VecS& Zu;
  const VecS& zl;
  const VecS& zu;
};

// Only what one phase of an iteration hands to the next is kept: the iterate, its primal
// residuals, what the backward sweep needs (w, gamma) and the step. The rest is formed where read,
// by the same operations on the same values, so it is the same numbers without being stored: the
// bounds are read in the QP (StackedBounds), the masks are one bit a row (the 0 / 1 factors of
// every masked sum are formed from them; the soft rows' are their rows'), the soft slacks'
// stationarity residuals come from the iterate and the weights, and the complementarity residuals
// and reciprocals that linearise forms (CentringTerms) are formed again by recover. Without FMA
// every result is that of keeping them; with FMA the compiler may fuse a product it no longer
// stores, a rounding-level difference.
template <int nc, int ns, class Scalar = double>
struct StageInequalities {
  using VecC = Eigen::Matrix<Scalar, nc, 1>;
  using VecS = Eigen::Matrix<Scalar, ns, 1>;
  using Weights = SlackWeights<ns, Scalar>;

  // data: which sides are present (1 = finite bound on a present row), the stacked row of soft
  // slack j
  RowMask<nc> has_l, has_u;
  Eigen::Matrix<int, ns, 1> row;
  // iterate
  VecC tl, tu, laml, lamu;
  VecS sl, su, lamsl, lamsu;
  // linearisation at the iterate
  VecC rgl, rgu;  // primal residuals g(z) - t
  VecC w, gamma;
  // step; its products dt .* dlam are Mehrotra's second-order term of the corrector's linearise
  VecC dtl, dtu, dlaml, dlamu;
  VecS dsl, dsu, dlamsl, dlamsu;

  // The masks as factors: 1 where the side is present, 0 where it is absent.
  VecC ml() const noexcept { return has_l.template factors<Scalar>(); }
  VecC mu() const noexcept { return has_u.template factors<Scalar>(); }
  VecS msl() const noexcept { return soft_rows(ml()); }
  VecS msu() const noexcept { return soft_rows(mu()); }
  // Finite stand-ins for the bounds (a StackedBounds of nc rows): the QP's bound where the side is
  // present, 0 where absent.
  template <class Bounds>
  VecC lb(const Bounds& b) const noexcept { return present(has_l, b.stacked(b.lower)); }
  template <class Bounds>
  VecC ub(const Bounds& b) const noexcept { return present(has_u, b.stacked(b.upper)); }

  // Sets the masks: the first `absent_rows` rows are absent (stage 0's x-boxes), and so is every
  // infinite bound. Returns false if a hard row has lb > ub.
  template <class Bounds, class Idx>
  bool load(const Bounds& b, int absent_rows, int soft_offset, const Idx& idxs) noexcept {
    const VecC lower = b.stacked(b.lower), upper = b.stacked(b.upper);
    for (int i = 0; i < nc; ++i) {
      has_l.set(i, i >= absent_rows && std::isfinite(lower(i)));
      has_u.set(i, i >= absent_rows && std::isfinite(upper(i)));
    }
    for (int j = 0; j < ns; ++j) row(j) = soft_offset + idxs(j);
    bool consistent = true;
    for (int i = 0; i < nc; ++i) {
      bool soft = false;
      for (int j = 0; j < ns; ++j) soft = soft || row(j) == i;
      if (!soft && has_l(i) && has_u(i) && lower(i) > upper(i)) consistent = false;
    }
    return consistent;
  }

  // Zeroes every iterate and workspace quantity, so that no value of an earlier (possibly failed)
  // solve can reach this one.
  void clear_workspace() noexcept {
    for (VecC* v : {&tl, &tu, &laml, &lamu, &rgl, &rgu, &w, &gamma, &dtl, &dtu, &dlaml, &dlamu})
      v->setZero();
    for (VecS* v : {&sl, &su, &lamsl, &lamsu, &dsl, &dsu, &dlamsl, &dlamsu}) v->setZero();
  }

  Scalar count() const noexcept { return ml().sum() + mu().sum() + msl().sum() + msu().sum(); }

  // Cold start: slacks t at least 1 (or the current distance to the bound), lam = mu0 / t.
  template <class Bounds>
  void cold_start(const VecC& c, const Bounds& b, Scalar mu0) noexcept {
    sl = VecS::Ones();
    su = VecS::Ones();
    lamsl = mu0 * VecS::Ones();
    lamsu = lamsl;
    const VecC ml_ = ml(), mu_ = mu(), lb_ = lb(b), ub_ = ub(b);
    VecC sls = scatter(msl().cwiseProduct(sl)), sus = scatter(msu().cwiseProduct(su));
    for (int i = 0; i < nc; ++i) {
      tl(i) = std::max(c(i) - lb_(i) + sls(i), Scalar(1));
      tu(i) = std::max(ub_(i) - c(i) + sus(i), Scalar(1));
      laml(i) = ml_(i) * mu0 / tl(i);
      lamu(i) = mu_(i) * mu0 / tu(i);
    }
  }

  // Warm start from a previous solution: every positive quantity floored at `floor`.
  template <class Bounds, class L, class U, class SL, class SU, class LSL, class LSU>
  void warm_start(const VecC& c, const Bounds& b, const L& lam_l, const U& lam_u, const SL& sl_,
                  const SU& su_, const LSL& lam_sl, const LSU& lam_su, Scalar floor) noexcept {
    for (int j = 0; j < ns; ++j) {
      sl(j) = std::max(sl_(j), floor);
      su(j) = std::max(su_(j), floor);
      lamsl(j) = std::max(lam_sl(j), floor);
      lamsu(j) = std::max(lam_su(j), floor);
    }
    const VecC ml_ = ml(), mu_ = mu(), lb_ = lb(b), ub_ = ub(b);
    VecC sls = scatter(msl().cwiseProduct(sl)), sus = scatter(msu().cwiseProduct(su));
    for (int i = 0; i < nc; ++i) {
      tl(i) = std::max(c(i) - lb_(i) + sls(i), floor);
      tu(i) = std::max(ub_(i) - c(i) + sus(i), floor);
      laml(i) = ml_(i) * std::max(lam_l(i), floor);
      lamu(i) = mu_(i) * std::max(lam_u(i), floor);
    }
  }

  // Primal residuals at the iterate given c = J z: rgl, rgu.
  template <class Bounds>
  void residuals(const VecC& c, const Bounds& b) noexcept {
    const VecC ml_ = ml(), mu_ = mu();
    const VecC sls = scatter(soft_rows(ml_).cwiseProduct(sl)), sus = scatter(soft_rows(mu_).cwiseProduct(su));
    rgl = ml_.cwiseProduct(c - lb(b) + sls - tl);
    rgu = mu_.cwiseProduct(ub(b) - c + sus - tu);
  }

  // Stationarity of the soft slacks at the iterate: Zl sl + zl - lam_l[row] - lam_sl, and the
  // same for su.
  struct SlackResiduals {
    VecS rsl, rsu;
  };
  SlackResiduals slack_residuals(const Weights& wt) const noexcept {
    return slack_residuals(wt, msl(), msu());
  }
  SlackResiduals slack_residuals(const Weights& wt, const VecS& msl_, const VecS& msu_) const noexcept {
    SlackResiduals r;
    for (int j = 0; j < ns; ++j) {
      r.rsl(j) = msl_(j) * (wt.Zl(j) * sl(j) + wt.zl(j) - laml(row(j)) - lamsl(j));
      r.rsu(j) = msu_(j) * (wt.Zu(j) * su(j) + wt.zu(j) - lamu(row(j)) - lamsu(j));
    }
    return r;
  }

  Scalar complementarity_sum() const noexcept {
    const VecC ml_ = ml(), mu_ = mu();
    return ml_.dot(laml.cwiseProduct(tl)) + mu_.dot(lamu.cwiseProduct(tu)) +
           soft_rows(ml_).dot(lamsl.cwiseProduct(sl)) + soft_rows(mu_).dot(lamsu.cwiseProduct(su));
  }
  Scalar complementarity_max() const noexcept {
    const VecC ml_ = ml(), mu_ = mu();
    return std::max(max_abs(ml_.cwiseProduct(laml).cwiseProduct(tl)),
                    std::max(max_abs(mu_.cwiseProduct(lamu).cwiseProduct(tu)),
                             std::max(max_abs(soft_rows(ml_).cwiseProduct(lamsl).cwiseProduct(sl)),
                                      max_abs(soft_rows(mu_).cwiseProduct(lamsu).cwiseProduct(su)))));
  }
  Scalar primal_residual_max() const noexcept { return std::max(max_abs(rgl), max_abs(rgu)); }
  Scalar slack_stationarity_max(const Weights& wt) const noexcept {
    const SlackResiduals r = slack_residuals(wt);
    return std::max(max_abs(r.rsl), max_abs(r.rsu));
  }
  Scalar dual_max() const noexcept {
    return std::max(std::max(max_abs(laml), max_abs(lamu)),
                    std::max(max_abs(lamsl), max_abs(lamsu)));
  }

  Scalar dual_sum() const noexcept {
    const VecC ml_ = ml(), mu_ = mu();
    return ml_.dot(laml) + mu_.dot(lamu) + soft_rows(ml_).dot(lamsl) + soft_rows(mu_).dot(lamsu);
  }

  // Terms of the primal infeasibility certificate (see RiccatiIpm::infeasibility_certified) for
  // the multipliers as they stand: lam_l' lb - lam_u' ub, the constant part of the Lagrangian ...
  template <class Bounds>
  Scalar ray_value(const Bounds& b) const noexcept {
    return ml().dot(laml.cwiseProduct(lb(b))) - mu().dot(lamu.cwiseProduct(ub(b)));
  }
  // ... and the l1 norm of its gradient in the soft slacks: -(lam_l[row] + lam_sl) for sl (and the
  // same for su). Both multipliers are >= 0, so soft rows can only spoil a certificate, never make
  // one: a softened row is always satisfiable.
  Scalar slack_ray_residual() const noexcept {
    Scalar r = 0.0;
    const VecS msl_ = msl(), msu_ = msu();
    for (int j = 0; j < ns; ++j)
      r += msl_(j) * std::abs(laml(row(j)) + lamsl(j)) + msu_(j) * std::abs(lamu(row(j)) + lamsu(j));
    return r;
  }
  template <class Bounds>
  Scalar bound_max(const Bounds& b) const noexcept {
    return std::max(max_abs(ml().cwiseProduct(lb(b))), max_abs(mu().cwiseProduct(ub(b))));
  }
  Scalar slack_max() const noexcept {
    return std::max(max_abs(reported_sl()), max_abs(reported_su()));
  }

  // What linearise forms from the iterate for the centring target sigma_mu and recover reads:
  // the complementarity residuals lam .* t - sigma mu (with `corrector`, plus Mehrotra's
  // second-order term dt .* dlam of the predictor's step, still held: Mehrotra 1992; Nocedal &
  // Wright eq. 14.35; the predictor never reads it, as 0 * a stale inf would be NaN), the
  // reciprocals of the slacks (recover multiplies instead of dividing) and of the soft-slack
  // pivots, the soft slacks' stationarity residuals, and the masks' factors.
  struct CentringTerms {
    VecC ml, mu, rcl, rcu, itl, itu;
    VecS msl, msu, rcsl, rcsu, isl, isu, idl, idu, rsl, rsu;
  };
  CentringTerms centring_terms(Scalar sigma_mu, bool corrector, const Weights& wt) const noexcept {
    CentringTerms c;
    c.ml = ml(), c.mu = mu(), c.msl = soft_rows(c.ml), c.msu = soft_rows(c.mu);
    c.rcl = c.ml.cwiseProduct(laml.cwiseProduct(tl) - VecC::Constant(sigma_mu));
    c.rcu = c.mu.cwiseProduct(lamu.cwiseProduct(tu) - VecC::Constant(sigma_mu));
    c.rcsl = c.msl.cwiseProduct(lamsl.cwiseProduct(sl) - VecS::Constant(sigma_mu));
    c.rcsu = c.msu.cwiseProduct(lamsu.cwiseProduct(su) - VecS::Constant(sigma_mu));
    if (corrector) {
      c.rcl += c.ml.cwiseProduct(dtl.cwiseProduct(dlaml));
      c.rcu += c.mu.cwiseProduct(dtu.cwiseProduct(dlamu));
      c.rcsl += c.msl.cwiseProduct(dsl.cwiseProduct(dlamsl));
      c.rcsu += c.msu.cwiseProduct(dsu.cwiseProduct(dlamsu));
    }
    c.itl = tl.cwiseInverse();
    c.itu = tu.cwiseInverse();
    c.isl = sl.cwiseInverse();
    c.isu = su.cwiseInverse();
    const VecC Wl = c.ml.cwiseProduct(laml.cwiseProduct(c.itl));
    const VecC Wu = c.mu.cwiseProduct(lamu.cwiseProduct(c.itu));
    const VecS Wsl = c.msl.cwiseProduct(lamsl.cwiseProduct(c.isl));
    const VecS Wsu = c.msu.cwiseProduct(lamsu.cwiseProduct(c.isu));
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      // soft slack elimination: d sl = -(rsl + rhol + rhosl + Wl dc) / (Zl + Wl + Wsl)
      c.idl(j) = Scalar(1) / (wt.Zl(j) + Wl(i) + Wsl(j) + (1 - c.msl(j)));
      c.idu(j) = Scalar(1) / (wt.Zu(j) + Wu(i) + Wsu(j) + (1 - c.msu(j)));
    }
    const SlackResiduals r = slack_residuals(wt, c.msl, c.msu);
    c.rsl = r.rsl, c.rsu = r.rsu;
    return c;
  }

  // Builds w and gamma for target complementarity sigma_mu (centring_terms says what `corrector`
  // adds).
  void linearise(Scalar sigma_mu, bool corrector, const Weights& wt) noexcept {
    const CentringTerms c = centring_terms(sigma_mu, corrector, wt);
    const VecC Wl = c.ml.cwiseProduct(laml.cwiseProduct(c.itl));
    const VecC Wu = c.mu.cwiseProduct(lamu.cwiseProduct(c.itu));
    const VecC rhol = (c.rcl + laml.cwiseProduct(rgl)).cwiseProduct(c.itl);
    const VecC rhou = (c.rcu + lamu.cwiseProduct(rgu)).cwiseProduct(c.itu);
    const VecS rhosl = c.rcsl.cwiseProduct(c.isl);
    const VecS rhosu = c.rcsu.cwiseProduct(c.isu);
    VecC wl = Wl, wu = Wu, hl = rhol, hu = rhou;
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      hl(i) -= c.msl(j) * Wl(i) * (c.rsl(j) + rhol(i) + rhosl(j)) * c.idl(j);
      hu(i) -= c.msu(j) * Wu(i) * (c.rsu(j) + rhou(i) + rhosu(j)) * c.idu(j);
      wl(i) -= c.msl(j) * Wl(i) * Wl(i) * c.idl(j);
      wu(i) -= c.msu(j) * Wu(i) * Wu(i) * c.idu(j);
    }
    w = wl + wu;
    gamma = lamu - laml + hl - hu;
  }

  // Recovers the step of every inequality quantity from dc = J dz, for the linearisation that
  // built w and gamma (the same sigma_mu, corrector and weights).
  void recover(const VecC& dc, Scalar sigma_mu, bool corrector, const Weights& wt) noexcept {
    const CentringTerms c = centring_terms(sigma_mu, corrector, wt);
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      const Scalar Wl = c.ml(i) * (laml(i) * c.itl(i)), Wu = c.mu(i) * (lamu(i) * c.itu(i));
      const Scalar rhol = (c.rcl(i) + laml(i) * rgl(i)) * c.itl(i);
      const Scalar rhou = (c.rcu(i) + lamu(i) * rgu(i)) * c.itu(i);
      dsl(j) = -c.msl(j) * (c.rsl(j) + rhol + c.rcsl(j) * c.isl(j) + Wl * dc(i)) * c.idl(j);
      dsu(j) = -c.msu(j) * (c.rsu(j) + rhou + c.rcsu(j) * c.isu(j) - Wu * dc(i)) * c.idu(j);
    }
    dtl = c.ml.cwiseProduct(dc + scatter(dsl) + rgl);
    dtu = c.mu.cwiseProduct(-dc + scatter(dsu) + rgu);
    dlaml = -(c.rcl + laml.cwiseProduct(dtl)).cwiseProduct(c.itl);
    dlamu = -(c.rcu + lamu.cwiseProduct(dtu)).cwiseProduct(c.itu);
    dlamsl = -(c.rcsl + lamsl.cwiseProduct(dsl)).cwiseProduct(c.isl);
    dlamsu = -(c.rcsu + lamsu.cwiseProduct(dsu)).cwiseProduct(c.isu);
  }

  // Largest alpha <= a_max keeping every t, lam, s positive (masked entries have zero steps).
  Scalar max_step(Scalar a) const noexcept {
    a = ratio(tl, dtl, a);
    a = ratio(tu, dtu, a);
    a = ratio(laml, dlaml, a);
    a = ratio(lamu, dlamu, a);
    a = ratio(sl, dsl, a);
    a = ratio(su, dsu, a);
    a = ratio(lamsl, dlamsl, a);
    return ratio(lamsu, dlamsu, a);
  }

  Scalar complementarity_after(Scalar a) const noexcept {
    const VecC ml_ = ml(), mu_ = mu();
    return ml_.dot((tl + a * dtl).cwiseProduct(laml + a * dlaml)) +
           mu_.dot((tu + a * dtu).cwiseProduct(lamu + a * dlamu)) +
           soft_rows(ml_).dot((sl + a * dsl).cwiseProduct(lamsl + a * dlamsl)) +
           soft_rows(mu_).dot((su + a * dsu).cwiseProduct(lamsu + a * dlamsu));
  }

  // Sum of every step component: NaN or +-inf as soon as one component is (see step_finite).
  Scalar step_sum() const noexcept {
    return (dtl + dtu + dlaml + dlamu).sum() + (dsl + dsu + dlamsl + dlamsu).sum();
  }

  void take_step(Scalar a) noexcept {
    tl += a * dtl;
    tu += a * dtu;
    laml += a * dlaml;
    lamu += a * dlamu;
    sl += a * dsl;
    su += a * dsu;
    lamsl += a * dlamsl;
    lamsu += a * dlamsu;
  }

  // Soft slacks as reported (0 where the side is absent).
  VecS reported_sl() const noexcept { return msl().cwiseProduct(sl); }
  VecS reported_su() const noexcept { return msu().cwiseProduct(su); }

  Scalar slack_cost(const Weights& wt) const noexcept {
    const VecS s_l = reported_sl(), s_u = reported_su();
    return Scalar(0.5) * s_l.dot(wt.Zl.cwiseProduct(s_l)) + wt.zl.dot(s_l) +
           Scalar(0.5) * s_u.dot(wt.Zu.cwiseProduct(s_u)) + wt.zu.dot(s_u);
  }

 private:
  static VecC present(const RowMask<nc>& on, const VecC& v) noexcept {
    VecC out;
    for (int i = 0; i < nc; ++i) out(i) = on(i) ? v(i) : Scalar(0);
    return out;
  }
  // the soft rows' entries of a stacked-row vector
  VecS soft_rows(const VecC& v) const noexcept {
    VecS out;
    for (int j = 0; j < ns; ++j) out(j) = v(row(j));
    return out;
  }
  VecC scatter(const VecS& v) const noexcept {
    VecC out = VecC::Zero();
    for (int j = 0; j < ns; ++j) out(row(j)) += v(j);
    return out;
  }
  template <class V>
  static Scalar max_abs(const V& v) noexcept {
    return v.size() == 0 ? Scalar(0) : v.cwiseAbs().maxCoeff();
  }
  // Largest alpha <= a with v + alpha dv > 0 for v > 0: 1 / max(-dv / v) when that largest rate
  // is positive, as one vectorised division and max-reduction (a running minimum of -v / dv over
  // the entries with dv < 0 is a chain of dependent selects: max_step 76 -> 30 ns per aircraft
  // stage). Masked entries have dv = 0 and may have v = 0: the floor on v turns 0 / 0 into 0.
  // The steps are finite here (RiccatiIpm::step_finite runs first).
  template <class V>
  static Scalar ratio(const V& v, const V& dv, Scalar a) noexcept {
    if constexpr (V::SizeAtCompileTime == 0) return a;
    else {
      const Scalar m = (-dv.array() / v.array().max(std::numeric_limits<Scalar>::min())).maxCoeff();
      return m * a > 1 ? Scalar(1) / m : a;
    }
  }
};

}  // namespace ocpgen::qp
