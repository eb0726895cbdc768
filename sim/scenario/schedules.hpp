#pragma once
// Time- and event-dependent runtime data: the failed actuator's shrinking rate bound and the
// position-weight schedule around obstacles.
#include <optional>

#include "scenario.hpp"

namespace flight {

// du_max_i(t) = du_max sat_[eps_fail/du_max, 1](1 + (Tfail - t)/dt_fail) for the failed surface,
// du_max for the others (spec: "Actuator failure").
Vec3 rate_bound(const std::optional<Failure>& failure, double t);

// Tracks when the aircraft passes restore_x and gives the position-weight factor in [0, 1].
class PositionWeightSchedule {
 public:
  explicit PositionWeightSchedule(std::optional<PositionWeightsOff> window) : window_(window) {}

  // Called with each measured state: starts the restore once x > restore_x after off_time.
  void observe(double t, const State& x);

  // The factor known at time `now` for a node at `node_time` >= now. Before off_time the
  // controller does not know the weights will drop (they drop with the obstacles' reveal).
  double factor(double now, double node_time) const;

 private:
  std::optional<PositionWeightsOff> window_;
  std::optional<double> restore_start_;
};

}  // namespace flight
