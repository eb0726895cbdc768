#pragma once
// Produces the controller's per-node runtime data from a scenario: references, weights, rate
// bounds and obstacles as known at the current time. Events (failure, level flight, obstacles,
// position weights off) become known to the controller when they happen, never before.
#include "controller.hpp"
#include "schedules.hpp"

namespace flight {

// The spec's Q = diag(0.1, 0.1, 1 | 1, 1, 1 | 10 x 9 | 1, 1, 1 | q_u = 0) and R.
State nominal_Q();
Control nominal_R();

// The sideslip weight once a failure is known, unless the scenario file sets one. With the
// aileron frozen the roll comes from the rudder through the yaw rate; a plan that rolls out in
// coordinated yaw instead of a skid does not overshoot wings level, and on a plant with less lift
// than the model (a pitch near the wings-level tolerance) that overshoot decided the check
// (docs/campaigns.md, measured over 30..3000).
inline constexpr double failure_qbeta = 300.0;

// The thrust setpoint's weight under the level-flight reference (nominal 1). That reference has no
// speed: with the setpoint weighted at 1 the plan settles near 50 m/s, whose trim pitch (0.0995)
// is the wings-level tolerance itself, so a plant with less lift than the model never came within
// it. A lighter thrust weight lets the plan buy a smaller pitch with speed, up to the envelope's
// backed-off airspeed (docs/campaigns.md, measured over 0.01..1).
inline constexpr double level_flight_thrust_weight = 0.05;

class RuntimeData {
 public:
  explicit RuntimeData(const Scenario& scenario);

  // Feeds the measured state at each sampling instant (the position-weight restore is triggered
  // by where the aircraft is).
  void observe(double t, const State& x);

  NodeData node(double now, double node_time) const;
  Horizon horizon(double now) const;  // node k at now + k * sampling

  // The state reference and the position-weight factor the controller sees for `node_time`.
  State reference(double now, double node_time) const;
  double position_weight(double now, double node_time) const;
  bool level_flight(double now) const;
  bool failure_known(double now) const;

 private:
  const Scenario& scenario_;
  PositionWeightSchedule weights_;
};

}  // namespace flight
