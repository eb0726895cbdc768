// Gauss-Legendre s = 2 (order 4) with 1 (the spec's counter-example) and 4..8 steps, 2 and 3
// simplified-Newton iterations.
#include "integrator_options.hpp"

namespace ocpgen::bench {

std::vector<Option> gauss2_options() {
  std::vector<Option> o;
  add_options<IntegratorKind::gauss_legendre, 2, 2, 1, 4, 5, 6, 7, 8>(o);
  add_options<IntegratorKind::gauss_legendre, 2, 3, 1, 4, 5, 6, 7, 8>(o);
  return o;
}

}  // namespace ocpgen::bench
