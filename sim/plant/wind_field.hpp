#pragma once
// The air's velocity the plant flies in: a steady wind plus at most one discrete gust of the
// "1 - cosine" shape (as in the certification gust of CS-25.341): along `direction`, its speed
// rises from 0 to `amplitude` and back over `length` seconds from `start`.
#include <cmath>
#include <optional>

#include "airframe.hpp"

namespace flight {

struct Gust {
  Vec3 direction{1.0, 0.0, 0.0};  // unit vector, E frame
  double amplitude = 0.0;         // m/s, peak speed
  double start = 0.0;             // s
  double length = 1.0;            // s
};

struct WindField {
  Vec3 steady{0.0, 0.0, 0.0};
  std::optional<Gust> gust;

  Vec3 at(double t) const {
    Vec3 w = steady;
    if (gust && t > gust->start && t < gust->start + gust->length) {
      const double s =
          0.5 * gust->amplitude * (1.0 - std::cos(2.0 * airframe::pi * (t - gust->start) / gust->length));
      for (int i = 0; i < 3; ++i) w[i] += s * gust->direction[i];
    }
    return w;
  }
};

}  // namespace flight
