#pragma once
// The largest entry of a cost's gradient over the controls, by central differences: the SQP
// tests' stationarity check on costs written as single-shooting functions of u (one control per
// interval), independent of the solver's own KKT residual.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rti_test {

template <class Cost>
double largest_control_gradient(const std::vector<double>& u, Cost cost, double delta = 1e-6) {
  double worst = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    auto up = u, um = u;
    up[k] += delta;
    um[k] -= delta;
    worst = std::max(worst, std::abs((cost(up) - cost(um)) / (2 * delta)));
  }
  return worst;
}

}  // namespace rti_test
