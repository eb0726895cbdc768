#pragma once
// One finiteness test for every runtime part, so NaN/Inf detection is spelled the same way
// everywhere (the integrators, the RTI driver's input and iterate checks).
#include <cmath>

namespace ocpgen {

inline bool all_finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace ocpgen
