// hpipm_compare: ocpgen's RiccatiIpm and HPIPM on the same aircraft QPs (tests/qp/data's
// aircraft_N20 and its stages repeated for N = 50), cold starts at the same tolerances (1e-8),
// in one Google Benchmark program so that `--benchmark_enable_random_interleaving=true` with
// repetitions alternates them. HPIPM runs as it is (modes SPEED_ABS and ROBUST) and after its
// partial condensing to N/4 and N/2 stages. Each HPIPM case reports its largest deviation from
// ocpgen's first control (u0_difference): both must reach the same optimum.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "hpipm_problem.hpp"
#include "hpipm_solver.hpp"
#include "ocp_qp_text.hpp"
#include "solve_repeatedly.hpp"

namespace ocpgen::bench::hpipm {
namespace {

constexpr double tolerance = 1e-8;  // ocpgen's default tolerances

template <int N>
void ocpgen_qp(benchmark::State& state) {
  qp::bench::solve_repeatedly(state, *qp::test::read_aircraft_qp<qp::test::aircraft_dims(N)>());
}

template <int N>
void hpipm_qp(benchmark::State& state, int condensed_stages, Mode mode) {
  constexpr qp::Dims dm = qp::test::aircraft_dims(N);
  const auto p = qp::test::read_aircraft_qp<dm>();
  auto ocpgen_solution = std::make_unique<qp::OcpQpSolution<dm>>();
  qp::RiccatiIpm<dm>().solve(*p, *ocpgen_solution);
  Solver solver(problem(*p), condensed_stages, mode, tolerance);
  int status = 0;
  for (auto _ : state) status = solver.solve();
  double difference = 0;
  const std::vector<double> u0 = solver.u0();
  for (int i = 0; i < dm.nu; ++i) difference = std::max(difference, std::abs(u0[static_cast<std::size_t>(i)] - ocpgen_solution->u[0](i)));
  state.counters["qp_iterations"] = solver.iterations();
  state.counters["solved"] = status == 0 ? 1.0 : 0.0;
  state.counters["u0_difference"] = difference;
}

template <int N>
void register_size() {
  const std::string n = "aircraft_N" + std::to_string(N);
  benchmark::RegisterBenchmark(("BM_QP/" + n).c_str(), ocpgen_qp<N>)->Unit(benchmark::kMicrosecond);
  struct Case {
    const char* name;
    int stages;
    Mode mode;
  };
  for (const Case& c : {Case{"speed_abs", 0, Mode::speed_abs}, Case{"robust", 0, Mode::robust},
                        Case{"speed_abs_N/4", N / 4, Mode::speed_abs}, Case{"speed_abs_N/2", N / 2, Mode::speed_abs}})
    benchmark::RegisterBenchmark(("BM_HPIPM/" + n + "/" + c.name).c_str(), hpipm_qp<N>, c.stages, c.mode)
        ->Unit(benchmark::kMicrosecond);
}

}  // namespace
}  // namespace ocpgen::bench::hpipm

int main(int argc, char** argv) {
  ocpgen::bench::hpipm::register_size<20>();
  ocpgen::bench::hpipm::register_size<50>();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
