#pragma once
// Points across the aircraft's flight envelope (spec: 30..63 m/s, banked, rolling, with surface
// deflections) at which every integrator option is judged, and the spec's per-group error of one
// interval.
#include <array>
#include <string>
#include <vector>

namespace ocpgen::bench {

inline constexpr int nx = 22;
inline constexpr int nu = 4;

struct EnvelopePoint {
  std::string name;
  std::array<double, nx> x;
  std::array<double, nu> u;
};

// Seven states from slow wings-level trim to a rolling, deflected state at VNE (63 m/s).
std::vector<EnvelopePoint> flight_envelope();

// Erel of the spec's integrator table: the worst of the groups, each scaled as the spec says: position by the distance flown over the interval, velocity by |v|, attitude entries and
// omega absolute, surface deflections by their range (30 deg) and thrust by its range (1).
double interval_error(const std::array<double, nx>& x0, const std::array<double, nx>& reference,
                      const std::array<double, nx>& x_next);

}  // namespace ocpgen::bench
