#include "aircraft_plant.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>

#include "aerodynamics.hpp"

namespace flight {

State derivative(const State& x, const Vec3& rates, double u4ref, const Vec3& wind,
                 const PlantModel& model) {
  using namespace airframe;
  const Aerodynamics aero = aerodynamics(x, wind, model);
  const Vec3& inertia = model.inertia;
  State dx{};
  for (int i = 0; i < 3; ++i) {
    dx[StateIndex::p + i] = x[StateIndex::v + i];
    dx[StateIndex::v + i] = aero.force[i] / model.mass;  // deviation 1: m v' = F - m g 1z
  }
  dx[StateIndex::v + 2] -= g;

  // R' = R Omega(omega): e1' = w3 e2 - w2 e3, e2' = -w3 e1 + w1 e3, e3' = w2 e1 - w1 e2.
  const double w1 = x[StateIndex::omega], w2 = x[StateIndex::omega + 1], w3 = x[StateIndex::omega + 2];
  for (int i = 0; i < 3; ++i) {
    const double e1 = x[StateIndex::e1 + i], e2 = x[StateIndex::e2 + i], e3 = x[StateIndex::e3 + i];
    dx[StateIndex::e1 + i] = w3 * e2 - w2 * e3;
    dx[StateIndex::e2 + i] = -w3 * e1 + w1 * e3;
    dx[StateIndex::e3 + i] = w2 * e1 - w1 * e2;
  }

  // Deviation 2, Euler's equation: I w' = T - w x (I w), I diagonal.
  const Vec3 Iw{inertia[0] * w1, inertia[1] * w2, inertia[2] * w3};
  dx[StateIndex::omega] = (aero.torque[0] - (w2 * Iw[2] - w3 * Iw[1])) / inertia[0];
  dx[StateIndex::omega + 1] = (aero.torque[1] - (w3 * Iw[0] - w1 * Iw[2])) / inertia[1];
  dx[StateIndex::omega + 2] = (aero.torque[2] - (w1 * Iw[1] - w2 * Iw[0])) / inertia[2];

  for (int i = 0; i < 3; ++i) dx[StateIndex::u1 + i] = rates[i];
  dx[StateIndex::u4] = (u4ref - x[StateIndex::u4]) / tau_h;
  return dx;
}

Vec3 applied_rates(const State& x, const Control& u, const Vec3& bound) {
  Vec3 rates{};
  for (int i = 0; i < 3; ++i) {
    const double r = std::clamp(u[i], -bound[i], bound[i]);
    const double deflection = x[StateIndex::u1 + i];
    const bool pushing_out =
        (deflection >= airframe::u_max && r > 0.0) || (deflection <= -airframe::u_max && r < 0.0);
    rates[i] = pushing_out ? 0.0 : r;
  }
  return rates;
}

State AircraftPlant::advance(const State& x, const Control& u, double t, double duration,
                             const RateBound& bound) const {
  namespace odeint = boost::numeric::odeint;
  const double u4ref = std::clamp(u[3], 0.0, 1.0);
  const auto rhs = [&](const State& s, State& ds, double time) {
    ds = derivative(s, applied_rates(s, u, bound(time)), u4ref, options_.wind.at(time), options_.model);
  };
  auto stepper = odeint::make_controlled(options_.abs_tol, options_.rel_tol,
                                         odeint::runge_kutta_dopri5<State>());
  State s = x;
  // The first step guess only seeds the step-size control; the stiff modes (real parts near
  // -200 1/s) make the controller settle on about 1e-2 s anyway.
  odeint::integrate_adaptive(stepper, rhs, s, t, t + duration, 1e-3);
  for (int i = 0; i < 3; ++i)
    s[StateIndex::u1 + i] = std::clamp(s[StateIndex::u1 + i], -airframe::u_max, airframe::u_max);
  return s;
}

}  // namespace flight
