#pragma once
// What the simulator drives: a controller that maps the measured state and the horizon's runtime
// data to a control. The horizon data map 1:1 onto the parameters of models/aircraft.ocp
// (docs/architecture.md), the generated aircraft::NodeData (node_parameters.hpp), for every node
// k = 0..N.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "airframe.hpp"
#include "scenario.hpp"

namespace flight {

inline constexpr int N = ::aircraft::Model::N;             // shooting intervals
inline constexpr double sampling = ::aircraft::Model::dt;  // s, one interval: TH / N

// The runtime parameters of one shooting node, named and sized as in models/aircraft.ocp (the
// generated aircraft::NodeData); the optional ones, absent, keep the model file's value.
struct NodeData {
  using Model = ::aircraft::NodeData;
  decltype(Model::x_ref) x_ref{};
  decltype(Model::u_ref) u_ref{};
  decltype(Model::Q) Q{};
  decltype(Model::R) R{};
  decltype(Model::Q_N) Q_N{};
  std::optional<decltype(Model::Qbeta)> Qbeta;
  std::optional<decltype(Model::W_env_l1)> W_env_l1, W_env_l2;
  std::optional<decltype(Model::W_obs_l1)> W_obs_l1, W_obs_l2;
  decltype(Model::du_max) du_max{};
  decltype(Model::obstacle_center) obstacle_center{};  // column-major 3 x NO
  decltype(Model::obstacle_radius) obstacle_radius{};
  decltype(Model::obstacle_active) obstacle_active{};  // 1 = active, 0 = ignored
  decltype(Model::wind) wind{};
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
  std::array<double, n_envelope_rows> envelope_slack{};  // node 0's soft envelope rows
  std::array<double, max_obstacles> obstacle_slack{};
};

// Node 0's slacks of the soft rows into r, the larger of each row's lower and upper slack, from
// the rows' places in the model (aircraft::SoftRowIndex). `sl` and `su` index the node's rows.
template <class Slacks>
void read_node0_slacks(const Slacks& sl, const Slacks& su, ControlResult& r) {
  for (int j = 0; j < n_envelope_rows; ++j)
    r.envelope_slack[j] = std::max(sl[SoftRowIndex::CL_max + j], su[SoftRowIndex::CL_max + j]);
  for (int j = 0; j < max_obstacles; ++j)
    r.obstacle_slack[j] = std::max(sl[SoftRowIndex::obstacle + j], su[SoftRowIndex::obstacle + j]);
}

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called once per sampling instant t with the measured state and the horizon's data.
  virtual ControlResult control(double t, const State& x, const Horizon& horizon) = 0;
};

}  // namespace flight
