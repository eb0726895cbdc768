#include "comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "json_text.hpp"

namespace rti_vs_nmpc {

using flight::json_number;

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

std::string run_json(const Run& r) {
  return fmt::format(
      "{{\"controller\": {}, \"steps\": {}, \"diverged\": {}, \"checks_passed\": {}, \"nonzero_status\": {}, "
      "\"tracking_cost\": {}, \"soft_penalty\": {}, \"closed_loop_cost\": {}, \"step_ms_median\": {}, "
      "\"step_ms_max\": {}}}",
      flight::json_string(r.record.controller), r.record.steps.size(), r.record.diverged ? "true" : "false",
      r.summary.passed ? "true" : "false", r.summary.nonzero_status, json_number(r.total.tracking),
      json_number(r.total.soft_penalty), json_number(r.total.total()), json_number(r.step_ms.median),
      json_number(r.step_ms.max));
}

std::string array_json(const std::array<double, 4>& v) {
  return fmt::format("[{}, {}, {}, {}]", json_number(v[0]), json_number(v[1]), json_number(v[2]),
                     json_number(v[3]));
}

}  // namespace

std::string to_json(const Comparison& c) {
  const IpoptFigures& s = c.solves;
  return fmt::format(
      "{{\n  \"scenario\": {},\n  \"duration\": {},\n  \"rti\": {},\n  \"ipopt\": {},\n"
      "  \"cost_ratio_rti_over_ipopt\": {},\n  \"max_abs_du\": {},\n  \"max_abs_du_time\": {},\n"
      "  \"ipopt_solves\": {{\"start\": {}, \"steps\": {}, \"not_converged\": {}, \"retried_cold\": {}, "
      "\"first_iterations\": {}, \"first_cpu_s\": {}, \"later_iterations_median\": {}, \"later_iterations_max\": {}, "
      "\"later_cpu_s_median\": {}, \"later_cpu_s_max\": {}, \"failures\": {}}}\n}}\n",
      flight::json_string(c.scenario), json_number(c.duration), run_json(c.rti), run_json(c.ipopt),
      json_number(c.cost_ratio), array_json(c.max_du), array_json(c.max_du_time), flight::json_string(s.start),
      s.steps, s.not_converged, s.retried, json_number(s.first_iterations), json_number(s.first_cpu),
      json_number(s.later_iterations.median), json_number(s.later_iterations.max),
      json_number(s.later_cpu.median), json_number(s.later_cpu.max), flight::json_string(s.failures));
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
