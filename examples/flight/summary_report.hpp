#pragma once
// summary.md (a Markdown table, one row per scenario, then the checks) and summary.json (one
// object per scenario, keyed by its name).
#include <filesystem>
#include <string>
#include <vector>

#include "summary.hpp"

namespace flight {

std::string summary_markdown(const std::vector<ScenarioSummary>& runs);
std::string summary_json(const std::vector<ScenarioSummary>& runs);
void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace flight
