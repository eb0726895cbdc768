#pragma once
// The variational right-hand side dS = [fx Sx, fx Su + fu] from dense Jacobians, for the
// hand-written test models of every test folder (generated models skip structural zeros instead).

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

}  // namespace ocpgen::testing
