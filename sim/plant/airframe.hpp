#pragma once
// The aircraft's constants: Table I of Gros, Quirynen, Diehl (CDC 2012), as cleaned up in
// docs/spec/aircraft-model.md. Units as in the spec: deflections in degrees, forces in N.
// The state and control layout is the generated solver's (models/aircraft.ocp declares it), so the
// plant, the references and the controller index one vector the same way.
#include <aircraft_solver.hpp>
#include <array>

namespace flight {

inline constexpr int nx = ::aircraft::Model::nx;  // [p, v, e1, e2, e3, omega, u1, u2, u3, u4]
inline constexpr int nu = ::aircraft::Model::nu;  // [du1, du2, du3, u4ref]

using State = std::array<double, nx>;
using Control = std::array<double, nu>;
using Vec3 = std::array<double, 3>;

// Where each named block of the state and the control starts.
using StateIndex = ::aircraft::StateIndex;
using ControlIndex = ::aircraft::ControlIndex;

namespace airframe {
inline constexpr double g = 9.81;
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0;
inline constexpr double m = 6e3;
inline constexpr double A = 100.0;
inline constexpr Vec3 inertia{4.4e3, 2.1e3, 6.2e3};
inline constexpr double rho = 1.23;
inline constexpr double tau_h = 1.5;
inline constexpr Vec3 Lt{-15.0, 0.0, 0.0};  // tail position, body axes
inline constexpr double alpha_t0 = -10.0 * deg;
inline constexpr double CLa = 3.82;
inline constexpr double CD0 = 1e-2, CDa = 0.25, CDb = 0.1;
inline constexpr double CRu = 0.1, CR1 = -4.0, CR3 = 1.0;
inline constexpr double CPu = 0.1, CPT = 7.5, CPa = 1.0;
inline constexpr double CYu = 0.1, CY1 = 0.1, CYT = 7.5;
inline constexpr double Tmax = 10e3;     // N
inline constexpr double u_max = 30.0;    // deg, surfaces 1..3
inline constexpr double du_max = 10.0;   // deg/s, nominal surface rate bound
inline constexpr double eps_fail = 0.5;  // deg/s, residual mobility of a failed surface
inline constexpr double dt_fail = 5.0;   // s, time over which a failed surface's bound shrinks
inline constexpr double eps_obstacle = 0.05;
}  // namespace airframe

}  // namespace flight
