#include "uturn_flight.hpp"

#include <aircraft_solver.hpp>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "aircraft_rti_policy.hpp"
#include "closed_loop.hpp"
#include "runtime_data.hpp"
#include "scenario_file.hpp"

namespace ocpgen::bench {

const UturnFlight& UturnFlight::get() {
  static const UturnFlight flight;
  return flight;
}

UturnFlight::UturnFlight() : scenario_(flight::load_scenario(OCPGEN_SCENARIOS_DIR "/uturn.scn")) {
  auto solver = std::make_unique<::aircraft::Solver>();
  flight::AircraftRtiController controller(*solver, "nmpc");
  flight::SimulationOptions options;
  options.duration = (first_point + points) * flight::sampling;
  const flight::RunRecord run = flight::simulate(scenario_, controller, options);
  if (run.diverged || run.steps.size() != static_cast<std::size_t>(first_point + points)) {
    std::fprintf(stderr, "ocpgen_bench: the U-turn did not fly to its representative points\n");
    std::exit(1);
  }
  // The runtime data again, in the same order as simulate() made it (observe, then the nodes).
  flight::RuntimeData data(scenario_);
  nodes_.resize(run.steps.size());
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const flight::StepRecord& s = run.steps[i];
    steps_.push_back({s.t, s.x, s.result.u});
    data.observe(s.t, s.x);
    for (int k = 0; k < max_nodes; ++k) nodes_[i][static_cast<std::size_t>(k)] = data.node(s.t, s.t + k * flight::sampling);
  }
}

}  // namespace ocpgen::bench
