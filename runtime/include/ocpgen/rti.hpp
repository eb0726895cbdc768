#pragma once
// ocpgen::RtiSolver<M>: direct multiple shooting with piecewise-constant controls, a Gauss-Newton
// Hessian from the least-squares residuals, linearised path constraints with L1/L2 slacks on the
// soft rows, and one stage-wise QP per iteration solved by qp::RiccatiIpm.
//
// Real-time iteration (Diehl, Bock, Schloeder, SIAM J. Control Optim. 43(5), 2005; as used by
// Gros, Quirynen, Diehl, CDC 2012): preparation() linearises at the current iterate (integration
// with sensitivities, residuals, constraints: everything that does not need the new state),
// feedback(x0) embeds the measured state as the QP's fixed x_0, solves the QP, takes the full
// step and returns u0; shift() moves the iterate one interval forward. sqp(x0) repeats
// preparation and QP to a KKT tolerance with a line search on an exact-penalty merit function.
// Either may add the path constraints' curvature to the Gauss-Newton Hessian (RtiOptions,
// rti_curvature.hpp) when the model has second derivatives (HasSecondDerivatives).
//
// The QP is written in the step (dx, du) from the iterate; slacks are absolute. On any failure
// the iterate is kept and the returned control is its first one (after shift(): the previous
// plan's next control). All memory is inside the object (large: keep it static or in one owner).
#include <array>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/qp/ocp_qp.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"
#include "ocpgen/rti_options.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M>
class RtiSolver {
 public:
  static constexpr int N = M::N, nx = M::nx, nu = M::nu, np = M::np;
  static constexpr int nh = M::nh, nhN = M::nhN;
  static constexpr qp::Dims dims{N, nx, nu, M::nbx, M::nbu, M::nh, M::nhN, M::nsh, M::nshN};
  using State = std::array<double, nx>;
  using Control = std::array<double, nu>;
  using Parameters = std::array<double, np>;
  using Qp = qp::OcpQp<dims>;
  using QpSolution = qp::OcpQpSolution<dims>;

  RtiSolver() noexcept;

  // Per-node data, k = 0..N, initialised from M::default_parameters.
  Parameters& parameters(int k) noexcept { return p_[k]; }
  const Parameters& parameters(int k) const noexcept { return p_[k]; }

  // The iterate: states k = 0..N, controls k = 0..N-1.
  void set_state_guess(int k, const State& x) noexcept;
  void set_control_guess(int k, const Control& u) noexcept;
  const State& state(int k) const noexcept { return x_[k]; }
  const Control& control(int k) const noexcept { return u_[k]; }

  // Multipliers and slacks of the iterate (the last accepted QP solution, QP sign conventions:
  // see qp/ocp_qp.hpp); x and u in it are the last step. Writable so a user can restore them.
  QpSolution& multipliers() noexcept { return duals_; }
  const QpSolution& multipliers() const noexcept { return duals_; }
  // Path-constraint values h at the point of the last preparation(): k = 0..N-1, and at N.
  const std::array<double, nh>& constraint_values(int k) const noexcept { return h_[k]; }
  const std::array<double, nhN>& terminal_constraint_values() const noexcept { return hN_; }
  // The QP of the last preparation() (x0 as of the last feedback), for inspection.
  const Qp& qp() const noexcept { return qp_; }

  RtiOptions& options() noexcept { return options_; }
  qp::IpmOptions& qp_options() noexcept { return ipm_.options(); }
  const RtiStats& stats() const noexcept { return stats_; }

  Status preparation() noexcept;
  Status feedback(const State& x0, Control& u0) noexcept;
  void shift() noexcept;
  Status sqp(const State& x0) noexcept;

  // Max-norm KKT residual of the multiple-shooting NLP at the last preparation()'s point with
  // the stored multipliers and slacks (stationarity, dynamics and x0 = x_0, inequalities,
  // complementarity), or infinity if that preparation failed.
  double kkt_residual(const State& x0) const noexcept;

 private:
  Status prepare(bool curvature) noexcept;
  Status linearise(bool curvature) noexcept;
  bool linearise_stage(int k) noexcept;
  bool linearise_terminal() noexcept;
  bool stage_cost_blocks(int k) noexcept;
  bool terminal_cost_blocks() noexcept;
  // the path rows' curvature (rti_curvature.hpp)
  bool add_constraint_curvature(bool project) noexcept;
  void use_gauss_newton_hessian() noexcept;
  bool weaken_hessian() noexcept;
  Status solve_qp(const State& x0) noexcept;
  bool qp_usable(Status s) const noexcept;
  bool step_finite() const noexcept;
  bool model_defined_at(const State& x0) const noexcept;
  void clamp_controls_to_bounds() noexcept;
  Status prepare_for_feedback(const State& x0) noexcept;
  void reseat_iterate(const State& x0) noexcept;
  // x = iterate + alpha * QP step (x may be the iterate itself: entry by entry)
  void point_along_step(double alpha, std::array<State, N + 1>& x, std::array<Control, N>& u) const noexcept;
  double elapsed_since(double start) const noexcept;
  double now() const noexcept { return options_.clock != nullptr ? options_.clock() : 0.0; }
  Status finish(Status s) noexcept;
  // sqp() parts (rti_sqp.hpp)
  double merit(const State& x0, double penalty, bool& ok) noexcept;
  double infeasibility_at_linearisation() const noexcept;
  double soft_penalty_at_linearisation() const noexcept;
  double max_multiplier() const noexcept;
  qp::IpmOptions tightened(const qp::IpmOptions& user) const noexcept;
  Status solve_sqp_qp(const State& x0, const qp::IpmOptions& tight, const qp::IpmOptions& user) noexcept;
  bool shift_qp_by_second_order_error() noexcept;

  RtiOptions options_;
  RtiStats stats_;
  std::array<Parameters, N + 1> p_;
  std::array<State, N + 1> x_;
  std::array<Control, N> u_;
  std::array<State, N + 1> x_trial_;
  std::array<Control, N> u_trial_;
  std::array<std::array<double, nh>, N> h_{};
  std::array<double, nhN> hN_{};
  // the residual Jacobian of one node at a time (rti_linearisation.hpp): here, not on the stack
  std::array<double, (M::ny * (nx + nu) > M::nyN * nx ? M::ny * (nx + nu) : M::nyN * nx)>
      residual_jacobian_{};
  bool prepared_ = false;  // qp_ holds the linearisation at the current iterate
  bool curvature_in_qp_ = false;      // qp_'s Hessian blocks hold the path rows' curvature
  bool curvature_projected_ = false;  // ... with its indefinite node blocks projected
  Status preparation_status_ = Status::success;
  // After a failure the collocation warm starts may hold finite garbage (the solution of a bad
  // parameter set): the next preparation() starts every integrator cold.
  bool cold_start_ = false;
  int failed_preparations_ = 0;  // feedback() calls in a row whose linearisation failed

  Integrator<M> integrator_;
  std::array<typename Integrator<M>::WarmStart, N> warm_;
  Qp qp_;
  QpSolution qp_solution_;
  QpSolution duals_;
  // Value-initialised: zeroed before first use, so nothing the QP reads is indeterminate.
  qp::RiccatiIpm<dims> ipm_{};
};

}  // namespace ocpgen

#include "ocpgen/rti_curvature.hpp"
#include "ocpgen/rti_kkt.hpp"
#include "ocpgen/rti_linearisation.hpp"
#include "ocpgen/rti_sqp.hpp"
#include "ocpgen/rti_steps.hpp"
