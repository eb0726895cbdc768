#pragma once
// The figures of one RTI-against-converged-NMPC experiment (docs/reference.md): each run's closed-loop cost
// (stage_cost.hpp), the largest difference of the applied controls step by step, the step times,
// and Ipopt's iterations and time per solve; written as JSON and as a Markdown table.
#include <array>
#include <string>
#include <vector>

#include "ipopt_nmpc_controller.hpp"
#include "run_record.hpp"
#include "stage_cost.hpp"
#include "summary.hpp"

namespace rti_vs_nmpc {

struct Run {
  flight::RunRecord record;
  flight::ScenarioSummary summary;
  std::vector<StageCost> costs;  // one per controller step
  StageCost total;
  flight::MedianMax step_ms;  // RTI: preparation + feedback; Ipopt: the whole step (wall)
};

struct IpoptFigures {
  std::string start;  // the warm-start mode
  int steps = 0, not_converged = 0, retried = 0;
  std::string failures;  // "t: status" of every step Ipopt did not converge
  double first_iterations = 0.0, first_cpu = 0.0;  // the first step: always cold
  flight::MedianMax later_iterations, later_cpu;   // the other steps, in the start mode
};

struct Comparison {
  std::string scenario;
  double duration = 0.0;
  Run rti, ipopt;
  IpoptFigures solves;
  double cost_ratio = 0.0;             // RTI's total closed-loop cost / Ipopt's
  std::array<double, 4> max_du{};      // max over the common steps of |u_rti - u_ipopt|, per control
  std::array<double, 4> max_du_time{};  // where
};

IpoptFigures ipopt_figures(const std::vector<flight::IpoptSolveRecord>& solves, const std::string& start);
Comparison compare(const std::string& scenario, double duration, Run rti, Run ipopt, IpoptFigures solves);

std::string to_json(const Comparison& c);
std::string to_markdown(const Comparison& c);

}  // namespace rti_vs_nmpc
