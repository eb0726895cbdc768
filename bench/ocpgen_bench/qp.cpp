// BM_QP/aircraft_N<N>: cold-start RiccatiIpm solves, default options, of the QP of a real flight
// (tests/qp/data/aircraft_N20.txt), its stages repeated for N = 50 and 100: the HPIPM
// comparison and the growth in N.
#include <memory>
#include <string>

#include "benchmarks.hpp"
#include "ocp_qp_text.hpp"
#include "solve_repeatedly.hpp"

namespace ocpgen::bench {
namespace {

template <int N>
void aircraft_qp(benchmark::State& state) {
  constexpr qp::Dims dm = qp::test::aircraft_dims(N);
  qp::bench::solve_repeatedly(state, *qp::test::read_aircraft_qp<dm>());
}

}  // namespace

void register_qp() {
  benchmark::RegisterBenchmark("BM_QP/aircraft_N20", aircraft_qp<20>)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_QP/aircraft_N50", aircraft_qp<50>)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_QP/aircraft_N100", aircraft_qp<100>)->Unit(benchmark::kMicrosecond);
}

}  // namespace ocpgen::bench
