#pragma once
// The summary row of docs/spec/scenarios.md for one run, and its completion checks.
#include <optional>
#include <string>
#include <vector>

#include "run_record.hpp"
#include "scenario.hpp"

namespace flight {

struct CheckResult {
  std::string check;  // as written in the scenario file
  double value;       // the measured figure
  double limit;       // what it is compared with
  bool passed;
  std::string detail;  // what the value is, in words
};

struct MedianMax {
  double median = 0.0;
  double max = 0.0;
};

// The controller's closest approach to a ball against the best escape the plant could fly from
// the reveal state (best_escape.hpp), both as min |p - pO| / RO.
struct EscapeFigure {
  int obstacle = 0;           // 0-based
  double reveal_time = 0.0;   // s
  double best = 0.0;          // the optimum over the starts (the NLP's own integrator)
  double flown_by_plant = 0.0;  // the optimum's controls flown by the plant
  double controller = 0.0;    // the closed loop's minimum over the same window
  double ratio = 0.0;         // controller / best
  double seconds = 0.0;       // wall time of the solves
};

struct ScenarioSummary {
  std::string name;
  std::string controller;
  double time_flown = 0.0;  // s
  bool diverged = false;
  std::array<EnvelopeRatio, n_quantities> envelope{};  // max over the run, per Quantity
  std::optional<double> rms_position_error;            // over samples with full position weights
  std::vector<double> obstacle_min_ratio;              // min |p - pO_k| / RO_k, per obstacle
  std::vector<EscapeFigure> escapes;                   // one per EscapeRequest of the scenario
  std::optional<double> altitude_lost;                 // after the failure, m
  std::optional<double> time_to_wings_level;           // |e3 - 1z| < 0.1 after the failure, s
  MedianMax preparation_ms, feedback_ms, qp_iterations;
  int nonzero_status = 0;
  int restarts = 0;  // steps whose first iteration failed and the controller restarted
  std::vector<CheckResult> checks;
  bool passed = true;  // every check passed and the run did not diverge
};

inline constexpr double wings_level_tolerance = 0.1;  // on |e3 - 1z| (docs/scenarios.md)

// `escapes`: the best escapes the scenario asks for (escape_report.hpp computes them).
ScenarioSummary summarize(const Scenario& scenario, const RunRecord& run,
                          const std::vector<EscapeFigure>& escapes = {});

// First time after `from` at which |e3 - 1z| < tolerance, measured from `from`.
std::optional<double> time_to_wings_level(const RunRecord& run, double from, double tolerance);

MedianMax median_max(std::vector<double> values);

}  // namespace flight
