// The summary figures and completion checks on a synthetic run whose answers are known.
#include "summary.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "scenario_file.hpp"
#include "summary_report.hpp"

namespace flight {
namespace {

Scenario parse(const std::string& text) {
  std::istringstream in(text);
  return parse_scenario(in, "synthetic.scn");
}

// Level flight along +x at 50 m/s, 1 s samples; the position 3 m above the reference.
RunRecord straight_run(int samples, const std::string& name = "synthetic") {
  RunRecord run;
  run.scenario = name;
  run.controller = "test";
  for (int i = 0; i < samples; ++i) {
    PlantSample p{};
    p.t = i;
    p.step = i;
    p.x[StateIndex::p] = 50.0 * i;
    p.x[StateIndex::p + 2] = 3.0;
    p.x[StateIndex::v] = 50.0;
    p.x[StateIndex::e1] = 1.0, p.x[StateIndex::e2 + 1] = 1.0, p.x[StateIndex::e3 + 2] = 1.0;
    p.x_ref = p.x;
    p.x_ref[StateIndex::p + 2] = 0.0;
    p.position_weight = 1.0;
    p.envelope = {0.4, 50.0, 6e4, 0.0};
    run.samples.push_back(p);
    StepRecord s{};
    s.t = i;
    s.x = p.x;
    run.steps.push_back(s);
  }
  return run;
}

TEST(Summary, EnvelopeRatiosUseTheWorstRowOfEachQuantity) {
  RunRecord run = straight_run(5);
  run.samples[2].envelope = {1.53, 62.0, -1.8e5, 4.2e4};
  run.samples[3].envelope = {-0.21, 40.0, 9e4, -8.4e4};
  const ScenarioSummary s = summarize(parse("name s\nduration 4\nairspeed 50\nline\n"), run);
  EXPECT_NEAR(s.envelope[0].physical, 1.05, 1e-12);           // -CL / 0.2 with CL = -0.21
  EXPECT_NEAR(s.envelope[0].backed_off, 0.21 / 0.16, 1e-12);  // beats 1.53 / 1.2 = 1.275
  EXPECT_NEAR(s.envelope[1].physical, 62.0 / 63.0, 1e-12);
  EXPECT_NEAR(s.envelope[1].backed_off, 62.0 / 59.85, 1e-12);
  EXPECT_NEAR(s.envelope[2].physical, 1.0, 1e-12);
  EXPECT_NEAR(s.envelope[2].backed_off, 1.0 / 0.83, 1e-12);
  EXPECT_NEAR(s.envelope[3].physical, 1.0, 1e-12);
}

TEST(Summary, RmsPositionErrorCountsOnlySamplesWithFullPositionWeights) {
  RunRecord run = straight_run(6);
  run.samples[1].position_weight = 0.0;
  run.samples[1].x[StateIndex::p + 1] = 100.0;  // far off while the weights are off: not counted
  run.samples[2].position_weight = 0.5;
  run.samples[2].x[StateIndex::p + 1] = 100.0;
  run.samples[4].x[StateIndex::p + 1] = 4.0;  // 5 m off here
  const ScenarioSummary s = summarize(parse("name s\nduration 5\nairspeed 50\nline\n"), run);
  ASSERT_TRUE(s.rms_position_error);
  EXPECT_NEAR(*s.rms_position_error, std::sqrt((3 * 9.0 + 25.0) / 4.0), 1e-12);
}

TEST(Summary, ObstacleRatiosAndChecks) {
  const RunRecord run = straight_run(11);  // passes (100, 0, 3), (200, 0, 3), ...
  const Scenario sc = parse(
      "name s\nduration 10\nairspeed 50\nline\nobstacle 0 100 0 0 25\nobstacle 0 200 30 3 25\n"
      "check obstacle-ratio 1 0.9\ncheck obstacle-ratio 2 1.0\n");
  const ScenarioSummary s = summarize(sc, run);
  ASSERT_EQ(s.obstacle_min_ratio.size(), 2u);
  EXPECT_NEAR(s.obstacle_min_ratio[0], 3.0 / 25.0, 1e-12);
  EXPECT_NEAR(s.obstacle_min_ratio[1], 30.0 / 25.0, 1e-12);
  EXPECT_FALSE(s.checks[0].passed);
  EXPECT_TRUE(s.checks[1].passed);
  EXPECT_FALSE(s.passed);
}

TEST(Summary, FailureFiguresAltitudeLostAndTimeToWingsLevel) {
  RunRecord run = straight_run(21);
  for (PlantSample& p : run.samples) {
    // Banked 60 deg until t = 12 s; the altitude sags by 40 m between the failure and t = 15 s.
    const double bank = p.t < 12 ? 60.0 * airframe::deg : 0.0;
    p.x[StateIndex::e3 + 1] = -std::sin(bank);
    p.x[StateIndex::e3 + 2] = std::cos(bank);
    p.x[StateIndex::p + 2] = p.t <= 5 ? 0.0 : -40.0 * std::min(1.0, (p.t - 5.0) / 10.0);
  }
  const Scenario sc = parse(
      "name s\nduration 20\nairspeed 50\nline\nfailure aileron 5\n"
      "check wings-level-within 6 0.1\ncheck altitude-loss-below 30\ncheck rate-within-bound\n");
  run.steps[7].result.u[0] = 9.0;  // the bound at 7 s is 6 deg/s: commanded beyond it
  const ScenarioSummary s = summarize(sc, run);
  EXPECT_NEAR(*s.altitude_lost, 40.0, 1e-12);
  EXPECT_NEAR(*s.time_to_wings_level, 7.0, 1e-12);
  EXPECT_FALSE(s.checks[0].passed);  // 7 s > 6 s
  EXPECT_FALSE(s.checks[1].passed);  // 40 m >= 30 m
  EXPECT_FALSE(s.checks[2].passed);
  EXPECT_NEAR(s.checks[2].value, 1.5, 1e-12);
}

TEST(Summary, SolverTimesIterationsAndStatuses) {
  RunRecord run = straight_run(4);
  const std::int64_t prep[] = {1'000'000, 2'000'000, 3'000'000, 10'000'000};
  const int iterations[] = {4, 9, 5, 6};
  const int statuses[] = {0, 1, 0, 2};
  for (int i = 0; i < 4; ++i) {
    run.steps[i].result.preparation_ns = prep[i];
    run.steps[i].result.feedback_ns = prep[i] / 2;
    run.steps[i].result.qp_iterations = iterations[i];
    run.steps[i].result.status = statuses[i];
  }
  const ScenarioSummary s =
      summarize(parse("name s\nduration 3\nairspeed 50\nline\ncheck solver-success\n"), run);
  EXPECT_NEAR(s.preparation_ms.median, 2.5, 1e-12);
  EXPECT_NEAR(s.preparation_ms.max, 10.0, 1e-12);
  EXPECT_NEAR(s.feedback_ms.median, 1.25, 1e-12);
  EXPECT_NEAR(s.qp_iterations.median, 5.5, 1e-12);
  EXPECT_EQ(s.qp_iterations.max, 9.0);
  EXPECT_EQ(s.nonzero_status, 2);
  EXPECT_FALSE(s.checks[0].passed);
}

TEST(Summary, FinalChecksOnTheLastSample) {
  const RunRecord run = straight_run(5);  // ends at (200, 0, 3) flying +x
  const Scenario sc = parse(
      "name s\nduration 4\nairspeed 50\nline\ncheck final-distance 5\ncheck final-heading 0.99\n"
      "check upright-at-end 0.01\ncheck inverted 10\ncheck envelope-within 1.02\n");
  const ScenarioSummary s = summarize(sc, run);
  EXPECT_NEAR(s.checks[0].value, 3.0, 1e-12);
  EXPECT_TRUE(s.checks[0].passed);
  EXPECT_NEAR(s.checks[1].value, 1.0, 1e-12);
  EXPECT_TRUE(s.checks[2].passed);
  EXPECT_FALSE(s.checks[3].passed);  // never inverted
  EXPECT_TRUE(s.checks[4].passed);
}

TEST(Summary, EscapeRatioCheckComparesWithTheGivenBestEscape) {
  const Scenario sc = parse(
      "name s\nduration 4\nairspeed 50\nline\nobstacle 1 100 0 0 10\nbest-escape 1 2\n"
      "check escape-ratio 1 0.85\n");
  const RunRecord run = straight_run(5);
  EscapeFigure e;
  e.best = 0.6, e.controller = 0.54, e.ratio = 0.9;
  const ScenarioSummary passed = summarize(sc, run, {e});
  ASSERT_EQ(passed.checks.size(), 1u);
  EXPECT_TRUE(passed.checks[0].passed);
  EXPECT_EQ(passed.checks[0].value, 0.9);
  e.ratio = 0.8;
  EXPECT_FALSE(summarize(sc, run, {e}).checks[0].passed);
  EXPECT_FALSE(summarize(sc, run).checks[0].passed);  // no best escape computed: fails
  const nlohmann::json j = summary_object(passed);
  EXPECT_EQ(j["best_escapes"][0]["controller_over_best"].get<double>(), 0.9);
  EXPECT_NE(summary_markdown({passed}).find("## Best escapes"), std::string::npos);
}

TEST(SummaryReport, JsonIsKeyedByScenarioAndMarkdownHasOneRowEach) {
  const ScenarioSummary a =
      summarize(parse("name a\nduration 4\nairspeed 50\nline\n"), straight_run(5, "a"));
  const ScenarioSummary b =
      summarize(parse("name b\nduration 4\nairspeed 50\nline\n"), straight_run(5, "b"));
  const nlohmann::json json = nlohmann::json::parse(summary_json({a, b}));
  ASSERT_TRUE(json.contains("a"));
  ASSERT_TRUE(json.contains("b"));
  EXPECT_EQ(json["a"]["rms_position_error_m"].get<double>(), 3.0);
  EXPECT_TRUE(json["a"]["altitude_lost_after_failure_m"].is_null());
  EXPECT_EQ(json["b"]["checks"].size(), 0u);
  const std::string md = summary_markdown({a, b});
  EXPECT_NE(md.find("| `a` | test |"), std::string::npos);
  EXPECT_NE(md.find("| `b` | test |"), std::string::npos);
}

}  // namespace
}  // namespace flight
