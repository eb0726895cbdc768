// The references of the four scenarios: gamma is continuous, the attitude axes are orthonormal,
// and the manoeuvres are as demanding as docs/spec/scenarios.md says.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "attitude_reference.hpp"
#include "scenario_file.hpp"

namespace flight {
namespace {

Scenario load(const std::string& name) {
  return load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/" + name + ".scn");
}

double distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The load factor |L| / g the attitude reference asks for at t.
double load_factor(const Path& path, double t) {
  const PathPoint p = path.at(t);
  const Vec3 a{p.acceleration[0], p.acceleration[1], p.acceleration[2] + airframe::g};
  const double along = dot(a, p.velocity) / std::sqrt(dot(p.velocity, p.velocity));
  return std::sqrt(dot(a, a) - along * along) / airframe::g;
}

class ScenarioReference : public testing::TestWithParam<std::string> {};

TEST_P(ScenarioReference, GammaIsContinuousAcrossJoins) {
  const Scenario s = load(GetParam());
  const auto& segments = s.path.segments();
  for (std::size_t i = 1; i < segments.size(); ++i) {
    const double tj = segments[i].t0;
    EXPECT_LT(distance(segments[i - 1].at(tj).position, segments[i].start), 1e-9);
    EXPECT_LT(distance(s.path.at(tj - 1e-7).position, s.path.at(tj + 1e-7).position), 1e-4);
    // The chain is tangent: velocity is continuous too (only gamma'' jumps).
    EXPECT_LT(distance(segments[i - 1].at(tj).velocity, segments[i].at(tj).velocity), 1e-9);
  }
  for (double t = 0.0; t < s.duration + 10.0; t += 0.01) {  // no jump anywhere else
    EXPECT_LT(distance(s.path.at(t).position, s.path.at(t + 0.01).position),
              0.01 * s.airspeed + 1e-9);
  }
}

TEST_P(ScenarioReference, AttitudeAxesAreARightHandedOrthonormalFrame) {
  const Scenario s = load(GetParam());
  for (double t = 0.0; t <= s.duration + 10.0; t += 0.05) {
    const PathPoint p = s.path.at(t);
    const Attitude a = attitude_reference(p.velocity, p.acceleration);
    SCOPED_TRACE(t);
    EXPECT_NEAR(dot(a.e1, a.e1), 1.0, 1e-12);
    EXPECT_NEAR(dot(a.e2, a.e2), 1.0, 1e-12);
    EXPECT_NEAR(dot(a.e3, a.e3), 1.0, 1e-12);
    EXPECT_NEAR(dot(a.e1, a.e2), 0.0, 1e-12);
    EXPECT_NEAR(dot(a.e1, a.e3), 0.0, 1e-12);
    const Vec3 e1xe2{a.e1[1] * a.e2[2] - a.e1[2] * a.e2[1], a.e1[2] * a.e2[0] - a.e1[0] * a.e2[2],
                     a.e1[0] * a.e2[1] - a.e1[1] * a.e2[0]};
    EXPECT_LT(distance(e1xe2, a.e3), 1e-12);
    EXPECT_NEAR(std::sqrt(dot(p.velocity, p.velocity)), s.airspeed, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenarios, ScenarioReference,
                         testing::Values("uturn", "flip", "aileron-failure", "obstacles"));

TEST(UturnReference, TurnsLeftAboutTheSpecCentreNeedingAbout3Point5G) {
  const Scenario s = load("uturn");
  ASSERT_EQ(s.path.segments().size(), 3u);
  const Segment& arc = s.path.segments()[1];
  EXPECT_LT(distance(arc.centre, {300, 75, 0}), 1e-9);
  EXPECT_NEAR(arc.t0, 6.0, 1e-12);
  const double t_mid = arc.t0 + 0.5 * arc.duration;
  EXPECT_NEAR(load_factor(s.path, t_mid), 3.5, 0.1);  // sqrt((50^2/75)^2 + g^2) / g = 3.54
  // The bank the reference asks for leans into the turn (e3 towards the centre, +y).
  const PathPoint p = s.path.at(arc.t0 + 0.1);
  EXPECT_GT(attitude_reference(p.velocity, p.acceleration).e3[1], 0.9);
  // The final straight runs along -x at y = 150 m.
  const PathPoint end = s.path.at(s.duration);
  EXPECT_NEAR(end.velocity[0], -50.0, 1e-9);
  EXPECT_NEAR(end.position[1], 150.0, 1e-9);
}

TEST(FlipReference, LoopsOverTheTopInvertedNeedingAbout5Point6G) {
  const Scenario s = load("flip");
  const Segment& loop = s.path.segments()[1];
  EXPECT_LT(distance(loop.centre, {250, 0, 75}), 1e-9);
  EXPECT_NEAR(load_factor(s.path, loop.t0 + 1e-6), 5.6, 0.1);  // (58^2/75 + g) / g = 5.57
  const PathPoint top = s.path.at(loop.t0 + 0.5 * loop.duration);
  EXPECT_NEAR(top.position[2], 150.0, 1e-9);
  EXPECT_LT(attitude_reference(top.velocity, top.acceleration).e3[2], -0.99);  // inverted
  const PathPoint after = s.path.at(loop.t0 + loop.duration + 1.0);
  EXPECT_NEAR(after.position[2], 0.0, 1e-9);
  EXPECT_NEAR(after.velocity[0], 58.0, 1e-9);
}

TEST(AileronFailureReference, CirclesLeftAndThenFliesLevel) {
  const Scenario s = load("aileron-failure");
  EXPECT_LT(distance(s.path.segments()[0].centre, {0, 150, 0}), 1e-9);
  const double lap = 2.0 * airframe::pi * 150.0 / 50.0;
  EXPECT_LT(distance(s.path.at(lap).position, {0, 0, 0}),
            1e-9);  // the open-ended arc keeps circling
  ASSERT_TRUE(s.level_flight);
  const State level = level_flight_reference(s.path.at(20.0), s.level_flight->altitude);
  EXPECT_EQ(level[StateIndex::e3 + 2], 1.0);
  EXPECT_EQ(level[StateIndex::e1 + 2], 0.0);
  EXPECT_EQ(level[StateIndex::e2 + 2], 0.0);
  EXPECT_EQ(level[StateIndex::p + 2], 0.0);
  EXPECT_EQ(level[StateIndex::v + 2], 0.0);
}

}  // namespace
}  // namespace flight
