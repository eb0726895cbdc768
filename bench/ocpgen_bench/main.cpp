// ocpgen_bench: the benchmarks a script reads (docs/performance.md). The aircraft's RTI phases
// at representative points of the U-turn for N = 20, 50, 100, its QP, one integrator interval
// and warm-started Ipopt on the same NLP.
//   ocpgen_bench [google benchmark flags]
//   ocpgen_bench --callgrind-phases      under callgrind: scripts/callgrind_phases.sh
//   ocpgen_bench --check                 checks the representative points (a ctest)
#include <benchmark/benchmark.h>

#include <cstring>

#include "benchmarks.hpp"

int main(int argc, char** argv) {
  using namespace ocpgen::bench;
  if (argc == 2 && std::strcmp(argv[1], "--callgrind-phases") == 0) return callgrind_phases();
  if (argc == 2 && std::strcmp(argv[1], "--check") == 0)
    return check_rti_aircraft() + check_rti_aircraft_n50() + check_rti_aircraft_n100() == 0 ? 0 : 1;
  register_rti_aircraft();
  register_rti_aircraft_n50();
  register_rti_aircraft_n100();
  register_qp();
  register_ipopt();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
