#include "time_series_csv.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "summary_report.hpp"

namespace flight {

namespace {

const std::array<std::string, nx> state_names{
    "p_x",  "p_y",  "p_z",  "v_x",  "v_y",     "v_z",     "e1_x",    "e1_y", "e1_z", "e2_x", "e2_y",
    "e2_z", "e3_x", "e3_y", "e3_z", "omega_1", "omega_2", "omega_3", "u1",   "u2",   "u3",   "u4"};

// Limit columns that exist for a quantity (|V| has no lower limit).
std::vector<std::pair<std::string, double>> limit_columns(Quantity q) {
  const QuantityBounds b = quantity_bounds(q);
  const std::string name = quantity_names[static_cast<int>(q)];
  std::vector<std::pair<std::string, double>> cols;
  if (std::isfinite(b.lower)) {
    cols.push_back({name + "_min", b.lower});
    cols.push_back({name + "_min_backed_off", b.lower_backed_off});
  }
  cols.push_back({name + "_max", b.upper});
  cols.push_back({name + "_max_backed_off", b.upper_backed_off});
  return cols;
}

std::string number(double v) { return fmt::format("{:.10g}", v); }

}  // namespace

void write_time_series_csv(const std::filesystem::path& file, const RunRecord& run) {
  std::vector<std::string> header{"t", "step", "sampling_instant"};
  for (const std::string& s : state_names) header.push_back(s);
  for (const char* c : {"du1_cmd", "du2_cmd", "du3_cmd", "u4ref_cmd"}) header.push_back(c);
  for (const std::string& s : state_names) header.push_back("ref_" + s);
  header.push_back("position_weight");
  header.push_back("level_flight");
  for (const char* c :
       {"du_max_1", "du_max_2", "du_max_3", "du1_applied", "du2_applied", "du3_applied"})
    header.push_back(c);
  for (int q = 0; q < n_quantities; ++q) {
    header.push_back(quantity_names[q]);
    for (const auto& [name, value] : limit_columns(static_cast<Quantity>(q)))
      header.push_back(name);
  }
  for (int i = 1; i <= n_envelope_rows; ++i) header.push_back("slack_envelope_" + std::to_string(i));
  for (int i = 1; i <= max_obstacles; ++i) header.push_back("slack_obstacle_" + std::to_string(i));
  for (const char* c : {"status", "qp_iterations", "preparation_ns", "feedback_ns"})
    header.push_back(c);

  auto out = fmt::output_file(file.string());
  out.print("{}\n", fmt::join(header, ","));
  for (const PlantSample& p : run.samples) {
    const StepRecord& step = run.steps[std::max(p.step, 0)];
    std::vector<std::string> row{number(p.t), std::to_string(p.step), p.t == step.t ? "1" : "0"};
    for (double v : p.x) row.push_back(number(v));
    for (double v : step.result.u) row.push_back(number(v));
    for (double v : p.x_ref) row.push_back(number(v));
    row.push_back(number(p.position_weight));
    row.push_back(p.level_flight ? "1" : "0");
    for (double v : p.rate_bound) row.push_back(number(v));
    for (double v : p.applied_rates) row.push_back(number(v));
    for (int q = 0; q < n_quantities; ++q) {
      row.push_back(number(p.envelope[q]));
      for (const auto& [name, value] : limit_columns(static_cast<Quantity>(q)))
        row.push_back(number(value));
    }
    for (double v : step.result.envelope_slack) row.push_back(number(v));
    for (double v : step.result.obstacle_slack) row.push_back(number(v));
    row.push_back(std::to_string(step.result.status));
    row.push_back(std::to_string(step.result.qp_iterations));
    row.push_back(std::to_string(step.result.preparation_ns));
    row.push_back(std::to_string(step.result.feedback_ns));
    out.print("{}\n", fmt::join(row, ","));
  }
}

void write_run_json(const std::filesystem::path& file, const Scenario& scenario,
                    const RunRecord& run) {
  using nlohmann::ordered_json;  // the keys in the order a reader of the file expects them
  ordered_json j{{"scenario", scenario.name},
                 {"description", scenario.description},
                 {"controller", run.controller},
                 {"duration_s", scenario.duration},
                 {"airspeed_m_s", scenario.airspeed},
                 {"trim",
                  {{"pitch_deg", run.trim.pitch / airframe::deg},
                   {"elevator_deg", run.trim.elevator},
                   {"thrust", run.trim.thrust}}}};
  j["failure"] = nullptr;
  if (scenario.failure) {
    static const std::array<const char*, 3> surfaces{"aileron", "elevator", "rudder"};
    j["failure"] = {{"surface", surfaces[scenario.failure->surface]},
                    {"index", scenario.failure->surface + 1},
                    {"time_s", scenario.failure->time}};
  }
  j["obstacles"] = ordered_json::array();
  for (const Obstacle& o : scenario.obstacles)
    j["obstacles"].push_back(
        {{"centre", o.centre}, {"radius", o.radius}, {"reveal_time_s", o.reveal_time}});
  j["diverged"] = run.diverged;
  write_text(file, j.dump(2) + "\n");
}

}  // namespace flight
