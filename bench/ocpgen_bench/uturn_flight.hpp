#pragma once
// Where ocpgen_bench measures: the paper's U-turn (sim/scenarios/uturn.scn) flown once in closed
// loop by the simulator with the generated aircraft RTI controller (N = 20, the controller
// flight_sim flies), to the middle of the arc, where the envelope rows are active. The benchmarks
// of every horizon replay this one flight: the same measured states at the same instants, and
// each node's runtime data for any N over the same 0.5 s intervals (node k at t + k dt).
#include <array>
#include <vector>

#include "controller.hpp"
#include "scenario.hpp"

namespace ocpgen::bench {

// The representative points: steps first_point .. first_point + points - 1 of the flight (t = 7.5,
// 8.0, 8.5, 9.0 s; the arc runs from 6.0 s to 10.7 s). The test checks that envelope rows are
// active at each (tests/bench).
inline constexpr int first_point = 15;
inline constexpr int points = 4;
inline constexpr int max_nodes = 101;  // node data for horizons up to N = 100

struct FlightStep {
  double t = 0.0;
  flight::State x{};    // the measured state handed to the controller
  flight::Control u{};  // what it applied
};

class UturnFlight {
 public:
  // Flown on first use (a few hundred RTI steps' time), then shared.
  static const UturnFlight& get();

  // Steps 0 .. first_point + points - 1.
  const std::vector<FlightStep>& steps() const { return steps_; }
  // The runtime data the controller saw at step i for node k (k < max_nodes).
  const flight::NodeData& node(int i, int k) const { return nodes_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)]; }

 private:
  UturnFlight();
  flight::Scenario scenario_;
  std::vector<FlightStep> steps_;
  std::vector<std::array<flight::NodeData, max_nodes>> nodes_;
};

}  // namespace ocpgen::bench
