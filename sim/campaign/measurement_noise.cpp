#include "measurement_noise.hpp"

#include <Eigen/Dense>

namespace flight {

State MeasurementNoise::measure(const State& x) {
  State y = x;
  for (int i = 0; i < 3; ++i) y[StateIndex::p + i] += sigmas_.position * random_.normal();
  for (int i = 0; i < 3; ++i) y[StateIndex::v + i] += sigmas_.velocity * random_.normal();
  Eigen::Vector3d delta;
  for (int i = 0; i < 3; ++i) delta[i] = sigmas_.attitude_deg * airframe::deg * random_.normal();
  for (int i = 0; i < 3; ++i) y[StateIndex::omega + i] += sigmas_.rate_deg_s * airframe::deg * random_.normal();
  // Exp(delta): the rotation by |delta| about delta (Rodrigues).
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(delta.norm(), delta.normalized()).toRotationMatrix();
  Eigen::Matrix3d R;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) R(i, j) = x[StateIndex::e1 + 3 * j + i];
  const Eigen::Matrix3d Rm = R * (delta.norm() > 0.0 ? turn : Eigen::Matrix3d::Identity());
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) y[StateIndex::e1 + 3 * j + i] = Rm(i, j);
  return y;
}

}  // namespace flight
