#pragma once
// The aircraft ODE right-hand side of docs/spec/aircraft-model.md (Gros, Quirynen, Diehl, CDC
// 2012, with the spec's deviations 1-5), written with the graph's C++ API. The force model uses the
// Gram-Schmidt projection of R (the spec's last section): V_E, alpha, beta and the lift and thrust
// directions come from orthonormalised axes; the kinematics R' = R Omega use the raw axes.
#include <vector>

#include "expr/graph.hpp"
#include "expr/matrix.hpp"

namespace ocpgen::test {

struct AircraftOde {
  expr::Matrix x;           // 22: p, v, e1, e2, e3, omega, u1..u4
  expr::Matrix u;           // 4: du1, du2, du3, u4ref
  expr::Matrix p;           // 3: wind in E
  std::vector<expr::Expr> f;  // dx/dt, 22
  expr::Expr airspeed;        // |v - wind|
};

AircraftOde build_aircraft_ode(expr::Graph& graph);

// The state of wings-level flight along +x: pitch `theta` (rad), elevator `u2` (deg), thrust
// `u4`, airspeed `speed`; omega = 0, u1 = u3 = 0.
std::vector<double> level_flight_state(double speed, double theta, double u2, double u4);

}  // namespace ocpgen::test
