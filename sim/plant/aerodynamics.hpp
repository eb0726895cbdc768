#pragma once
// Forces and torques of the aircraft model (docs/spec/aircraft-model.md, "Dynamics", with its
// deviations 3 and 4). The plant uses the body axes as they are (true R, no projection): it is the
// physics; only the controller's model orthonormalises them.
#include "plant_model.hpp"

namespace flight {

struct Aerodynamics {
  Vec3 force;       // F = F_L + F_D + F_T, inertial frame, N
  Vec3 torque;      // [roll, pitch, yaw] torque, body axes, N m
  double CL;        // lift coefficient
  double airspeed;  // |V|, m/s
  double alpha;     // -V3 / V1
  double beta;      // V2 / sqrt(V1^2 + V3^2)
};

Aerodynamics aerodynamics(const State& x, const Vec3& wind, const PlantModel& model = {});

}  // namespace flight
