#include "aerodynamics.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace flight {

namespace {
Eigen::Vector3d block(const State& x, int offset) {
  return {x[offset], x[offset + 1], x[offset + 2]};
}
Vec3 to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

Aerodynamics aerodynamics(const State& x, const Vec3& wind, const PlantModel& model) {
  using namespace airframe;
  const PlantModel& c = model;
  const Eigen::Vector3d e1 = block(x, StateIndex::e1), e2 = block(x, StateIndex::e2), e3 = block(x, StateIndex::e3);
  const Eigen::Vector3d omega = block(x, StateIndex::omega);
  const Eigen::Vector3d V = block(x, StateIndex::v) - Eigen::Vector3d(wind[0], wind[1], wind[2]);
  const double speed = V.norm();
  const Eigen::Vector3d VE(e1.dot(V), e2.dot(V), e3.dot(V));
  // Deviation 3: the tail's air-relative velocity is VE + omega x Lt (rigid-body kinematics).
  const Eigen::Vector3d Vt = VE + omega.cross(Eigen::Vector3d(Lt[0], Lt[1], Lt[2]));

  const double alpha = -VE.z() / VE.x();
  const double alpha_t = alpha_t0 - Vt.z() / Vt.x();
  const double beta = VE.y() / std::hypot(VE.x(), VE.z());
  const double beta_t = Vt.y() / std::hypot(Vt.x(), Vt.z());

  const double CL = c.CLa * alpha;
  const double CD = c.CD0 + CDa * alpha * alpha + CDb * beta * beta;
  const double q = 0.5 * rho * A;
  // Deviation 4: lift along V x e2, which is "up" for positive CL.
  const Eigen::Vector3d F_L = q * CL * speed * V.cross(e2);
  const Eigen::Vector3d F_D = -q * CD * speed * V;
  const Eigen::Vector3d F_T = Tmax * x[StateIndex::u4] * e1;

  const double CR = c.CRu * x[StateIndex::u1] + c.CR1 * omega.x() + c.CR3 * omega.z();
  const double CP = c.CPu * x[StateIndex::u2] + c.CPT * alpha_t + c.CPa * alpha;
  const double CY = c.CYu * x[StateIndex::u3] + c.CY1 * omega.x() + c.CYT * beta_t;
  const double qV2 = q * speed * speed;

  return {to_array(F_L + F_D + F_T), {qV2 * CR, qV2 * CP, qV2 * CY}, CL, speed, alpha, beta};
}

}  // namespace flight
