// The aircraft with N = 50 intervals of the same 0.5 s (generated at build time: CMakeLists.txt).
#include <aircraft_n50_solver.hpp>

#include "benchmarks.hpp"
#include "point_checks.hpp"
#include "rti_phases.hpp"

namespace ocpgen::bench {

void register_rti_aircraft_n50() { register_rti<::aircraft_n50::Solver>("aircraft_N50"); }

int check_rti_aircraft_n50() { return check_points<::aircraft_n50::Solver>("aircraft_N50", false); }

}  // namespace ocpgen::bench
