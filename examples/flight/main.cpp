// flight_sim: flies the closed-loop scenarios of docs/spec/scenarios.md and writes, per run,
// <out>/<scenario>/time_series.csv and run.json, then <out>/summary.md and summary.json.
// Figures: scripts/plot_scenario.py <out>/<scenario>.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "campaign_run.hpp"
#include "closed_loop.hpp"
#include "escape_report.hpp"
#include "hold_trim_controller.hpp"
#include "nmpc_controller.hpp"
#include "scenario_command_line.hpp"
#include "scenario_file.hpp"
#include "summary_report.hpp"
#include "time_series_csv.hpp"

namespace {

const std::vector<std::string> paper_scenarios{"uturn", "flip", "aileron-failure", "obstacles",
                                               "obstacles-late"};

const std::vector<std::string> controllers{"nmpc", "hold-trim"};

// "i/n" with 1 <= i <= n.
bool parse_shard(const std::string& text, flight::CampaignOptions& campaign) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t used_i = 0, used_n = 0;
    campaign.shard = std::stoi(text.substr(0, slash), &used_i);
    campaign.shards = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return campaign.shard >= 1 && campaign.shard <= campaign.shards;
}

// The campaign mode: every scenario's shard of runs, one JSON file each under <out>/runs.
int fly_campaigns(const std::vector<std::string>& names, const flight::ScenarioCommandLine& command_line,
                  const flight::CampaignOptions& campaign, const flight::SimulationOptions& options) {
  int flown = 0;
  for (const std::string& name : names) {
    const flight::Scenario sc = flight::load_scenario(command_line.scenarios_dir / (name + ".scn"));
    flown += flight::fly_campaign_shard(sc, campaign, options, command_line.out_dir);
  }
  fmt::print("campaign shard {}/{}: {} runs written to {}\n", campaign.shard, campaign.shards, flown,
             (command_line.out_dir / "runs").string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop flight scenarios of the aircraft NMPC (Gros, Quirynen, Diehl 2012)"};
  std::string scenario = "all";
  flight::ScenarioCommandLine command_line;
  command_line.out_dir = "out";
  std::string controller_name = "nmpc";
  int substeps = 10;
  double rel_tol = 1e-10;
  app.add_option("--scenario", scenario,
                 "uturn, flip, aileron-failure, obstacles, obstacles-late, all, or the name of any "
                 "<scenarios-dir>/<name>.scn");
  flight::add_scenario_options(app, command_line);
  app.add_option("--controller", controller_name, "nmpc (the generated aircraft solver) or hold-trim (holds the initial trim controls)")
      ->check(CLI::IsMember(controllers));
  app.add_option("--substeps", substeps, "plant samples per 0.5 s sampling period")
      ->check(CLI::Range(1, 1000));
  app.add_option("--rel-tol", rel_tol, "plant integrator tolerance (relative and absolute)")
      ->check(CLI::Range(1e-14, 1e-8));
  flight::CampaignOptions campaign;
  std::string shard = "1/1";
  auto* runs_option = app.add_option("--runs", campaign.runs,
                                     "a Monte Carlo campaign of this many runs per scenario (docs/campaigns.md)")
                          ->check(CLI::Range(1, 1000000));
  app.add_option("--seed", campaign.seed, "the campaign's first seed: run j uses seed + j")->needs(runs_option);
  app.add_option("--shard", shard, "i/n: fly the runs j with j mod n = i - 1")->needs(runs_option);
  std::vector<std::string> disturbances{"wind", "gust", "model", "noise"};
  app.add_option("--disturbances", disturbances,
                 "the drawn disturbances a campaign applies (default: all of wind gust model noise)")
      ->check(CLI::IsMember({"wind", "gust", "model", "noise"}))
      ->needs(runs_option);
  if (const auto exit_code = flight::parse_or_exit_code(app, argc, argv)) return *exit_code;
  const auto applies = [&](const char* d) {
    return std::find(disturbances.begin(), disturbances.end(), d) != disturbances.end();
  };
  campaign.apply = {applies("wind"), applies("gust"), applies("model"), applies("noise")};
  if (!parse_shard(shard, campaign)) {
    fmt::print(stderr, "flight_sim: error: --shard wants i/n with 1 <= i <= n, got '{}'\n", shard);
    return 2;
  }

  const std::vector<std::string> names =
      scenario == "all" ? paper_scenarios : std::vector<std::string>{scenario};
  try {
    if (!runs_option->empty()) {
      if (controller_name != "nmpc") throw flight::ScenarioError("flight_sim: error: campaigns fly the nmpc controller");
      flight::SimulationOptions options;
      options.plant.rel_tol = options.plant.abs_tol = rel_tol;
      options.substeps = substeps;
      options.duration = command_line.duration;
      return fly_campaigns(names, command_line, campaign, options);
    }
    std::vector<flight::ScenarioSummary> summaries;
    for (std::size_t n = 0; n < names.size(); ++n) {
      const flight::Scenario sc = flight::load_scenario(command_line.scenarios_dir / (names[n] + ".scn"));
      std::unique_ptr<flight::Controller> controller =
          controller_name == "nmpc"
              ? flight::make_nmpc_controller()
              : std::make_unique<flight::HoldTrimController>(flight::wings_level_trim(sc.airspeed).control);
      flight::SimulationOptions options;
      options.plant.rel_tol = options.plant.abs_tol = rel_tol;
      options.substeps = substeps;
      options.duration = command_line.duration;
      // One line updated in place on a terminal; a line per quarter of the run in a log.
      const bool terminal = isatty(fileno(stderr));
      int quarters_shown = 0;
      options.progress = [&](double t, double total) {
        if (terminal) {
          std::fprintf(stderr, "\r[%zu/%zu %s] t = %5.1f / %.1f s", n + 1, names.size(),
                       sc.name.c_str(), t, total);
        } else if (t >= 0.25 * (quarters_shown + 1) * total - 1e-9) {
          ++quarters_shown;
          std::fprintf(stderr, "[%zu/%zu %s] t = %5.1f / %.1f s\n", n + 1, names.size(),
                       sc.name.c_str(), t, total);
        }
      };
      const flight::RunRecord run = flight::simulate(sc, *controller, options);
      if (terminal) std::fprintf(stderr, "\n");
      const std::filesystem::path run_dir = command_line.out_dir / sc.name;
      std::filesystem::create_directories(run_dir);
      flight::write_time_series_csv(run_dir / "time_series.csv", run);
      flight::write_run_json(run_dir / "run.json", sc, run);
      flight::WindField wind = options.plant.wind;
      wind.steady = sc.wind;
      summaries.push_back(flight::summarize(sc, run, flight::escape_figures(sc, run, wind)));
      const flight::ScenarioSummary& s = summaries.back();
      fmt::print("{}: {}{} ({} of {} checks passed); {}\n", sc.name, s.passed ? "pass" : "FAIL",
                 s.diverged ? ", diverged" : "",
                 std::count_if(s.checks.begin(), s.checks.end(),
                               [](const flight::CheckResult& c) { return c.passed; }),
                 s.checks.size(), (run_dir / "time_series.csv").string());
    }
    flight::write_text(command_line.out_dir / "summary.md", flight::summary_markdown(summaries));
    flight::write_text(command_line.out_dir / "summary.json", flight::summary_json(summaries));
    fmt::print("summary: {} and {}\n", (command_line.out_dir / "summary.md").string(),
               (command_line.out_dir / "summary.json").string());
  } catch (const flight::ScenarioError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "flight_sim: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
