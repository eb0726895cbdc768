#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "schedules.hpp"

namespace flight {

namespace {

double upright_deviation(const State& x) {
  return std::hypot(x[StateIndex::e3], x[StateIndex::e3 + 1], x[StateIndex::e3 + 2] - 1.0);
}

double norm3(const State& x, int offset) {
  return std::hypot(x[offset], x[offset + 1], x[offset + 2]);
}

Vec3 position(const State& x) { return {x[StateIndex::p], x[StateIndex::p + 1], x[StateIndex::p + 2]}; }

CheckResult final_heading(const Check& c, const Scenario& scenario, const RunRecord& run) {
  const State& end = run.samples.back().x;
  const Vec3 ref = scenario.path.at(run.samples.back().t).velocity;
  double dot = 0.0;
  for (int i = 0; i < 3; ++i) dot += end[StateIndex::v + i] * ref[i];
  const double cosine = dot / (norm3(end, StateIndex::v) * std::hypot(ref[0], ref[1], ref[2]));
  return {c.text, cosine, c.args[0], cosine >= c.args[0],
          "cosine between the final velocity and the reference direction"};
}

CheckResult inverted(const Check& c, const RunRecord& run) {
  const double inf = std::numeric_limits<double>::infinity();
  double min_e3z = inf, min_speed = inf;
  for (const PlantSample& p : run.samples) {
    min_e3z = std::min(min_e3z, p.x[StateIndex::e3 + 2]);
    min_speed = std::min(min_speed, p.envelope[static_cast<int>(Quantity::airspeed)]);
  }
  return {c.text, min_speed, c.args[0], min_e3z < 0.0 && min_speed > c.args[0],
          "minimum airspeed, m/s (the check also needs min e3_z = " + std::to_string(min_e3z) +
              " < 0)"};
}

CheckResult rate_within_bound(const Check& c, const Scenario& scenario, const RunRecord& run) {
  const int i = scenario.failure->surface;
  double worst = 0.0;
  for (const StepRecord& step : run.steps)
    worst = std::max(worst, std::abs(step.result.u[i]) / rate_bound(scenario.failure, step.t)[i]);
  return {c.text, worst, 1.0, worst <= 1.0 + 1e-9,
          "max |commanded rate| / bound of the failed surface"};
}

CheckResult escape_ratio(const Check& c, const ScenarioSummary& s) {
  const int k = static_cast<int>(c.args[0]) - 1;
  const auto e = std::find_if(s.escapes.begin(), s.escapes.end(),
                              [k](const EscapeFigure& f) { return f.obstacle == k; });
  if (e == s.escapes.end()) return {c.text, 0.0, c.args[1], false, "the best escape was not computed"};
  return {c.text, e->ratio, c.args[1], e->ratio >= c.args[1],
          "closest approach to the centre / the best escape's (" + std::to_string(e->best) + " RO)"};
}

CheckResult evaluate(const Check& c, const Scenario& scenario, const RunRecord& run,
                     const ScenarioSummary& s) {
  const double inf = std::numeric_limits<double>::infinity();
  const State& end = run.samples.back().x;
  switch (c.kind) {
    case Check::Kind::final_distance: {
      const double d = distance_to_segment_carrier(scenario.path.segments().back(), position(end));
      return {c.text, d, c.args[0], d <= c.args[0],
              "distance from the final segment at the end, m"};
    }
    case Check::Kind::final_heading: return final_heading(c, scenario, run);
    case Check::Kind::inverted: return inverted(c, run);
    case Check::Kind::upright_at_end: {
      const double d = upright_deviation(end);
      return {c.text, d, c.args[0], d <= c.args[0], "|e3 - 1z| at the end"};
    }
    case Check::Kind::wings_level_within: {
      const double from = scenario.failure ? scenario.failure->time : 0.0;
      const double t = time_to_wings_level(run, from, c.args[1]).value_or(inf);
      return {c.text, t, c.args[0], t <= c.args[0],
              "time after the failure until |e3 - 1z| < " + std::to_string(c.args[1]) + ", s"};
    }
    case Check::Kind::altitude_loss_below: {
      const double lost = s.altitude_lost.value_or(inf);
      return {c.text, lost, c.args[0], lost < c.args[0], "altitude lost after the failure, m"};
    }
    case Check::Kind::rate_within_bound: return rate_within_bound(c, scenario, run);
    case Check::Kind::obstacle_ratio: {
      const double r = s.obstacle_min_ratio[static_cast<std::size_t>(c.args[0]) - 1];
      return {c.text, r, c.args[1], r >= c.args[1], "min |p - pO| / RO"};
    }
    case Check::Kind::envelope_within: {
      double worst = 0.0;
      for (const EnvelopeRatio& r : s.envelope) worst = std::max(worst, r.physical);
      return {c.text, worst, c.args[0], worst <= c.args[0],
              "max of the envelope quantities over their physical limits"};
    }
    case Check::Kind::escape_ratio: return escape_ratio(c, s);
    case Check::Kind::solver_success:
      return {c.text, static_cast<double>(s.nonzero_status), 0.0, s.nonzero_status == 0,
              "count of non-zero solver statuses"};
  }
  return {c.text, 0.0, 0.0, false, "unknown check"};
}

// Per quantity, the worst ratio to its physical and to its backed-off limit over the run.
std::array<EnvelopeRatio, n_quantities> envelope_maxima(const RunRecord& run) {
  std::array<EnvelopeRatio, n_quantities> worst{};
  for (int q = 0; q < n_quantities; ++q) {
    worst[q] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const PlantSample& p : run.samples) {
      const EnvelopeRatio r = envelope_ratio(static_cast<Quantity>(q), p.envelope[q]);
      worst[q].physical = std::max(worst[q].physical, r.physical);
      worst[q].backed_off = std::max(worst[q].backed_off, r.backed_off);
    }
  }
  return worst;
}

// Over the samples with the position weights fully on and the path's reference in force.
std::optional<double> rms_position_error(const RunRecord& run) {
  double sum = 0.0;
  int count = 0;
  for (const PlantSample& p : run.samples) {
    if (p.position_weight < 1.0 || p.level_flight) continue;
    for (int i = 0; i < 3; ++i) sum += std::pow(p.x[StateIndex::p + i] - p.x_ref[StateIndex::p + i], 2);
    ++count;
  }
  if (count == 0) return std::nullopt;
  return std::sqrt(sum / count);
}

double min_ratio(const RunRecord& run, const Obstacle& o) {
  double ratio = std::numeric_limits<double>::infinity();
  for (const PlantSample& p : run.samples)
    ratio = std::min(ratio, std::hypot(p.x[StateIndex::p] - o.centre[0], p.x[StateIndex::p + 1] - o.centre[1],
                                       p.x[StateIndex::p + 2] - o.centre[2]) /
                                o.radius);
  return ratio;
}

// The altitude at the failure minus the lowest altitude after it.
std::optional<double> altitude_lost(const RunRecord& run, double failure_time) {
  std::optional<double> z_fail, z_min;
  for (const PlantSample& p : run.samples) {
    if (p.t < failure_time) continue;
    if (!z_fail) z_fail = p.x[StateIndex::p + 2];
    z_min = std::min(z_min.value_or(p.x[StateIndex::p + 2]), p.x[StateIndex::p + 2]);
  }
  if (!z_fail) return std::nullopt;
  return *z_fail - *z_min;
}

void add_solver_figures(const RunRecord& run, ScenarioSummary& s) {
  std::vector<double> prep, feed, iters;
  for (const StepRecord& step : run.steps) {
    prep.push_back(step.result.preparation_ns * 1e-6);
    feed.push_back(step.result.feedback_ns * 1e-6);
    iters.push_back(step.result.qp_iterations);
    if (step.result.status != 0) ++s.nonzero_status;
    if (step.result.failed_status != 0) ++s.restarts;
  }
  s.preparation_ms = median_max(prep);
  s.feedback_ms = median_max(feed);
  s.qp_iterations = median_max(iters);
}

}  // namespace

MedianMax median_max(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return {median, values.back()};
}

std::optional<double> time_to_wings_level(const RunRecord& run, double from, double tolerance) {
  for (const PlantSample& p : run.samples)
    if (p.t >= from && upright_deviation(p.x) < tolerance) return p.t - from;
  return std::nullopt;
}

ScenarioSummary summarize(const Scenario& scenario, const RunRecord& run,
                          const std::vector<EscapeFigure>& escapes) {
  ScenarioSummary s;
  s.escapes = escapes;
  s.name = run.scenario;
  s.controller = run.controller;
  s.diverged = run.diverged;
  if (run.samples.empty()) {
    s.passed = false;
    return s;
  }
  s.time_flown = run.samples.back().t;
  s.envelope = envelope_maxima(run);
  s.rms_position_error = rms_position_error(run);
  for (const Obstacle& o : scenario.obstacles) s.obstacle_min_ratio.push_back(min_ratio(run, o));
  if (scenario.failure) {
    s.altitude_lost = altitude_lost(run, scenario.failure->time);
    s.time_to_wings_level = time_to_wings_level(run, scenario.failure->time, wings_level_tolerance);
  }
  add_solver_figures(run, s);
  s.passed = !run.diverged;
  for (const Check& c : scenario.checks) {
    s.checks.push_back(evaluate(c, scenario, run, s));
    s.passed = s.passed && s.checks.back().passed;
  }
  return s;
}

}  // namespace flight
