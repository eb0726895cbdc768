// Explicit RK4 with 37 (the spec's smallest stable count at 60 m/s), 45 and 60 steps.
#include "integrator_options.hpp"

namespace ocpgen::bench {

std::vector<Option> rk4_options() {
  std::vector<Option> o;
  add_options<IntegratorKind::explicit_rk4, 4, 1, 34, 37, 40, 45, 60>(o);
  return o;
}

}  // namespace ocpgen::bench
