#pragma once
// ocpgen::AdvancedStep<M>: what RtiSolver keeps between the phases of the advanced-step real-time
// iteration (AS-RTI level A: Nurkanovic, Frey, Diehl et al.; the sensitivity update of Zavala &
// Biegler's advanced-step NMPC, Automatica 45(1), 2009). shift() predicts the next measured state
// by integrating the first interval from the last feedback's measured state with the control it
// returned; preparation() solves the QP with x_0 fixed at that prediction; feedback(x0) returns
// the QP's first control moved to first order, u_0* + K_0 (x0 - x_pred), where K_0 is the Riccati
// gain of the QP solver's last factorisation (its inequalities weighted by the last interior-point
// iterate, so an active bound keeps its control nearly still), clipped into the control bounds.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ocpgen/model.hpp"
#include "ocpgen/nlp/ocp_nlp.hpp"
#include "ocpgen/rti/rti_options.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M>
class AdvancedStep {
 public:
  using Nlp = nlp::OcpNlp<M>;
  using Scalar = scalar_t<M>;
  static constexpr int nx = M::nx, nu = M::nu;
  using State = typename Nlp::State;
  using Control = std::array<Scalar, nu>;

  // The last feedback's measured state and returned control: where the next prediction starts.
  void applied(const State& x0, const Control& u0) noexcept {
    x_applied_ = x0;
    u_applied_ = u0;
    have_applied_ = true;
  }
  // The state one interval after the last applied pair, with node 0's parameters (those the
  // plant flew the interval with; the caller sets the next instant's after shift()), into
  // prediction(). Called before the iterate's shift: the first interval's warm start is the
  // nearest one, and the shift overwrites it next. False without an applied pair or on failure.
  bool predict(Nlp& nlp) noexcept {
    if (!have_applied_) return false;
    have_applied_ = false;
    const Status s = nlp.integrator.integrate(nlp.warm[0], x_applied_.data(), u_applied_.data(),
                                              nlp.iterate.p[0].data(), x_pred_.data(), nullptr, nullptr);
    return s == Status::success;
  }
  const State& prediction() const noexcept { return x_pred_; }

  // After the preparation's QP with x_0 = iterate.x[0], of status s: the point and the gain.
  void solved_at_prediction(const Nlp& nlp, Status s, bool usable) noexcept {
    usable_ = usable;
    qp_status_ = s;
    revision_ = nlp.state.revision;
    x_pred_ = nlp.iterate.x[0];
    K0_ = nlp.ipm.first_stage_gain();
    set_scale(nlp.iterate.p[0].data());
  }
  Status qp_status() const noexcept { return qp_status_; }

  // True if the tangential predictor answers for x0: the QP at the prediction was usable, the
  // iterate, the QP and its solution are as it left them, and x0 lies within max_deviation of
  // the prediction; counted in stats either way.
  bool answers(const Nlp& nlp, const State& x0, double max_deviation, RtiStats& stats) const noexcept {
    const bool ready = usable_ && nlp.state.prepared() && nlp.state.revision == revision_;
    stats.prediction_deviation = ready ? deviation(x0) : std::numeric_limits<Scalar>::infinity();
    const bool near = ready && stats.prediction_deviation <= max_deviation;
    ++(near ? stats.predictor_feedbacks : stats.predictor_fallbacks);
    return near;
  }

  // max_i |x0_i - x_pred_i| / s_i: s_i the width of the state's bounds where it has finite ones
  // (the share of its range it moved: an actuator state that lags its command by 0.25 deg of
  // +-30 deg is well within the linear range), else max(1, |x_pred_i|) (relative for large
  // entries such as positions and speeds, absolute for unit vectors, rates and angles).
  Scalar deviation(const State& x0) const noexcept {
    Scalar d = 0;
    for (int i = 0; i < nx; ++i) d = std::max(d, std::abs(x0[i] - x_pred_[i]) * inverse_scale_[i]);
    return d;
  }

  // u_0 (the QP's first control, already in the iterate) moved by K_0 (x0 - x_pred), then the
  // controls clipped into their bounds (the QP's own are inside them already).
  void correct_first_control(nlp::Iterate<M>& it, const State& x0) const noexcept {
    qp::Vec<nx, Scalar> dx;
    for (int i = 0; i < nx; ++i) dx(i) = x0[i] - x_pred_[i];
    const qp::Vec<nu, Scalar> du = K0_ * dx;
    for (int i = 0; i < nu; ++i) it.u[0][i] += du(i);
    it.clamp_controls_to_bounds();
  }

 private:
  void set_scale(const Scalar* p0) noexcept {
    for (int i = 0; i < nx; ++i) inverse_scale_[i] = Scalar(1) / std::max(Scalar(1), std::abs(x_pred_[i]));
    std::array<Scalar, M::nbx> lb{}, ub{};
    M::state_bounds(p0, lb.data(), ub.data());
    for (int i = 0; i < M::nbx; ++i) {
      const Scalar width = ub[i] - lb[i];
      if (std::isfinite(width) && width > 0) inverse_scale_[M::idxbx[i]] = Scalar(1) / width;
    }
  }

  State x_applied_{}, x_pred_{}, inverse_scale_{};
  Control u_applied_{};
  qp::Mat<nu, nx, Scalar> K0_ = qp::Mat<nu, nx, Scalar>::Zero();
  Status qp_status_ = Status::success;
  std::uint32_t revision_ = 0;
  bool have_applied_ = false, usable_ = false;
};

}  // namespace ocpgen
