#pragma once
// A seeded Monte Carlo campaign of one scenario (docs/campaigns.md): run j of `runs` has the seed
// `seed + j`, draws everything from that seed (campaign_draw.hpp), flies the generated NMPC
// against the drawn plant with measurement noise and writes one JSON file per run. Runs are split
// over shards by j mod shards, so shards run anywhere in parallel; scripts/campaign_report.py
// merges the files into the campaign report.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "campaign_draw.hpp"
#include "closed_loop.hpp"
#include "run_record.hpp"
#include "summary.hpp"

namespace flight {

// Which of the drawn disturbances a campaign applies (all by default; fewer to find which one
// makes a draw fail). The draw itself is the same either way.
struct Disturbances {
  bool wind = true;   // the steady wind
  bool gust = true;
  bool model = true;  // the plant's coefficients
  bool noise = true;  // the measurement noise
};

struct CampaignOptions {
  Disturbances apply;
  int runs = 1;
  std::uint64_t seed = 1;
  int shard = 1;   // 1..shards
  int shards = 1;
};

// One run's file: the scenario, the draw, the summary (every check) and the campaign figures.
nlohmann::json campaign_run_json(const CampaignDraw& draw, const RunRecord& run,
                                 const ScenarioSummary& summary);

// A fresh controller for each run (no state carried from one draw to the next).
using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

// Flies the shard's runs of `scenario`, writing <out>/runs/<scenario>-<seed>.json; returns the
// number of runs flown. `base` supplies the plant tolerance and the sampling of the plant.
int fly_campaign_shard(const Scenario& scenario, const CampaignOptions& campaign,
                       const SimulationOptions& base, const std::filesystem::path& out,
                       const ControllerFactory& make_controller);

}  // namespace flight
