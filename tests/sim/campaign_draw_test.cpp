// The campaign's draws: reproducible from the seed alone, portable, inside their bands; the
// measurement noise has the stated sigmas and keeps the attitude a rotation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "campaign_draw.hpp"
#include "measurement_noise.hpp"
#include "portable_random.hpp"
#include "trim.hpp"

namespace flight {
namespace {

// The standard fixes mt19937_64's output: the 10000th number from the default seed 5489.
TEST(PortableRandom, EngineIsTheStandardsMersenneTwister) {
  PortableRandom r(5489u);
  for (int i = 0; i < 9999; ++i) r.bits();
  EXPECT_EQ(r.bits(), 9981545732273789042ull);
}

TEST(PortableRandom, NormalHasZeroMeanAndUnitVariance) {
  PortableRandom r(7);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z, sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(CampaignDraw, TheSameSeedGivesTheSameDrawAndAnotherSeedAnother) {
  EXPECT_EQ(to_json(draw_campaign_run(42)), to_json(draw_campaign_run(42)));
  EXPECT_NE(to_json(draw_campaign_run(42)), to_json(draw_campaign_run(43)));
}

TEST(CampaignDraw, EveryFieldStaysInItsBand) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const CampaignDraw d = draw_campaign_run(seed);
    EXPECT_LE(std::hypot(d.steady_wind[0], d.steady_wind[1]), 3.0);
    EXPECT_EQ(d.steady_wind[2], 0.0);
    EXPECT_NEAR(std::hypot(d.gust.direction[0], d.gust.direction[1], d.gust.direction[2]), 1.0, 1e-12);
    EXPECT_GE(d.gust.amplitude, 0.0);
    EXPECT_LE(d.gust.amplitude, 5.0);
    for (double v : {d.gust.start, d.gust.length}) {
      EXPECT_GE(v, 1.0);
      EXPECT_LE(v, 5.0);
    }
    const nlohmann::json ratios = to_json(d)["plant_over_nominal"];
    for (const auto& [name, value] : ratios.items())
      for (double r : value.is_array() ? value.get<std::vector<double>>() : std::vector<double>{value})
        EXPECT_TRUE(r >= 0.9 && r <= 1.1) << name << " " << r << " seed " << seed;
  }
}

TEST(WindField, OneMinusCosineGustPeaksHalfWayAndVanishesOutside) {
  WindField w{{1.0, 0.0, 0.0}, Gust{{0.0, 0.0, 1.0}, 4.0, 2.0, 2.0}};
  EXPECT_EQ(w.at(1.9)[2], 0.0);
  EXPECT_NEAR(w.at(3.0)[2], 4.0, 1e-12);
  EXPECT_NEAR(w.at(2.5)[2], 2.0, 1e-12);
  EXPECT_EQ(w.at(4.1)[2], 0.0);
  EXPECT_EQ(w.at(3.0)[0], 1.0);
}

TEST(MeasurementNoise, HasTheStatedSigmasAndKeepsTheAttitudeARotation) {
  MeasurementNoise noise(3, NoiseSigmas{});
  const State x = wings_level_trim(50.0).state;
  const int n = 20000;
  double p2 = 0.0, v2 = 0.0, w2 = 0.0, angle2 = 0.0, worst_orthonormality = 0.0;
  for (int k = 0; k < n; ++k) {
    const State y = noise.measure(x);
    p2 += std::pow(y[StateIndex::p] - x[StateIndex::p], 2);
    v2 += std::pow(y[StateIndex::v + 1] - x[StateIndex::v + 1], 2);
    w2 += std::pow(y[StateIndex::omega + 2] - x[StateIndex::omega + 2], 2);
    Eigen::Matrix3d R, Rm;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) R(i, j) = x[StateIndex::e1 + 3 * j + i], Rm(i, j) = y[StateIndex::e1 + 3 * j + i];
    worst_orthonormality = std::max(worst_orthonormality, (Rm.transpose() * Rm - Eigen::Matrix3d::Identity()).norm());
    angle2 += std::pow(Eigen::AngleAxisd(R.transpose() * Rm).angle(), 2);
    EXPECT_EQ(y[StateIndex::u2], x[StateIndex::u2]);
  }
  EXPECT_NEAR(std::sqrt(p2 / n), 0.5, 0.02);
  EXPECT_NEAR(std::sqrt(v2 / n), 0.2, 0.01);
  EXPECT_NEAR(std::sqrt(w2 / n), 0.5 * airframe::deg, 0.02 * airframe::deg);
  EXPECT_NEAR(std::sqrt(angle2 / n), std::sqrt(3.0) * 0.5 * airframe::deg, 0.03 * airframe::deg);
  EXPECT_LT(worst_orthonormality, 1e-13);
}

}  // namespace
}  // namespace flight
