#pragma once
// One shooting interval as a function of (x, u, p) alone. A collocation call runs a fixed number
// of simplified Newton iterations from the interval's warm start, so its x_next depends on the
// call history; repeating the call until x_next settles solves the collocation equations, which
// makes Phi the exact collocation map (the NLP the SQP's merit and the Ipopt reference evaluate).
// An explicit integrator needs one call.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "ocpgen/integrators/integrator.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

// A call that fails from its warm start drops it (collocation.hpp), so the settling is tried once
// more from a cold start: a neighbouring point's warm start may not contract where a cold one does.
template <OcpModel M>
Status integrate_settled(Integrator<M>& integrator, typename Integrator<M>::WarmStart& warm, const scalar_t<M>* x,
                         const scalar_t<M>* u, const scalar_t<M>* p, scalar_t<M>* x_next, int max_calls = 50) noexcept {
  using Scalar = scalar_t<M>;
  if constexpr (M::integrator == IntegratorKind::explicit_rk4) {
    return integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
  } else {
    // 1e-13 in double, about 450 rounding units; in float the same share of its epsilon.
    constexpr Scalar relative_change = std::is_same_v<Scalar, float> ? Scalar(5e-5) : Scalar(1e-13);
    const auto settle = [&]() noexcept {
      std::array<Scalar, M::nx> previous{};
      for (int call = 0; call < max_calls; ++call) {
        const Status s = integrator.integrate(warm, x, u, p, x_next, nullptr, nullptr);
        if (s != Status::success) return s;
        Scalar change = 0, size = 1;
        for (int i = 0; i < M::nx; ++i) {
          change = std::max(change, std::abs(x_next[i] - previous[i]));
          size = std::max(size, std::abs(x_next[i]));
          previous[i] = x_next[i];
        }
        if (call > 0 && change <= relative_change * size) return Status::success;
      }
      return Status::max_iterations;
    };
    const Status s = settle();
    return s == Status::numerical_failure ? settle() : s;
  }
}

}  // namespace ocpgen
