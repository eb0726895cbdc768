#pragma once
// flight_sim's campaign options (docs/campaigns.md): --runs, --seed, --shard i/n, --disturbances.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "campaign_run.hpp"

namespace flight {

struct CampaignCommandLine {
  CampaignOptions campaign;
  std::string shard = "1/1";
  std::vector<std::string> disturbances{"wind", "gust", "model", "noise"};
  CLI::Option* runs = nullptr;  // given: campaign mode
};

inline void add_campaign_options(CLI::App& app, CampaignCommandLine& c) {
  c.runs = app.add_option("--runs", c.campaign.runs,
                          "a Monte Carlo campaign of this many runs per scenario (docs/campaigns.md)")
               ->check(CLI::Range(1, 1000000));
  app.add_option("--seed", c.campaign.seed, "the campaign's first seed: run j uses seed + j")->needs(c.runs);
  app.add_option("--shard", c.shard, "i/n: fly the runs j with j mod n = i - 1")->needs(c.runs);
  app.add_option("--disturbances", c.disturbances,
                 "the drawn disturbances a campaign applies (default: all of wind gust model noise)")
      ->check(CLI::IsMember({"wind", "gust", "model", "noise"}))
      ->needs(c.runs);
}

// After parsing: the shard "i/n" (1 <= i <= n) and the disturbances into c.campaign; false for a
// malformed shard.
inline bool finish_campaign_options(CampaignCommandLine& c) {
  const auto applies = [&](const char* d) {
    return std::find(c.disturbances.begin(), c.disturbances.end(), d) != c.disturbances.end();
  };
  c.campaign.apply = {applies("wind"), applies("gust"), applies("model"), applies("noise")};
  const std::size_t slash = c.shard.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t used_i = 0, used_n = 0;
    c.campaign.shard = std::stoi(c.shard.substr(0, slash), &used_i);
    c.campaign.shards = std::stoi(c.shard.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != c.shard.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return c.campaign.shard >= 1 && c.campaign.shard <= c.campaign.shards;
}

}  // namespace flight
