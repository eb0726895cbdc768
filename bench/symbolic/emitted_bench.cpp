// The emitted aircraft functions, compiled at the project's flags: f, the Jacobian's structural
// nonzeros, the dense Jacobian, and f with the variational product [fx Sx, fx Su + fu].
#include <benchmark/benchmark.h>

#include <array>

#include "aircraft_ode.hpp"
#include "emitted_test_functions.hpp"

namespace {

namespace gen = ocpgen_test_generated;

struct Point {
  std::vector<double> x = ocpgen::test::level_flight_state(50, 0.0995, 4.6, 0.193);
  std::array<double, 4> u = {0.1, -0.2, 0.3, 0.2};
  std::array<double, 3> p = {1.0, -0.5, 0.2};
  std::array<double, 22 * 26> S{};
  Point() {
    for (std::size_t k = 0; k < S.size(); ++k) S[k] = 1.0 / static_cast<double>(k + 1);
  }
};

void BM_EmittedOde(benchmark::State& state) {
  Point pt;
  std::array<double, 22> f{};
  for (auto _ : state) {
    gen::aircraft_f(pt.x.data(), pt.u.data(), pt.p.data(), f.data());
    benchmark::DoNotOptimize(f);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EmittedOde);

void BM_EmittedJacobianNonzeros(benchmark::State& state) {
  Point pt;
  std::array<double, gen::aircraft_jacobian_row.size()> J{};
  for (auto _ : state) {
    gen::aircraft_jacobian_nonzeros(pt.x.data(), pt.u.data(), pt.p.data(), J.data());
    benchmark::DoNotOptimize(J);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EmittedJacobianNonzeros);

void BM_EmittedJacobianDense(benchmark::State& state) {
  Point pt;
  std::array<double, 22 * 26> J{};
  for (auto _ : state) {
    gen::aircraft_jacobian_dense(pt.x.data(), pt.u.data(), pt.p.data(), J.data());
    benchmark::DoNotOptimize(J);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EmittedJacobianDense);

void BM_EmittedVariational(benchmark::State& state) {
  Point pt;
  std::array<double, 22> f{};
  std::array<double, 22 * 26> dS{};
  for (auto _ : state) {
    gen::aircraft_forward(pt.x.data(), pt.u.data(), pt.p.data(), pt.S.data(), f.data(), dS.data());
    benchmark::DoNotOptimize(dS);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EmittedVariational);

}  // namespace
