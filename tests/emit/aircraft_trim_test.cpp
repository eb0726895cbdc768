// The aircraft ODE at the spec's wings-level trim table: solve for pitch, elevator and thrust by
// Newton's method on the graph evaluator, then check the table's digits and that the whole
// right-hand side vanishes (except p' = v).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "aircraft_ode.hpp"
#include "expr/evaluator.hpp"

namespace ocpgen::test {
namespace {

struct TrimRow {
  double speed, alpha_deg, elevator_deg, thrust, CL;
};
// docs/spec/aircraft-model.md, "Facts to test against".
constexpr std::array<TrimRow, 4> table = {{{30, 15.44, -10.39, 0.167, 1.055},
                                           {40, 8.86, -0.16, 0.160, 0.596},
                                           {50, 5.70, 4.60, 0.193, 0.382},
                                           {60, 3.97, 7.19, 0.249, 0.265}}};

class Trim {
 public:
  Trim() : ode_(build_aircraft_ode(graph_)), f_(ode_.f, inputs()) {}

  std::vector<double> rhs(double speed, const std::array<double, 3>& z) const {
    std::vector<double> at = level_flight_state(speed, z[0], z[1], z[2]);
    at.insert(at.end(), {0.0, 0.0, 0.0, z[2], 0.0, 0.0, 0.0});  // u = (0, 0, 0, u4), no wind
    return f_(at);
  }
  // Residuals of level trim: v_x', v_z', omega_2'.
  std::array<double, 3> residual(double speed, const std::array<double, 3>& z) const {
    const std::vector<double> f = rhs(speed, z);
    return {f[3], f[5], f[16]};
  }
  std::array<double, 3> solve(double speed) const {
    std::array<double, 3> z = {0.1, 0.0, 0.2};
    for (int it = 0; it < 30; ++it) {
      const std::array<double, 3> r = residual(speed, z);
      double J[3][3];
      for (int j = 0; j < 3; ++j) {
        std::array<double, 3> zp = z, zm = z;
        const double h = 1e-7 * (1 + std::fabs(z[static_cast<std::size_t>(j)]));
        zp[static_cast<std::size_t>(j)] += h;
        zm[static_cast<std::size_t>(j)] -= h;
        const auto rp = residual(speed, zp), rm = residual(speed, zm);
        for (int i = 0; i < 3; ++i) J[i][j] = (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2 * h);
      }
      const std::array<double, 3> dz = solve3(J, r);
      for (int i = 0; i < 3; ++i) z[static_cast<std::size_t>(i)] -= dz[static_cast<std::size_t>(i)];
    }
    return z;
  }

 private:
  std::vector<expr::Expr> inputs() const {
    std::vector<expr::Expr> in = ode_.x.entries();
    in.insert(in.end(), ode_.u.entries().begin(), ode_.u.entries().end());
    in.insert(in.end(), ode_.p.entries().begin(), ode_.p.entries().end());
    return in;
  }
  // Cramer's rule: 3 x 3 only.
  static std::array<double, 3> solve3(const double (&A)[3][3], const std::array<double, 3>& b) {
    const auto det = [](const double (&M)[3][3]) {
      return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    };
    const double d = det(A);
    std::array<double, 3> x{};
    for (int k = 0; k < 3; ++k) {
      double M[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M[i][j] = j == k ? b[static_cast<std::size_t>(i)] : A[i][j];
      x[static_cast<std::size_t>(k)] = det(M) / d;
    }
    return x;
  }

  expr::Graph graph_;
  AircraftOde ode_;
  expr::Evaluator f_;
};

TEST(AircraftTrim, ReproducesTheSpecTableAndTheRightHandSideVanishes) {
  const Trim trim;
  for (const TrimRow& row : table) {
    const std::array<double, 3> z = trim.solve(row.speed);
    const double alpha = std::tan(z[0]);  // alpha = -V3 / V1 for v = (V, 0, 0) and pitch z[0]
    EXPECT_NEAR(z[0] * 180 / std::numbers::pi, row.alpha_deg, 0.005 + 1e-9) << row.speed;
    EXPECT_NEAR(z[1], row.elevator_deg, 0.005 + 1e-9) << row.speed;
    EXPECT_NEAR(z[2], row.thrust, 0.0005 + 1e-9) << row.speed;
    EXPECT_NEAR(3.82 * alpha, row.CL, 0.0005 + 1e-9) << row.speed;
    const std::vector<double> f = trim.rhs(row.speed, z);
    EXPECT_NEAR(f[0], row.speed, 1e-12);  // p' = v
    for (std::size_t i = 1; i < f.size(); ++i) EXPECT_NEAR(f[i], 0.0, 1e-9) << "f[" << i << "] at " << row.speed;
  }
}

}  // namespace
}  // namespace ocpgen::test
