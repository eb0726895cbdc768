#include "envelope.hpp"

#include <algorithm>
#include <limits>

#include "aerodynamics.hpp"

namespace flight {

EnvelopeValues envelope(const State& x, const Vec3& wind, const PlantModel& model) {
  const Aerodynamics aero = aerodynamics(x, wind, model);
  double e3F = 0.0;
  for (int i = 0; i < 3; ++i) e3F += x[StateIndex::e3 + i] * aero.force[i];
  return {aero.CL, aero.airspeed, e3F, aero.torque[0]};
}

EnvelopeRatio envelope_ratio(Quantity q, double value) {
  EnvelopeRatio r{-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  for (const EnvelopeRow& row : envelope_rows) {
    if (row.quantity != q) continue;
    r.physical = std::max(r.physical, row.sign * value / row.hmax);
    r.backed_off = std::max(r.backed_off, row.sign * value / row.backed_off());
  }
  return r;
}

QuantityBounds quantity_bounds(Quantity q) {
  const double inf = std::numeric_limits<double>::infinity();
  QuantityBounds b{-inf, inf, -inf, inf};
  for (const EnvelopeRow& row : envelope_rows) {
    if (row.quantity != q) continue;
    if (row.sign > 0) {
      b.upper = row.hmax;
      b.upper_backed_off = row.backed_off();
    } else {
      b.lower = -row.hmax;
      b.lower_backed_off = -row.backed_off();
    }
  }
  return b;
}

}  // namespace flight
