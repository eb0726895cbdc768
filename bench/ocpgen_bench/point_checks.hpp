#pragma once
// ocpgen_bench --check: that the representative points are what the benchmarks say they are.
//  - the N = 20 replay applies the controls the simulator's closed loop applied, to the bit: its
//    points are the closed loop's solver states;
//  - a step on a copy of a point's solver gives the replay's control at that step, twice, and
//    leaves the point unchanged: a copy is an independent solver;
//  - envelope rows are active in the feedback QP's solution at every point;
//  - with the advanced-step scheme, its points are that scheme's: the step's QP was solved in
//    the preparation and the predictor answered the feedback.
// Prints one line per check and returns the number of failed checks.
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "rti_phases.hpp"

namespace ocpgen::bench {

template <class Solver>
int check_points(const char* name, bool replays_the_flight, RtiVariant variant = RtiVariant::standard) {
  const auto& points = RepresentativePoints<Solver>::get(variant);
  const auto& steps = UturnFlight::get().steps();
  int failed = 0;
  const auto report = [&](bool ok, const char* what, int i) {
    if (i < 0) std::printf("%s %s: %s\n", ok ? "ok  " : "FAIL", name, what);
    else std::printf("%s %s: %s (point %d, t = %.1f s)\n", ok ? "ok  " : "FAIL", name, what, i, steps[static_cast<std::size_t>(first_point + i)].t);
    failed += !ok;
  };
  if (replays_the_flight) {
    bool same = true;
    for (std::size_t s = 0; s < steps.size(); ++s) same = same && points.replayed_control(static_cast<int>(s)) == steps[s].u;
    report(same, "the replay applies the closed loop's controls", -1);
  }
  auto work = std::make_unique<Solver>();
  std::vector<unsigned char> original(sizeof(Solver));
  for (int i = 0; i < points.size(); ++i) {
    // The point's own bytes (padding included), before and after the steps on its copies.
    std::memcpy(original.data(), &points.before(i), sizeof(Solver));
    bool repeatable = true;
    for (int run = 0; run < 2; ++run) {
      *work = points.before(i);
      typename Solver::Control u{};
      work->preparation();
      const long predictor_feedbacks = work->stats().predictor_feedbacks;
      work->feedback(points.x(i), u);
      if (run == 0 && variant == RtiVariant::advanced_step)
        report(work->stats().predictor_feedbacks > predictor_feedbacks, "the tangential predictor answered", i);
      repeatable = repeatable && u == points.replayed_control(first_point + i);
      if (run == 0) report(envelope_rows_active(*work) > 0, "envelope rows active", i);
      work->shift();
    }
    report(repeatable, "a step on a copy gives the replay's control", i);
    report(std::memcmp(original.data(), &points.before(i), sizeof(Solver)) == 0, "the point is unchanged by steps on copies", i);
  }
  return failed;
}

}  // namespace ocpgen::bench
