#include "summary_report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "json_text.hpp"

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
  md +=
      "\n## Completion checks\n\n| scenario | check | value | limit | result | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const ScenarioSummary& s : runs)
    for (const CheckResult& c : s.checks)
      md += fmt::format("| `{}` | `{}` | {} | {} | {} | {} |\n", s.name, c.check, fixed(c.value, 3),
                        fixed(c.limit, 3), c.passed ? "pass" : "**FAIL**", c.detail);
  return md;
}

std::string summary_json(const std::vector<ScenarioSummary>& runs) {
  std::string js = "{\n";
  for (std::size_t n = 0; n < runs.size(); ++n) {
    const ScenarioSummary& s = runs[n];
    js += fmt::format("  {}: {{\n", json_string(s.name));
    js += fmt::format("    \"controller\": {},\n    \"time_flown_s\": {},\n    \"diverged\": {},\n",
                      json_string(s.controller), json_number(s.time_flown),
                      s.diverged ? "true" : "false");
    js += "    \"envelope\": {";
    for (int q = 0; q < n_quantities; ++q)
      js += fmt::format(
          "{}{}: {{\"max_over_physical_limit\": {}, \"max_over_backed_off_limit\": {}}}",
          q ? ", " : "", json_string(quantity_names[q]), json_number(s.envelope[q].physical),
          json_number(s.envelope[q].backed_off));
    js += "},\n";
    js += fmt::format("    \"rms_position_error_m\": {},\n", json_number(s.rms_position_error));
    std::vector<std::string> obstacles;
    for (double r : s.obstacle_min_ratio) obstacles.push_back(json_number(r));
    js += fmt::format("    \"obstacle_min_distance_over_radius\": [{}],\n",
                      fmt::join(obstacles, ", "));
    js += fmt::format("    \"altitude_lost_after_failure_m\": {},\n", json_number(s.altitude_lost));
    js += fmt::format("    \"time_to_wings_level_after_failure_s\": {},\n",
                      json_number(s.time_to_wings_level));
    const auto mm = [](const MedianMax& m) {
      return fmt::format("{{\"median\": {}, \"max\": {}}}", json_number(m.median),
                         json_number(m.max));
    };
    js += fmt::format("    \"preparation_time_ms\": {},\n    \"feedback_time_ms\": {},\n",
                      mm(s.preparation_ms), mm(s.feedback_ms));
    js += fmt::format("    \"qp_iterations\": {},\n    \"nonzero_solver_statuses\": {},\n",
                      mm(s.qp_iterations), s.nonzero_status);
    js += "    \"checks\": [";
    for (std::size_t i = 0; i < s.checks.size(); ++i) {
      const CheckResult& c = s.checks[i];
      js += fmt::format(
          "{}\n      {{\"check\": {}, \"value\": {}, \"limit\": {}, \"passed\": {}, "
          "\"meaning\": {}}}",
          i ? "," : "", json_string(c.check), json_number(c.value), json_number(c.limit),
          c.passed ? "true" : "false", json_string(c.detail));
    }
    js += s.checks.empty() ? "],\n" : "\n    ],\n";
    js += fmt::format("    \"passed\": {}\n  }}{}\n", s.passed ? "true" : "false",
                      n + 1 < runs.size() ? "," : "");
  }
  return js + "}\n";
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace flight
