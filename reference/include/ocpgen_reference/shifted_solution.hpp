#pragma once
// The previous NMPC step's solution moved one shooting interval forward: the warm start of the
// next step's solve (the shift of Diehl, Bock, Schloeder 2005, sec. 4.3, applied to Ipopt's
// primal-dual point). Node k takes node k+1's variables, bound multipliers and row multipliers;
// the last interval repeats its control, slacks and multipliers, and x_N is the old x_N flown by
// the last interval with that control and the new parameters.
//
// Multiplier signs (solution.hpp, Lagrangian f + lambda' g): the new x_0 is the old x_1, whose
// stationarity held -lambda(continuity row 0); the new x_0 enters through the row x_0 - x0 with
// +lambda, so that row's multiplier is the old continuity multiplier negated (pi[0] = -dV/dx0).
#include <algorithm>
#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/model.hpp>
#include <ocpgen_reference/converged_integration.hpp>
#include <ocpgen_reference/nlp_layout.hpp>
#include <ocpgen_reference/solution.hpp>
#include <stdexcept>
#include <vector>

namespace ocpgen::reference {

template <OcpModel M>
Solution<M> shifted_solution(const Solution<M>& previous, const Parameters<M>& params) {
  using L = NlpLayout<M>;
  constexpr int N = M::N, nx = M::nx;
  if (previous.w.size() != static_cast<std::size_t>(L::n) || previous.lambda.size() != static_cast<std::size_t>(L::m))
    throw std::invalid_argument("shifted_solution: not a solution of this problem");
  Solution<M> s = previous;
  // Variables and their bound multipliers: stage blocks forward, the last stage's u and slacks
  // repeated, the terminal block kept (x_N replaced below).
  const auto shift_variables = [](const std::vector<double>& from, std::vector<double>& to) {
    std::copy(from.begin() + L::x(1), from.begin() + L::x(N), to.begin() + L::x(0));
    std::copy(from.begin() + L::x(N), from.begin() + L::x(N) + nx, to.begin() + L::x(N - 1));
  };
  shift_variables(previous.w, s.w);
  shift_variables(previous.z_lower, s.z_lower);
  shift_variables(previous.z_upper, s.z_upper);
  for (int i = 0; i < nx; ++i) s.lambda[L::initial_row + i] = -previous.lambda[L::continuity_row(0) + i];
  std::copy(previous.lambda.begin() + L::h_row(1), previous.lambda.begin() + L::h_row(N),
            s.lambda.begin() + L::h_row(0));

  Integrator<M> integrator;
  const double* x = s.w.data() + L::x(N - 1);
  const double* u = s.w.data() + L::u(N - 1);
  std::array<double, nx> x_end{};
  if (integrate_converged<M>(integrator, x, u, params[N - 1].data(), x_end.data(), nullptr, nullptr) ==
      Status::success)
    std::copy(x_end.begin(), x_end.end(), s.w.begin() + L::x(N));

  // The structured copies, from the shifted raw vectors.
  for (int k = 0; k <= N; ++k) std::copy(s.w.begin() + L::x(k), s.w.begin() + L::x(k) + nx, s.x[k].begin());
  for (int k = 0; k < N; ++k) std::copy(s.w.begin() + L::u(k), s.w.begin() + L::u(k) + M::nu, s.u[k].begin());
  for (int k = 0; k < N; ++k) {
    std::copy(s.w.begin() + L::sl(k), s.w.begin() + L::sl(k) + M::nsh, s.sl[k].begin());
    std::copy(s.w.begin() + L::su(k), s.w.begin() + L::su(k) + M::nsh, s.su[k].begin());
  }
  for (int i = 0; i < nx; ++i) s.pi[0][i] = s.lambda[L::initial_row + i];
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < nx; ++i) s.pi[k + 1][i] = s.lambda[L::continuity_row(k) + i];
    s.lam_h[k] = L::template path_row_multipliers<M::nh, M::nsh>(k, M::idxsh, s.lambda.data());
  }
  return s;
}

}  // namespace ocpgen::reference
