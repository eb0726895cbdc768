#pragma once
// What the simulator drives: a controller that maps the measured state and the horizon's runtime
// data to a control. The horizon data map 1:1 onto the parameters of models/aircraft.ocp
// (docs/architecture.md), so the generated solver's adapter calls set_<name>(k, node.<name>) for
// every node k = 0..N and every field.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "airframe.hpp"
#include "scenario.hpp"

namespace flight {

inline constexpr int N = ::aircraft::Model::N;             // shooting intervals
inline constexpr double sampling = ::aircraft::Model::dt;  // s, one interval: TH / N

// The runtime parameters of one shooting node, named as in models/aircraft.ocp.
struct NodeData {
  State x_ref{};
  Control u_ref{};
  State Q{};
  Control R{};
  State Q_N{};
  std::optional<double> Qbeta;  // absent: keep the model file's value
  std::optional<std::array<double, 7>> W_env_l1, W_env_l2;
  std::optional<std::array<double, max_obstacles>> W_obs_l1, W_obs_l2;
  Vec3 du_max{};
  std::array<double, 3 * max_obstacles> obstacle_center{};  // column-major 3 x NO
  std::array<double, max_obstacles> obstacle_radius{};
  std::array<double, max_obstacles> obstacle_active{};  // 1 = active, 0 = ignored
  Vec3 wind{};
};

// Node k holds the data for time t + k * sampling.
using Horizon = std::array<NodeData, N + 1>;

struct ControlResult {
  Control u{};
  int status = 0;  // ocpgen::Status as an integer, 0 = success
  int failed_status = 0;  // non-zero: the step first failed so, and the controller restarted
  int qp_iterations = 0;
  std::int64_t preparation_ns = 0;
  std::int64_t feedback_ns = 0;
  std::array<double, 7> envelope_slack{};  // node 0's soft envelope rows
  std::array<double, max_obstacles> obstacle_slack{};
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called once per sampling instant t with the measured state and the horizon's data.
  virtual ControlResult control(double t, const State& x, const Horizon& horizon) = 0;
};

}  // namespace flight
