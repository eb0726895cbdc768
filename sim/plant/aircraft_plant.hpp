#pragma once
// The simulated aircraft: the spec's dynamics integrated by Boost.Odeint's adaptive Dormand-Prince
// 5(4) with the control held constant, and actuators saturated as physical ones would be. This is
// independent of the controller's model and integrator on purpose: the closed loop then tests the
// controller against the physics, not against itself.
#include <functional>

#include "plant_model.hpp"
#include "wind_field.hpp"

namespace flight {

// Surface rate bounds du_max_i(t) in deg/s (a failed surface's bound shrinks with time).
using RateBound = std::function<Vec3(double t)>;

struct PlantOptions {
  double rel_tol = 1e-10;  // the spec asks for 1e-8 or better
  double abs_tol = 1e-10;
  WindField wind{};    // steady wind and gust
  PlantModel model{};  // nominal unless a campaign draws a mismatch
};

// X' = f(X) with the surface rates already saturated (`rates`, deg/s) and the thrust setpoint.
State derivative(const State& x, const Vec3& rates, double u4ref, const Vec3& wind,
                 const PlantModel& model = {});

// The surface rates the actuators deliver for command u: clipped to +-bound, and zero while the
// surface sits at its deflection limit and is driven further out.
Vec3 applied_rates(const State& x, const Control& u, const Vec3& bound);

class AircraftPlant {
 public:
  explicit AircraftPlant(PlantOptions options = {}) : options_(options) {}

  // The state at t + duration from x at t, with u held. u4ref is clipped to [0, 1] and the
  // deflections to +-u_max (removing the integrator's overshoot at a limit).
  State advance(const State& x, const Control& u, double t, double duration,
                const RateBound& bound) const;

  const PlantOptions& options() const { return options_; }

 private:
  PlantOptions options_;
};

}  // namespace flight
