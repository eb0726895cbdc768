// RTI phase times on the hand-written inverted pendulum (nx = 2, nu = 1, N = 20, one soft path
// row, state and control bounds), in closed loop so every call sees a fresh state, for each
// integrator family. Also one integrator call with sensitivities.
#include <benchmark/benchmark.h>

#include <array>
#include <memory>

#include "ocpgen/rti.hpp"
#include "pendulum.hpp"

namespace {

using ocpgen::IntegratorKind;
using Rk4 = test_models::Pendulum<IntegratorKind::explicit_rk4, 4, 2>;
using Radau2 = test_models::Pendulum<IntegratorKind::radau_iia, 2, 2, 2>;
using Gauss2 = test_models::Pendulum<IntegratorKind::gauss_legendre, 2, 2, 2>;

// Runs the closed loop; times only the phase selected.
enum class Phase { preparation, feedback };

template <class M, Phase phase>
void BM_RtiPhase(benchmark::State& state) {
  auto solver = std::make_unique<ocpgen::RtiSolver<M>>();
  ocpgen::Integrator<M> plant;
  std::array<double, 2> x{0.4, 0.0};
  std::array<double, 1> u{};
  long qp_iterations = 0, calls = 0;
  for (auto _ : state) {
    if (phase == Phase::preparation) {
      benchmark::DoNotOptimize(solver->preparation());
      state.PauseTiming();
      solver->feedback(x, u);
    } else {
      state.PauseTiming();
      solver->preparation();
      state.ResumeTiming();
      benchmark::DoNotOptimize(solver->feedback(x, u));
      state.PauseTiming();
      qp_iterations += solver->stats().qp_iterations;
      ++calls;
    }
    plant.integrate(x.data(), u.data(), M::default_parameters.data(), x.data(), nullptr, nullptr);
    solver->shift();
    if (x[0] * x[0] + x[1] * x[1] < 1e-6) x = {0.4, 0.0};  // keep the problem non-trivial
    state.ResumeTiming();
  }
  if (calls > 0) state.counters["qp_iterations"] = static_cast<double>(qp_iterations) / calls;
}

template <class M>
void BM_IntegratorWithSensitivities(benchmark::State& state) {
  ocpgen::Integrator<M> integrator;
  const std::array<double, 2> x{0.4, -0.3};
  const std::array<double, 1> u{1.0};
  std::array<double, 2> x_next{};
  std::array<double, 4> Sx{};
  std::array<double, 2> Su{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(integrator.integrate(x.data(), u.data(), M::default_parameters.data(),
                                                  x_next.data(), Sx.data(), Su.data()));
    benchmark::ClobberMemory();
  }
}

BENCHMARK_TEMPLATE(BM_RtiPhase, Rk4, Phase::preparation)->Name("preparation/pendulum_rk4_2steps");
BENCHMARK_TEMPLATE(BM_RtiPhase, Rk4, Phase::feedback)->Name("feedback/pendulum_rk4_2steps");
BENCHMARK_TEMPLATE(BM_RtiPhase, Radau2, Phase::preparation)
    ->Name("preparation/pendulum_radau2_2steps");
BENCHMARK_TEMPLATE(BM_RtiPhase, Radau2, Phase::feedback)->Name("feedback/pendulum_radau2_2steps");
BENCHMARK_TEMPLATE(BM_RtiPhase, Gauss2, Phase::preparation)
    ->Name("preparation/pendulum_gauss2_2steps");
BENCHMARK_TEMPLATE(BM_IntegratorWithSensitivities, Rk4)->Name("integrate/pendulum_rk4_2steps");
BENCHMARK_TEMPLATE(BM_IntegratorWithSensitivities, Radau2)
    ->Name("integrate/pendulum_radau2_2steps");

}  // namespace

BENCHMARK_MAIN();
