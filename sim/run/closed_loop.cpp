#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime_data.hpp"
#include "schedules.hpp"

namespace flight {

namespace {
bool finite(const State& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

RunRecord simulate(const Scenario& scenario, Controller& controller,
                   const SimulationOptions& options) {
  PlantOptions plant_options = options.plant;
  plant_options.wind.steady = scenario.wind;
  const AircraftPlant plant(plant_options);
  const RateBound bound = [&](double t) { return rate_bound(scenario.failure, t); };
  RuntimeData data(scenario);

  RunRecord run;
  run.scenario = scenario.name;
  run.controller = controller.name();
  run.trim = wings_level_trim(scenario.airspeed);

  const double duration = options.duration.value_or(scenario.duration);
  const int steps = std::max(1, static_cast<int>(std::lround(duration / sampling)));
  const double h = sampling / options.substeps;

  const auto sample = [&](double t, const State& x, const Control& u) {
    run.samples.push_back({t, static_cast<int>(run.steps.size()) - 1, x, data.reference(t, t),
                           data.position_weight(t, t), data.level_flight(t), bound(t),
                           applied_rates(x, u, bound(t)), envelope(x, plant_options.wind.at(t), plant_options.model)});
  };

  State x = run.trim.state;
  for (int k = 0; k < steps; ++k) {
    const double t = k * sampling;
    const State measured = options.measure ? options.measure(x) : x;
    data.observe(t, measured);
    const Horizon horizon = data.horizon(t);
    const ControlResult result = controller.control(t, measured, horizon);
    run.steps.push_back({t, measured, result});
    for (int j = 0; j < options.substeps; ++j) {
      const double tj = t + j * h;
      sample(tj, x, result.u);
      try {
        x = plant.advance(x, result.u, tj, h, bound);
      } catch (const std::runtime_error&) {  // odeint gave up: the step size collapsed
        run.diverged = true;
        return run;
      }
    }
    if (options.progress) options.progress(t + sampling, duration);
    // A diverged plant ends the run; the record up to here is still written and summarised.
    if (!finite(x)) {
      run.diverged = true;
      return run;
    }
  }
  sample(steps * sampling, x, run.steps.back().result.u);
  return run;
}

}  // namespace flight
