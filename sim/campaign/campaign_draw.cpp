#include "campaign_draw.hpp"

#include <cmath>

#include "portable_random.hpp"

namespace flight {

namespace {
constexpr double mismatch = 0.10;  // relative half-width of the coefficients' band
}

CampaignDraw draw_campaign_run(std::uint64_t seed) {
  PortableRandom r(seed);
  CampaignDraw d;
  d.seed = seed;
  // Steady: uniform in the disc of radius 3 m/s (horizontal: a mean wind has no vertical part).
  const double speed = 3.0 * std::sqrt(r.uniform()), heading = r.uniform(0.0, 2.0 * airframe::pi);
  d.steady_wind = {speed * std::cos(heading), speed * std::sin(heading), 0.0};
  d.gust.direction = r.direction();
  d.gust.amplitude = r.uniform(0.0, 5.0);
  d.gust.start = r.uniform(1.0, 5.0);
  d.gust.length = r.uniform(1.0, 5.0);
  const auto scale = [&](double nominal) { return nominal * r.uniform(1.0 - mismatch, 1.0 + mismatch); };
  PlantModel& m = d.plant;
  m.mass = scale(m.mass);
  for (double& i : m.inertia) i = scale(i);
  m.CLa = scale(m.CLa);
  m.CD0 = scale(m.CD0);
  for (double* c : {&m.CRu, &m.CR1, &m.CR3, &m.CPu, &m.CPT, &m.CPa, &m.CYu, &m.CY1, &m.CYT})
    *c = scale(*c);
  d.noise_seed = r.bits();
  return d;
}

nlohmann::json to_json(const CampaignDraw& d) {
  const PlantModel& m = d.plant;
  const PlantModel nominal;
  const auto rel = [](double v, double n) { return v / n; };
  return {{"seed", d.seed},
          {"steady_wind_m_s", d.steady_wind},
          {"gust", {{"direction", d.gust.direction}, {"amplitude_m_s", d.gust.amplitude},
                    {"start_s", d.gust.start}, {"length_s", d.gust.length}}},
          {"plant_over_nominal",
           {{"mass", rel(m.mass, nominal.mass)},
            {"inertia", {rel(m.inertia[0], nominal.inertia[0]), rel(m.inertia[1], nominal.inertia[1]),
                         rel(m.inertia[2], nominal.inertia[2])}},
            {"CLa", rel(m.CLa, nominal.CLa)}, {"CD0", rel(m.CD0, nominal.CD0)},
            {"CRu", rel(m.CRu, nominal.CRu)}, {"CR1", rel(m.CR1, nominal.CR1)},
            {"CR3", rel(m.CR3, nominal.CR3)}, {"CPu", rel(m.CPu, nominal.CPu)},
            {"CPT", rel(m.CPT, nominal.CPT)}, {"CPa", rel(m.CPa, nominal.CPa)},
            {"CYu", rel(m.CYu, nominal.CYu)}, {"CY1", rel(m.CY1, nominal.CY1)},
            {"CYT", rel(m.CYT, nominal.CYT)}}},
          {"noise_seed", d.noise_seed}};
}

}  // namespace flight
