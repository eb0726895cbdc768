// flight_sim: flies the closed-loop scenarios of docs/spec/scenarios.md and writes, per run,
// <out>/<scenario>/time_series.csv and run.json, then <out>/summary.md and summary.json.
// Figures: scripts/plot_scenario.py <out>/<scenario>.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "campaign_command_line.hpp"
#include "campaign_run.hpp"
#include "closed_loop.hpp"
#include "escape_report.hpp"
#include "hold_trim_controller.hpp"
#include "nmpc_controller.hpp"
#include "scenario_command_line.hpp"
#include "scenario_file.hpp"
#include "stage_cost.hpp"
#include "summary_report.hpp"
#include "time_series_csv.hpp"

namespace {

const std::vector<std::string> paper_scenarios{"uturn", "flip", "aileron-failure", "obstacles",
                                               "obstacles-late"};

const std::vector<std::string> controllers{"nmpc", "hold-trim"};

const std::map<std::string, ocpgen::RtiScheme> schemes{{"standard", ocpgen::RtiScheme::standard},
                                                       {"advanced-step", ocpgen::RtiScheme::advanced_step}};

// The campaign mode: every scenario's shard of runs, one JSON file each under <out>/runs.
int fly_campaigns(const std::vector<std::string>& names, const flight::ScenarioCommandLine& command_line,
                  const flight::CampaignOptions& campaign, const flight::SimulationOptions& options,
                  const flight::RtiControllerOptions& rti) {
  int flown = 0;
  const auto make = [&] { return flight::make_nmpc_controller(rti); };
  for (const std::string& name : names) {
    const flight::Scenario sc = flight::load_scenario(command_line.scenarios_dir / (name + ".scn"));
    flown += flight::fly_campaign_shard(sc, campaign, options, command_line.out_dir, make);
  }
  fmt::print("campaign shard {}/{}: {} runs written to {}\n", campaign.shard, campaign.shards, flown,
             (command_line.out_dir / "runs").string());
  return 0;
}

// The controller's answers passed through, and the closed-loop cost of the applied controls
// summed (rti_vs_nmpc's stage-cost meter: the OCP's stage cost at the measured state against
// node 0's data), so two runs of a scenario compare by one number.
class CostMeter final : public flight::Controller {
 public:
  explicit CostMeter(flight::Controller& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  flight::ControlResult control(double t, const flight::State& x, const flight::Horizon& horizon) override {
    const flight::ControlResult r = inner_.control(t, x, horizon);
    total += meter_(x, r.u, horizon[0]).total();
    return r;
  }
  double total = 0.0;

 private:
  flight::Controller& inner_;
  rti_vs_nmpc::StageCostMeter meter_;
};

// One run of the scenario, its files written under <out>/<scenario>/, and its summary.
flight::ScenarioSummary fly_one(const flight::Scenario& sc, flight::Controller& controller,
                                flight::SimulationOptions options, const std::filesystem::path& out,
                                const std::string& position) {
  // One line updated in place on a terminal; a line per quarter of the run in a log.
  const bool terminal = isatty(fileno(stderr));
  int quarters_shown = 0;
  options.progress = [&](double t, double total) {
    if (terminal) {
      std::fprintf(stderr, "\r[%s %s] t = %5.1f / %.1f s", position.c_str(), sc.name.c_str(), t, total);
    } else if (t >= 0.25 * (quarters_shown + 1) * total - 1e-9) {
      ++quarters_shown;
      std::fprintf(stderr, "[%s %s] t = %5.1f / %.1f s\n", position.c_str(), sc.name.c_str(), t, total);
    }
  };
  CostMeter metered(controller);
  const flight::RunRecord run = flight::simulate(sc, metered, options);
  if (terminal) std::fprintf(stderr, "\n");
  const std::filesystem::path run_dir = out / sc.name;
  std::filesystem::create_directories(run_dir);
  flight::write_time_series_csv(run_dir / "time_series.csv", run);
  flight::write_run_json(run_dir / "run.json", sc, run);
  flight::WindField wind = options.plant.wind;
  wind.steady = sc.wind;
  const flight::ScenarioSummary s = flight::summarize(sc, run, flight::escape_figures(sc, run, wind));
  fmt::print("{}: {}{} ({} of {} checks passed), closed-loop cost {:.9g}; {}\n", sc.name,
             s.passed ? "pass" : "FAIL", s.diverged ? ", diverged" : "",
             std::count_if(s.checks.begin(), s.checks.end(), [](const flight::CheckResult& c) { return c.passed; }),
             s.checks.size(), metered.total, (run_dir / "time_series.csv").string());
  return s;
}

// Every scenario once with the named controller, then <out>/summary.md and summary.json.
int fly_scenarios(const std::vector<std::string>& names, const flight::ScenarioCommandLine& command_line,
                  const std::string& controller_name, const flight::SimulationOptions& options,
                  const flight::RtiControllerOptions& rti) {
  std::vector<flight::ScenarioSummary> summaries;
  for (std::size_t n = 0; n < names.size(); ++n) {
    const flight::Scenario sc = flight::load_scenario(command_line.scenarios_dir / (names[n] + ".scn"));
    std::unique_ptr<flight::Controller> controller =
        controller_name == "nmpc"
            ? flight::make_nmpc_controller(rti)
            : std::make_unique<flight::HoldTrimController>(flight::wings_level_trim(sc.airspeed).control);
    summaries.push_back(fly_one(sc, *controller, options, command_line.out_dir,
                                fmt::format("{}/{}", n + 1, names.size())));
  }
  flight::write_text(command_line.out_dir / "summary.md", flight::summary_markdown(summaries));
  flight::write_text(command_line.out_dir / "summary.json", flight::summary_json(summaries));
  fmt::print("summary: {} and {}\n", (command_line.out_dir / "summary.md").string(),
             (command_line.out_dir / "summary.json").string());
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
  std::string scheme;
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
  app.add_option("--rti-scheme", scheme,
                 "nmpc: standard (the QP in the feedback) or advanced-step (the QP in the preparation, "
                 "a tangential predictor in the feedback); default: the solver's")
      ->check(CLI::IsMember(schemes));
  flight::CampaignCommandLine campaign_line;
  flight::add_campaign_options(app, campaign_line);
  if (const auto exit_code = flight::parse_or_exit_code(app, argc, argv)) return *exit_code;
  if (!flight::finish_campaign_options(campaign_line)) {
    fmt::print(stderr, "flight_sim: error: --shard wants i/n with 1 <= i <= n, got '{}'\n",
               campaign_line.shard);
    return 2;
  }

  const std::vector<std::string> names =
      scenario == "all" ? paper_scenarios : std::vector<std::string>{scenario};
  flight::SimulationOptions options;
  options.plant.rel_tol = options.plant.abs_tol = rel_tol;
  options.substeps = substeps;
  options.duration = command_line.duration;
  flight::RtiControllerOptions rti;
  if (!scheme.empty()) rti.scheme = schemes.at(scheme);
  try {
    if (campaign_line.runs->empty()) return fly_scenarios(names, command_line, controller_name, options, rti);
    if (controller_name != "nmpc") throw flight::ScenarioError("flight_sim: error: campaigns fly the nmpc controller");
    return fly_campaigns(names, command_line, campaign_line.campaign, options, rti);
  } catch (const flight::ScenarioError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "flight_sim: error: {}\n", e.what());
    return 1;
  }
}
