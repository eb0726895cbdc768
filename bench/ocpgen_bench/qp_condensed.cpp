// BM_QP_PartialCondensing/aircraft_N<N>_M<M>: BM_QP's QPs (qp.cpp: the flight's QP, its stages
// repeated for N = 50 and 100) solved by PartialCondensingIpm with blocks of M stages, cold
// starts at default options: condensing, the interior-point method on N / M stages and the
// expansion, all in the timed loop. BM_QP_Condense/aircraft_N20_M<M> times the condensing alone.
// Registered when the program starts (before main's register_* calls), so they run first.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/partial_condensing_ipm.hpp"

namespace ocpgen::bench {
namespace {

template <int N, int M>
void condensed_qp(benchmark::State& state) {
  constexpr qp::Dims dm = qp::test::aircraft_dims(N);
  const auto qp = qp::test::read_aircraft_qp<dm>();
  auto sol = std::make_unique<qp::OcpQpSolution<dm>>();
  auto solver = std::make_unique<qp::PartialCondensingIpm<dm, M>>();
  Status status = Status::success;
  for (auto _ : state) {
    status = solver->solve(*qp, *sol);
    benchmark::DoNotOptimize(sol->objective);
  }
  state.counters["qp_iterations"] = solver->stats().iterations;
  state.counters["solved"] = status == Status::success ? 1.0 : 0.0;
  state.counters["us_per_iteration"] = benchmark::Counter(
      solver->stats().iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <int M>
void condense_only(benchmark::State& state) {
  constexpr qp::Dims dm = qp::test::aircraft_dims(20);
  const auto qp = qp::test::read_aircraft_qp<dm>();
  auto condensing = std::make_unique<qp::PartialCondensing<dm, M>>();
  auto cqp = std::make_unique<qp::OcpQp<qp::condensed_dims<dm, M>()>>();
  for (auto _ : state) {
    condensing->condense(*qp, *cqp);
    benchmark::DoNotOptimize(cqp->R[0](0, 0));
  }
}

template <int N, int M>
void add(const char* family, void (*f)(benchmark::State&)) {
  const std::string name = std::string(family) + "/aircraft_N" + std::to_string(N) + "_M" + std::to_string(M);
  benchmark::RegisterBenchmark(name.c_str(), f)->Unit(benchmark::kMicrosecond);
}

const bool registered = [] {
  add<20, 1>("BM_QP_PartialCondensing", condensed_qp<20, 1>);
  add<20, 2>("BM_QP_PartialCondensing", condensed_qp<20, 2>);
  add<20, 4>("BM_QP_PartialCondensing", condensed_qp<20, 4>);
  add<20, 5>("BM_QP_PartialCondensing", condensed_qp<20, 5>);
  add<50, 2>("BM_QP_PartialCondensing", condensed_qp<50, 2>);
  add<50, 5>("BM_QP_PartialCondensing", condensed_qp<50, 5>);
  add<100, 4>("BM_QP_PartialCondensing", condensed_qp<100, 4>);
  add<100, 5>("BM_QP_PartialCondensing", condensed_qp<100, 5>);
  add<20, 2>("BM_QP_Condense", condense_only<2>);
  add<20, 4>("BM_QP_Condense", condense_only<4>);
  add<20, 5>("BM_QP_Condense", condense_only<5>);
  return true;
}();

}  // namespace
}  // namespace ocpgen::bench
