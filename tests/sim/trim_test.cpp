// The simulator's trim against the trim table of docs/spec/aircraft-model.md, to its printed
// digits.
#include "trim.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aircraft_plant.hpp"

namespace flight {
namespace {

struct TrimRow {
  double airspeed, alpha_deg, elevator_deg, thrust, CL;
};

// The spec's table prints alpha and u2 to 2 decimals, u4 and CL to 3: each value must round to it.
constexpr TrimRow trim_table[] = {
    {30, 15.44, -10.39, 0.167, 1.055},
    {40, 8.86, -0.16, 0.160, 0.596},
    {50, 5.70, 4.60, 0.193, 0.382},
    {60, 3.97, 7.19, 0.249, 0.265},
};

TEST(Trim, MatchesTheSpecTableToItsPrintedDigits) {
  for (const TrimRow& row : trim_table) {
    SCOPED_TRACE(row.airspeed);
    const Trim t = wings_level_trim(row.airspeed);
    EXPECT_NEAR(t.pitch / airframe::deg, row.alpha_deg, 0.005);
    EXPECT_NEAR(t.elevator, row.elevator_deg, 0.005);
    EXPECT_NEAR(t.thrust, row.thrust, 0.0005);
    EXPECT_NEAR(t.CL, row.CL, 0.0005);
  }
}

TEST(Trim, IsAnEquilibriumOfEveryStateButPosition) {
  const Trim t = wings_level_trim(50.0);
  const State dx = derivative(t.state, {0, 0, 0}, t.control[3], {0, 0, 0});
  EXPECT_NEAR(dx[StateIndex::p], 50.0, 1e-12);  // flies along +x at the trim speed
  for (int i = StateIndex::v; i < nx; ++i) EXPECT_NEAR(dx[i], 0.0, 1e-9) << "state " << i;
}

TEST(Trim, BodyAxesAreOrthonormal) {
  const Trim t = wings_level_trim(40.0);
  const State& x = t.state;
  const auto dot = [&](int a, int b) {
    return x[a] * x[b] + x[a + 1] * x[b + 1] + x[a + 2] * x[b + 2];
  };
  EXPECT_NEAR(dot(StateIndex::e1, StateIndex::e1), 1.0, 1e-15);
  EXPECT_NEAR(dot(StateIndex::e3, StateIndex::e3), 1.0, 1e-15);
  EXPECT_NEAR(dot(StateIndex::e1, StateIndex::e3), 0.0, 1e-15);
  EXPECT_NEAR(std::tan(t.pitch), t.alpha, 1e-15);
}

}  // namespace
}  // namespace flight
