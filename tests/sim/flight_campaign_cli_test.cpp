// flight_sim's campaign mode end to end on shortened runs: one JSON file per run with the draw,
// the checks and the figures; a run is reproducible from its seed alone, whatever the shard.
#include <gtest/gtest.h>

#include "flight_sim_program.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

using flight_sim_program::run;
using flight_sim_program::scenarios;

fs::path fresh_folder(const std::string& name) { return flight_sim_program::fresh_folder("campaign_" + name); }

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::string campaign(const fs::path& out, const std::string& extra) {
  return "--scenario uturn --duration 4 --runs 3 --seed 11 --scenarios-dir " + scenarios +
         " --out " + out.string() + " " + extra;
}

// The figures that depend on the draw only (not on the machine's timing).
nlohmann::json deterministic_part(const nlohmann::json& run) {
  nlohmann::json f = run["figures"];
  f.erase("step_time_ms");
  return {run["draw"], f, run["summary"]["checks"], run["summary"]["envelope"]};
}

TEST(FlightCampaignCli, WritesOneReproducibleFilePerRunWhateverTheShard) {
  const fs::path whole = fresh_folder("whole"), sharded = fresh_folder("sharded");
  ASSERT_EQ(run(campaign(whole, "")), 0);
  ASSERT_EQ(run(campaign(sharded, "--shard 1/2")), 0);
  ASSERT_EQ(run(campaign(sharded, "--shard 2/2")), 0);
  for (int seed = 11; seed <= 13; ++seed) {
    const std::string name = "uturn-" + std::to_string(seed) + ".json";
    const nlohmann::json a = read_json(whole / "runs" / name), b = read_json(sharded / "runs" / name);
    EXPECT_EQ(a["scenario"], "uturn");
    EXPECT_EQ(a["draw"]["seed"].get<int>(), seed);
    EXPECT_TRUE(a["figures"]["completes"].is_boolean());
    EXPECT_EQ(a["figures"]["step_time_ms"].size(), 8u);  // 4 s at 0.5 s
    EXPECT_GT(a["summary"]["checks"].size(), 0u);
    EXPECT_EQ(deterministic_part(a), deterministic_part(b)) << name;
  }
  EXPECT_FALSE(fs::exists(whole / "runs" / "uturn-14.json"));
  EXPECT_NE(read_json(whole / "runs" / "uturn-11.json")["draw"],
            read_json(whole / "runs" / "uturn-12.json")["draw"]);
}

TEST(FlightCampaignCli, ARunFlownAloneAlsoWritesItsTimeSeries) {
  const fs::path alone = fresh_folder("alone"), many = fresh_folder("many");
  ASSERT_EQ(run("--scenario uturn --duration 2 --runs 1 --seed 12 --scenarios-dir " + scenarios +
                " --out " + alone.string()), 0);
  std::ifstream csv(alone / "runs" / "uturn-12.csv");
  std::string header, line;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_EQ(header.rfind("t,step,sampling_instant,p_x", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 41);  // 2 s at 0.05 s, both ends
  ASSERT_EQ(run(campaign(many, "")), 0);
  EXPECT_FALSE(fs::exists(many / "runs" / "uturn-12.csv"));  // a campaign writes JSON only
}

TEST(FlightCampaignCli, BadShardsAndOptionsWithoutRunsExitWith2) {
  const fs::path out = fresh_folder("errors");
  EXPECT_EQ(run(campaign(out, "--shard 3/2")), 2);
  EXPECT_EQ(run(campaign(out, "--shard 0/2")), 2);
  EXPECT_EQ(run(campaign(out, "--shard 1-2")), 2);
  EXPECT_EQ(run("--seed 3 --scenarios-dir " + scenarios), 2);
  EXPECT_EQ(run(campaign(out, "--disturbances magic")), 2);
}

}  // namespace
