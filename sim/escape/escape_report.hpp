#pragma once
// The best escapes a scenario asks for (its `best-escape` lines), each from the plant's state at
// the ball's reveal in the finished run, set against the controller's closest approach.
#include <vector>

#include "best_escape.hpp"
#include "run_record.hpp"
#include "scenario.hpp"
#include "summary.hpp"

namespace flight {

// `wind` and `model`: the plant's, as flown in `run`. A run that ended before a reveal gets no
// figure for that ball.
std::vector<EscapeFigure> escape_figures(const Scenario& scenario, const RunRecord& run,
                                         const WindField& wind, const PlantModel& model = {});

}  // namespace flight
