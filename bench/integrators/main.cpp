// The integrator study on the aircraft (the spec's "stiffness" and its accuracy table).
//   bench_integrators [google benchmark flags]     time per interval with sensitivities, every
//                                                 option, with its accuracy as counters
//   bench_integrators --accuracy                  the accuracy and stability table (Markdown)
//   bench_integrators --callgrind=<option> --calls=<n>   n intervals of one option, for callgrind
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstring>
#include <random>

#include "integrator_options.hpp"

namespace ocpgen::bench {
namespace {

using Model = aircraft_test::Model;
constexpr int nw = nx + nu;

// ode_forward against the dense Jacobians with a full, non-identity S (the emitted product is a
// loop over the sparsity pattern; the reference below depends on it).
bool forward_product_is_exact(const std::vector<EnvelopePoint>& points) {
  const std::array<double, Model::np> p = Model::default_parameters;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (const EnvelopePoint& pt : points) {
    std::array<double, nx * nw> S{}, dS{};
    for (double& s : S) s = d(rng);
    std::array<double, nx> f{}, f2{};
    std::array<double, nx * nx> Jx{};
    std::array<double, nx * nu> Ju{};
    Model::ode_forward(pt.x.data(), pt.u.data(), p.data(), S.data(), f.data(), dS.data());
    Model::ode_jacobian(pt.x.data(), pt.u.data(), p.data(), f2.data(), Jx.data(), Ju.data());
    for (int j = 0; j < nw; ++j) {
      for (int i = 0; i < nx; ++i) {
        double ref = j < nx ? 0.0 : Ju[static_cast<std::size_t>(i + (j - nx) * nx)], size = std::fabs(ref);
        for (int c = 0; c < nx; ++c) {
          const double t = Jx[static_cast<std::size_t>(i + c * nx)] * S[static_cast<std::size_t>(c + j * nx)];
          ref += t;
          size += std::fabs(t);
        }
        if (std::fabs(dS[static_cast<std::size_t>(i + j * nx)] - ref) > 1e-13 * (1.0 + size)) return false;
      }
    }
  }
  return true;
}

std::vector<Option> all_options() {
  std::vector<Option> all;
  for (auto family : {rk4_options, radau2_options, radau3_options, gauss2_options}) {
    for (Option& o : family()) all.push_back(std::move(o));
  }
  return all;
}

std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.2g}", v) : "diverges"; }

void print_accuracy_table(const std::vector<Option>& options, const std::vector<EnvelopePoint>& points,
                          const std::vector<Flow>& flows, const std::vector<std::complex<double>>& eig) {
  double fastest = 0.0;
  for (const auto& l : eig) fastest = std::min(fastest, l.real());
  fmt::print("envelope: {} points; reference dopri5 steps per interval: ", points.size());
  for (const Flow& f : flows) fmt::print("{} ", f.steps);
  fmt::print("\nmost negative real part of an eigenvalue of df/dx over the envelope: {:.1f} 1/s\n\n", fastest);
  fmt::print("| option | Erel (cold) | Erel (warm) | Sx error | Su error | max abs R(h lambda) | worst point (warm) | failures cold, warm |\n");
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  for (const Option& o : options) {
    const Accuracy a = o.accuracy(points, flows);
    const double R = max_amplification(o.tableau, Model::dt / o.steps, eig);
    fmt::print("| {} | {} | {} | {} | {} | {:.6f} | {} | {}, {} |\n", o.name, sci(a.erel_cold), sci(a.erel_warm), sci(a.sx),
               sci(a.su), R, a.worst_point, a.cold_failures, a.warm_failures);
  }
}

void BM_ModelOde(benchmark::State& state, const EnvelopePoint& pt) {
  const std::array<double, Model::np> p = Model::default_parameters;
  std::array<double, nx> f{};
  for (auto _ : state) {
    Model::ode(pt.x.data(), pt.u.data(), p.data(), f.data());
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
}

void BM_ModelOdeJacobian(benchmark::State& state, const EnvelopePoint& pt) {
  const std::array<double, Model::np> p = Model::default_parameters;
  std::array<double, nx> f{};
  std::array<double, nx * nx> Jx{};
  std::array<double, nx * nu> Ju{};
  for (auto _ : state) {
    Model::ode_jacobian(pt.x.data(), pt.u.data(), p.data(), f.data(), Jx.data(), Ju.data());
    benchmark::DoNotOptimize(Jx.data());
    benchmark::ClobberMemory();
  }
}

void BM_ModelOdeForward(benchmark::State& state, const EnvelopePoint& pt) {
  const std::array<double, Model::np> p = Model::default_parameters;
  std::array<double, nx> f{};
  std::array<double, nx * nw> S{}, dS{};
  for (std::size_t k = 0; k < S.size(); ++k) S[k] = 1.0 / static_cast<double>(k + 1);
  for (auto _ : state) {
    Model::ode_forward(pt.x.data(), pt.u.data(), p.data(), S.data(), f.data(), dS.data());
    benchmark::DoNotOptimize(dS.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace
}  // namespace ocpgen::bench

int main(int argc, char** argv) {
  using namespace ocpgen::bench;
  benchmark::Initialize(&argc, argv);
  const std::vector<EnvelopePoint> points = flight_envelope();
  if (!forward_product_is_exact(points)) {
    fmt::print(stderr, "ode_forward disagrees with the dense Jacobian product\n");
    return 1;
  }
  const std::vector<Option> options = all_options();
  std::vector<Flow> flows;
  for (const EnvelopePoint& pt : points) flows.push_back(reference_flow(pt, Model::dt));
  const EnvelopePoint& timed = points[3];  // 50 m/s, banked, every surface deflected and moving

  std::string callgrind;
  int calls = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--accuracy") == 0) {
      print_accuracy_table(options, points, flows, jacobian_eigenvalues(points));
      return 0;
    }
    if (std::strncmp(argv[i], "--callgrind=", 12) == 0) callgrind = argv[i] + 12;
    else if (std::strncmp(argv[i], "--calls=", 8) == 0) calls = std::atoi(argv[i] + 8);
    else {
      fmt::print(stderr, "unknown argument {}\n", argv[i]);
      return 2;
    }
  }
  if (!callgrind.empty()) {
    for (const Option& o : options) {
      if (o.name == callgrind) {
        o.repeat(timed, calls);
        return 0;
      }
    }
    fmt::print(stderr, "no option named {}\n", callgrind);
    return 2;
  }

  benchmark::RegisterBenchmark("Model/ode", BM_ModelOde, timed);
  benchmark::RegisterBenchmark("Model/ode_jacobian", BM_ModelOdeJacobian, timed);
  benchmark::RegisterBenchmark("Model/ode_forward", BM_ModelOdeForward, timed);
  for (const Option& o : options) {
    const Accuracy a = o.accuracy(points, flows);
    benchmark::RegisterBenchmark(o.name.c_str(), [&o, a, &timed](benchmark::State& state) {
      o.time(state, timed);
      state.counters["Erel_warm"] = a.erel_warm;
      state.counters["Erel_cold"] = a.erel_cold;
      state.counters["Sx_err"] = a.sx;
      state.counters["failures"] = a.cold_failures + a.warm_failures;
    })->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
