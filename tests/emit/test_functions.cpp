#include "test_functions.hpp"

#include <memory>

#include "ad/derivatives.hpp"

namespace ocpgen::test {

using expr::Expr;
using expr::Matrix;

expr::Matrix variational_rhs(const AircraftOde& ode, const Matrix& S, const ad::SparseMatrix& J) {
  const int nx = ode.x.size(), nu = ode.u.size();
  Matrix seed(nx + nu, nx + nu);  // [Sx Su; 0 I]: the controls' own sensitivity is the identity
  for (int j = 0; j < nx + nu; ++j)
    for (int i = 0; i < nx; ++i) seed(i, j) = S(i, j);
  for (int i = 0; i < nu; ++i) seed(nx + i, nx + i) = Expr(1.0);
  return ad::multiply(J, seed);
}

TestFunctions build_test_functions(expr::Graph& g) {
  const AircraftOde a = build_aircraft_ode(g);
  const std::vector<Expr> xu = expr::vertcat({a.x, a.u}).entries();
  const ad::SparseMatrix J = ad::jacobian(a.f, xu);
  const Matrix S = Matrix::variables(g, "S", a.x.size(), a.x.size() + a.u.size());
  const emit::CppInput x{"x", a.x.entries()}, u{"u", a.u.entries()}, p{"p", a.p.entries()};

  const Expr s = g.variable("s"), t = g.variable("t");
  const std::vector<Expr> ops = {s + t, s - t, s * t, s / t, -s, pow(s, t), pow(s, 3), sqrt(s), exp(s), log(s),
                                 sin(s), cos(s), tan(s), atan(s), atan2(s, t), tanh(s), abs(s), min(s, t), max(s, t),
                                 sat(s, -0.5, 0.5), smooth_sat(s, -1.0, 2.0), lt(s, t), le(s, t), gt(s, t), ge(s, t),
                                 eq(s, t), select(lt(s, t), s * s, log(t)), Expr(1e-300) * s + 1e300};
  std::vector<Expr> grads;
  for (const Expr& e : ops) {
    const std::vector<Expr> d = ad::gradient(e, {s, t});
    grads.insert(grads.end(), d.begin(), d.end());
  }

  TestFunctions out;
  out.aircraft_jacobian_pattern = J.pattern;
  const auto fn = [](std::string name, std::vector<emit::CppInput> in, std::vector<emit::CppOutput> res) {
    return emit::CppFunction{std::move(name), std::move(in), std::move(res), "", "inline", ""};
  };
  out.functions.push_back(fn("aircraft_f", {x, u, p}, {{"f", a.f, "f, 22"}}));
  out.functions.push_back(fn("aircraft_jacobian_dense", {x, u, p}, {emit::dense_output("J", J.to_dense(), "df/d[x u], 22 x 26")}));
  out.functions.push_back(fn("aircraft_jacobian_nonzeros", {x, u, p}, {emit::nonzeros_output("J", J, "structural nonzeros")}));
  out.functions.push_back(fn("aircraft_forward", {x, u, p, {"S", S.entries()}},
                             {{"f", a.f, ""}, emit::dense_output("dS", variational_rhs(a, S, J), "22 x 26")}));
  out.functions.push_back(fn("every_op", {{"a", {s, t}}}, {{"value", ops, ""}, {"gradient", grads, ""}}));
  return out;
}

ocp::Problem aircraft_problem() {
  ocp::Problem pr;
  pr.name = "aircraft_test";
  pr.graph = std::make_shared<expr::Graph>();
  expr::Graph& g = *pr.graph;
  const AircraftOde a = build_aircraft_ode(g);
  const Expr v_max = g.variable("v_max");
  pr.states = {{"X", 22, 1, 0, "state", {}}};
  pr.controls = {{"U", 4, 1, 0, "control", {}}};
  ocp::Parameter wind;
  wind.name = "wind";
  wind.rows = 3;
  wind.default_value = {0.0, 0.0, 0.0};
  ocp::Parameter vmax;
  vmax.name = "v_max";
  vmax.offset = 3;
  vmax.default_value = {63.0};
  pr.parameters = {wind, vmax};
  pr.x = a.x.entries();
  pr.u = a.u.entries();
  pr.p = a.p.entries();
  pr.p.push_back(v_max);
  pr.ode = a.f;
  pr.stage_cost.residual = expr::vertcat({a.x, a.u}).entries();
  pr.stage_cost.weight.assign(26, Expr(0.5));
  pr.terminal_cost.residual = a.x.entries();
  pr.terminal_cost.weight.assign(22, Expr(5.0));
  pr.stage_constraints.h = {a.airspeed, a.x[21] - a.u[3]};
  pr.stage_constraints.lower = {0.0, -0.75};
  pr.stage_constraints.upper = {0.95 * v_max, 0.75};
  pr.stage_constraints.soft = {true, false};
  pr.stage_constraints.row_statements = {"airspeed", "thrust_lag"};
  pr.stage_constraints.z_lower = {0.0};
  pr.stage_constraints.z_upper = {10.0};
  pr.stage_constraints.Z_lower = {0.0};
  pr.stage_constraints.Z_upper = {100.0};
  for (int i = 18; i < 21; ++i) pr.state_bounds.push_back({i, -30.0, 30.0});
  for (int i = 0; i < 3; ++i) pr.control_bounds.push_back({i, -10.0, 10.0});
  pr.control_bounds.push_back({3, 0.0, 1.0});
  pr.discretization = {20, 10.0, ocp::Integrator::radau_iia, 2, 4, 2};
  return pr;
}

}  // namespace ocpgen::test
