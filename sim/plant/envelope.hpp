#pragma once
// The flight envelope h(X) <= hmax of the spec ("Constraints"): CL, |V|, e3^T F and the roll
// torque TR, with their physical limits and the backed-off limits (1 - eps_i) hmax_i the controller
// aims at.
#include <array>

#include "plant_model.hpp"

namespace flight {

enum class Quantity : int { CL = 0, airspeed = 1, e3F = 2, TR = 3 };
inline constexpr int n_quantities = 4;
inline constexpr std::array<const char*, n_quantities> quantity_names{"CL", "airspeed", "e3F",
                                                                      "TR"};

using EnvelopeValues = std::array<double, n_quantities>;  // indexed by Quantity

// One row sign * quantity <= hmax of the spec's 7-row h(X,U) <= hmax.
struct EnvelopeRow {
  Quantity quantity;
  double sign;
  double hmax;
  double eps;  // back-off
  double backed_off() const { return (1.0 - eps) * hmax; }
};

inline constexpr std::array<EnvelopeRow, 7> envelope_rows{{
    {Quantity::CL, 1.0, 1.5, 0.2},
    {Quantity::CL, -1.0, 0.2, 0.2},  // -CL <= -CLmin, CLmin = -0.2
    {Quantity::airspeed, 1.0, 63.0, 0.05},
    {Quantity::e3F, 1.0, 1.8e5, 0.17},
    {Quantity::e3F, -1.0, 1.8e5, 0.17},
    {Quantity::TR, 1.0, 8.4e4, 0.17},
    {Quantity::TR, -1.0, 8.4e4, 0.17},
}};

EnvelopeValues envelope(const State& x, const Vec3& wind, const PlantModel& model = {});

// Per quantity: max over its rows of sign * value / limit, for the physical limit and for the
// backed-off one (above 1 means the limit is exceeded).
struct EnvelopeRatio {
  double physical;
  double backed_off;
};
EnvelopeRatio envelope_ratio(Quantity q, double value);

// The quantity's bounds [lower, upper] as plain numbers (lower = -inf for |V|).
struct QuantityBounds {
  double lower, upper, lower_backed_off, upper_backed_off;
};
QuantityBounds quantity_bounds(Quantity q);

}  // namespace flight
