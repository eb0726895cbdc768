// The committed aircraft solver (generated/aircraft: N = 20 intervals of 0.5 s).
#include <aircraft_solver.hpp>

#include "benchmarks.hpp"
#include "point_checks.hpp"
#include "rti_phases.hpp"

namespace ocpgen::bench {

void register_rti_aircraft() {
  register_rti<::aircraft::Solver>("aircraft");
  register_integrator<::aircraft::Solver>("aircraft");
}

int check_rti_aircraft() { return check_points<::aircraft::Solver>("aircraft", true); }

}  // namespace ocpgen::bench
