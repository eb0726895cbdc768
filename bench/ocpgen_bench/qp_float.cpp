// BM_QP/aircraft_N20_float: BM_QP/aircraft_N20's QP (qp.cpp) solved by the float instantiation of
// RiccatiIpm with its float defaults (IpmOptions::defaults<float>, one refinement pass per Newton
// step), and _float_unrefined with refinement_steps = 0: the float / double ratio on this host and
// what the refinement costs (docs/precision.md).
#include <benchmark/benchmark.h>

#include <memory>

#include "ocp_qp_text.hpp"
#include "solve_repeatedly.hpp"

namespace ocpgen::bench {
namespace {

template <int refinement_steps>
void aircraft_qp_float(benchmark::State& state) {
  constexpr qp::Dims dm = [] {
    qp::Dims d = qp::test::aircraft_dims(20);
    d.precision = qp::Precision::float_;
    return d;
  }();
  const auto qp = qp::test::read_aircraft_qp<dm>();
  qp::IpmOptions options = qp::IpmOptions::defaults<float>();
  options.refinement_steps = refinement_steps;
  qp::bench::solve_repeatedly(state, *qp, options);
}

// Registered statically (before main's), as rti_aircraft_float.cpp.
const bool registered = [] {
  benchmark::RegisterBenchmark("BM_QP/aircraft_N20_float", aircraft_qp_float<1>)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_QP/aircraft_N20_float_unrefined", aircraft_qp_float<0>)
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
}  // namespace ocpgen::bench
