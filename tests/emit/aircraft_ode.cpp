#include "aircraft_ode.hpp"

#include <cmath>
#include <numbers>

namespace ocpgen::test {

using expr::Expr;
using expr::Matrix;

namespace {
// Table I of the paper (spec "Parameters").
constexpr double m = 6e3, A = 100.0, rho = 1.23, tau_h = 1.5, g = 9.81;
constexpr double Ixx = 4.4e3, Iyy = 2.1e3, Izz = 6.2e3;
constexpr double alpha_t0 = -10.0 * std::numbers::pi / 180.0;
constexpr double CLa = 3.82, CD0 = 1e-2, CDa = 0.25, CDb = 0.1;
constexpr double CRu = 0.1, CR1 = -4.0, CR3 = 1.0, CPu = 0.1, CPT = 7.5, CPa = 1.0;
constexpr double CYu = 0.1, CY1 = 0.1, CYT = 7.5;
constexpr double Tmax = 10e3;  // N
}  // namespace

AircraftOde build_aircraft_ode(expr::Graph& graph) {
  AircraftOde a{Matrix::variables(graph, "x", 22), Matrix::variables(graph, "u", 4),
                Matrix::variables(graph, "wind", 3), {}, Expr()};
  const Matrix v = a.x.segment(3, 3), e1 = a.x.segment(6, 3), e2 = a.x.segment(9, 3), e3 = a.x.segment(12, 3);
  const Matrix omega = a.x.segment(15, 3);
  const Expr w1 = omega[0], w2 = omega[1], w3 = omega[2];
  const Expr u1 = a.x[18], u2 = a.x[19], u3 = a.x[20], u4 = a.x[21];

  // Gram-Schmidt: exact on SO(3), keeps the force model sane when the nine numbers drift off it.
  const Matrix n1 = e1 / norm(e1);
  const Matrix e2_orth = e2 - dot(n1, e2) * n1;
  const Matrix n2 = e2_orth / norm(e2_orth);
  const Matrix n3 = cross(n1, n2);
  const Matrix R = Matrix::from_columns({n1, n2, n3});

  const Matrix V = v - a.p;
  const Expr speed = norm(V);
  graph.set_name(speed, "airspeed");
  const Matrix VE = R.transpose() * V;
  const Matrix Lt = {-15.0, 0.0, 0.0};
  const Matrix Vt = VE + cross(omega, Lt);
  const Expr alpha = -VE[2] / VE[0];
  const Expr alpha_t = alpha_t0 - Vt[2] / Vt[0];
  const Expr beta = VE[1] / sqrt(VE[0] * VE[0] + VE[2] * VE[2]);
  const Expr beta_t = Vt[1] / sqrt(Vt[0] * Vt[0] + Vt[2] * Vt[2]);
  graph.set_name(alpha, "alpha");
  graph.set_name(beta, "beta");

  const Expr CL = CLa * alpha;
  const Expr CD = CD0 + CDa * alpha * alpha + CDb * beta * beta;
  const Expr q = 0.5 * rho * A * speed;
  const Matrix F = q * CL * cross(V, n2) - q * CD * V + Tmax * u4 * n1;

  const Expr CR = CRu * u1 + CR1 * w1 + CR3 * w3;
  const Expr CP = CPu * u2 + CPT * alpha_t + CPa * alpha;
  const Expr CY = CYu * u3 + CY1 * w1 + CYT * beta_t;
  const Expr qq = 0.5 * rho * A * speed * speed;
  const Matrix T = {qq * CR, qq * CP, qq * CY};
  const Matrix I = {Ixx, Iyy, Izz};
  const Matrix gyro = cross(omega, elementwise_product(I, omega));

  std::vector<Expr> f;
  const auto append = [&f](const Matrix& m) { f.insert(f.end(), m.entries().begin(), m.entries().end()); };
  append(v);
  append(F / m - Matrix{0.0, 0.0, g});
  append(w3 * e2 - w2 * e3);
  append(-w3 * e1 + w1 * e3);
  append(w2 * e1 - w1 * e2);
  for (int i = 0; i < 3; ++i) f.push_back((T[i] - gyro[i]) / I[i]);
  append(a.u.segment(0, 3));
  f.push_back((a.u[3] - u4) / tau_h);
  a.f = std::move(f);
  a.airspeed = speed;
  return a;
}

std::vector<double> level_flight_state(double speed, double theta, double u2, double u4) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {0, 0, 0, speed, 0, 0, c, 0, s, 0, 1, 0, -s, 0, c, 0, 0, 0, 0, u2, 0, u4};
}

}  // namespace ocpgen::test
