// Radau IIA s = 2 (order 3) with 2..8 steps and 1..3 simplified-Newton iterations.
#include "integrator_options.hpp"

namespace ocpgen::bench {

std::vector<Option> radau2_options() {
  std::vector<Option> o;
  add_options<IntegratorKind::radau_iia, 2, 1, 2, 3, 4, 5, 6, 7, 8>(o);
  add_options<IntegratorKind::radau_iia, 2, 2, 2, 3, 4, 5, 6, 7, 8>(o);
  add_options<IntegratorKind::radau_iia, 2, 3, 2, 3, 4, 5, 6, 7, 8>(o);
  return o;
}

}  // namespace ocpgen::bench
