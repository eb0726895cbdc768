#pragma once
// What one run of a Monte Carlo campaign draws from its seed (docs/campaigns.md): a steady wind
// and a 1-cosine gust for the plant, the plant's coefficients within +-10 % of nominal (the
// controller keeps the nominal model), and the seed of the state measurement noise.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "plant_model.hpp"
#include "wind_field.hpp"

namespace flight {

struct CampaignDraw {
  std::uint64_t seed = 0;
  Vec3 steady_wind{};  // m/s, horizontal, up to 3 m/s; the controller is told it
  Gust gust{};         // random direction, peak up to 5 m/s, start and length 1-5 s
  PlantModel plant{};  // mass, inertia, CLa, CD0 and the nine moment coefficients, each +-10 %
  std::uint64_t noise_seed = 0;
};

// Every field from `seed` alone, in a fixed order.
CampaignDraw draw_campaign_run(std::uint64_t seed);

// Measurement noise, 1 sigma (docs/spec: position 0.5 m, velocity 0.2 m/s, attitude 0.5 deg per
// axis, rates 0.5 deg/s).
struct NoiseSigmas {
  double position = 0.5, velocity = 0.2, attitude_deg = 0.5, rate_deg_s = 0.5;
};

nlohmann::json to_json(const CampaignDraw& d);

}  // namespace flight
