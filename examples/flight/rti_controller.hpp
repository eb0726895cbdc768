#pragma once
// The adapter from the simulator's Controller to a generated RTI solver (docs/architecture.md,
// "The generated solver"): every NodeData field goes to the parameter of the same name, then one
// real-time iteration: preparation(), feedback(x0, u0), shift(). Preparation is run after the
// new parameters are set, so it linearises with the data of the current instant; both phases are
// timed with a steady clock.
//
// Slacks: the soft stage rows of models/aircraft.ocp are, in order, the 7 envelope rows and then
// the NO obstacle rows; node 0's QP slacks (the larger of its lower and upper slack) are reported.
#include <algorithm>
#include <chrono>
#include <string>
#include <utility>

#include "controller.hpp"

namespace flight {

template <class Solver>
class RtiController final : public Controller {
 public:
  // `solver` must outlive the controller (a generated solver is large: its owner keeps it).
  RtiController(Solver& solver, std::string name) : solver_(solver), name_(std::move(name)) {}

  std::string name() const override { return name_; }

  ControlResult control(double, const State& x, const Horizon& horizon) override {
    for (int k = 0; k <= N; ++k) set_node(k, horizon[k]);
    if (first_) {
      // The first iterate: the measured state everywhere, surfaces still, thrust held.
      for (int k = 0; k <= N; ++k) solver_.set_state_guess(k, x);
      for (int k = 0; k < N; ++k) solver_.set_control_guess(k, {0.0, 0.0, 0.0, x[idx::u4]});
      first_ = false;
    }
    using clock = std::chrono::steady_clock;
    ControlResult r;
    const auto t0 = clock::now();
    const auto prepared = solver_.preparation();
    const auto t1 = clock::now();
    const auto fed_back = solver_.feedback(x, r.u);
    const auto t2 = clock::now();
    r.preparation_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    r.feedback_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t2 - t1).count();
    r.status =
        static_cast<int>(prepared) != 0 ? static_cast<int>(prepared) : static_cast<int>(fed_back);
    r.qp_iterations = solver_.stats().qp_iterations;
    const auto& qp = solver_.multipliers();
    for (int j = 0; j < 7; ++j) r.envelope_slack[j] = std::max(qp.sl[0][j], qp.su[0][j]);
    for (int j = 0; j < max_obstacles; ++j)
      r.obstacle_slack[j] = std::max(qp.sl[0][7 + j], qp.su[0][7 + j]);
    solver_.shift();
    return r;
  }

 private:
  void set_node(int k, const NodeData& d) {
    solver_.set_x_ref(k, d.x_ref);
    solver_.set_u_ref(k, d.u_ref);
    solver_.set_Q(k, d.Q);
    solver_.set_R(k, d.R);
    solver_.set_Q_N(k, d.Q_N);
    if (d.Qbeta) solver_.set_Qbeta(k, *d.Qbeta);
    if (d.W_env_l1) solver_.set_W_env_l1(k, *d.W_env_l1);
    if (d.W_env_l2) solver_.set_W_env_l2(k, *d.W_env_l2);
    if (d.W_obs_l1) solver_.set_W_obs_l1(k, *d.W_obs_l1);
    if (d.W_obs_l2) solver_.set_W_obs_l2(k, *d.W_obs_l2);
    solver_.set_du_max(k, d.du_max);
    solver_.set_obstacle_center(k, d.obstacle_center);
    solver_.set_obstacle_radius(k, d.obstacle_radius);
    solver_.set_obstacle_active(k, d.obstacle_active);
    solver_.set_wind(k, d.wind);
  }

  Solver& solver_;
  std::string name_;
  bool first_ = true;
};

}  // namespace flight
