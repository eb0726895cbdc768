// The best escape from the obstacle scenarios' first ball (centre (300, 0, 0), R = 25 m) on the
// 50 m/s trim path: the Ipopt optimum must be at least as good as every held-rate manoeuvre
// (each surface at -10, 0 or +10 deg/s, full thrust: the search of obstacle_reach_test.cpp), and
// the plant's own adaptive integrator, flying the optimum's controls, must find the same distance
// (the NLP's RK4 is the plant's model, not an approximation of it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "best_escape.hpp"
#include "trim.hpp"

namespace flight {
namespace {

EscapeProblem from_reveal(double reveal) {
  EscapeProblem p;
  p.x0 = wings_level_trim(50.0).state;
  p.x0[StateIndex::p] = 50.0 * reveal;  // the trim flown to the reveal
  p.centre = {300.0, 0.0, 0.0};
  p.radius = 25.0;
  return p;
}

double best_held_rates(const EscapeProblem& p) {
  const int K = static_cast<int>(p.window / p.sample + 0.5);
  double best = 0.0;
  for (double aileron : {-10.0, 0.0, 10.0})
    for (double elevator : {-10.0, 0.0, 10.0})
      for (double rudder : {-10.0, 0.0, 10.0})
        best = std::max(best, flown_ratio(p, std::vector<Control>(K, {aileron, elevator, rudder, 1.0})));
  return best;
}

EscapeResult expect_optimum_beats_held_rates(double reveal) {
  const EscapeProblem p = from_reveal(reveal);
  const EscapeResult r = best_escape(p);
  const double held = best_held_rates(p);
  for (const EscapeSolve& s : r.solves)
    std::printf("reveal %.2f s, start %s (%.4f R): %s, %d iterations: %.4f R\n", reveal,
                s.start.c_str(), s.start_ratio, s.status.c_str(), s.iterations, s.ratio);
  std::printf("reveal %.2f s: best %.4f R (flown by the plant %.4f), best held rates %.4f, %.1f s\n",
              reveal, r.ratio, r.replayed_ratio, held, r.seconds);
  EXPECT_GE(r.ratio, held - 1e-3);
  EXPECT_NEAR(r.replayed_ratio, r.ratio, 2e-3);
  EXPECT_EQ(r.controls.size(), 80u);  // 4 s at 0.05 s
  for (const Control& u : r.controls) {
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(u[i]), 10.0 + 1e-9);
    EXPECT_GE(u[3], -1e-9);
    EXPECT_LE(u[3], 1.0 + 1e-9);
  }
  return r;
}

TEST(BestEscape, FromThePapersRevealBeatsEveryHeldRateManoeuvre) {
  expect_optimum_beats_held_rates(3.5);
}

TEST(BestEscape, FromTheEarlierRevealBeatsEveryHeldRateManoeuvreAndClearsTheBall) {
  EXPECT_GT(expect_optimum_beats_held_rates(3.0).ratio, 1.0);
}

}  // namespace
}  // namespace flight
