/* The wings-level trim at 50 m/s of models/aircraft.ocp (its x_trim50 and u_trim50): flying along
 * +x, pitched by the trim angle of attack. For the C programs, which see the solver through the C
 * interface only and so cannot read the model's default reference. */
#ifndef OCPGEN_FIRMWARE_AIRCRAFT_TRIM_H
#define OCPGEN_FIRMWARE_AIRCRAFT_TRIM_H
#include <string.h>

#include "aircraft_c_api.h"

#define AIRCRAFT_TRIM_SPEED 50.0
#define AIRCRAFT_TRIM_THRUST 0.19305929501355623

/* The trim state at x = position. */
static inline void aircraft_trim_state(double x[AIRCRAFT_NX], double position) {
  const double c = 0.9950479857569795, s = 0.099395704338658;
  const double trim[AIRCRAFT_NX] = {0, 0, 0, AIRCRAFT_TRIM_SPEED, 0, 0, c, 0, s, 0, 1, 0, -s, 0, c,
                                    0, 0, 0, 0, 4.599288548712755, 0, AIRCRAFT_TRIM_THRUST};
  memcpy(x, trim, sizeof trim);
  x[0] = position;
}
#endif
