// The plant: integration accuracy and the physical actuator limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aircraft_plant.hpp"
#include "schedules.hpp"
#include "trim.hpp"

namespace flight {
namespace {

const RateBound nominal = [](double) { return Vec3{10.0, 10.0, 10.0}; };

State fly(const AircraftPlant& plant, State x, const Control& u, double duration) {
  for (double t = 0.0; t < duration - 1e-12; t += 0.5) x = plant.advance(x, u, t, 0.5, nominal);
  return x;
}

// A manoeuvre that excites every mode: roll, pitch and yaw inputs and a thrust change.
constexpr Control manoeuvre{8.0, -4.0, 3.0, 0.6};

TEST(Plant, TightAndLooseTolerancesAgree) {
  const State x0 = wings_level_trim(50.0).state;
  const State loose = fly(AircraftPlant({1e-9, 1e-9, {}, {}}), x0, manoeuvre, 3.0);
  const State tight = fly(AircraftPlant({1e-12, 1e-12, {}, {}}), x0, manoeuvre, 3.0);
  // Error scaled per group as in the spec's accuracy table: p by the distance flown, v by |v|.
  double worst = 0.0;
  for (int i = 0; i < nx; ++i) {
    const double scale = i < StateIndex::v ? 150.0 : i < StateIndex::e1 ? 50.0 : 1.0;
    worst = std::max(worst, std::abs(loose[i] - tight[i]) / scale);
  }
  EXPECT_LT(worst, 1e-8);  // measured: 4e-10
  // The manoeuvre really moved the aircraft off trim (so agreement is not trivial).
  EXPECT_GT(std::abs(tight[StateIndex::omega]), 1e-2);
  EXPECT_GT(std::abs(tight[StateIndex::e2 + 2]), 1e-2);
}

TEST(Plant, KeepsTheTrueRotationOrthonormal) {
  const State x = fly(AircraftPlant(), wings_level_trim(50.0).state, manoeuvre, 5.0);
  const auto dot = [&](int a, int b) {
    return x[a] * x[b] + x[a + 1] * x[b + 1] + x[a + 2] * x[b + 2];
  };
  for (int a : {StateIndex::e1, StateIndex::e2, StateIndex::e3}) {
    EXPECT_NEAR(dot(a, a), 1.0, 1e-8);
    for (int b : {StateIndex::e1, StateIndex::e2, StateIndex::e3}) {
      if (b > a) {
        EXPECT_NEAR(dot(a, b), 0.0, 1e-8);
      }
    }
  }
}

TEST(Plant, StaysInTrimWithTrimControls) {
  const Trim trim = wings_level_trim(50.0);
  const State x = fly(AircraftPlant(), trim.state, trim.control, 10.0);
  EXPECT_NEAR(x[StateIndex::p], 500.0, 1e-6);
  EXPECT_NEAR(x[StateIndex::p + 2], 0.0, 1e-6);
  for (int i = StateIndex::v + 1; i < nx; ++i) EXPECT_NEAR(x[i], trim.state[i], 1e-8) << "state " << i;
}

TEST(Plant, ClipsCommandedRatesToTheirBound) {
  const State x0 = wings_level_trim(50.0).state;
  const State x = AircraftPlant().advance(x0, {25.0, -25.0, 4.0, x0[StateIndex::u4]}, 0.0, 0.5, nominal);
  EXPECT_NEAR(x[StateIndex::u1], 5.0, 1e-9);
  EXPECT_NEAR(x[StateIndex::u2], x0[StateIndex::u2] - 5.0, 1e-9);
  EXPECT_NEAR(x[StateIndex::u3], 2.0, 1e-9);
}

TEST(Plant, StopsSurfacesAtTheirDeflectionLimit) {
  State x0 = wings_level_trim(50.0).state;
  x0[StateIndex::u3] = 29.0;
  x0[StateIndex::u1] = -28.0;
  const State x = AircraftPlant().advance(x0, {-10.0, 0.0, 10.0, x0[StateIndex::u4]}, 0.0, 0.5, nominal);
  EXPECT_DOUBLE_EQ(x[StateIndex::u3], 30.0);
  EXPECT_DOUBLE_EQ(x[StateIndex::u1], -30.0);
  // Driving back from the limit is free.
  const State back = AircraftPlant().advance(x, {10.0, 0.0, -10.0, x0[StateIndex::u4]}, 0.5, 0.5, nominal);
  EXPECT_NEAR(back[StateIndex::u3], 25.0, 1e-9);
  EXPECT_NEAR(back[StateIndex::u1], -25.0, 1e-9);
}

TEST(Plant, ClipsTheThrustSetpointAndLagsIt) {
  const State x0 = wings_level_trim(50.0).state;
  const State x = AircraftPlant().advance(x0, {0, 0, 0, 3.0}, 0.0, 0.5, nominal);
  // u4' = (1 - u4) / tau_h with u4ref clipped to 1.
  EXPECT_NEAR(x[StateIndex::u4], 1.0 - (1.0 - x0[StateIndex::u4]) * std::exp(-0.5 / airframe::tau_h), 1e-9);
}

TEST(Plant, FailedAileronFollowsTheShrinkingBound) {
  const Failure failure{0, 2.0};
  const RateBound bound = [&](double t) { return rate_bound(failure, t); };
  State x = wings_level_trim(50.0).state;
  const AircraftPlant plant;
  for (int k = 0; k < 14; ++k) x = plant.advance(x, {20.0, 0, 0, x[StateIndex::u4]}, 0.5 * k, 0.5, bound);
  // 2 s at 10 deg/s, then more than the 10 deg left: the deflection limit holds it.
  EXPECT_DOUBLE_EQ(x[StateIndex::u1], 30.0);
  // From the failure on: the integral of 10 max(0.05, 1 - s/5) over 5 s = 25.0625 deg.
  State y = wings_level_trim(50.0).state;
  for (int k = 4; k < 14; ++k) y = plant.advance(y, {20.0, 0, 0, y[StateIndex::u4]}, 0.5 * k, 0.5, bound);
  EXPECT_NEAR(y[StateIndex::u1], 25.0625, 1e-7);
}

}  // namespace
}  // namespace flight
