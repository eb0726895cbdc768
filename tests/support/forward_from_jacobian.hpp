#pragma once
// The variational right-hand side dS = [fx Sx, fx Su + fu] from dense Jacobians, for the
// hand-written test models of every test folder (generated models skip structural zeros instead).
#include <array>

namespace ocpgen::testing {

template <int nx, int nu>
void forward_from_jacobian(const double* Jx, const double* Ju, const double* S,
                           double* dS) noexcept {
  for (int c = 0; c < nx + nu; ++c) {
    for (int r = 0; r < nx; ++r) {
      double acc = c >= nx ? Ju[(c - nx) * nx + r] : 0.0;
      for (int k = 0; k < nx; ++k) acc += Jx[k * nx + r] * S[c * nx + k];
      dS[c * nx + r] = acc;
    }
  }
}

// A model's ode_forward from its own ode_jacobian (every output written there), for models that
// write only dense Jacobians: `ode_forward(...) { forward_through_jacobian<Self>(x, u, p, S, f, dS); }`.
template <class M>
void forward_through_jacobian(const double* x, const double* u, const double* p, const double* S, double* f,
                              double* dS) noexcept {
  std::array<double, M::nx * M::nx> Jx{};
  std::array<double, M::nx * M::nu> Ju{};
  M::ode_jacobian(x, u, p, f, Jx.data(), Ju.data());
  forward_from_jacobian<M::nx, M::nu>(Jx.data(), Ju.data(), S, dS);
}

}  // namespace ocpgen::testing
