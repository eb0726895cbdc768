#include "trim.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aircraft_plant.hpp"

namespace flight {

namespace {

State trim_state(double airspeed, const Eigen::Vector3d& z) {
  const double c = std::cos(z[0]), s = std::sin(z[0]);
  State x{};
  x[StateIndex::v] = airspeed;
  x[StateIndex::e1] = c, x[StateIndex::e1 + 2] = s;  // nose up by the pitch angle
  x[StateIndex::e2 + 1] = 1.0;
  x[StateIndex::e3] = -s, x[StateIndex::e3 + 2] = c;
  x[StateIndex::u2] = z[1];
  x[StateIndex::u4] = z[2];
  return x;
}

Eigen::Vector3d residual(double airspeed, const Eigen::Vector3d& z) {
  const State dx = derivative(trim_state(airspeed, z), {0.0, 0.0, 0.0}, z[2], {0.0, 0.0, 0.0});
  return {dx[StateIndex::v], dx[StateIndex::v + 2], dx[StateIndex::omega + 1]};
}

}  // namespace

Trim wings_level_trim(double airspeed) {
  Eigen::Vector3d z(0.1, 0.0, 0.2);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector3d r = residual(airspeed, z);
    if (r.norm() < 1e-12) {
      Trim t{};
      t.airspeed = airspeed;
      t.pitch = z[0];
      t.alpha = std::tan(z[0]);
      t.elevator = z[1];
      t.thrust = z[2];
      t.CL = airframe::CLa * t.alpha;
      t.state = trim_state(airspeed, z);
      t.control = {0.0, 0.0, 0.0, z[2]};
      return t;
    }
    Eigen::Matrix3d J;  // central differences: the residual is smooth and cheap
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h[j] = 1e-6;
      J.col(j) = (residual(airspeed, z + h) - residual(airspeed, z - h)) / 2e-6;
    }
    z -= J.partialPivLu().solve(r);
  }
  throw std::runtime_error("wings-level trim at " + std::to_string(airspeed) +
                           " m/s: Newton did not converge");
}

}  // namespace flight
