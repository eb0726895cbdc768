// The aircraft with N = 100 intervals of the same 0.5 s (generated at build time: CMakeLists.txt).
#include <aircraft_n100_solver.hpp>

#include "benchmarks.hpp"
#include "point_checks.hpp"
#include "rti_phases.hpp"

namespace ocpgen::bench {

void register_rti_aircraft_n100() { register_rti<::aircraft_n100::Solver>("aircraft_N100"); }

int check_rti_aircraft_n100() { return check_points<::aircraft_n100::Solver>("aircraft_N100", false); }

}  // namespace ocpgen::bench
