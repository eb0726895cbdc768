// Scenario files: the four shipped ones load; mistakes are reported with file and line.
#include "scenario_file.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace flight {
namespace {

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_scenario(in, "bad.scn");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

const std::string header = "name x\nduration 10\nairspeed 50\n";  // lines 1-3

TEST(ScenarioFile, TheFiveScenariosLoad) {
  for (const std::string name : {"uturn", "flip", "aileron-failure", "obstacles", "obstacles-late"}) {
    const Scenario s =
        load_scenario(std::string(OCPGEN_SOURCE_DIR) + "/sim/scenarios/" + name + ".scn");
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.description.empty());
    EXPECT_FALSE(s.checks.empty());
  }
}

TEST(ScenarioFile, ReadsEveryKeyword) {
  std::istringstream in(header +
                        "speed 40 # reference speed from here on\n"
                        "line 200\narc right 100 90\narc down 80\n"
                        "failure rudder 4\nlevel-flight 4 -10\nobstacle 1 2 3 4 5\n"
                        "position-weights-off 1 100 2\nwind 1 2 3\nqbeta 0.5\n"
                        "envelope-slack-weights 1e4 5\nobstacle-slack-weights 300\n"
                        "check obstacle-ratio 1 0.9\ncheck rate-within-bound\n");
  const Scenario s = parse_scenario(in, "all.scn");
  ASSERT_EQ(s.path.segments().size(), 3u);
  EXPECT_EQ(s.path.segments()[0].speed, 40.0);
  EXPECT_NEAR(s.path.segments()[1].centre[1], -100.0, 1e-9);  // right of +x is -y
  EXPECT_EQ(s.failure->surface, 2);
  EXPECT_EQ(s.level_flight->altitude, -10.0);
  EXPECT_EQ(s.obstacles[0].radius, 5.0);
  EXPECT_EQ(s.position_weights_off->restore_duration, 2.0);
  EXPECT_EQ(s.wind[2], 3.0);
  EXPECT_EQ(*s.qbeta, 0.5);
  EXPECT_EQ(s.envelope_slack.l1, 1e4);
  EXPECT_EQ(s.envelope_slack.l2, 5.0);
  EXPECT_EQ(s.obstacle_slack.l1, 300.0);
  EXPECT_FALSE(s.obstacle_slack.l2);  // not given: the model file's value stays
  ASSERT_EQ(s.checks.size(), 2u);
  EXPECT_EQ(s.checks[0].kind, Check::Kind::obstacle_ratio);
  EXPECT_EQ(s.checks[0].text, "obstacle-ratio 1 0.9");
}

TEST(ScenarioFile, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of(header + "line 100\nbanana 3\n"),
            "bad.scn:5: error: unknown keyword 'banana'");
  EXPECT_EQ(error_of("name x\nduration ten\n"),
            "bad.scn:2: error: 'ten' is not a number (argument 1 of 'duration')");
  EXPECT_EQ(error_of("name x\nduration -3\n"),
            "bad.scn:2: error: 'duration' needs a positive value, got -3");
  EXPECT_EQ(error_of(header + "line 1 2\n"),
            "bad.scn:4: error: 'line' takes 0 to 1 argument(s), got 2");
  EXPECT_EQ(error_of(header + "line\nline 100\n"),
            "bad.scn:5: error: no segment can follow the open-ended segment of line 4");
  EXPECT_EQ(error_of(header + "arc sideways 50 90\n"),
            "bad.scn:4: error: arc direction must be left, right, up or down, got 'sideways'");
  EXPECT_EQ(error_of(header + "line\nfailure flap 3\n"),
            "bad.scn:5: error: failed surface must be aileron, elevator or rudder, got 'flap'");
  EXPECT_EQ(error_of(header + "duration 5\n"), "bad.scn:4: error: 'duration' given twice");
  EXPECT_EQ(error_of(header + "line\nenvelope-slack-weights 1 2 3\n"),
            "bad.scn:5: error: 'envelope-slack-weights' takes 1 to 2 argument(s), got 3");
  EXPECT_EQ(error_of(header + "line\nobstacle-slack-weights -1\n"),
            "bad.scn:5: error: 'obstacle-slack-weights' needs a non-negative value, got -1");
  EXPECT_EQ(error_of(header + "line\ncheck obstacle-ratio 1 1\n"),
            "bad.scn:5: error: check obstacle-ratio: no obstacle number 1 (declare obstacles "
            "before their checks)");
  EXPECT_EQ(error_of(header + "line\ncheck final-distance\n"),
            "bad.scn:5: error: check 'final-distance' takes 1 argument(s), got 0");
  EXPECT_EQ(error_of(header + "line\ncheck flies-well 1\n"),
            "bad.scn:5: error: unknown check 'flies-well'");
  EXPECT_EQ(error_of(header + "line\ncheck rate-within-bound\n"),
            "bad.scn:5: error: check rate-within-bound needs a 'failure' line before it");
  EXPECT_EQ(error_of(header + "line\nobstacle 0 0 0 0 1\nobstacle 0 0 0 0 1\n"
                              "obstacle 0 0 0 0 1\nobstacle 0 0 0 0 1\n"),
            "bad.scn:8: error: at most 3 obstacles (the solver's NO)");
  EXPECT_EQ(error_of(header + "line\nobstacle 1 0 0 0 5\ncheck escape-ratio 1 0.8\n"),
            "bad.scn:6: error: check escape-ratio needs a 'best-escape 1' line before it");
  EXPECT_EQ(error_of(header + "line\nbest-escape 1 4\n"),
            "bad.scn:5: error: best-escape: no obstacle number 1 (declare obstacles before their "
            "checks)");
}

TEST(ScenarioFile, BestEscapeAndItsCheckReferToAnObstacle) {
  std::istringstream in(header + "line\nobstacle 1 0 0 0 5\nobstacle 2 9 0 0 5\nbest-escape 2 3.5\n"
                        "check escape-ratio 2 0.8\n");
  const Scenario s = parse_scenario(in, "ok.scn");
  ASSERT_EQ(s.escapes.size(), 1u);
  EXPECT_EQ(s.escapes[0].obstacle, 1);
  EXPECT_EQ(s.escapes[0].window, 3.5);
  ASSERT_EQ(s.checks.size(), 1u);
  EXPECT_EQ(s.checks[0].kind, Check::Kind::escape_ratio);
}

TEST(ScenarioFile, ReportsWhatIsMissingAtTheLastLine) {
  EXPECT_EQ(error_of("duration 10\nairspeed 50\nline\n"), "bad.scn:3: error: missing 'name'");
  EXPECT_EQ(error_of("name x\nairspeed 50\nline\n"), "bad.scn:3: error: missing 'duration'");
  EXPECT_EQ(error_of(header + "\n# only a comment\n"),
            "bad.scn:5: error: the reference needs at least one 'line' or 'arc'");
  EXPECT_EQ(error_of(""), "bad.scn:1: error: missing 'name'");
}

TEST(ScenarioFile, ReportsAnUndefinedTurnPlaneAtTheArcsLine) {
  EXPECT_EQ(error_of(header + "arc up 50 90\narc left 50 90\n"),
            "bad.scn:5: error: a left/right turn needs a non-vertical heading");
}

TEST(ScenarioFile, ReportsAMissingFile) {
  EXPECT_THROW(load_scenario("/nonexistent/x.scn"), ScenarioError);
}

}  // namespace
}  // namespace flight
