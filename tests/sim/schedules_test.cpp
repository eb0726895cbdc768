// The failure's shrinking rate bound, the position-weight schedule, and the per-node data the
// controller gets (events become known when they happen).
#include <gtest/gtest.h>

#include <sstream>

#include "attitude_reference.hpp"
#include "runtime_data.hpp"
#include "scenario_file.hpp"

namespace flight {
namespace {

TEST(RateBound, ShrinksLinearlyFromTheFailureToTheResidualMobility) {
  const Failure aileron{0, 8.0};
  EXPECT_EQ(rate_bound(aileron, 0.0)[0], 10.0);
  EXPECT_EQ(rate_bound(aileron, 8.0)[0], 10.0);
  EXPECT_NEAR(rate_bound(aileron, 10.5)[0], 5.0, 1e-12);   // 10 (1 - 2.5/5)
  EXPECT_NEAR(rate_bound(aileron, 12.75)[0], 0.5, 1e-12);  // reaches eps_fail at 4.75 s
  EXPECT_NEAR(rate_bound(aileron, 12.0)[0], 2.0, 1e-12);
  EXPECT_EQ(rate_bound(aileron, 30.0)[0], 0.5);
  EXPECT_EQ(rate_bound(aileron, 30.0)[1], 10.0);  // the other surfaces keep their bound
  EXPECT_EQ(rate_bound(aileron, 30.0)[2], 10.0);
  EXPECT_EQ(rate_bound(Failure{2, 0.0}, 5.0)[2], 0.5);
  EXPECT_EQ(rate_bound(std::nullopt, 30.0)[0], 10.0);
}

Scenario parse(const std::string& text) {
  std::istringstream in(text);
  return parse_scenario(in, "test.scn");
}

TEST(PositionWeights, DropAtTheRevealAndReturnLinearlyOnceTheObstaclesArePassed) {
  PositionWeightSchedule w(PositionWeightsOff{3.5, 445.0, 3.0});
  EXPECT_EQ(w.factor(3.0, 8.0), 1.0);  // before the reveal nothing is known
  State x{};
  x[StateIndex::p] = 200.0;
  w.observe(4.0, x);
  EXPECT_EQ(w.factor(4.0, 14.0), 0.0);
  x[StateIndex::p] = 450.0;
  w.observe(9.0, x);  // passes x = 445 m at t = 9 s
  EXPECT_EQ(w.factor(9.0, 9.0), 0.0);
  EXPECT_NEAR(w.factor(9.0, 10.5), 0.5, 1e-12);
  EXPECT_EQ(w.factor(9.0, 12.0), 1.0);
  x[StateIndex::p] = 600.0;
  w.observe(12.0, x);  // a later observation does not restart the restore
  EXPECT_EQ(w.factor(12.0, 12.0), 1.0);
}

TEST(RuntimeData, FailureBoundIsKnownOnlyFromTheFailureOn) {
  const Scenario s = parse(
      "name f\nduration 20\nairspeed 50\narc left 150\nfailure aileron 8\nlevel-flight 8 0\n");
  const RuntimeData data(s);
  const Horizon before = data.horizon(7.5);
  EXPECT_EQ(before[N].du_max[0], 10.0);  // node at 17.5 s: the failure is not yet known
  const Horizon after = data.horizon(8.0);
  EXPECT_EQ(after[0].du_max[0], 10.0);
  EXPECT_NEAR(after[5].du_max[0], 5.0, 1e-12);  // node at 10.5 s
  EXPECT_EQ(after[N].du_max[0], 0.5);
  EXPECT_EQ(after[N].du_max[1], 10.0);
}

TEST(RuntimeData, SideslipWeightRisesWhenTheFailureIsKnownUnlessTheFileSetsIt) {
  const std::string failing = "name f\nduration 20\nairspeed 50\narc left 150\nfailure aileron 8\n";
  const Scenario model_weight = parse(failing);
  const RuntimeData data(model_weight);
  EXPECT_FALSE(data.node(7.5, 12.0).Qbeta);  // before the failure: the model file's value
  ASSERT_TRUE(data.node(8.0, 8.0).Qbeta);
  EXPECT_EQ(*data.node(8.0, 8.0).Qbeta, failure_qbeta);
  const Scenario file_weight = parse(failing + "qbeta 2\n");
  EXPECT_EQ(*RuntimeData(file_weight).node(9.0, 9.0).Qbeta, 2.0);
}

TEST(RuntimeData, LevelFlightFreesTheHeadingAndTheSpeed) {
  const Scenario s = parse(
      "name f\nduration 20\nairspeed 50\narc left 150\nfailure aileron 8\nlevel-flight 8 0\n");
  const RuntimeData data(s);
  const NodeData circling = data.node(7.5, 12.0);
  const NodeData level = data.node(8.0, 12.0);
  const State q = nominal_Q();
  EXPECT_EQ(circling.Q, q);
  EXPECT_LT(circling.x_ref[StateIndex::e3 + 2], 0.6);  // banked into the circle
  EXPECT_EQ(level.x_ref[StateIndex::e3 + 2], 1.0);
  for (int i : {StateIndex::p, StateIndex::p + 1, StateIndex::v, StateIndex::v + 1, StateIndex::e1, StateIndex::e1 + 1, StateIndex::e2, StateIndex::e2 + 1})
    EXPECT_EQ(level.Q[i], 0.0) << "state " << i;
  for (int i : {StateIndex::p + 2, StateIndex::v + 2, StateIndex::e1 + 2, StateIndex::e2 + 2, StateIndex::e3, StateIndex::e3 + 1, StateIndex::e3 + 2,
                StateIndex::omega})
    EXPECT_EQ(level.Q[i], q[i]) << "state " << i;
  EXPECT_EQ(level.Q_N, level.Q);
  // Free speed too: the thrust setpoint's weight drops, the surface rates' weights stay.
  EXPECT_EQ(circling.R, nominal_R());
  EXPECT_EQ(level.R[3], level_flight_thrust_weight);
  EXPECT_LT(level.R[3], nominal_R()[3]);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(level.R[i], nominal_R()[i]) << "control " << i;
}

TEST(RuntimeData, NodesFollowTheReferenceAtTheirOwnTimes) {
  const Scenario s = parse("name u\nduration 25\nairspeed 50\nline 300\narc left 75 180\nline\n");
  const Horizon h = RuntimeData(s).horizon(3.0);
  for (int k = 0; k <= N; ++k)
    EXPECT_EQ(h[k].x_ref, path_reference(s.path.at(3.0 + k * sampling))) << "node " << k;
  EXPECT_EQ(h[0].R, nominal_R());
  EXPECT_FALSE(h[0].Qbeta);  // not set by the file: the model file's value stays
  EXPECT_FALSE(h[0].W_env_l1 || h[0].W_env_l2 || h[0].W_obs_l1 || h[0].W_obs_l2);
  EXPECT_EQ(h[0].obstacle_active, (std::array<double, max_obstacles>{0, 0, 0}));
}

TEST(RuntimeData, ObstaclesAppearAtTheirRevealTogetherWithTheWeightDrop) {
  const Scenario s = parse(
      "name o\nduration 20\nairspeed 50\nline\nobstacle 3.5 300 0 0 25\n"
      "obstacle 3.5 420 -20 10 25\nposition-weights-off 3.5 445 3\nqbeta 2\n"
      "envelope-slack-weights 1e4\nobstacle-slack-weights 7 8\n");
  const RuntimeData data(s);
  const NodeData early = data.node(3.0, 4.0);
  EXPECT_EQ(early.obstacle_active[0], 0.0);
  EXPECT_EQ(early.Q[StateIndex::p], 0.1);
  const NodeData revealed = data.node(3.5, 4.0);
  EXPECT_EQ(revealed.obstacle_active, (std::array<double, max_obstacles>{1, 1, 0}));
  EXPECT_EQ(revealed.obstacle_center[3], 420.0);  // column 1 of the 3 x NO matrix
  EXPECT_EQ(revealed.obstacle_center[4], -20.0);
  EXPECT_EQ(revealed.obstacle_center[5], 10.0);
  EXPECT_EQ(revealed.obstacle_radius[1], 25.0);
  EXPECT_EQ(revealed.Q[StateIndex::p], 0.0);
  EXPECT_EQ(revealed.Q[StateIndex::p + 2], 0.0);
  EXPECT_EQ(revealed.Q[StateIndex::v], 1.0);  // only the position weights drop
  ASSERT_TRUE(revealed.Qbeta);
  EXPECT_EQ(*revealed.Qbeta, 2.0);
  // The file's slack weights go to every row of their family at every node.
  ASSERT_TRUE(early.W_env_l1);
  EXPECT_EQ(*early.W_env_l1, (std::array<double, 7>{1e4, 1e4, 1e4, 1e4, 1e4, 1e4, 1e4}));
  EXPECT_FALSE(early.W_env_l2);
  ASSERT_TRUE(revealed.W_obs_l1 && revealed.W_obs_l2);
  EXPECT_EQ(*revealed.W_obs_l1, (std::array<double, max_obstacles>{7, 7, 7}));
  EXPECT_EQ(*revealed.W_obs_l2, (std::array<double, max_obstacles>{8, 8, 8}));
}

}  // namespace
}  // namespace flight
