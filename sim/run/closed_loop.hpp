#pragma once
// The closed loop: at each sampling instant the controller gets the measured state and the
// horizon's data; the plant then flies the held control for one sampling period.
#include <functional>

#include "aircraft_plant.hpp"
#include "controller.hpp"
#include "run_record.hpp"

namespace flight {

struct SimulationOptions {
  PlantOptions plant;              // its steady wind is replaced by the scenario's
  int substeps = 10;               // plant samples per sampling period
  std::optional<double> duration;  // overrides the scenario's; at least one sampling period
  std::function<void(double t, double duration)> progress;  // called after every step
  // The state the controller (and the event logic) sees; absent: the plant's state exactly.
  std::function<State(const State& x)> measure;
};

// Starts in wings-level trim at the scenario's airspeed at the origin along +x.
RunRecord simulate(const Scenario& scenario, Controller& controller,
                   const SimulationOptions& options = {});

}  // namespace flight
