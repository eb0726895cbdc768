// rti_vs_nmpc: flies one scenario (default the U-turn) once with the generated RTI controller and
// once with Ipopt solving the same OCP to convergence at every step (the same runtime data, the
// same plant), and writes <out>/rti_vs_nmpc.json and .md: both closed-loop costs, the largest
// difference of the applied controls, step times and Ipopt's iterations (docs/reference.md).
// Offline: minutes (Ipopt takes seconds per step).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "closed_loop.hpp"
#include "comparison.hpp"
#include "ipopt_nmpc_controller.hpp"
#include "nmpc_controller.hpp"
#include "scenario_command_line.hpp"
#include "scenario_file.hpp"
#include "stage_cost.hpp"
#include "summary_report.hpp"

namespace {

// Passes the controller's answer through and meters the stage cost of every applied control.
class Metered final : public flight::Controller {
 public:
  Metered(flight::Controller& inner, rti_vs_nmpc::StageCostMeter& meter) : inner_(inner), meter_(meter) {}
  std::string name() const override { return inner_.name(); }
  flight::ControlResult control(double t, const flight::State& x, const flight::Horizon& horizon) override {
    const flight::ControlResult r = inner_.control(t, x, horizon);
    costs.push_back(meter_(x, r.u, horizon[0]));
    return r;
  }
  std::vector<rti_vs_nmpc::StageCost> costs;

 private:
  flight::Controller& inner_;
  rti_vs_nmpc::StageCostMeter& meter_;
};

rti_vs_nmpc::Run fly(const flight::Scenario& scenario, flight::Controller& controller,
                     const flight::SimulationOptions& options, rti_vs_nmpc::StageCostMeter& meter) {
  Metered metered(controller, meter);
  rti_vs_nmpc::Run run;
  run.record = flight::simulate(scenario, metered, options);
  run.summary = flight::summarize(scenario, run.record);
  run.costs = metered.costs;
  for (const rti_vs_nmpc::StageCost& c : run.costs) {
    run.total.tracking += c.tracking;
    run.total.soft_penalty += c.soft_penalty;
  }
  std::vector<double> ms;
  for (const flight::StepRecord& s : run.record.steps)
    ms.push_back(1e-6 * static_cast<double>(s.result.preparation_ns + s.result.feedback_ns));
  run.step_ms = flight::median_max(ms);
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The RTI controller against Ipopt solving the same OCP to convergence at every step"};
  std::string scenario = "uturn";
  flight::ScenarioCommandLine command_line;
  command_line.out_dir = "out/rti_vs_nmpc";
  std::string start = "shifted-primal";
  const std::map<std::string, flight::IpoptStart> starts{{"cold", flight::IpoptStart::cold},
                                                         {"shifted-primal", flight::IpoptStart::shifted_primal},
                                                         {"shifted-primal-dual",
                                                          flight::IpoptStart::shifted_primal_dual}};
  app.add_option("--scenario", scenario, "the name of <scenarios-dir>/<name>.scn");
  flight::add_scenario_options(app, command_line);
  app.add_option("--ipopt-start", start, "cold, shifted-primal or shifted-primal-dual: each later Ipopt solve's start")
      ->check(CLI::IsMember({"cold", "shifted-primal", "shifted-primal-dual"}));
  if (const auto exit_code = flight::parse_or_exit_code(app, argc, argv)) return *exit_code;
  try {
    const flight::Scenario sc = flight::load_scenario(command_line.scenarios_dir / (scenario + ".scn"));
    flight::SimulationOptions options;
    options.duration = command_line.duration;
    options.progress = [](double t, double total) { std::fprintf(stderr, "\r t = %5.1f / %.1f s", t, total); };
    rti_vs_nmpc::StageCostMeter meter;

    const std::unique_ptr<flight::Controller> rti = flight::make_nmpc_controller();
    rti_vs_nmpc::Run rti_run = fly(sc, *rti, options, meter);
    std::fprintf(stderr, "  RTI done\n");
    flight::IpoptNmpcController ipopt({starts.at(start)});
    rti_vs_nmpc::Run ipopt_run = fly(sc, ipopt, options, meter);
    std::fprintf(stderr, "  Ipopt done\n");

    const rti_vs_nmpc::Comparison c =
        rti_vs_nmpc::compare(sc.name, options.duration.value_or(sc.duration), std::move(rti_run),
                             std::move(ipopt_run), rti_vs_nmpc::ipopt_figures(ipopt.solves(), start));
    std::filesystem::create_directories(command_line.out_dir);
    flight::write_text(command_line.out_dir / "rti_vs_nmpc.json", rti_vs_nmpc::to_json(c));
    flight::write_text(command_line.out_dir / "rti_vs_nmpc.md", rti_vs_nmpc::to_markdown(c));
    fmt::print("{}", rti_vs_nmpc::to_markdown(c));
  } catch (const std::exception& e) {
    fmt::print(stderr, "rti_vs_nmpc: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
