#include "flight_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ocpgen::bench {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Flight along +x at `speed` with pitch `theta` (deg, = alpha in level flight) and bank `phi`
// (deg, rotation about e1), body rates omega (rad/s), deflections u1..u3 (deg), thrust u4.
std::array<double, nx> flight_state(double speed, double theta, double phi, std::array<double, 3> omega,
                                    std::array<double, 4> deflections) {
  const double ct = std::cos(theta * deg), st = std::sin(theta * deg);
  const double cp = std::cos(phi * deg), sp = std::sin(phi * deg);
  const std::array<double, 3> e1 = {ct, 0.0, st}, e2_level = {0.0, 1.0, 0.0}, e3_level = {-st, 0.0, ct};
  std::array<double, nx> x{};
  x[3] = speed;
  for (int i = 0; i < 3; ++i) {
    x[6 + i] = e1[i];
    x[9 + i] = cp * e2_level[i] + sp * e3_level[i];
    x[12 + i] = -sp * e2_level[i] + cp * e3_level[i];
    x[15 + i] = omega[i];
  }
  for (int i = 0; i < 4; ++i) x[18 + i] = deflections[i];
  return x;
}

double norm3(const std::array<double, nx>& a, const std::array<double, nx>& b, int first) {
  double s = 0.0;
  for (int i = first; i < first + 3; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace

std::vector<EnvelopePoint> flight_envelope() {
  // Trims of the spec's table (30, 40, 50, 60 m/s); 45, 55 and 63 m/s interpolated from it.
  return {
      {"30 m/s level trim", flight_state(30, 15.44, 0, {0, 0, 0}, {0, -10.39, 0, 0.167}), {0, 0, 0, 0.167}},
      {"40 m/s bank 30, rolling", flight_state(40, 8.86, 30, {0.3, 0.05, 0.1}, {5, -0.16, 3, 0.16}), {10, 0, -5, 0.3}},
      {"45 m/s pitching, elevator step", flight_state(45, 7.0, 0, {0, 0.2, 0}, {0, 2.5, 0, 0.17}), {0, -10, 0, 0.2}},
      {"50 m/s bank -45, deflected", flight_state(50, 5.70, -45, {-0.4, 0.1, -0.1}, {-15, 9.6, 10, 0.193}), {-10, 5, 10, 0.6}},
      {"55 m/s bank 75, rolling hard", flight_state(55, 4.8, 75, {0.6, 0.1, 0.3}, {25, 6.0, -10, 0.22}), {-10, -10, 10, 0.0}},
      {"60 m/s level trim", flight_state(60, 3.97, 0, {0, 0, 0}, {0, 7.19, 0, 0.249}), {0, 0, 0, 0.249}},
      {"63 m/s (VNE) bank 60, rolling", flight_state(63, 3.6, 60, {0.5, 0.0, 0.2}, {20, 7.6, 0, 0.27}), {-10, 0, 0, 1.0}},
  };
}

double interval_error(const std::array<double, nx>& x0, const std::array<double, nx>& reference,
                      const std::array<double, nx>& x_next) {
  const double flown = norm3(reference, x0, 0);
  double speed = 0.0;
  for (int i = 3; i < 6; ++i) speed += reference[i] * reference[i];
  double e = std::max(norm3(x_next, reference, 0) / flown, norm3(x_next, reference, 3) / std::sqrt(speed));
  for (int i = 6; i < 18; ++i) e = std::max(e, std::fabs(x_next[i] - reference[i]));
  for (int i = 18; i < 21; ++i) e = std::max(e, std::fabs(x_next[i] - reference[i]) / 30.0);
  return std::max(e, std::fabs(x_next[21] - reference[21]));
}

}  // namespace ocpgen::bench
