// How far the plant itself can get from the obstacles scenario's first ball (centre (300, 0, 0),
// radius 25 m, revealed at t = 3.5 s on the path of a 50 m/s trim), whatever the controller:
// every surface at its full 10 deg/s rate in either direction (or still) from the reveal, full
// thrust. The surfaces' rate limit, not the envelope, bounds the escape, so these bang-bang
// escapes are the best there is (a hill climb over 0.25 s pieces of all four controls, with or
// without the envelope as a constraint, found no better: docs/scenarios.md). The spec's 0.9 of
// the radius for ball 1 is out of the plant's reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aircraft_plant.hpp"
#include "trim.hpp"

namespace flight {
namespace {

constexpr Vec3 centre{300.0, 0.0, 0.0};
constexpr double radius = 25.0;
constexpr double reveal = 3.5;  // s

// min over 4 s from the reveal of |p - centre| / radius, with the rates held.
double reach(const Control& u) {
  const AircraftPlant plant({1e-8, 1e-8, {}, {}});
  const RateBound nominal = [](double) { return Vec3{10.0, 10.0, 10.0}; };
  State x = wings_level_trim(50.0).state;
  x[StateIndex::p] = 50.0 * reveal;  // the trim flown to the reveal
  double ratio = 1e9;
  for (int j = 0; j < 80; ++j) {
    x = plant.advance(x, u, reveal + 0.05 * j, 0.05, nominal);
    const double dx = x[StateIndex::p] - centre[0], dy = x[StateIndex::p + 1] - centre[1],
                 dz = x[StateIndex::p + 2] - centre[2];
    ratio = std::min(ratio, std::sqrt(dx * dx + dy * dy + dz * dz) / radius);
  }
  return ratio;
}

TEST(ObstacleReach, BallOneCannotBeClearedToNinetyPercentOfItsRadius) {
  double best = 0.0;
  for (double aileron : {-10.0, 0.0, 10.0})
    for (double elevator : {-10.0, 0.0, 10.0})
      for (double rudder : {-10.0, 0.0, 10.0})
        best = std::max(best, reach({aileron, elevator, rudder, 1.0}));
  const double holding_trim = reach({0.0, 0.0, 0.0, wings_level_trim(50.0).control[3]});
  EXPECT_LT(holding_trim, 0.01);  // straight through the centre
  EXPECT_GT(best, 0.5);           // the escapes do move the aircraft (measured: 0.662)
  EXPECT_LT(best, 0.9);
  // Pulling up (elevator rate < 0) is the best single move: the pitch is the fastest axis.
  EXPECT_GT(reach({0.0, -10.0, 0.0, 1.0}), reach({10.0, 0.0, -10.0, 1.0}));
}

}  // namespace
}  // namespace flight
