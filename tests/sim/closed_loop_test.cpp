// The closed loop with the trivial controller: trim holds straight flight on the reference, and
// the controller sees the state and the horizon data at the right times.
#include "closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "attitude_reference.hpp"
#include "hold_trim_controller.hpp"
#include "scenario_file.hpp"
#include "summary.hpp"

namespace flight {
namespace {

Scenario load(const std::string& name) {
  return load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/" + name + ".scn");
}

TEST(ClosedLoop, HoldingTrimStaysOnAStraightReference) {
  const Scenario s = load("obstacles");
  HoldTrimController trim(wings_level_trim(s.airspeed).control);
  SimulationOptions options;
  options.duration = 3.0;  // before the obstacles appear
  const RunRecord run = simulate(s, trim, options);
  ASSERT_EQ(run.steps.size(), 6u);
  ASSERT_EQ(run.samples.size(), 6u * 10u + 1u);
  EXPECT_NEAR(run.samples.back().t, 3.0, 1e-12);
  EXPECT_FALSE(run.diverged);
  const ScenarioSummary summary = summarize(s, run);
  ASSERT_TRUE(summary.rms_position_error);
  EXPECT_LT(*summary.rms_position_error, 1e-6);
  EXPECT_NEAR(run.samples.back().x[StateIndex::p], 150.0, 1e-6);
}

// Records what the loop hands to the controller.
class RecordingController final : public Controller {
 public:
  std::string name() const override { return "recording"; }
  ControlResult control(double t, const State& x, const Horizon& horizon) override {
    times.push_back(t);
    states.push_back(x);
    horizons.push_back(horizon);
    ControlResult r;
    r.u = {0.0, 0.0, 0.0, x[StateIndex::u4]};
    r.status = t >= 1.0 ? 1 : 0;
    return r;
  }
  std::vector<double> times;
  std::vector<State> states;
  std::vector<Horizon> horizons;
};

TEST(ClosedLoop, GivesTheControllerTheMeasuredStateAndTheHorizonAtItsTimes) {
  const Scenario s = load("uturn");
  RecordingController c;
  SimulationOptions options;
  options.duration = 2.0;
  options.substeps = 2;
  const RunRecord run = simulate(s, c, options);
  ASSERT_EQ(c.times.size(), 4u);
  for (std::size_t i = 0; i < c.times.size(); ++i) {
    EXPECT_EQ(c.times[i], 0.5 * i);
    EXPECT_EQ(c.states[i], run.steps[i].x);
    EXPECT_EQ(c.horizons[i][N].x_ref, path_reference(s.path.at(c.times[i] + 10.0)));
  }
  EXPECT_EQ(c.states[0], wings_level_trim(50.0).state);
  EXPECT_EQ(c.states[1], run.samples[2].x);  // the plant's state after one sampling period
  EXPECT_EQ(summarize(s, run).nonzero_status, 2);
}

}  // namespace
}  // namespace flight

namespace flight {
namespace {

class NanController final : public Controller {
 public:
  std::string name() const override { return "nan"; }
  ControlResult control(double t, const State& x, const Horizon&) override {
    ControlResult r;
    r.u = {t >= 1.0 ? std::nan("") : 0.0, 0.0, 0.0, x[StateIndex::u4]};
    return r;
  }
};

TEST(ClosedLoop, ADivergedPlantEndsTheRunAndFailsIt) {
  const Scenario s = load("uturn");
  NanController c;
  const RunRecord run = simulate(s, c);
  EXPECT_TRUE(run.diverged);
  EXPECT_EQ(run.steps.size(), 3u);  // the NaN command at t = 1 s was the last
  EXPECT_FALSE(summarize(s, run).passed);
}

}  // namespace
}  // namespace flight
