#pragma once
// Wings-level trim: straight flight along +x at zero flight-path angle, no wind.
#include "airframe.hpp"

namespace flight {

struct Trim {
  double airspeed;  // m/s
  double pitch;     // rad; the body's pitch equals the angle of attack at zero flight-path angle
  double alpha;     // the model's alpha = -V3 / V1 = tan(pitch)
  double elevator;  // u2, deg
  double thrust;    // u4
  double CL;
  State state;      // at the origin, along +x
  Control control;  // surface rates zero, u4ref = u4
};

// Newton's method on (pitch, u2, u4) so that v' = 0 (x and z) and the pitch rate stays zero; the
// other residuals vanish by symmetry. Throws std::runtime_error if it does not converge.
Trim wings_level_trim(double airspeed);

}  // namespace flight
