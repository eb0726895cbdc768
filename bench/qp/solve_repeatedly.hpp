#pragma once
// Cold-start RiccatiIpm solves of one QP as a Google Benchmark loop, with the iterations, whether
// it solved and the time per iteration as counters (qp_bench and ocpgen_bench's BM_QP).
#include <benchmark/benchmark.h>

#include <memory>

#include "ocpgen/qp/riccati_ipm.hpp"

namespace ocpgen::qp::bench {

// Default options unless `options` is given.
template <Dims dm>
void solve_repeatedly(benchmark::State& state, const OcpQp<dm>& qp, const IpmOptions& options = IpmOptions{}) {
  auto sol = std::make_unique<OcpQpSolution<dm>>();
  auto solver = std::make_unique<RiccatiIpm<dm>>();
  solver->options() = options;
  Status status = Status::success;
  for (auto _ : state) {
    status = solver->solve(qp, *sol);
    benchmark::DoNotOptimize(sol->objective);
  }
  state.counters["qp_iterations"] = solver->stats().iterations;  // "iterations" is Google Benchmark's own JSON key
  state.counters["solved"] = status == Status::success ? 1.0 : 0.0;
  state.counters["us_per_iteration"] = benchmark::Counter(
      solver->stats().iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace ocpgen::qp::bench
