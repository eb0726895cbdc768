// Radau IIA s = 3 (order 5) with 1..4 steps and 1..3 simplified-Newton iterations.
#include "integrator_options.hpp"

namespace ocpgen::bench {

std::vector<Option> radau3_options() {
  std::vector<Option> o;
  add_options<IntegratorKind::radau_iia, 3, 1, 1, 2, 3, 4>(o);
  add_options<IntegratorKind::radau_iia, 3, 2, 1, 2, 3, 4>(o);
  add_options<IntegratorKind::radau_iia, 3, 3, 1, 2, 3, 4>(o);
  return o;
}

}  // namespace ocpgen::bench
