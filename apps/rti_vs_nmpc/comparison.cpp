#include "comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace rti_vs_nmpc {

IpoptFigures ipopt_figures(const std::vector<flight::IpoptSolveRecord>& solves, const std::string& start) {
  IpoptFigures f;
  f.start = start;
  f.steps = static_cast<int>(solves.size());
  std::vector<double> iterations, cpu;
  for (std::size_t i = 0; i < solves.size(); ++i) {
    const flight::IpoptSolveRecord& s = solves[i];
    f.not_converged += s.converged ? 0 : 1;
    if (!s.converged) f.failures += fmt::format("{}{}: {}", f.failures.empty() ? "" : ", ", s.t, s.status);
    f.retried += s.retried ? 1 : 0;
    if (i == 0) {
      f.first_iterations = s.iterations;
      f.first_cpu = s.cpu_time;
    } else {
      iterations.push_back(s.iterations);
      cpu.push_back(s.cpu_time);
    }
  }
  f.later_iterations = flight::median_max(iterations);
  f.later_cpu = flight::median_max(cpu);
  return f;
}

Comparison compare(const std::string& scenario, double duration, Run rti, Run ipopt, IpoptFigures solves) {
  Comparison c{scenario, duration, std::move(rti), std::move(ipopt), std::move(solves), 0.0, {}, {}};
  c.cost_ratio = c.rti.total.total() / c.ipopt.total.total();
  const auto& a = c.rti.record.steps;
  const auto& b = c.ipopt.record.steps;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    for (int i = 0; i < 4; ++i) {
      const double d = std::abs(a[k].result.u[i] - b[k].result.u[i]);
      if (d > c.max_du[i]) {
        c.max_du[i] = d;
        c.max_du_time[i] = a[k].t;
      }
    }
  }
  return c;
}

namespace {

using nlohmann::ordered_json;  // the keys in the order a reader of the file expects them

ordered_json run_json(const Run& r) {
  return {{"controller", r.record.controller},
          {"steps", r.record.steps.size()},
          {"diverged", r.record.diverged},
          {"checks_passed", r.summary.passed},
          {"nonzero_status", r.summary.nonzero_status},
          {"tracking_cost", r.total.tracking},
          {"soft_penalty", r.total.soft_penalty},
          {"closed_loop_cost", r.total.total()},
          {"step_ms_median", r.step_ms.median},
          {"step_ms_max", r.step_ms.max}};
}

ordered_json ipopt_json(const IpoptFigures& s) {
  return {{"start", s.start},
          {"steps", s.steps},
          {"not_converged", s.not_converged},
          {"retried_cold", s.retried},
          {"first_iterations", s.first_iterations},
          {"first_cpu_s", s.first_cpu},
          {"later_iterations_median", s.later_iterations.median},
          {"later_iterations_max", s.later_iterations.max},
          {"later_cpu_s_median", s.later_cpu.median},
          {"later_cpu_s_max", s.later_cpu.max},
          {"failures", s.failures}};
}

}  // namespace

std::string to_json(const Comparison& c) {
  const ordered_json j{{"scenario", c.scenario},
                       {"duration", c.duration},
                       {"rti", run_json(c.rti)},
                       {"ipopt", run_json(c.ipopt)},
                       {"cost_ratio_rti_over_ipopt", c.cost_ratio},
                       {"max_abs_du", c.max_du},
                       {"max_abs_du_time", c.max_du_time},
                       {"ipopt_solves", ipopt_json(c.solves)}};
  return j.dump(2) + "\n";
}

std::string to_markdown(const Comparison& c) {
  std::string md = fmt::format("# RTI against fully converged NMPC: {} ({} s)\n\n", c.scenario, c.duration);
  md += "| controller | closed-loop cost | tracking | soft penalty | checks | statuses | step ms median / max |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const Run* r : {&c.rti, &c.ipopt}) {
    md += fmt::format("| {} | {:.6g} | {:.6g} | {:.6g} | {}{} | {} | {:.3g} / {:.3g} |\n", r->record.controller,
                      r->total.total(), r->total.tracking, r->total.soft_penalty, r->summary.passed ? "pass" : "FAIL",
                      r->record.diverged ? ", diverged" : "", r->summary.nonzero_status, r->step_ms.median,
                      r->step_ms.max);
  }
  md += fmt::format("\nRTI cost / converged cost = {:.5f} ({:+.2f} %).\n\n", c.cost_ratio, 100.0 * (c.cost_ratio - 1.0));
  md += "Largest |u_RTI - u_Ipopt| over the steps (surface rates in deg/s, thrust rate in 1/s), at time:\n\n";
  md += "| u1 | u2 | u3 | u4 |\n|---|---|---|---|\n";
  md += fmt::format("| {:.3g} (t = {} s) | {:.3g} (t = {} s) | {:.3g} (t = {} s) | {:.3g} (t = {} s) |\n\n", c.max_du[0],
                    c.max_du_time[0], c.max_du[1], c.max_du_time[1], c.max_du[2], c.max_du_time[2], c.max_du[3],
                    c.max_du_time[3]);
  const IpoptFigures& s = c.solves;
  md += fmt::format(
      "Ipopt (exact Hessian, tol 1e-10), start `{}`: first step (cold) {} iterations {:.3g} s CPU; "
      "other steps median / max {} / {} iterations, {:.3g} / {:.3g} s CPU; {} of {} steps not converged, {} "
      "retried cold{}.\n",
      s.start, s.first_iterations, s.first_cpu, s.later_iterations.median, s.later_iterations.max, s.later_cpu.median,
      s.later_cpu.max, s.not_converged, s.steps, s.retried, s.failures.empty() ? "" : " (" + s.failures + ")");
  return md;
}

}  // namespace rti_vs_nmpc
