#pragma once
// The adapter from the simulator's Controller to a generated RTI solver (docs/architecture.md,
// "The generated solver"): every NodeData field goes to the parameter of the same name, then one
// real-time iteration: preparation(), feedback(x0, u0), shift(). Preparation is run after the
// new parameters are set, so it linearises with the data of the current instant; both phases are
// timed with a steady clock.
//
// Slacks: the soft stage rows of models/aircraft.ocp are, in order, the 7 envelope rows and then
// the NO obstacle rows; node 0's QP slacks (the larger of its lower and upper slack) are reported.
//
// The first plan: the spec's known trap ("the rotation matrix leaves SO(3)") is an initial guess
// far from the U-turn's first plan. RtiControllerOptions chooses how the first iterate is made
// and whether a full SQP solve converges it before the first feedback, and again when the
// obstacle flags change (a new obstacle is a new problem for the plan; docs/rti.md, measured).
//
// The obstacle event's guess: a ball on the path has, at nodes on the line through its centre,
// a linearised constraint whose gradient is along the flight direction, so the QP brakes instead
// of steering aside. Before the event SQP, each node's position guess inside an active inflated
// ball is moved sideways (perpendicular to its velocity guess) out to the ball's surface; the NLP
// is unchanged, only where its Newton iterations start (docs/rti.md, measured).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/rti.hpp>

#include "controller.hpp"
#include "node_parameters.hpp"

namespace flight {

enum class InitialGuess {
  measured_state,    // the measured state at every node, surfaces still, thrust held
  trim_simulation,   // the measured state flown forward with those controls by the model
  reference,         // the state reference of every node (position, velocity, attitude from gamma)
};

struct RtiControllerOptions {
  InitialGuess initial_guess = InitialGuess::reference;
  int initial_sqp_iterations = 3;  // > 0: sqp(x0) with this many iterations before the first step
  int event_sqp_iterations = 10;   // > 0: the same when the horizon's obstacle flags change
  bool clear_obstacles_in_guess = true;  // before the event SQP: positions moved out of the balls
  // After a non-zero status: re-initialise the iterate as at the first step and iterate again.
  bool restart_after_failure = true;
};

namespace detail {
template <class M>
M model_of(const ocpgen::RtiSolver<M>&);
}  // namespace detail

template <class Solver>
class RtiController final : public Controller {
 public:
  // `solver` must outlive the controller (a generated solver is large: its owner keeps it).
  RtiController(Solver& solver, std::string name, RtiControllerOptions options = {})
      : solver_(solver), name_(std::move(name)), options_(options) {}

  std::string name() const override { return name_; }

  ControlResult control(double, const State& x, const Horizon& horizon) override {
    for (int k = 0; k <= N; ++k) set_node(k, horizon[k]);
    if (first_) {
      initialise(x, horizon);
      first_ = false;
    } else if (options_.event_sqp_iterations > 0 && horizon[N].obstacle_active != last_active_) {
      if (options_.clear_obstacles_in_guess) clear_obstacles_in_guess(horizon);
      run_sqp(x, options_.event_sqp_iterations);
    }
    last_active_ = horizon[N].obstacle_active;
    ControlResult r = iterate(x);
    if (r.status != 0 && options_.restart_after_failure) {
      // The iterate after a failed step may hold NaN or garbage that every later step inherits:
      // start again from the reference as at the first step, and report what the retry gave.
      const auto t0 = std::chrono::steady_clock::now();
      initialise(x, horizon);
      const std::int64_t restart_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now() - t0)
                                          .count();
      const int failed = r.status;
      const std::int64_t spent = r.preparation_ns + r.feedback_ns + restart_ns;
      r = iterate(x);
      r.failed_status = failed;
      r.preparation_ns += spent;
    }
    solver_.shift();
    return r;
  }

 private:
  using Model = decltype(detail::model_of(std::declval<Solver&>()));

  // One real-time iteration at x: preparation() and feedback(), timed; node 0's slacks.
  ControlResult iterate(const State& x) {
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
    return r;
  }

  // Surfaces still and thrust held at every interval; the states as the options say. A failed
  // initial SQP solve leaves its iterate, which the first real-time iteration starts from.
  void initialise(const State& x, const Horizon& horizon) {
    const Control hold{0.0, 0.0, 0.0, x[idx::u4]};
    for (int k = 0; k < N; ++k) solver_.set_control_guess(k, hold);
    State xk = x;
    ocpgen::Integrator<Model> integrator;
    for (int k = 0; k <= N; ++k) {
      switch (options_.initial_guess) {
        case InitialGuess::measured_state: solver_.set_state_guess(k, x); break;
        case InitialGuess::reference: solver_.set_state_guess(k, horizon[k].x_ref); break;
        case InitialGuess::trim_simulation:
          solver_.set_state_guess(k, xk);
          if (k < N) {
            State next{};
            integrator.integrate(xk.data(), hold.data(), solver_.parameters(k).data(), next.data(),
                                 nullptr, nullptr);
            xk = next;
          }
          break;
      }
    }
    if (options_.initial_sqp_iterations > 0) run_sqp(x, options_.initial_sqp_iterations);
  }

  // Node k's position guess p, velocity guess v, active inflated ball (c, R): with r = p - c split
  // into a along v and a lateral part l, a guess with |r| < R goes to
  // c + a + sqrt(R^2 - |a|^2) l / |l|, the surface point at the same distance along v.
  // On the line through the centre (|l| < R / 5) the side is fixed instead: away from the other
  // active centres, or the body's left (e2) when there are none, the same for every node.
  void clear_obstacles_in_guess(const Horizon& horizon) {
    for (int k = 1; k <= N; ++k) {
      const NodeData& d = horizon[k];
      State xk = solver_.state(k);
      bool moved = false;
      for (int j = 0; j < max_obstacles; ++j) {
        if (d.obstacle_active[j] < 0.5) continue;
        const double R = (1.0 + aircraft::eps_obstacle) * d.obstacle_radius[j];
        const Eigen::Vector3d c = centre(d, j);
        const Eigen::Vector3d r = block(xk, idx::p) - c;
        if (r.norm() >= R) continue;
        const Eigen::Vector3d along = unit(block(xk, idx::v));
        const double a = std::clamp(r.dot(along), -R, R);
        Eigen::Vector3d side = r - a * along;
        if (side.norm() < R / 5.0) side = tie_break_side(d, j, xk, along);
        const Eigen::Vector3d p = c + a * along + std::sqrt(R * R - a * a) * unit(side);
        for (int i = 0; i < 3; ++i) xk[idx::p + i] = p[i];
        moved = true;
      }
      if (moved) solver_.set_state_guess(k, xk);
    }
  }

  static Eigen::Vector3d tie_break_side(const NodeData& d, int j, const State& xk,
                                        const Eigen::Vector3d& along) {
    Eigen::Vector3d away = Eigen::Vector3d::Zero();
    for (int i = 0; i < max_obstacles; ++i)
      if (i != j && d.obstacle_active[i] >= 0.5) away += centre(d, j) - centre(d, i);
    const Eigen::Vector3d side = away - away.dot(along) * along;
    if (side.norm() > 1e-6) return side;
    const Eigen::Vector3d left = block(xk, idx::e2);
    return left - left.dot(along) * along;
  }

  static Eigen::Vector3d centre(const NodeData& d, int j) {
    return Eigen::Vector3d::Map(&d.obstacle_center[3 * j]);
  }
  static Eigen::Vector3d block(const State& x, int i) { return Eigen::Vector3d::Map(&x[i]); }
  static Eigen::Vector3d unit(const Eigen::Vector3d& a) {
    const double n = a.norm();
    return n > 0.0 ? Eigen::Vector3d(a * (1.0 / n)) : Eigen::Vector3d::UnitX();
  }

  void run_sqp(const State& x, int iterations) {
    const int saved = solver_.sqp_options().max_iterations;
    solver_.sqp_options().max_iterations = iterations;
    solver_.sqp(x);
    solver_.sqp_options().max_iterations = saved;
  }

  void set_node(int k, const NodeData& d) { set_node_parameters(solver_, k, d); }

  Solver& solver_;
  std::string name_;
  RtiControllerOptions options_;
  bool first_ = true;
  std::array<double, max_obstacles> last_active_{};
};

}  // namespace flight
