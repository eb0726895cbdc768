#include "attitude_reference.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace flight {

namespace {
Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
void put(State& x, int offset, const Vec3& v) {
  for (int i = 0; i < 3; ++i) x[offset + i] = v[i];
}
}  // namespace

Attitude attitude_reference(const Vec3& velocity, const Vec3& acceleration) {
  const Eigen::Vector3d a =
      Eigen::Vector3d(acceleration[0], acceleration[1], acceleration[2] + airframe::g);
  const Eigen::Vector3d e1 = Eigen::Vector3d(velocity[0], velocity[1], velocity[2]).normalized();
  const Eigen::Vector3d L = a - a.dot(e1) * e1;
  const Eigen::Vector3d e3 = L / std::max(L.norm(), airframe::g);
  return {arr(e1), arr(e3.cross(e1)), arr(e3)};
}

State path_reference(const PathPoint& gamma) {
  const Attitude att = attitude_reference(gamma.velocity, gamma.acceleration);
  State x{};
  put(x, StateIndex::p, gamma.position);
  put(x, StateIndex::v, gamma.velocity);
  put(x, StateIndex::e1, att.e1);
  put(x, StateIndex::e2, att.e2);
  put(x, StateIndex::e3, att.e3);
  return x;
}

State level_flight_reference(const PathPoint& gamma, double altitude) {
  State x = path_reference(gamma);
  x[StateIndex::p + 2] = altitude;
  x[StateIndex::v + 2] = 0.0;
  x[StateIndex::e1 + 2] = 0.0;
  x[StateIndex::e2 + 2] = 0.0;
  put(x, StateIndex::e3, {0.0, 0.0, 1.0});
  return x;
}

}  // namespace flight
