#pragma once
// The generated cart-pole (models/cartpole.ocp, built by tests/CMakeLists.txt into the target
// ocpgen_test_cartpole) as the Ipopt tests set it up: parameters written by the generated solver's
// named setters, and a guess swinging straight from x0 to the upright.
#include <array>
#include <cartpole_solver.hpp>
#include <cmath>
#include <memory>
#include <ocpgen_reference/solve.hpp>

namespace cartpole_cases {

namespace ref = ocpgen::reference;
using Model = ::cartpole::Model;

// The parameter vectors of a generated solver after `configure` has set them by name.
template <class Configure>
ref::Parameters<Model> parameters(Configure configure) {
  auto solver = std::make_unique<::cartpole::Solver>();
  configure(*solver);
  ref::Parameters<Model> p(Model::N + 1);
  for (int k = 0; k <= Model::N; ++k) p[k] = solver->parameters(k);
  return p;
}

// x_k moving linearly from x0 to the upright at the origin, u_k = 0, on M's horizon (M: the
// cart-pole, or it on fewer intervals).
template <class M = Model>
ref::Guess<M> straight_line_guess(const std::array<double, M::nx>& x0) {
  ref::Guess<M> g = ref::constant_guess<M>(x0);
  const std::array<double, M::nx> up{0.0, M_PI, 0.0, 0.0, 0.0};
  for (int k = 0; k <= M::N; ++k) {
    const double s = static_cast<double>(k) / M::N;
    for (int i = 0; i < M::nx; ++i) g.x[k][i] = (1.0 - s) * x0[i] + s * up[i];
  }
  return g;
}

}  // namespace cartpole_cases
