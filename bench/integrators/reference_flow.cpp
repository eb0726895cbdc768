#include "reference_flow.hpp"

#include <boost/numeric/odeint.hpp>
#include <vector>

#include "aircraft_test_model.hpp"

namespace ocpgen::bench {

using Model = aircraft_test::Model;
static_assert(Model::nx == nx && Model::nu == nu);

Flow reference_flow(const EnvelopePoint& point, double dt) {
  namespace odeint = boost::numeric::odeint;
  constexpr int nw = nx + nu;
  // y = [x, S], S = [Sx Su] column-major, S(0) = [I 0]; y' = [f, fx S + [0 fu]].
  std::vector<double> y(nx + nx * nw, 0.0);
  for (int i = 0; i < nx; ++i) {
    y[static_cast<std::size_t>(i)] = point.x[static_cast<std::size_t>(i)];
    y[static_cast<std::size_t>(nx + i * nx + i)] = 1.0;
  }
  const std::array<double, Model::np> p = Model::default_parameters;
  const auto rhs = [&](const std::vector<double>& state, std::vector<double>& dydt, double) {
    Model::ode_forward(state.data(), point.u.data(), p.data(), state.data() + nx, dydt.data(), dydt.data() + nx);
  };
  auto stepper = odeint::make_controlled(1e-11, 1e-11, odeint::runge_kutta_dopri5<std::vector<double>>());
  Flow flow{};
  flow.steps = static_cast<int>(odeint::integrate_adaptive(stepper, rhs, y, 0.0, dt, 1e-4));
  for (int i = 0; i < nx; ++i) flow.x_next[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(i)];
  for (int k = 0; k < nx * nx; ++k) flow.Sx[static_cast<std::size_t>(k)] = y[static_cast<std::size_t>(nx + k)];
  for (int k = 0; k < nx * nu; ++k) flow.Su[static_cast<std::size_t>(k)] = y[static_cast<std::size_t>(nx + nx * nx + k)];
  return flow;
}

}  // namespace ocpgen::bench
