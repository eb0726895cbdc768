// The adapter to a generated RTI solver, driven against a fake with the generated API: every
// horizon field reaches the parameter of its name at its node, and one RTI step runs in order.
#include "rti_controller.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runtime_data.hpp"
#include "scenario_file.hpp"

namespace flight {
namespace {

enum class FakeStatus : int { success = 0, max_iterations = 1 };

// The generated aircraft::Solver's surface as docs/architecture.md states it.
class FakeSolver {
 public:
  static constexpr int N = flight::N;
  struct Stats {
    int qp_iterations = 0;
  };
  struct Multipliers {
    std::array<std::array<double, 10>, N> sl{}, su{};
  };

  std::map<std::string, std::vector<double>> nodes[N + 1];
  std::vector<std::string> calls;
  State guess0{};
  Control control_guess0{};
  Stats stats_;
  Multipliers multipliers_;

  template <std::size_t n>
  bool store(const std::string& name, int k, const std::array<double, n>& v) {
    nodes[k][name].assign(v.begin(), v.end());
    return true;
  }
  bool set_x_ref(int k, const std::array<double, 22>& v) { return store("x_ref", k, v); }
  bool set_u_ref(int k, const std::array<double, 4>& v) { return store("u_ref", k, v); }
  bool set_Q(int k, const std::array<double, 22>& v) { return store("Q", k, v); }
  bool set_R(int k, const std::array<double, 4>& v) { return store("R", k, v); }
  bool set_Q_N(int k, const std::array<double, 22>& v) { return store("Q_N", k, v); }
  bool set_Qbeta(int k, double v) { return store("Qbeta", k, std::array<double, 1>{v}); }
  bool set_W_env_l1(int k, const std::array<double, 7>& v) { return store("W_env_l1", k, v); }
  bool set_W_env_l2(int k, const std::array<double, 7>& v) { return store("W_env_l2", k, v); }
  bool set_W_obs_l1(int k, const std::array<double, 3>& v) { return store("W_obs_l1", k, v); }
  bool set_W_obs_l2(int k, const std::array<double, 3>& v) { return store("W_obs_l2", k, v); }
  bool set_du_max(int k, const std::array<double, 3>& v) { return store("du_max", k, v); }
  bool set_obstacle_center(int k, const std::array<double, 9>& v) {
    return store("obstacle_center", k, v);
  }
  bool set_obstacle_radius(int k, const std::array<double, 3>& v) {
    return store("obstacle_radius", k, v);
  }
  bool set_obstacle_active(int k, const std::array<double, 3>& v) {
    return store("obstacle_active", k, v);
  }
  bool set_wind(int k, const std::array<double, 3>& v) { return store("wind", k, v); }
  void set_state_guess(int k, const State& x) {
    if (k == 0) guess0 = x;
  }
  void set_control_guess(int k, const Control& u) {
    if (k == 0) control_guess0 = u;
  }
  FakeStatus preparation() {
    calls.push_back("preparation");
    return FakeStatus::success;
  }
  FakeStatus feedback(const State& x0, Control& u0) {
    calls.push_back("feedback");
    u0 = {1.0, 2.0, 3.0, x0[idx::u4]};
    stats_.qp_iterations = 7;
    multipliers_.su[0][2] = 0.25;   // |V| row
    multipliers_.sl[0][8] = 0.125;  // obstacle 2
    return FakeStatus::max_iterations;
  }
  void shift() { calls.push_back("shift"); }
  const Stats& stats() const { return stats_; }
  const Multipliers& multipliers() const { return multipliers_; }
};

Scenario obstacles() {
  std::istringstream in(
      "name o\nduration 20\nairspeed 50\nline\nobstacle 0 300 0 0 25\nobstacle 0 420 -20 10 25\n"
      "qbeta 3\nwind 1 2 3\n");
  return parse_scenario(in, "o.scn");
}

TEST(RtiController, SetsEveryParameterAtEveryNodeAndRunsOneRealTimeIteration) {
  const Scenario s = obstacles();
  const Horizon h = RuntimeData(s).horizon(4.0);
  FakeSolver solver;
  RtiController<FakeSolver> c(solver, "fake");
  State x = h[0].x_ref;
  x[idx::u4] = 0.2;
  const ControlResult r = c.control(4.0, x, h);

  EXPECT_EQ(solver.calls, (std::vector<std::string>{"preparation", "feedback", "shift"}));
  for (int k = 0; k <= N; ++k) {
    auto& p = solver.nodes[k];
    EXPECT_EQ(p["x_ref"], std::vector<double>(h[k].x_ref.begin(), h[k].x_ref.end()));
    EXPECT_EQ(p["Q"], std::vector<double>(h[k].Q.begin(), h[k].Q.end()));
    EXPECT_EQ(p["Q_N"].size(), 22u);
    EXPECT_EQ(p["R"], (std::vector<double>{0.1, 0.1, 0.1, 1.0}));
    EXPECT_EQ(p["u_ref"].size(), 4u);
    EXPECT_EQ(p["Qbeta"], (std::vector<double>{3.0}));
    EXPECT_EQ(p["du_max"], (std::vector<double>{10.0, 10.0, 10.0}));
    EXPECT_EQ(p["obstacle_center"], (std::vector<double>{300, 0, 0, 420, -20, 10, 1e5, 1e5, 1e5}));
    EXPECT_EQ(p["obstacle_radius"], (std::vector<double>{25, 25, 1}));
    EXPECT_EQ(p["obstacle_active"], (std::vector<double>{1, 1, 0}));
    EXPECT_EQ(p["wind"], (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(p.count("W_env_l1"), 0u);  // not in the scenario: the model file's value stays
  }
  EXPECT_EQ(solver.guess0, x);
  EXPECT_EQ(solver.control_guess0, (Control{0, 0, 0, 0.2}));
  EXPECT_EQ(r.u, (Control{1.0, 2.0, 3.0, 0.2}));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.qp_iterations, 7);
  EXPECT_EQ(r.envelope_slack[2], 0.25);
  EXPECT_EQ(r.obstacle_slack[1], 0.125);
  EXPECT_GE(r.feedback_ns, 0);
  EXPECT_EQ(c.name(), "fake");

  solver.guess0 = {};
  c.control(4.5, x, RuntimeData(s).horizon(4.5));
  EXPECT_EQ(solver.guess0, State{});  // later steps keep the shifted iterate
}

}  // namespace
}  // namespace flight
