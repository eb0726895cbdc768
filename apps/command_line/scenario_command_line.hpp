#pragma once
// The command line every scenario program shares: where the .scn files are, where the output goes,
// how long to fly; and CLI11's parse with this project's exit codes.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>

namespace flight {

struct ScenarioCommandLine {
  std::filesystem::path scenarios_dir = "sim/scenarios";
  std::filesystem::path out_dir;
  std::optional<double> duration;
};

inline void add_scenario_options(CLI::App& app, ScenarioCommandLine& options) {
  app.add_option("--scenarios-dir", options.scenarios_dir, "folder of the .scn files")->check(CLI::ExistingDirectory);
  app.add_option("--out", options.out_dir, "output folder (created)");
  app.add_option("--duration", options.duration, "fly this many seconds instead of the scenario's")
      ->check(CLI::PositiveNumber);
}

// The exit code if the program should stop here: 0 after --help, 2 for a usage error (CLI11's own
// codes are 100-127; ours is 2, as for every other tool of the project).
inline std::optional<int> parse_or_exit_code(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

}  // namespace flight
