#pragma once
// The parts of ocpgen_bench, each registering its benchmarks (main.cpp calls them in this order),
// and the callgrind mode (callgrind_phases.cpp).
namespace ocpgen::bench {

void register_rti_aircraft();       // BM_RTI_*/aircraft, BM_Integrator/aircraft (N = 20), BM_RTI_*/aircraft_advanced_step
void register_rti_aircraft_n50();   // BM_RTI_*/aircraft_N50
void register_rti_aircraft_n100();  // BM_RTI_*/aircraft_N100
void register_qp();                 // BM_QP/aircraft_N20, _N50, _N100
void register_ipopt();              // BM_Ipopt_Solve/aircraft

// ocpgen_bench --check: the representative points of each horizon (point_checks.hpp); each
// returns the number of failed checks.
int check_rti_aircraft();
int check_rti_aircraft_n50();
int check_rti_aircraft_n100();

// Every phase once per representative point under callgrind's client requests (a dump per call,
// labelled "<phase> <calls>"): scripts/callgrind_phases.sh reads them.
int callgrind_phases();

}  // namespace ocpgen::bench
