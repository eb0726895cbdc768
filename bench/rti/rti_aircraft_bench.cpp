// RTI phase times on the generated aircraft (generated/aircraft: nx = 22, nu = 4, N = 20, Radau IIA
// s = 2, 3 steps, 2 Newton iterations), in closed loop from a disturbed trim so that every call
// sees a fresh state, and one interval of the integrator with sensitivities.
//   bench_rti_aircraft [google benchmark flags]
//   bench_rti_aircraft --steps=<n>     n closed-loop RTI steps and nothing else, for callgrind:
//     valgrind --tool=callgrind --toggle-collect='*RtiSolver*feedback*' bench_rti_aircraft --steps=20
#include <benchmark/benchmark.h>

#include <aircraft_model.hpp>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "ocpgen/rti.hpp"

namespace {

using Model = aircraft::Model;
using Solver = ocpgen::RtiSolver<Model>;
using State = Solver::State;
using Control = Solver::Control;
constexpr int nx = Model::nx, nu = Model::nu, N = Model::N;

// The model's default reference is the 50 m/s wings-level trim; its thrust state is the trim
// thrust setpoint (entries 0..21 of the parameters are x_ref, docs/architecture.md).
State trim_state() {
  State x{};
  for (int i = 0; i < nx; ++i) x[i] = Model::default_parameters[i];
  return x;
}

Control trim_control() { return {0.0, 0.0, 0.0, Model::default_parameters[21]}; }

// A disturbed trim: 5 m off to the side, rolling at 0.3 rad/s, aileron 3 deg off.
State disturbed(State x) {
  x[1] += 5.0;
  x[15] += 0.3;
  x[18] += 3.0;
  return x;
}

// The solver flying a straight line at trim, the reference moving along +x at trim speed.
class ClosedLoop {
 public:
  ClosedLoop() { restart(); }

  void restart() {
    const State trim = trim_state();
    for (int k = 0; k <= N; ++k) {
      State x = trim;
      x[0] = trim[3] * Model::dt * k;
      set_reference(k, x);
      solver_->set_state_guess(k, x);
      if (k < N) solver_->set_control_guess(k, trim_control());
    }
    x_ = disturbed(trim);
    steps_ = 0;
  }

  Solver& solver() { return *solver_; }
  const State& x() const { return x_; }
  Control& u() { return u_; }

  // Plant step with the model's own integrator, reference and iterate moved one interval.
  void advance() {
    plant_.integrate(x_.data(), u_.data(), Model::default_parameters.data(), x_.data(), nullptr,
                     nullptr);
    for (int k = 0; k <= N; ++k) solver_->parameters(k)[0] += x_ref_speed() * Model::dt;
    solver_->shift();
    if (++steps_ == 40) restart();  // keep the problem away from the settled trim
  }

 private:
  static double x_ref_speed() { return Model::default_parameters[3]; }
  void set_reference(int k, const State& x) {
    for (int i = 0; i < nx; ++i) solver_->parameters(k)[i] = x[i];
  }

  std::unique_ptr<Solver> solver_ = std::make_unique<Solver>();
  ocpgen::Integrator<Model> plant_;
  State x_{};
  Control u_{};
  int steps_ = 0;
};

void BM_AircraftPreparation(benchmark::State& state) {
  ClosedLoop loop;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop.solver().preparation());
    state.PauseTiming();
    loop.solver().feedback(loop.x(), loop.u());
    loop.advance();
    state.ResumeTiming();
  }
}

void BM_AircraftFeedback(benchmark::State& state) {
  ClosedLoop loop;
  long qp_iterations = 0, calls = 0;
  for (auto _ : state) {
    state.PauseTiming();
    loop.solver().preparation();
    state.ResumeTiming();
    benchmark::DoNotOptimize(loop.solver().feedback(loop.x(), loop.u()));
    state.PauseTiming();
    qp_iterations += loop.solver().stats().qp_iterations;
    ++calls;
    loop.advance();
    state.ResumeTiming();
  }
  state.counters["qp_iterations"] = static_cast<double>(qp_iterations) / static_cast<double>(calls);
}

void BM_AircraftShift(benchmark::State& state) {
  ClosedLoop loop;
  for (auto _ : state) {
    state.PauseTiming();
    loop.solver().preparation();
    loop.solver().feedback(loop.x(), loop.u());
    state.ResumeTiming();
    loop.solver().shift();
    state.PauseTiming();
    loop.advance();
    state.ResumeTiming();
  }
}

// One interval with sensitivities at a disturbed trim, warm-started by the previous call.
void BM_AircraftIntegrate(benchmark::State& state) {
  auto integrator = std::make_unique<ocpgen::Integrator<Model>>();
  const State x = disturbed(trim_state());
  const Control u{5.0, -2.0, 1.0, 0.3};
  State x_next{};
  std::array<double, nx * nx> Sx{};
  std::array<double, nx * nu> Su{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(integrator->integrate(x.data(), u.data(),
                                                   Model::default_parameters.data(), x_next.data(),
                                                   Sx.data(), Su.data()));
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_AircraftIntegrate)->Name("integrate/aircraft_radau2_3steps");
BENCHMARK(BM_AircraftPreparation)->Name("preparation/aircraft");
BENCHMARK(BM_AircraftFeedback)->Name("feedback/aircraft");
BENCHMARK(BM_AircraftShift)->Name("shift/aircraft");

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strncmp(argv[1], "--steps=", 8) == 0) {
    const int steps = std::atoi(argv[1] + 8);
    auto loop = std::make_unique<ClosedLoop>();
    int failures = 0;
    for (int i = 0; i < steps; ++i) {
      failures += loop->solver().preparation() != ocpgen::Status::success;
      failures += loop->solver().feedback(loop->x(), loop->u()) != ocpgen::Status::success;
      loop->advance();
    }
    std::printf("%d steps, %d failed calls, u0 = %.17g %.17g %.17g %.17g\n", steps, failures,
                loop->u()[0], loop->u()[1], loop->u()[2], loop->u()[3]);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
