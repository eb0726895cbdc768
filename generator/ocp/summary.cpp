#include "ocp/summary.hpp"

#include <fmt/format.h>

#include "ad/derivatives.hpp"
#include "expr/evaluator.hpp"
#include "ocp/dependence.hpp"

namespace ocpgen::ocp {

using expr::Expr;

const char* integrator_name(Integrator integrator) {
  switch (integrator) {
    case Integrator::explicit_rk4: return "rk4";
    case Integrator::radau_iia: return "radau";
    case Integrator::gauss_legendre: return "gauss";
  }
  return "?";
}

ConstraintCounts count_constraints(const Problem& problem, const ConstraintRows& rows) {
  DependenceAnalysis dependence(problem.x, problem.u, problem.p);
  ConstraintCounts counts;
  for (std::size_t i = 0; i < rows.h.size(); ++i) {
    if (rows.soft[i]) ++counts.soft;
    else if (dependence.affine(rows.h[i])) ++counts.linear_hard;
    else ++counts.nonlinear_hard;
  }
  return counts;
}

namespace {

std::string symbols(const std::vector<Symbol>& list) {
  std::string out;
  for (const Symbol& s : list) {
    out += out.empty() ? "" : " ";
    out += s.name;
    if (s.size() > 1) out += s.cols == 1 ? fmt::format("[{}]", s.rows) : fmt::format("[{},{}]", s.rows, s.cols);
  }
  return out.empty() ? "(none)" : out;
}

std::string symbols(const std::vector<Parameter>& list) {
  std::vector<Symbol> plain(list.begin(), list.end());
  return symbols(plain);
}

// "f by x: 22x22, 112 nonzeros (23%), 431 operations" for one Jacobian block.
std::string jacobian_line(const std::string& label, const std::vector<Expr>& f, const std::vector<Expr>& wrt) {
  if (f.empty() || wrt.empty()) return fmt::format("  {}: empty\n", label);
  ad::SparseMatrix J = ad::jacobian(f, wrt);
  int total = J.pattern.rows * J.pattern.cols;
  expr::OperationCount ops = expr::count_operations(J.values);
  return fmt::format("  {}: {}x{}, {} nonzeros ({:.0f}%), {} nodes, {} flops\n", label, J.pattern.rows,
                     J.pattern.cols, J.pattern.nnz(), 100.0 * J.pattern.nnz() / total, ops.nodes, ops.flops);
}

std::string function_line(const std::string& label, const std::vector<Expr>& f) {
  expr::OperationCount ops = expr::count_operations(f);
  return fmt::format("  {}: {} outputs, {} nodes, {} flops\n", label, f.size(), ops.nodes, ops.flops);
}

}  // namespace

std::string summarize(const Problem& problem) {
  const Discretization& d = problem.discretization;
  std::string out;
  out += fmt::format("model {}\n", problem.name);
  out += fmt::format("sizes: nx = {}, nu = {}, np = {}, N = {}\n", problem.x.size(), problem.u.size(),
                     problem.p.size(), d.N);
  out += fmt::format("states: {}\ncontrols: {}\nparameters: {}\n", symbols(problem.states), symbols(problem.controls),
                     symbols(problem.parameters));
  out += fmt::format("discretization: horizon {} s, dt {} s, integrator {}, {} stages, {} steps per interval",
                     d.horizon, d.dt(), integrator_name(d.integrator), d.stages, d.steps);
  out += d.integrator == Integrator::explicit_rk4 ? "\n" : fmt::format(", {} Newton iterations\n", d.newton_iterations);
  out += fmt::format("cost: {} stage residuals, {} terminal residuals\n", problem.stage_cost.residual.size(),
                     problem.terminal_cost.residual.size());
  for (const auto& [label, rows] : {std::pair<const char*, const ConstraintRows*>{"stage", &problem.stage_constraints},
                                    {"terminal", &problem.terminal_constraints}}) {
    ConstraintCounts c = count_constraints(problem, *rows);
    out += fmt::format("{} constraints: {} rows ({} linear hard, {} nonlinear hard, {} soft)\n", label, c.total(),
                       c.linear_hard, c.nonlinear_hard, c.soft);
  }
  out += fmt::format("bounds: {} on states, {} on controls\n", problem.state_bounds.size(), problem.control_bounds.size());

  out += "Jacobians (structural):\n";
  out += jacobian_line("ode by x", problem.ode, problem.x);
  out += jacobian_line("ode by u", problem.ode, problem.u);
  out += jacobian_line("stage residual by x", problem.stage_cost.residual, problem.x);
  out += jacobian_line("stage residual by u", problem.stage_cost.residual, problem.u);
  out += jacobian_line("terminal residual by x", problem.terminal_cost.residual, problem.x);
  out += jacobian_line("stage constraints by x", problem.stage_constraints.h, problem.x);
  out += jacobian_line("stage constraints by u", problem.stage_constraints.h, problem.u);
  out += jacobian_line("terminal constraints by x", problem.terminal_constraints.h, problem.x);
  out += "operations:\n";
  out += function_line("ode", problem.ode);
  out += function_line("stage residual", problem.stage_cost.residual);
  out += function_line("stage constraints", problem.stage_constraints.h);
  return out;
}

}  // namespace ocpgen::ocp
