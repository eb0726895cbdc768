#pragma once
// The RTI phases of one generated aircraft solver at the representative points: each iteration
// copies the point's solver (outside the timing) and times one phase on the copy, cycling over
// the points, so every call is the closed loop's call at that point, warm from its previous step.
//   BM_RTI_Preparation/<name>  preparation() after the step's node data are set
//   BM_RTI_Feedback/<name>     feedback(x, u) after that preparation
//   BM_RTI_Step/<name>         preparation(), feedback(x, u) and shift(): the whole step
//   BM_Integrator/<name>       one interval with sensitivities, as the preparation integrates it
//                              (the iterate's x_k, u_k, p_k and interval k's warm start), over k
// Counters (means over the points): the QP's iterations (the feedback's; with the advanced-step
// scheme the preparation's at the predicted state, or the fallback's), the envelope rows active in
// that QP's solution (node, row pairs), and the feedbacks the tangential predictor answered
// (advanced step; 0 for the standard scheme).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>

#include "representative_points.hpp"

namespace ocpgen::bench {

// A row counts as active when its multiplier exceeds this (the envelope's L1 weight is 1e3;
// an inactive row's interior-point multiplier is of the order of the final barrier parameter).
inline constexpr double active_multiplier = 1e-3;

// Envelope rows (CL_max .. TR_min) with a multiplier above active_multiplier in the solution of
// the QP that `solver`'s last feedback solved, over nodes 0..N-1.
template <class Solver>
int envelope_rows_active(const Solver& solver) {
  const auto& qp = solver.qp();
  const auto& m = solver.multipliers();
  int active = 0;
  for (int k = 0; k < Solver::N; ++k) {
    for (int j = flight::SoftRowIndex::CL_max; j <= flight::SoftRowIndex::TR_min; ++j) {
      const int row = qp.idxs[static_cast<std::size_t>(k)](j);
      active += std::max(m.lam_lg[static_cast<std::size_t>(k)](row), m.lam_ug[static_cast<std::size_t>(k)](row)) > active_multiplier;
    }
  }
  return active;
}

// The counters every RTI benchmark reports, from one untimed feedback per point.
template <class Solver>
void rti_counters(benchmark::State& state, const RepresentativePoints<Solver>& points) {
  auto work = std::make_unique<Solver>();
  double iterations = 0.0, active = 0.0, predicted = 0.0;
  for (int i = 0; i < points.size(); ++i) {
    *work = points.before(i);
    typename Solver::Control u{};
    work->preparation();
    const int preparation_qp = work->stats().qp_iterations;
    const long predictor_feedbacks = work->stats().predictor_feedbacks;
    work->feedback(points.x(i), u);
    const bool by_predictor = work->stats().predictor_feedbacks > predictor_feedbacks;
    iterations += by_predictor ? preparation_qp : work->stats().qp_iterations;
    predicted += by_predictor;
    active += envelope_rows_active(*work);
  }
  state.counters["qp_iterations"] = iterations / points.size();
  state.counters["envelope_rows_active"] = active / points.size();
  state.counters["predictor_feedbacks"] = predicted / points.size();
}

enum class RtiPhase { preparation, feedback, step };

template <class Solver>
void rti_phase(benchmark::State& state, RtiPhase phase, RtiVariant variant) {
  const auto& points = RepresentativePoints<Solver>::get(variant);
  auto work = std::make_unique<Solver>();
  typename Solver::Control u{};
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    *work = phase == RtiPhase::feedback ? points.prepared(i) : points.before(i);
    state.ResumeTiming();
    if (phase != RtiPhase::feedback) benchmark::DoNotOptimize(work->preparation());
    if (phase != RtiPhase::preparation) benchmark::DoNotOptimize(work->feedback(points.x(i), u));
    if (phase == RtiPhase::step) work->shift();
    benchmark::ClobberMemory();
    i = (i + 1) % points.size();
  }
  rti_counters(state, points);
}

template <class Solver>
void integrator_interval(benchmark::State& state) {
  using Model = typename Solver::Model;
  const auto& points = RepresentativePoints<Solver>::get();
  auto integrator = std::make_unique<Integrator<Model>>();
  std::array<double, Model::nx> x_next{};
  std::array<double, Model::nx * Model::nx> Sx{};
  std::array<double, Model::nx * Model::nu> Su{};
  int i = 0, k = 0;
  for (auto _ : state) {
    const Solver& s = points.before(i);
    auto warm = s.nlp().warm[static_cast<std::size_t>(k)];
    benchmark::DoNotOptimize(integrator->integrate(warm, s.state(k).data(), s.control(k).data(),
                                                   s.parameters(k).data(), x_next.data(), Sx.data(), Su.data()));
    benchmark::ClobberMemory();
    if (++k == Solver::N) {
      k = 0;
      i = (i + 1) % points.size();
    }
  }
}

// Registers the three phases of `name` (e.g. "aircraft", "aircraft_advanced_step") with the
// points of `variant`.
template <class Solver>
void register_rti(const std::string& name, RtiVariant variant = RtiVariant::standard) {
  const std::pair<const char*, RtiPhase> phases[] = {
      {"BM_RTI_Preparation/", RtiPhase::preparation}, {"BM_RTI_Feedback/", RtiPhase::feedback}, {"BM_RTI_Step/", RtiPhase::step}};
  for (const auto& [prefix, phase] : phases) {
    benchmark::RegisterBenchmark((prefix + name).c_str(), [phase, variant](benchmark::State& state) {
      rti_phase<Solver>(state, phase, variant);
    })->Unit(benchmark::kMicrosecond);
  }
}

template <class Solver>
void register_integrator(const std::string& name) {
  benchmark::RegisterBenchmark(("BM_Integrator/" + name).c_str(), integrator_interval<Solver>)->Unit(benchmark::kMicrosecond);
}

}  // namespace ocpgen::bench
