#include "summary_report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>


namespace flight {

namespace {

std::string fixed(const std::optional<double>& v, int digits) {
  return v && std::isfinite(*v) ? fmt::format("{:.{}f}", *v, digits) : std::string("-");
}

std::string ratios(const EnvelopeRatio& r) {
  return fmt::format("{:.3f} / {:.3f}", r.physical, r.backed_off);
}

std::string median_max_text(const MedianMax& m, int digits) {
  return fmt::format("{:.{}f} / {:.{}f}", m.median, digits, m.max, digits);
}

// The controller's closest approach against the plant's best escape, where a scenario asks.
std::string escapes_markdown(const std::vector<ScenarioSummary>& runs) {
  std::string md;
  for (const ScenarioSummary& s : runs)
    for (const EscapeFigure& e : s.escapes)
      md += fmt::format("| `{}` | {} | {:.2f} | {:.3f} | {:.3f} ({:.3f}) | {:.3f} | {:.0f} |\n", s.name,
                        e.obstacle + 1, e.reveal_time, e.controller, e.best, e.flown_by_plant,
                        e.ratio, e.seconds);
  if (md.empty()) return md;
  return "\n## Best escapes\n\nThe plant's best escape from the ball over the window after its "
         "reveal (min \\|p-pO\\|/RO; an Ipopt optimal control problem on the plant's model, "
         "several starts; in brackets its controls flown by the plant's own integrator), against "
         "the controller's closest approach over the same window.\n\n"
         "| scenario | ball | reveal (s) | controller | best escape (flown) | controller / best | "
         "solve (s) |\n|---|---|---|---|---|---|---|\n" +
         md;
}

}  // namespace

std::string summary_markdown(const std::vector<ScenarioSummary>& runs) {
  std::string md = "# Closed-loop scenarios: summary\n\n";
  md +=
      "Envelope columns: max over the run of the quantity over its physical limit / over its "
      "backed-off limit (above 1 = exceeded). Times per step: median / max.\n\n";
  md +=
      "| scenario | controller | flown (s) | CL | e3'F | TR | \\|V\\| | RMS pos. err. (m) | "
      "min \\|p-pO\\|/RO | alt. lost (m) | to wings level (s) | preparation (ms) | "
      "feedback (ms) | QP iterations | non-zero statuses | checks |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioSummary& s : runs) {
    std::vector<std::string> obstacles;
    for (double r : s.obstacle_min_ratio) obstacles.push_back(fmt::format("{:.3f}", r));
    md += fmt::format(
        "| `{}` | {} | {:.1f}{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} "
        "|\n",
        s.name, s.controller, s.time_flown, s.diverged ? " (diverged)" : "",
        ratios(s.envelope[static_cast<int>(Quantity::CL)]),
        ratios(s.envelope[static_cast<int>(Quantity::e3F)]),
        ratios(s.envelope[static_cast<int>(Quantity::TR)]),
        ratios(s.envelope[static_cast<int>(Quantity::airspeed)]), fixed(s.rms_position_error, 2),
        obstacles.empty() ? std::string("-") : fmt::format("{}", fmt::join(obstacles, ", ")),
        fixed(s.altitude_lost, 1), fixed(s.time_to_wings_level, 1),
        median_max_text(s.preparation_ms, 3), median_max_text(s.feedback_ms, 3),
        median_max_text(s.qp_iterations, 0), s.nonzero_status, s.passed ? "pass" : "**FAIL**");
  }
  md += escapes_markdown(runs);
  md +=
      "\n## Completion checks\n\n| scenario | check | value | limit | result | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const ScenarioSummary& s : runs)
    for (const CheckResult& c : s.checks)
      md += fmt::format("| `{}` | `{}` | {} | {} | {} | {} |\n", s.name, c.check, fixed(c.value, 3),
                        fixed(c.limit, 3), c.passed ? "pass" : "**FAIL**", c.detail);
  return md;
}

nlohmann::json summary_object(const ScenarioSummary& s) {
  using nlohmann::json;
  const auto number = [](const std::optional<double>& v) {
    return v && std::isfinite(*v) ? json(*v) : json(nullptr);
  };
  const auto mm = [](const MedianMax& m) { return json{{"median", m.median}, {"max", m.max}}; };
  json j;
  j["controller"] = s.controller;
  j["time_flown_s"] = s.time_flown;
  j["diverged"] = s.diverged;
  for (int q = 0; q < n_quantities; ++q)
    j["envelope"][quantity_names[q]] = {
        {"max_over_physical_limit", number(s.envelope[q].physical)},
        {"max_over_backed_off_limit", number(s.envelope[q].backed_off)}};
  j["rms_position_error_m"] = number(s.rms_position_error);
  j["obstacle_min_distance_over_radius"] = json::array();
  for (double r : s.obstacle_min_ratio) j["obstacle_min_distance_over_radius"].push_back(number(r));
  j["best_escapes"] = json::array();
  for (const EscapeFigure& e : s.escapes)
    j["best_escapes"].push_back({{"obstacle", e.obstacle + 1},
                                 {"reveal_time_s", e.reveal_time},
                                 {"best_min_distance_over_radius", e.best},
                                 {"best_flown_by_plant", e.flown_by_plant},
                                 {"controller_min_distance_over_radius", e.controller},
                                 {"controller_over_best", e.ratio},
                                 {"solve_time_s", e.seconds}});
  j["altitude_lost_after_failure_m"] = number(s.altitude_lost);
  j["time_to_wings_level_after_failure_s"] = number(s.time_to_wings_level);
  j["preparation_time_ms"] = mm(s.preparation_ms);
  j["feedback_time_ms"] = mm(s.feedback_ms);
  j["qp_iterations"] = mm(s.qp_iterations);
  j["nonzero_solver_statuses"] = s.nonzero_status;
  j["solver_restarts_after_failure"] = s.restarts;
  j["checks"] = json::array();
  for (const CheckResult& c : s.checks)
    j["checks"].push_back({{"check", c.check}, {"value", number(c.value)}, {"limit", number(c.limit)},
                           {"passed", c.passed}, {"meaning", c.detail}});
  j["passed"] = s.passed;
  return j;
}

std::string summary_json(const std::vector<ScenarioSummary>& runs) {
  nlohmann::json j = nlohmann::json::object();
  for (const ScenarioSummary& s : runs) j[s.name] = summary_object(s);
  return j.dump(2) + "\n";
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace flight
