#pragma once
// Reads a scenario data file (sim/scenarios/<name>.scn; format in docs/scenarios.md).
// Every error names its place as `file:line: error: message`.
#include <filesystem>
#include <istream>
#include <stdexcept>
#include <string>

#include "scenario.hpp"

namespace flight {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scenario parse_scenario(std::istream& in, const std::string& filename);
Scenario load_scenario(const std::filesystem::path& file);

}  // namespace flight
