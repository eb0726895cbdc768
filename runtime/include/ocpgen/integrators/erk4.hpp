#pragma once
// Classical explicit Runge-Kutta 4 over one shooting interval (M::integrator_steps equal steps of
// M::dt), with forward sensitivities: the variational equations S' = fx S + [0 fu] are integrated
// by the same RK4 stages (internal numerical differentiation, Hairer/Norsett/Wanner I.II.6), so
// [Sx Su] is the exact derivative of the discrete map x_next(x, u), not an approximation of it.
#include <array>

#include "ocpgen/linalg/all_finite.hpp"
#include "ocpgen/model.hpp"
#include "ocpgen/status.hpp"

namespace ocpgen {

template <OcpModel M>
class Erk4 {
 public:
  using Scalar = scalar_t<M>;
  static constexpr int nx = M::nx;
  static constexpr int nu = M::nu;
  static constexpr int nw = nx + nu;  // columns of S = [Sx Su]

  // An explicit method keeps nothing between calls; the type exists so that the RTI driver
  // treats every integrator alike.
  struct WarmStart {
    void reset() noexcept {}
  };

  Status integrate(const Scalar* x, const Scalar* u, const Scalar* p, Scalar* x_next, Scalar* Sx,
                   Scalar* Su) noexcept {
    WarmStart none;
    return integrate(none, x, u, p, x_next, Sx, Su);
  }

  // Sx (nx x nx) and Su (nx x nu) are column-major; pass nullptr for both to skip sensitivities.
  Status integrate(WarmStart&, const Scalar* x, const Scalar* u, const Scalar* p, Scalar* x_next,
                   Scalar* Sx, Scalar* Su) noexcept {
    const bool sens = Sx != nullptr && Su != nullptr;
    constexpr Scalar h = M::dt / M::integrator_steps;
    xk_ = array_from(x);
    if (sens) {
      S_.fill(Scalar(0));
      for (int i = 0; i < nx; ++i) S_[i * nx + i] = Scalar(1);
    }
    for (int step = 0; step < M::integrator_steps; ++step) {
      // Stages 1..4: evaluation point = xk + c_i h k_{i-1}, weights 1/6, 1/3, 1/3, 1/6.
      constexpr std::array<Scalar, 4> c{0.0, 0.5, 0.5, 1.0};
      constexpr std::array<Scalar, 4> b{Scalar(Scalar(1) / 6.0), Scalar(Scalar(1) / 3.0), Scalar(Scalar(1) / 3.0), Scalar(Scalar(1) / 6.0)};
      xsum_ = xk_;
      if (sens) Ssum_ = S_;
      for (int stage = 0; stage < 4; ++stage) {
        // Stage 1 must not touch k_ at all: 0 * (a NaN left by an earlier call) is NaN.
        for (int i = 0; i < nx; ++i) xs_[i] = stage == 0 ? xk_[i] : xk_[i] + c[stage] * h * k_[i];
        if (sens) {
          for (int i = 0; i < nx * nw; ++i) {
            Ss_[i] = stage == 0 ? S_[i] : S_[i] + c[stage] * h * dS_[i];
          }
          M::ode_forward(xs_.data(), u, p, Ss_.data(), k_.data(), dS_.data());
          for (int i = 0; i < nx * nw; ++i) Ssum_[i] += b[stage] * h * dS_[i];
        } else {
          M::ode(xs_.data(), u, p, k_.data());
        }
        for (int i = 0; i < nx; ++i) xsum_[i] += b[stage] * h * k_[i];
      }
      xk_ = xsum_;
      if (sens) S_ = Ssum_;
    }
    for (int i = 0; i < nx; ++i) x_next[i] = xk_[i];
    if (!all_finite(xk_.data(), nx)) return Status::numerical_failure;
    if (sens) {
      for (int i = 0; i < nx * nx; ++i) Sx[i] = S_[i];
      for (int i = 0; i < nx * nu; ++i) Su[i] = S_[nx * nx + i];
      if (!all_finite(S_.data(), nx * nw)) return Status::numerical_failure;
    }
    return Status::success;
  }

 private:
  static std::array<Scalar, nx> array_from(const Scalar* v) noexcept {
    std::array<Scalar, nx> a{};
    for (int i = 0; i < nx; ++i) a[i] = v[i];
    return a;
  }

  std::array<Scalar, nx> xk_{}, xs_{}, xsum_{}, k_{};
  std::array<Scalar, nx * nw> S_{}, Ss_{}, Ssum_{}, dS_{};
};

}  // namespace ocpgen
