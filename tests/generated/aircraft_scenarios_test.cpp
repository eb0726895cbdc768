// Issue 7's closed-loop results, asserted on the full scenarios of examples/scenarios with the
// generated aircraft solver behind the simulator's adapter (examples/flight/rti_controller.hpp)
// and its default remedies: the attitude reference as the first iterate, three SQP iterations
// before the first real-time iteration and ten when an obstacle appears (docs/rti.md, "Closed
// loop on the four scenarios"); each scenario file's own weights (envelope slack) apply.
#include <gtest/gtest.h>

#include <aircraft_solver.hpp>
#include <memory>
#include <string>

#include "closed_loop.hpp"
#include "rti_controller.hpp"
#include "scenario_file.hpp"
#include "summary.hpp"

namespace {

flight::ScenarioSummary fly(const std::string& name) {
  const flight::Scenario scenario =
      flight::load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/examples/scenarios/" + name + ".scn");
  auto solver = std::make_unique<::aircraft::Solver>();
  flight::RtiController<::aircraft::Solver> controller(*solver, "nmpc");
  return flight::summarize(scenario, flight::simulate(scenario, controller));
}

const flight::CheckResult* find_check(const flight::ScenarioSummary& s, const std::string& prefix) {
  for (const auto& c : s.checks)
    if (c.check.rfind(prefix, 0) == 0) return &c;
  return nullptr;
}

// Every check of the scenario file passed, no divergence, every solver status zero.
void expect_every_check_passes(const flight::ScenarioSummary& s) {
  EXPECT_FALSE(s.diverged);
  for (const auto& c : s.checks) EXPECT_TRUE(c.passed) << c.check << ": " << c.value;
  EXPECT_EQ(s.nonzero_status, 0);
}

// Heading reversed and within 10 m of the final straight, envelope within the physical limits
// + 2 %, every status zero: the scenario file's checks.
TEST(AircraftScenarios, UturnCompletes) {
  const auto s = fly("uturn");
  expect_every_check_passes(s);
  ASSERT_NE(find_check(s, "final-distance"), nullptr);
  EXPECT_LE(find_check(s, "final-distance")->value, 10.0);
}

// Wings level within 15 s of the failure, altitude loss under 60 m, aileron rate within its
// shrinking bound.
TEST(AircraftScenarios, AileronFailureRecoversLevelFlight) {
  const auto s = fly("aileron-failure");
  EXPECT_FALSE(s.diverged);
  ASSERT_TRUE(s.time_to_wings_level.has_value());
  EXPECT_LT(*s.time_to_wings_level, 15.0);
  ASSERT_TRUE(s.altitude_lost.has_value());
  EXPECT_LT(*s.altitude_lost, 60.0);
  ASSERT_NE(find_check(s, "rate-within-bound"), nullptr);
  EXPECT_TRUE(find_check(s, "rate-within-bound")->passed);
}

// The second ball is cleared (min |p - pO| / RO >= 1), whatever happens at the first.
TEST(AircraftScenarios, ObstaclesClearsBallTwo) {
  const auto s = fly("obstacles");
  EXPECT_FALSE(s.diverged);
  ASSERT_EQ(s.obstacle_min_ratio.size(), 2u);
  EXPECT_GE(s.obstacle_min_ratio[1], 1.0);
  EXPECT_EQ(s.nonzero_status, 0);
}

// Through inverted flight at above 15 m/s and back, upright and on the final straight, the
// envelope within the physical limits + 2 % and every status zero: the scenario file's checks,
// with its envelope slack weight (1e4: at the model's 100 the 5.6 g pull-up is paid in slack).
TEST(AircraftScenarios, FlipCompletesWithinTheEnvelope) {
  const auto s = fly("flip");
  expect_every_check_passes(s);
  ASSERT_NE(find_check(s, "envelope-within"), nullptr);
  EXPECT_LE(find_check(s, "envelope-within")->value, 1.02);
}

// Known gap (docs/scenarios.md, "Ball 1 is out of reach"): the plant itself cannot get further
// than about 0.66 of the radius from ball 1 after its reveal (tests/sim/obstacle_reach_test.cpp);
// the controller reaches about 0.6. Disabled until the spec's timing or threshold is revisited.
TEST(AircraftScenarios, DISABLED_ObstaclesEntersBallOneByAtMostTenPercent) {
  const auto s = fly("obstacles");
  ASSERT_EQ(s.obstacle_min_ratio.size(), 2u);
  EXPECT_GE(s.obstacle_min_ratio[0], 0.9);
}

}  // namespace
