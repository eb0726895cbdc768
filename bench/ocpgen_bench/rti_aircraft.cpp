// The committed aircraft solver (generated/aircraft: N = 20 intervals of 0.5 s).
#include <aircraft_solver.hpp>

#include "benchmarks.hpp"
#include "point_checks.hpp"
#include "rti_phases.hpp"

namespace ocpgen::bench {

void register_rti_aircraft() {
  register_rti<::aircraft::Solver>("aircraft");
  register_integrator<::aircraft::Solver>("aircraft");
  register_rti<::aircraft::Solver>("aircraft_advanced_step", RtiVariant::advanced_step);
  register_rti<::aircraft::Solver>("aircraft_cold_qp", RtiVariant::standard_cold_qp);
  register_rti<::aircraft::Solver>("aircraft_advanced_step_cold_qp", RtiVariant::advanced_step_cold_qp);
}

int check_rti_aircraft() {
  return check_points<::aircraft::Solver>("aircraft", true) +
         check_points<::aircraft::Solver>("aircraft_advanced_step", false, RtiVariant::advanced_step);
}

}  // namespace ocpgen::bench
