#include "schedules.hpp"

#include <algorithm>

namespace flight {

Vec3 rate_bound(const std::optional<Failure>& failure, double t) {
  using namespace airframe;
  Vec3 bound{du_max, du_max, du_max};
  if (failure) {
    const double s = std::clamp(1.0 + (failure->time - t) / dt_fail, eps_fail / du_max, 1.0);
    bound[failure->surface] = du_max * s;
  }
  return bound;
}

void PositionWeightSchedule::observe(double t, const State& x) {
  if (window_ && !restore_start_ && t >= window_->off_time && x[StateIndex::p] > window_->restore_x)
    restore_start_ = t;
}

double PositionWeightSchedule::factor(double now, double node_time) const {
  if (!window_ || now < window_->off_time) return 1.0;
  if (!restore_start_) return 0.0;
  return std::clamp((node_time - *restore_start_) / window_->restore_duration, 0.0, 1.0);
}

}  // namespace flight
