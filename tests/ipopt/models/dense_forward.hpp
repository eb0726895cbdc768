#pragma once
// The variational right-hand side dS = [fx Sx, fx Su + fu] (model.hpp) from the dense Jacobians of
// a hand-written test model.

namespace ipopt_test_models {

template <int nx, int nu>
void dense_forward(const double* Jx, const double* Ju, const double* S, double* dS) noexcept {
  for (int c = 0; c < nx + nu; ++c) {
    for (int r = 0; r < nx; ++r) {
      double sum = c >= nx ? Ju[(c - nx) * nx + r] : 0.0;
      for (int i = 0; i < nx; ++i) sum += Jx[i * nx + r] * S[c * nx + i];
      dS[c * nx + r] = sum;
    }
  }
}

}  // namespace ipopt_test_models
