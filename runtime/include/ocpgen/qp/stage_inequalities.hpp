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

namespace ocpgen::qp {

// The soft-row weights of one stage (the QP's Zl, Zu, zl, zu), read in place.
template <int ns>
struct SlackWeights {
  using VecS = Eigen::Matrix<double, ns, 1>;
  const VecS& Zl;
  const VecS& Zu;
  const VecS& zl;
  const VecS& zu;
};

// Only what one phase of an iteration hands to the next is kept: the iterate, its residuals,
// what the backward sweep needs (w, gamma) and the step. The complementarity residuals and the
// reciprocals that linearise forms (CentringTerms) are formed again by recover, by the same
// operations on the same values, so they are the same numbers without being stored (1,088 B per
// aircraft stage; recover pays a few divisions). Without FMA every result is that of keeping
// them; with FMA the compiler may fuse a product it no longer stores, a rounding-level difference.
template <int nc, int ns>
struct StageInequalities {
  using VecC = Eigen::Matrix<double, nc, 1>;
  using VecS = Eigen::Matrix<double, ns, 1>;
  using Weights = SlackWeights<ns>;

  // data: finite stand-ins for the bounds (0 where absent), masks (1 = side present)
  VecC lb, ub, ml, mu;
  Eigen::Matrix<int, ns, 1> row;  // stacked row of soft slack j
  VecS msl, msu;
  // iterate
  VecC tl, tu, laml, lamu;
  VecS sl, su, lamsl, lamsu;
  // linearisation at the iterate
  VecC rgl, rgu;  // primal residuals g(z) - t
  VecS rsl, rsu;  // stationarity of the soft slacks
  VecC w, gamma;
  // step; its products dt .* dlam are Mehrotra's second-order term of the corrector's linearise
  VecC dtl, dtu, dlaml, dlamu;
  VecS dsl, dsu, dlamsl, dlamsu;

  // Sets bounds and masks; `present` masks whole rows (stage 0's x-boxes). Returns false if a hard
  // row has lb > ub.
  template <class Lb, class Ub, class Present, class Idx>
  bool load(const Lb& lower, const Ub& upper, const Present& present, int soft_offset,
            const Idx& idxs) noexcept {
    bool consistent = true;
    for (int i = 0; i < nc; ++i) {
      const bool has_l = present(i) != 0.0 && std::isfinite(lower(i));
      const bool has_u = present(i) != 0.0 && std::isfinite(upper(i));
      ml(i) = has_l ? 1.0 : 0.0;
      mu(i) = has_u ? 1.0 : 0.0;
      lb(i) = has_l ? lower(i) : 0.0;
      ub(i) = has_u ? upper(i) : 0.0;
    }
    for (int j = 0; j < ns; ++j) {
      row(j) = soft_offset + idxs(j);
      msl(j) = ml(row(j));
      msu(j) = mu(row(j));
    }
    for (int i = 0; i < nc; ++i) {
      bool soft = false;
      for (int j = 0; j < ns; ++j) soft = soft || row(j) == i;
      if (!soft && ml(i) * mu(i) != 0.0 && lb(i) > ub(i)) consistent = false;
    }
    return consistent;
  }

  // Zeroes every iterate and workspace quantity, so that no value of an earlier (possibly failed)
  // solve can reach this one.
  void clear_workspace() noexcept {
    for (VecC* v : {&tl, &tu, &laml, &lamu, &rgl, &rgu, &w, &gamma, &dtl, &dtu, &dlaml, &dlamu})
      v->setZero();
    for (VecS* v : {&sl, &su, &lamsl, &lamsu, &rsl, &rsu, &dsl, &dsu, &dlamsl, &dlamsu}) v->setZero();
  }

  double count() const noexcept { return ml.sum() + mu.sum() + msl.sum() + msu.sum(); }

  // Cold start: slacks t at least 1 (or the current distance to the bound), lam = mu0 / t.
  void cold_start(const VecC& c, double mu0) noexcept {
    sl = VecS::Ones();
    su = VecS::Ones();
    lamsl = mu0 * VecS::Ones();
    lamsu = lamsl;
    VecC sls = scatter(msl.cwiseProduct(sl)), sus = scatter(msu.cwiseProduct(su));
    for (int i = 0; i < nc; ++i) {
      tl(i) = std::max(c(i) - lb(i) + sls(i), 1.0);
      tu(i) = std::max(ub(i) - c(i) + sus(i), 1.0);
      laml(i) = ml(i) * mu0 / tl(i);
      lamu(i) = mu(i) * mu0 / tu(i);
    }
  }

  // Warm start from a previous solution: every positive quantity floored at `floor`.
  template <class L, class U, class SL, class SU, class LSL, class LSU>
  void warm_start(const VecC& c, const L& lam_l, const U& lam_u, const SL& sl_, const SU& su_,
                  const LSL& lam_sl, const LSU& lam_su, double floor) noexcept {
    for (int j = 0; j < ns; ++j) {
      sl(j) = std::max(sl_(j), floor);
      su(j) = std::max(su_(j), floor);
      lamsl(j) = std::max(lam_sl(j), floor);
      lamsu(j) = std::max(lam_su(j), floor);
    }
    VecC sls = scatter(msl.cwiseProduct(sl)), sus = scatter(msu.cwiseProduct(su));
    for (int i = 0; i < nc; ++i) {
      tl(i) = std::max(c(i) - lb(i) + sls(i), floor);
      tu(i) = std::max(ub(i) - c(i) + sus(i), floor);
      laml(i) = ml(i) * std::max(lam_l(i), floor);
      lamu(i) = mu(i) * std::max(lam_u(i), floor);
    }
  }

  // Residuals at the iterate given c = J z. Returns nothing; read rgl, rgu, rsl, rsu.
  void residuals(const VecC& c, const Weights& wt) noexcept {
    const VecC sls = scatter(msl.cwiseProduct(sl)), sus = scatter(msu.cwiseProduct(su));
    rgl = ml.cwiseProduct(c - lb + sls - tl);
    rgu = mu.cwiseProduct(ub - c + sus - tu);
    for (int j = 0; j < ns; ++j) {
      rsl(j) = msl(j) * (wt.Zl(j) * sl(j) + wt.zl(j) - laml(row(j)) - lamsl(j));
      rsu(j) = msu(j) * (wt.Zu(j) * su(j) + wt.zu(j) - lamu(row(j)) - lamsu(j));
    }
  }

  double complementarity_sum() const noexcept {
    return ml.dot(laml.cwiseProduct(tl)) + mu.dot(lamu.cwiseProduct(tu)) +
           msl.dot(lamsl.cwiseProduct(sl)) + msu.dot(lamsu.cwiseProduct(su));
  }
  double complementarity_max() const noexcept {
    return std::max(max_abs(ml.cwiseProduct(laml).cwiseProduct(tl)) ,
                    std::max(max_abs(mu.cwiseProduct(lamu).cwiseProduct(tu)),
                             std::max(max_abs(msl.cwiseProduct(lamsl).cwiseProduct(sl)),
                                      max_abs(msu.cwiseProduct(lamsu).cwiseProduct(su)))));
  }
  double primal_residual_max() const noexcept { return std::max(max_abs(rgl), max_abs(rgu)); }
  double slack_stationarity_max() const noexcept { return std::max(max_abs(rsl), max_abs(rsu)); }
  double dual_max() const noexcept {
    return std::max(std::max(max_abs(laml), max_abs(lamu)),
                    std::max(max_abs(lamsl), max_abs(lamsu)));
  }

  double dual_sum() const noexcept {
    return ml.dot(laml) + mu.dot(lamu) + msl.dot(lamsl) + msu.dot(lamsu);
  }

  // Terms of the primal infeasibility certificate (see RiccatiIpm::infeasibility_certified) for
  // the multipliers as they stand: lam_l' lb - lam_u' ub, the constant part of the Lagrangian ...
  double ray_value() const noexcept {
    return ml.dot(laml.cwiseProduct(lb)) - mu.dot(lamu.cwiseProduct(ub));
  }
  // ... and the l1 norm of its gradient in the soft slacks: -(lam_l[row] + lam_sl) for sl (and the
  // same for su). Both multipliers are >= 0, so soft rows can only spoil a certificate, never make
  // one: a softened row is always satisfiable.
  double slack_ray_residual() const noexcept {
    double r = 0.0;
    for (int j = 0; j < ns; ++j)
      r += msl(j) * std::abs(laml(row(j)) + lamsl(j)) + msu(j) * std::abs(lamu(row(j)) + lamsu(j));
    return r;
  }
  double bound_max() const noexcept {
    return std::max(max_abs(ml.cwiseProduct(lb)), max_abs(mu.cwiseProduct(ub)));
  }
  double slack_max() const noexcept {
    return std::max(max_abs(reported_sl()), max_abs(reported_su()));
  }

  // What linearise forms from the iterate for the centring target sigma_mu and recover reads:
  // the complementarity residuals lam .* t - sigma mu (with `corrector`, plus Mehrotra's
  // second-order term dt .* dlam of the predictor's step, still held: Mehrotra 1992; Nocedal &
  // Wright eq. 14.35; the predictor never reads it, as 0 * a stale inf would be NaN), the
  // reciprocals of the slacks (recover multiplies instead of dividing) and of the soft-slack pivots.
  struct CentringTerms {
    VecC rcl, rcu, itl, itu;
    VecS rcsl, rcsu, isl, isu, idl, idu;
  };
  CentringTerms centring_terms(double sigma_mu, bool corrector, const Weights& wt) const noexcept {
    CentringTerms c;
    c.rcl = ml.cwiseProduct(laml.cwiseProduct(tl) - VecC::Constant(sigma_mu));
    c.rcu = mu.cwiseProduct(lamu.cwiseProduct(tu) - VecC::Constant(sigma_mu));
    c.rcsl = msl.cwiseProduct(lamsl.cwiseProduct(sl) - VecS::Constant(sigma_mu));
    c.rcsu = msu.cwiseProduct(lamsu.cwiseProduct(su) - VecS::Constant(sigma_mu));
    if (corrector) {
      c.rcl += ml.cwiseProduct(dtl.cwiseProduct(dlaml));
      c.rcu += mu.cwiseProduct(dtu.cwiseProduct(dlamu));
      c.rcsl += msl.cwiseProduct(dsl.cwiseProduct(dlamsl));
      c.rcsu += msu.cwiseProduct(dsu.cwiseProduct(dlamsu));
    }
    c.itl = tl.cwiseInverse();
    c.itu = tu.cwiseInverse();
    c.isl = sl.cwiseInverse();
    c.isu = su.cwiseInverse();
    const VecC Wl = ml.cwiseProduct(laml.cwiseProduct(c.itl));
    const VecC Wu = mu.cwiseProduct(lamu.cwiseProduct(c.itu));
    const VecS Wsl = msl.cwiseProduct(lamsl.cwiseProduct(c.isl));
    const VecS Wsu = msu.cwiseProduct(lamsu.cwiseProduct(c.isu));
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      // soft slack elimination: d sl = -(rsl + rhol + rhosl + Wl dc) / (Zl + Wl + Wsl)
      c.idl(j) = 1.0 / (wt.Zl(j) + Wl(i) + Wsl(j) + (1.0 - msl(j)));
      c.idu(j) = 1.0 / (wt.Zu(j) + Wu(i) + Wsu(j) + (1.0 - msu(j)));
    }
    return c;
  }

  // Builds w and gamma for target complementarity sigma_mu (centring_terms says what `corrector`
  // adds).
  void linearise(double sigma_mu, bool corrector, const Weights& wt) noexcept {
    const CentringTerms c = centring_terms(sigma_mu, corrector, wt);
    const VecC Wl = ml.cwiseProduct(laml.cwiseProduct(c.itl));
    const VecC Wu = mu.cwiseProduct(lamu.cwiseProduct(c.itu));
    const VecC rhol = (c.rcl + laml.cwiseProduct(rgl)).cwiseProduct(c.itl);
    const VecC rhou = (c.rcu + lamu.cwiseProduct(rgu)).cwiseProduct(c.itu);
    const VecS rhosl = c.rcsl.cwiseProduct(c.isl);
    const VecS rhosu = c.rcsu.cwiseProduct(c.isu);
    VecC wl = Wl, wu = Wu, hl = rhol, hu = rhou;
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      hl(i) -= msl(j) * Wl(i) * (rsl(j) + rhol(i) + rhosl(j)) * c.idl(j);
      hu(i) -= msu(j) * Wu(i) * (rsu(j) + rhou(i) + rhosu(j)) * c.idu(j);
      wl(i) -= msl(j) * Wl(i) * Wl(i) * c.idl(j);
      wu(i) -= msu(j) * Wu(i) * Wu(i) * c.idu(j);
    }
    w = wl + wu;
    gamma = lamu - laml + hl - hu;
  }

  // Recovers the step of every inequality quantity from dc = J dz, for the linearisation that
  // built w and gamma (the same sigma_mu, corrector and weights).
  void recover(const VecC& dc, double sigma_mu, bool corrector, const Weights& wt) noexcept {
    const CentringTerms c = centring_terms(sigma_mu, corrector, wt);
    for (int j = 0; j < ns; ++j) {
      const int i = row(j);
      const double Wl = ml(i) * (laml(i) * c.itl(i)), Wu = mu(i) * (lamu(i) * c.itu(i));
      const double rhol = (c.rcl(i) + laml(i) * rgl(i)) * c.itl(i);
      const double rhou = (c.rcu(i) + lamu(i) * rgu(i)) * c.itu(i);
      dsl(j) = -msl(j) * (rsl(j) + rhol + c.rcsl(j) * c.isl(j) + Wl * dc(i)) * c.idl(j);
      dsu(j) = -msu(j) * (rsu(j) + rhou + c.rcsu(j) * c.isu(j) - Wu * dc(i)) * c.idu(j);
    }
    dtl = ml.cwiseProduct(dc + scatter(dsl) + rgl);
    dtu = mu.cwiseProduct(-dc + scatter(dsu) + rgu);
    dlaml = -(c.rcl + laml.cwiseProduct(dtl)).cwiseProduct(c.itl);
    dlamu = -(c.rcu + lamu.cwiseProduct(dtu)).cwiseProduct(c.itu);
    dlamsl = -(c.rcsl + lamsl.cwiseProduct(dsl)).cwiseProduct(c.isl);
    dlamsu = -(c.rcsu + lamsu.cwiseProduct(dsu)).cwiseProduct(c.isu);
  }

  // Largest alpha <= a_max keeping every t, lam, s positive (masked entries have zero steps).
  double max_step(double a) const noexcept {
    a = ratio(tl, dtl, a);
    a = ratio(tu, dtu, a);
    a = ratio(laml, dlaml, a);
    a = ratio(lamu, dlamu, a);
    a = ratio(sl, dsl, a);
    a = ratio(su, dsu, a);
    a = ratio(lamsl, dlamsl, a);
    return ratio(lamsu, dlamsu, a);
  }

  double complementarity_after(double a) const noexcept {
    return ml.dot((tl + a * dtl).cwiseProduct(laml + a * dlaml)) +
           mu.dot((tu + a * dtu).cwiseProduct(lamu + a * dlamu)) +
           msl.dot((sl + a * dsl).cwiseProduct(lamsl + a * dlamsl)) +
           msu.dot((su + a * dsu).cwiseProduct(lamsu + a * dlamsu));
  }

  // Sum of every step component: NaN or +-inf as soon as one component is (see step_finite).
  double step_sum() const noexcept {
    return (dtl + dtu + dlaml + dlamu).sum() + (dsl + dsu + dlamsl + dlamsu).sum();
  }

  void take_step(double a) noexcept {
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
  VecS reported_sl() const noexcept { return msl.cwiseProduct(sl); }
  VecS reported_su() const noexcept { return msu.cwiseProduct(su); }

  double slack_cost(const Weights& wt) const noexcept {
    const VecS s_l = reported_sl(), s_u = reported_su();
    return 0.5 * s_l.dot(wt.Zl.cwiseProduct(s_l)) + wt.zl.dot(s_l) +
           0.5 * s_u.dot(wt.Zu.cwiseProduct(s_u)) + wt.zu.dot(s_u);
  }

 private:
  VecC scatter(const VecS& v) const noexcept {
    VecC out = VecC::Zero();
    for (int j = 0; j < ns; ++j) out(row(j)) += v(j);
    return out;
  }
  template <class V>
  static double max_abs(const V& v) noexcept {
    return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
  }
  // Largest alpha <= a with v + alpha dv > 0 for v > 0: 1 / max(-dv / v) when that largest rate
  // is positive, as one vectorised division and max-reduction (a running minimum of -v / dv over
  // the entries with dv < 0 is a chain of dependent selects: max_step 76 -> 30 ns per aircraft
  // stage). Masked entries have dv = 0 and may have v = 0: the floor on v turns 0 / 0 into 0.
  // The steps are finite here (RiccatiIpm::step_finite runs first).
  template <class V>
  static double ratio(const V& v, const V& dv, double a) noexcept {
    if constexpr (V::SizeAtCompileTime == 0) return a;
    else {
      const double m = (-dv.array() / v.array().max(std::numeric_limits<double>::min())).maxCoeff();
      return m * a > 1.0 ? 1.0 / m : a;
    }
  }
};

}  // namespace ocpgen::qp
