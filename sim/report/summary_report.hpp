#pragma once
// summary.md (a Markdown table, one row per scenario, then the checks) and summary.json (one
// object per scenario, keyed by its name).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "summary.hpp"

namespace flight {

std::string summary_markdown(const std::vector<ScenarioSummary>& runs);
std::string summary_json(const std::vector<ScenarioSummary>& runs);
// One run's object of summary.json (NaN and Inf become null).
nlohmann::json summary_object(const ScenarioSummary& s);
void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace flight
