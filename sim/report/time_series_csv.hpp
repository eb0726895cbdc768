#pragma once
// The per-run files: the CSV time series (one row per plant sample, with the control, solver data
// and slacks of the controller step being held) and run.json (the scenario's events, for plots).
#include <filesystem>

#include "run_record.hpp"
#include "scenario.hpp"

namespace flight {

void write_time_series_csv(const std::filesystem::path& file, const RunRecord& run);
void write_run_json(const std::filesystem::path& file, const Scenario& scenario,
                    const RunRecord& run);

}  // namespace flight
