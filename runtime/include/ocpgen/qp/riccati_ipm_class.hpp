#pragma once
// Primal-dual interior-point solver for OcpQp: Mehrotra predictor-corrector (Mehrotra 1992;
// Nocedal & Wright 2006, sec. 14.2) whose Newton systems are solved by a backward Riccati
// recursion with x_0 eliminated and the soft slacks eliminated stage by stage, as in HPIPM
// (Frison & Diehl 2020). One factorisation per iteration serves both the predictor and the
// corrector right-hand sides. All workspace lives in the object; nothing is allocated.
//
// The object is large (about the size of the QP data): keep it static or inside one owning object.
//
// This header holds the class; its member functions are in qp/detail/ipm_*.hpp. Include
// riccati_ipm.hpp for all of them (riccati_ipm_iteration.hpp says how they are grouped).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>

#include "ocpgen/linalg/fixed_gemm.hpp"
#include "ocpgen/linalg/packed_symmetric.hpp"
#include "ocpgen/linalg/small_cholesky.hpp"
#include "ocpgen/qp/ocp_qp.hpp"
#include "ocpgen/qp/stage_inequalities.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen::qp {

struct IpmOptions {
  // max-norm of the Lagrangian gradient, relative to IpmStats::stat_scale: with multipliers of
  // 1e4 (aircraft U-turn) the gradient cannot be resolved to an absolute 1e-8 (Ipopt's scaled dual
  // infeasibility, Waechter & Biegler 2006, eq. 5)
  double tol_stat = 1e-8;
  double tol_eq = 1e-8;    // max-norm of the dynamics residual
  double tol_ineq = 1e-8;  // max-norm of the inequality residual g(z) - t
  double tol_comp = 1e-8;  // max of lam .* t; the centring target is never below 1e-3 tol_comp
  int max_iterations = 50;
  bool warm_start = false;         // start from the content of the solution object
  double warm_start_floor = 1e-4;  // warm start: slacks and multipliers raised to at least this
  double mu0 = 1.0;                // cold start: initial complementarity lam .* t
  // cold start: mu0 raised to the largest linear cost coefficient (|q|, |r|, |zl|, |zu|), so
  // that the first multipliers lam = mu0 / t are of the size the stationarity conditions ask for
  // (aircraft_N20: 10 iterations instead of 15)
  bool scale_mu0 = true;
  // smallest fraction tau of the step to the boundary; the step uses max(tau, 1 - mu) (Waechter &
  // Biegler 2006, eq. 8), so the last iterations land on the complementarity target instead of
  // 0.5 % of the way back from it (which left duals of nearly active rows 1e-4 off with scale_mu0)
  double fraction_to_boundary = 0.995;
  double infeasibility_dual_bound = 1e10;  // multipliers beyond this: declared infeasible
  // Primal infeasibility certificate (RiccatiIpm::infeasibility_certified): infeasible once
  // the multipliers prove that no feasible point lies within this many times the size of the
  // problem (largest |x0|, |b|, finite bound, iterate entry; at least 1). 0 disables the test.
  double infeasibility_radius = 1e6;
  // Iterative refinement of every Newton step through its factorisation (qp/detail/
  // ipm_refinement.hpp): passes per step (0: none; a float solver only), and whether it forms
  // the residual in double. The centring target sigma mu is never below centring_floor tol_comp.
  // Float (defaults<float>): one pass, wide, and a floor of 1e-2: below mu = 1e-4 a float slack of
  // an active row is beneath the rounding of its row value, the steps of lam lose their digits and
  // the Riccati factorisation breaks down (docs/precision.md has the measurements).
  int refinement_steps = 0;
  bool refinement_wide = true;
  double centring_floor = 1e-3;

  // The defaults of a solver in Scalar. In float the dynamics and inequality residuals reach 1e-5
  // (their tolerances are 1e-4), but the stationarity residual grows again once the barrier
  // weights lam / t pass about 1 / sqrt(epsilon) (the Riccati factors lose the digits; measured on
  // the aircraft's RTI QPs of tests/qp/data): the float solver stops at 1e-2 in stationarity
  // (relative, as tol_stat) and complementarity, before that point (docs/precision.md).
  template <class Scalar>
  static constexpr IpmOptions defaults() noexcept {
    IpmOptions o;
    if constexpr (std::is_same_v<Scalar, float>) {
      o.tol_eq = o.tol_ineq = 1e-4;
      o.tol_stat = o.tol_comp = 1e-2;
      o.refinement_steps = 1;
      o.centring_floor = 1e-2;
    }
    return o;
  }
};

struct IpmStats {
  int iterations = 0;
  double res_stat = 0.0;
  double stat_scale = 1.0;  // max(1, mean |multiplier| / 100) (pi and lam); see tol_stat
  double res_eq = 0.0;
  double res_ineq = 0.0;
  double res_comp = 0.0;
  double mu = 0.0;  // average complementarity at the returned point
  int shifted_factorisations = 0;  // Riccati steps whose H_uu lost a pivot to rounding (small_cholesky.hpp)
  Status status = Status::success;
};

template <Dims dm>
class RiccatiIpm {
 public:
  using Scalar = scalar_of<dm>;
  template <int rows, int cols>
  using Mat = qp::Mat<rows, cols, Scalar>;
  template <int rows>
  using Vec = qp::Vec<rows, Scalar>;
  static constexpr int N = dm.N, nx = dm.nx, nu = dm.nu;
  static constexpr int nc = dm.nbx + dm.nbu + dm.ng;  // stacked rows of a stage k < N
  static constexpr int ncN = dm.nbx + dm.ngN;         // stacked rows of stage N
  static constexpr int nz = nu + nx;                  // stage variables z = [u; x]
  // row counts padded to whole SIMD registers for the Riccati products (padding rows are zero).
  // Matrices whose rows are indexed by z (Jt, H) hold u in rows 0..nu-1 and x from row xo,
  // the first register block after u: the x columns of H then start at whole register blocks
  // (its lower-triangle tiles skip the zero rows) and H_xu, H_xx are read aligned.
  static constexpr int nxp = linalg::padded(nx), xo = linalg::padded(nu), nzp = xo + nxp;

  // Solves qp. On success, max_iterations and infeasible (certificate or divergence) `sol` holds
  // the last iterate; on any other failure the last finite iterate, the warm start or zeros.
  Status solve(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept;

  IpmOptions& options() noexcept { return options_; }
  const IpmOptions& options() const noexcept { return options_; }
  const IpmStats& stats() const noexcept { return stats_; }
  // K of the last factorisation's first stage (du_0 = K dx_0 + k): the derivative of the QP's
  // first control in x0, with the inequalities weighted as at the last iterate; the tangential
  // predictor of the advanced-step RTI.
  Mat<nu, nx> first_stage_gain() const noexcept {
    return Kt_[0].template topRows<nx>().transpose();
  }

 private:
  using VecX = Vec<nx>;
  using VecU = Vec<nu>;
  using VecC = Vec<nc>;
  using VecCN = Vec<ncN>;
  using VecZ = Vec<nz>;
  static constexpr int nj = nx + dm.ng;  // rows of J = [B A; D C]: dynamics, then general rows
  using VecJ = Vec<nj>;

  static SlackWeights<dm.ns, Scalar> slack_weights(const OcpQp<dm>& qp, int k) noexcept {
    return {qp.Zl[k], qp.Zu[k], qp.zl[k], qp.zu[k]};
  }
  static SlackWeights<dm.nsN, Scalar> terminal_slack_weights(const OcpQp<dm>& qp) noexcept {
    return {qp.ZlN, qp.ZuN, qp.zlN, qp.zuN};
  }
  // the stacked rows' bounds, read in place: [lbx; lbu; lg] of stage k, [lbx; lgN] of stage N
  static StackedBounds<dm.nbx, dm.nbu, dm.ng, Scalar> stage_bounds(const OcpQp<dm>& qp, int k) noexcept {
    return {{qp.lbx[k].data(), qp.lbu[k].data(), qp.lg[k].data()},
            {qp.ubx[k].data(), qp.ubu[k].data(), qp.ug[k].data()}};
  }
  static StackedBounds<dm.nbx, dm.ngN, 0, Scalar> terminal_bounds(const OcpQp<dm>& qp) noexcept {
    return {{qp.lbx[N].data(), qp.lgN.data(), nullptr}, {qp.ubx[N].data(), qp.ugN.data(), nullptr}};
  }
  void linearise(const OcpQp<dm>& qp, Scalar sigma_mu, bool corrector) noexcept;
  static bool data_finite(const OcpQp<dm>& qp) noexcept;
  static void make_safe(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept;
  void clear_workspace() noexcept;
  bool load(const OcpQp<dm>& qp) noexcept;
  Scalar linear_cost_scale(const OcpQp<dm>& qp) const noexcept;
  void start(const OcpQp<dm>& qp, const OcpQpSolution<dm>& sol) noexcept;
  static VecJ stage_product(const OcpQp<dm>& qp, int k, const VecU& u, const VecX& x) noexcept;
  // [B A; D C]' y into the u rows (0..nu-1) and x rows (from xo) of out, for y = [y_dyn; y_g]
  static void jacobian_transposed(const OcpQp<dm>& qp, int k, const Scalar* y_dyn, const Scalar* y_g,
                                  Vec<nzp>& out) noexcept;
  VecC stage_rows(const OcpQp<dm>& qp, int k, const VecX& x, const VecU& u,
                  const VecJ& Jz) const noexcept;
  VecC stage_rows(const OcpQp<dm>& qp, int k, const VecX& x, const VecU& u) const noexcept;
  VecCN terminal_rows(const OcpQp<dm>& qp, const VecX& x) const noexcept;
  // The convergence figures are the IPM's own, on its slack form (g(z) - t, lam .* t with the
  // absent sides masked), not ocp_qp_residual.hpp's projected ones at an exported point: the
  // iterate lives in this object's layout, and a second definition of the stopping test would
  // change where the IPM stops.
  void evaluate_residuals(const OcpQp<dm>& qp) noexcept;
  bool infeasibility_certified(const OcpQp<dm>& qp) const noexcept;
  VecZ stage_gradient(const OcpQp<dm>& qp, int k) const noexcept;
  VecX terminal_gradient(const OcpQp<dm>& qp) const noexcept;
  void add_box_weights(const OcpQp<dm>& qp, int k, Mat<nzp, nz>& H) const noexcept;
  void load_stage(const OcpQp<dm>& qp, int k) noexcept;
  void stage_cost_gradient(const OcpQp<dm>& qp, int k) noexcept;
  void terminal_cost_matrix(const OcpQp<dm>& qp) noexcept;
  bool factorise(const OcpQp<dm>& qp) noexcept;
  void solve_newton(const OcpQp<dm>& qp) noexcept;
  Scalar max_step() const noexcept;
  Scalar complementarity_after(Scalar alpha) const noexcept;
  bool step_finite() const noexcept;
  void take_step(Scalar alpha) noexcept;
  bool converged() const noexcept;
  bool predictor_corrector(const OcpQp<dm>& qp) noexcept;
  void export_solution(const OcpQp<dm>& qp, OcpQpSolution<dm>& sol) noexcept;
  // iterative refinement of the Newton step (qp/detail/ipm_refinement.hpp)
  void refine_newton(const OcpQp<dm>& qp) noexcept;
  template <class T>
  void refinement_backward(const OcpQp<dm>& qp) noexcept;
  void refinement_forward(const OcpQp<dm>& qp) noexcept;
  template <class T>
  qp::Vec<nz, T> newton_residual(const OcpQp<dm>& qp, int k) const noexcept;
  template <class T>
  qp::Vec<nx, T> terminal_newton_residual(const OcpQp<dm>& qp) const noexcept;
  template <class T>
  qp::Vec<nx, T> dynamics_newton_residual(const OcpQp<dm>& qp, int k) const noexcept;

  IpmOptions options_ = IpmOptions::defaults<Scalar>();
  IpmStats stats_;
  Scalar n_ineq_ = 0.0;
  Scalar data_size_ = 1.0;         // max(1, |x0|, |b|, finite bounds), set by load
  Scalar ray_residual_ = 0.0;      // l1 norm of J' y in (u, x) at the iterate (evaluate_residuals)
  // the latest linearise's centring target and whether it was the corrector's: the forward
  // sweep's recover forms the same terms again from them (stage_inequalities.hpp)
  Scalar sigma_mu_ = 0.0;
  bool corrector_ = false;
  // Nothing of the QP is copied per stage: the products read A, B, C, D, Q, S, R in place. Only
  // the Riccati step of one stage at a time stacks its data in z = [u; x], rows in the layout of
  // nzp (x from row xo, the other rows zero), for the register-blocked product
  // H = [R S; S' Q] + Jt [P [B A]; diag(w) [D C]] with Jt = [B A; D C]'. Kept here, not on the
  // stack (about 23 KB for the aircraft, beyond a firmware stack).
  static constexpr int nxg = nxp > nj ? nxp : nj;  // rows of [P [B A]; diag(w) [D C]]
  Mat<nzp, nj> Jt_;
  Mat<nxg, nz> PBA_WDC_;
  Mat<nzp, nz> H_;
  // iterate (x_[0] = x0 throughout)
  std::array<VecX, N + 1> x_;
  std::array<VecU, N> u_;
  std::array<VecX, N> pi_;
  std::array<StageInequalities<nc, dm.ns, Scalar>, N> ineq_;
  StageInequalities<ncN, dm.nsN, Scalar> ineqN_;
  // Newton system: dynamics residual e = x_{k+1} - A x - B u - b, cost gradient at the iterate
  // (f0, once per iteration), Riccati factors
  std::array<VecX, N> e_;
  std::array<VecZ, N> f0_;
  VecX f0N_;
  // Riccati cost matrices: P_{k+1} of stage k packed, the one the factorisation is on in full
  // (rows padded to nxp; outside the factorisation and the forward sweep it holds the unpacked
  // Q_k where the gradient and the objective read it) and P_{k+1} e_k, the backward sweep's only
  // use of P, formed by the factorisation (e does not change between predictor and corrector)
  std::array<linalg::PackedSymmetric<nx, Scalar>, N> Pnext_;
  Mat<nxp, nx> Pw_;
  std::array<VecX, N> Pe_;
  std::array<VecX, N + 1> p_;
  std::array<Mat<nxp, nu>, N> Kt_;  // K' (du = K dx + kff), rows padded to nxp
  std::array<VecU, N> kff_;
  std::array<Mat<nu, nu>, N> Lr_;  // Cholesky factor of the reduced Hessian H_uu
  // step
  std::array<VecX, N + 1> dx_;
  std::array<VecU, N> du_;
  std::array<VecX, N> pi_new_;
};

}  // namespace ocpgen::qp
