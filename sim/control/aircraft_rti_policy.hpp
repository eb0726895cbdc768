#pragma once
// The aircraft's policy for RtiController (rti_controller.hpp): what the generic real-time
// iteration cannot know about models/aircraft.ocp.
//
// A new problem: the horizon's obstacle flags change (a new obstacle is a new problem for the
// plan; docs/rti.md, measured), and the controller converges the plan by SQP before that step.
//
// The obstacle event's guess: a ball on the path has, at nodes on the line through its centre,
// a linearised constraint whose gradient is along the flight direction, so the QP brakes instead
// of steering aside. Before the event SQP, each node's position guess inside an active inflated
// ball is moved sideways (perpendicular to its velocity guess) out to the ball's surface; the NLP
// is unchanged, only where its Newton iterations start (docs/rti.md, measured).
//
// Slacks: node 0's QP slacks of the envelope and obstacle rows (read_node0_slacks).
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "controller.hpp"
#include "rti_controller.hpp"

namespace flight {

class AircraftRtiPolicy {
 public:
  AircraftRtiPolicy() = default;
  // clear_obstacles_in_guess: before the event SQP, positions are moved out of the balls.
  explicit AircraftRtiPolicy(bool clear_obstacles_in_guess)
      : clear_obstacles_in_guess_(clear_obstacles_in_guess) {}

  // Surfaces still, the thrust setpoint at the measured thrust.
  Control hold_control(const State& x) const {
    Control u{};
    u[ControlIndex::u4ref] = x[StateIndex::u4];
    return u;
  }

  bool new_problem(const Horizon& horizon) {
    const bool changed = horizon[N].obstacle_active != last_active_;
    last_active_ = horizon[N].obstacle_active;
    return changed;
  }

  template <class Solver>
  void prepare_event_guess(Solver& solver, const Horizon& horizon) const {
    if (!clear_obstacles_in_guess_) return;
    for (int k = 1; k <= N; ++k) {
      State xk = solver.state(k);
      if (clear_obstacles(horizon[k], xk)) solver.set_state_guess(k, xk);
    }
  }

  template <class Solver>
  void read_slacks(const Solver& solver, ControlResult& r) const {
    read_node0_slacks(solver.multipliers().sl[0], solver.multipliers().su[0], r);
  }

 private:
  // Node data d's active inflated balls (c, R) and the node's position guess p, velocity guess v:
  // with r = p - c split into a along v and a lateral part l, a guess with |r| < R goes to
  // c + a + sqrt(R^2 - |a|^2) l / |l|, the surface point at the same distance along v.
  // On the line through the centre (|l| < R / 5) the side is fixed instead: the pull-up side,
  // the same for every node.
  // Returns whether xk moved.
  static bool clear_obstacles(const NodeData& d, State& xk) {
    bool moved = false;
    for (int j = 0; j < max_obstacles; ++j) {
      if (d.obstacle_active[j] < 0.5) continue;
      const double R = (1.0 + airframe::eps_obstacle) * d.obstacle_radius[j];
      const Eigen::Vector3d c = centre(d, j);
      const Eigen::Vector3d r = block(xk, StateIndex::p) - c;
      if (r.norm() >= R) continue;
      const Eigen::Vector3d along = unit(block(xk, StateIndex::v));
      const double a = std::clamp(r.dot(along), -R, R);
      Eigen::Vector3d side = r - a * along;
      if (side.norm() < R / 5.0) side = tie_break_side(xk, along);
      const Eigen::Vector3d p = c + a * along + std::sqrt(R * R - a * a) * unit(side);
      for (int i = 0; i < 3; ++i) xk[StateIndex::p + i] = p[i];
      moved = true;
    }
    return moved;
  }

  // The pull-up side: the body's up axis across the velocity. The wing already lifts that way,
  // so the escape needs no roll before the lift grows, which at 10 deg/s surface rates decides
  // the reach (docs/campaigns.md, measured against the side away from the other balls).
  static Eigen::Vector3d tie_break_side(const State& xk, const Eigen::Vector3d& along) {
    const Eigen::Vector3d up = block(xk, StateIndex::e3);
    return up - up.dot(along) * along;
  }

  static Eigen::Vector3d centre(const NodeData& d, int j) {
    return Eigen::Vector3d::Map(&d.obstacle_center[3 * j]);
  }
  static Eigen::Vector3d block(const State& x, int i) { return Eigen::Vector3d::Map(&x[i]); }
  static Eigen::Vector3d unit(const Eigen::Vector3d& a) {
    const double n = a.norm();
    return n > 0.0 ? Eigen::Vector3d(a * (1.0 / n)) : Eigen::Vector3d::UnitX();
  }

  bool clear_obstacles_in_guess_ = true;
  std::array<double, max_obstacles> last_active_{};
};

// The generated aircraft solver behind the simulator's Controller, with the aircraft's policy.
using AircraftRtiController = RtiController<::aircraft::Solver, AircraftRtiPolicy>;

}  // namespace flight
