#pragma once
// One integrator option of the study (kind, stages, steps per interval, Newton iterations) on the
// emitted aircraft model, with the measurements the study makes of it: accuracy against the
// reference flow, linear stability, time per interval.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ocpgen/integrators/integrator.hpp>

#include "aircraft_test_model.hpp"
#include "flight_envelope.hpp"
#include "reference_flow.hpp"
#include "stability.hpp"

namespace ocpgen::bench {

// The emitted aircraft model with its integrator settings replaced.
template <IntegratorKind kind, int stages, int steps, int newton>
struct AircraftWith : aircraft_test::Model {
  static constexpr IntegratorKind integrator = kind;
  static constexpr int integrator_stages = stages;
  static constexpr int integrator_steps = steps;
  static constexpr int newton_iterations = newton;
};

struct Accuracy {
  double erel_cold = 0.0;  // worst Erel over the envelope, first call (no warm start)
  double erel_warm = 0.0;  // worst Erel, warm-started from a call at a nearby state
  double sx = 0.0;         // worst max|Sx - Sx_ref| / max|Sx_ref| (warm)
  double su = 0.0;         // the same for Su
  std::string worst_point; // where erel_warm is reached
  int cold_failures = 0;   // points where the first call did not return Status::success
  int warm_failures = 0;   // the same for the warm-started call
};

struct Option {
  std::string name;
  int steps;
  int newton;  // 0 for RK4
  Tableau tableau;
  Accuracy (*accuracy)(const std::vector<EnvelopePoint>&, const std::vector<Flow>&);
  void (*time)(benchmark::State&, const EnvelopePoint&);
  void (*repeat)(const EnvelopePoint&, int calls);  // for callgrind
};

// A state an RTI iteration earlier: 1 m/s faster, body rates 0.05 rad/s off, surfaces 1 deg off.
inline std::array<double, nx> nearby_state(const std::array<double, nx>& x) {
  std::array<double, nx> y = x;
  y[3] += 1.0;
  for (int i = 15; i < 21; ++i) y[static_cast<std::size_t>(i)] += i < 18 ? 0.05 : 1.0;
  return y;
}

inline double worse(double so_far, double e) { return std::isfinite(e) ? std::max(so_far, e) : std::numeric_limits<double>::infinity(); }

template <std::size_t n>
double relative_max_error(const std::array<double, n>& value, const std::array<double, n>& reference) {
  double e = 0.0, r = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    e = worse(e, std::fabs(value[k] - reference[k]));
    r = std::max(r, std::fabs(reference[k]));
  }
  return e / r;
}

template <class M>
Accuracy accuracy_of(const std::vector<EnvelopePoint>& points, const std::vector<Flow>& flows) {
  const std::array<double, M::np> p = M::default_parameters;
  Accuracy a;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const EnvelopePoint& pt = points[i];
    std::array<double, nx> x_next{};
    std::array<double, nx * nx> Sx{};
    std::array<double, nx * nu> Su{};
    const auto cold = std::make_unique<Integrator<M>>();
    if (cold->integrate(pt.x.data(), pt.u.data(), p.data(), x_next.data(), Sx.data(), Su.data()) != Status::success) ++a.cold_failures;
    a.erel_cold = worse(a.erel_cold, interval_error(pt.x, flows[i].x_next, x_next));
    const auto warm = std::make_unique<Integrator<M>>();
    const std::array<double, nx> before = nearby_state(pt.x);
    warm->integrate(before.data(), pt.u.data(), p.data(), x_next.data(), Sx.data(), Su.data());
    if (warm->integrate(pt.x.data(), pt.u.data(), p.data(), x_next.data(), Sx.data(), Su.data()) != Status::success) ++a.warm_failures;
    const double e = interval_error(pt.x, flows[i].x_next, x_next);
    if (!(e <= a.erel_warm)) a.worst_point = pt.name;
    a.erel_warm = worse(a.erel_warm, e);
    a.sx = worse(a.sx, relative_max_error(Sx, flows[i].Sx));
    a.su = worse(a.su, relative_max_error(Su, flows[i].Su));
  }
  return a;
}

// One interval with sensitivities per iteration, warm-started from the previous iteration.
template <class M>
void time_interval(benchmark::State& state, const EnvelopePoint& pt) {
  const std::array<double, M::np> p = M::default_parameters;
  const auto integrator = std::make_unique<Integrator<M>>();
  std::array<double, nx> x_next{};
  std::array<double, nx * nx> Sx{};
  std::array<double, nx * nu> Su{};
  for (auto _ : state) {
    const Status s = integrator->integrate(pt.x.data(), pt.u.data(), p.data(), x_next.data(), Sx.data(), Su.data());
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(Sx.data());
    benchmark::DoNotOptimize(Su.data());
    benchmark::ClobberMemory();
  }
}

template <class M>
void repeat_interval(const EnvelopePoint& pt, int calls) {
  const std::array<double, M::np> p = M::default_parameters;
  const auto integrator = std::make_unique<Integrator<M>>();
  std::array<double, nx> x_next{};
  std::array<double, nx * nx> Sx{};
  std::array<double, nx * nu> Su{};
  for (int c = 0; c < calls; ++c) {
    const Status s = integrator->integrate(pt.x.data(), pt.u.data(), p.data(), x_next.data(), Sx.data(), Su.data());
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(Sx.data());
  }
}

template <IntegratorKind kind, int stages>
Tableau tableau_of() {
  if constexpr (kind == IntegratorKind::explicit_rk4) {
    return {{{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1, 0}}, {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6}};
  } else {
    constexpr ButcherTableau<stages> t = CollocationTableau<kind, stages>::value;
    Tableau out;
    for (int i = 0; i < stages; ++i) {
      out.A.emplace_back(t.A[static_cast<std::size_t>(i)].begin(), t.A[static_cast<std::size_t>(i)].end());
      out.b.push_back(t.b[static_cast<std::size_t>(i)]);
    }
    return out;
  }
}

inline std::string kind_name(IntegratorKind kind, int stages) {
  switch (kind) {
    case IntegratorKind::explicit_rk4: return "RK4";
    case IntegratorKind::radau_iia: return "RadauIIA_s" + std::to_string(stages);
    case IntegratorKind::gauss_legendre: return "GaussLegendre_s" + std::to_string(stages);
  }
  return "unknown";
}

template <IntegratorKind kind, int stages, int steps, int newton>
Option make_option() {
  using M = AircraftWith<kind, stages, steps, newton>;
  const bool implicit = kind != IntegratorKind::explicit_rk4;
  std::string name = kind_name(kind, stages) + "/steps:" + std::to_string(steps);
  if (implicit) name += "/newton:" + std::to_string(newton);
  return {name, steps, implicit ? newton : 0, tableau_of<kind, stages>(), &accuracy_of<M>, &time_interval<M>, &repeat_interval<M>};
}

// Options of one kind and stage count, for each listed step count.
template <IntegratorKind kind, int stages, int newton, int... steps>
void add_options(std::vector<Option>& options) {
  (options.push_back(make_option<kind, stages, steps, newton>()), ...);
}

std::vector<Option> rk4_options();
std::vector<Option> radau2_options();
std::vector<Option> radau3_options();
std::vector<Option> gauss2_options();

}  // namespace ocpgen::bench
