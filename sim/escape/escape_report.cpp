#include "escape_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flight {

namespace {

double distance_ratio(const State& x, const Obstacle& o) {
  return std::hypot(x[StateIndex::p] - o.centre[0], x[StateIndex::p + 1] - o.centre[1],
                    x[StateIndex::p + 2] - o.centre[2]) /
         o.radius;
}

}  // namespace

std::vector<EscapeFigure> escape_figures(const Scenario& scenario, const RunRecord& run,
                                         const WindField& wind, const PlantModel& model) {
  std::vector<EscapeFigure> figures;
  for (const EscapeRequest& request : scenario.escapes) {
    const Obstacle& o = scenario.obstacles[static_cast<std::size_t>(request.obstacle)];
    const auto at_reveal = std::find_if(run.samples.begin(), run.samples.end(),
                                        [&](const PlantSample& p) { return p.t >= o.reveal_time - 1e-9; });
    if (at_reveal == run.samples.end()) continue;
    EscapeProblem problem;
    problem.x0 = at_reveal->x;
    problem.t0 = at_reveal->t;
    problem.centre = o.centre;
    problem.radius = o.radius;
    problem.window = request.window;
    problem.wind = wind;
    problem.model = model;
    problem.du_max = at_reveal->rate_bound;
    const EscapeResult best = best_escape(problem);

    double controller = std::numeric_limits<double>::infinity();
    for (auto p = at_reveal; p != run.samples.end() && p->t <= problem.t0 + request.window + 1e-9; ++p)
      controller = std::min(controller, distance_ratio(p->x, o));
    figures.push_back({request.obstacle, problem.t0, best.ratio, best.replayed_ratio, controller,
                       controller / best.ratio, best.seconds});
  }
  return figures;
}

}  // namespace flight
