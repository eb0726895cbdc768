#pragma once
// The state reference built from gamma (docs/spec/aircraft-model.md, "Attitude reference from a
// position reference gamma(t)"), and the level-flight, free-heading reference used after an
// actuator failure ("Actuator failure").
#include "path.hpp"

namespace flight {

struct Attitude {
  Vec3 e1, e2, e3;
};

// a = gamma'' + g 1z, e1 = gamma'/|gamma'|, L = a - <a,e1> e1, e3 = L / max(|L|, g), e2 = e3 x e1.
Attitude attitude_reference(const Vec3& velocity, const Vec3& acceleration);

// p = gamma, v = gamma', the attitude above; omega and the deflections zero.
State path_reference(const PathPoint& gamma);

// Level flight at altitude z: e3 = 1z, (e1)z = (e2)z = 0, z' = 0. The horizontal entries (x, y, x',
// y', (e1)x,y, (e2)x,y) carry zero weight then; they keep the path's values so the reference stays
// a plausible state.
State level_flight_reference(const PathPoint& gamma, double altitude);

}  // namespace flight
