#include "campaign_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "campaign_draw.hpp"
#include "escape_report.hpp"
#include "measurement_noise.hpp"
#include "summary_report.hpp"
#include "time_series_csv.hpp"

namespace flight {

namespace {

// The figures the campaign report aggregates, from one run.
nlohmann::json campaign_figures(const RunRecord& run, const ScenarioSummary& s) {
  double envelope_worst = 0.0;
  for (const EnvelopeRatio& r : s.envelope) envelope_worst = std::max(envelope_worst, r.physical);
  double penetration = 0.0;
  for (double r : s.obstacle_min_ratio) penetration = std::max(penetration, 1.0 - r);
  double z_min = 0.0;
  for (const PlantSample& p : run.samples) z_min = std::min(z_min, p.x[StateIndex::p + 2]);
  std::vector<double> step_ms;
  nlohmann::json statuses = nlohmann::json::array();  // [t, status] of the first few failures
  for (const StepRecord& step : run.steps) {
    step_ms.push_back(1e-6 * static_cast<double>(step.result.preparation_ns + step.result.feedback_ns));
    const int status = step.result.failed_status != 0 ? step.result.failed_status : step.result.status;
    if (status != 0 && statuses.size() < 5) statuses.push_back({step.t, status});
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const CheckResult& c : s.checks)
    if (!c.passed) failed.push_back(c.check);
  if (s.diverged) failed.push_back("diverged");
  return {{"completes", s.passed},
          {"failed_checks", failed},
          {"envelope_max_over_physical_limit", envelope_worst},
          {"obstacle_penetration_over_radius", penetration},  // 0: no ball entered
          {"altitude_lost_m", -z_min},  // below the start altitude at the lowest
          {"nonzero_statuses", s.nonzero_status},
          {"restarts_after_failure", s.restarts},
          {"first_failures", statuses},  // [t, status]: the first failed iterations, restarted or not
          {"step_time_ms", step_ms}};
}

}  // namespace

nlohmann::json campaign_run_json(const CampaignDraw& draw, const RunRecord& run,
                                 const ScenarioSummary& summary) {
  return {{"scenario", run.scenario},
          {"controller", run.controller},
          {"draw", to_json(draw)},
          {"figures", campaign_figures(run, summary)},
          {"summary", summary_object(summary)}};
}

int fly_campaign_shard(const Scenario& scenario, const CampaignOptions& campaign,
                       const SimulationOptions& base, const std::filesystem::path& out,
                       const ControllerFactory& make_controller) {
  if (campaign.runs < 1 || campaign.shards < 1 || campaign.shard < 1 || campaign.shard > campaign.shards)
    throw std::invalid_argument("campaign: needs runs >= 1 and a shard i/n with 1 <= i <= n");
  std::filesystem::create_directories(out / "runs");
  int flown = 0;
  for (int j = campaign.shard - 1; j < campaign.runs; j += campaign.shards) {
    const auto start = std::chrono::steady_clock::now();
    const CampaignDraw draw = draw_campaign_run(campaign.seed + static_cast<std::uint64_t>(j));
    const Disturbances& apply = campaign.apply;
    Scenario drawn = scenario;  // the controller is told the steady wind, not the gust
    for (int i = 0; i < 3 && apply.wind; ++i) drawn.wind[i] += draw.steady_wind[i];
    SimulationOptions options = base;
    if (apply.gust) options.plant.wind.gust = draw.gust;
    if (apply.model) options.plant.model = draw.plant;
    MeasurementNoise noise(draw.noise_seed, NoiseSigmas{});
    if (apply.noise) options.measure = [&noise](const State& x) { return noise.measure(x); };
    const auto controller = make_controller();
    const RunRecord run = simulate(drawn, *controller, options);
    WindField wind = options.plant.wind;
    wind.steady = drawn.wind;
    const ScenarioSummary summary =
        summarize(drawn, run, escape_figures(drawn, run, wind, draw.plant));
    const auto file = out / "runs" / fmt::format("{}-{}.json", scenario.name, draw.seed);
    nlohmann::json record = campaign_run_json(draw, run, summary);
    record["applied"] = {{"wind", apply.wind}, {"gust", apply.gust}, {"model", apply.model},
                         {"noise", apply.noise}};
    std::ofstream(file) << record.dump(1) << "\n";
    if (!std::filesystem::exists(file)) throw std::runtime_error("cannot write " + file.string());
    // A run flown alone (--runs 1, to look at one draw) also leaves its time series.
    if (campaign.runs == 1) write_time_series_csv(std::filesystem::path(file).replace_extension(".csv"), run);
    ++flown;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%s seed %llu] %s in %.1f s\n", scenario.name.c_str(),
                 static_cast<unsigned long long>(draw.seed), summary.passed ? "completes" : "FAILS",
                 seconds);
  }
  return flown;
}

}  // namespace flight
