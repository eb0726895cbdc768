// ocpgen_bench --callgrind-phases: each phase of the N = 20 aircraft once per representative
// point, between callgrind client requests that zero the counters before it and dump them after
// it, labelled "<phase> <calls>" (scripts/callgrind_phases.sh sums the dumps per label). Run under
// `valgrind --tool=callgrind --instr-atstart=no`: the flight and the replay run uninstrumented.
//   preparation, feedback, shift   on a copy of the point's solver, in the order of a step
//   qp           the QP that feedback solved, cold, by a fresh RiccatiIpm
//   integrator   the point's N intervals with sensitivities, as its preparation integrates them
//   advanced_step_preparation, advanced_step_feedback   the same step with RtiScheme::advanced_step
//                (its own replay's points): the QP in the preparation, the predictor as feedback
#include <aircraft_solver.hpp>
#include <valgrind/callgrind.h>

#include <cstdio>
#include <memory>

#include "benchmarks.hpp"
#include "rti_phases.hpp"

namespace ocpgen::bench {
namespace {

using Solver = ::aircraft::Solver;
using Model = ::aircraft::Model;

template <class F>
void dump(const char* label, F&& phase) {
  CALLGRIND_ZERO_STATS;
  phase();
  CALLGRIND_DUMP_STATS_AT(label);
}

}  // namespace

int callgrind_phases() {
  const auto& points = RepresentativePoints<Solver>::get();
  auto work = std::make_unique<Solver>();
  auto qp = std::make_unique<Solver::Qp>();
  auto qp_solution = std::make_unique<Solver::QpSolution>();
  auto ipm = std::make_unique<qp::RiccatiIpm<Solver::dims>>();
  auto integrator = std::make_unique<Integrator<Model>>();
  auto warm = std::make_unique<decltype(Solver::Nlp::warm)>();
  char integrator_label[32];
  std::snprintf(integrator_label, sizeof integrator_label, "integrator %d", Solver::N);
  std::array<double, Model::nx> x_next{};
  std::array<double, Model::nx * Model::nx> Sx{};
  std::array<double, Model::nx * Model::nu> Su{};
  int failures = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (int i = 0; i < points.size(); ++i) {
    *work = points.before(i);
    Solver::Control u{};
    dump("preparation 1", [&] { failures += work->preparation() != Status::success; });
    dump("feedback 1", [&] { failures += work->feedback(points.x(i), u) != Status::success; });
    *qp = work->qp();
    dump("shift 1", [&] { work->shift(); });
    dump("qp 1", [&] { failures += ipm->solve(*qp, *qp_solution) != Status::success; });
    const Solver& s = points.before(i);
    *warm = s.nlp().warm;
    dump(integrator_label, [&] {
      for (int k = 0; k < Solver::N; ++k)
        failures += integrator->integrate((*warm)[static_cast<std::size_t>(k)], s.state(k).data(), s.control(k).data(),
                                          s.parameters(k).data(), x_next.data(), Sx.data(), Su.data()) != Status::success;
    });
  }
  const auto& advanced = RepresentativePoints<Solver>::get(RtiVariant::advanced_step);
  for (int i = 0; i < advanced.size(); ++i) {
    *work = advanced.before(i);
    Solver::Control u{};
    dump("advanced_step_preparation 1", [&] { failures += work->preparation() != Status::success; });
    dump("advanced_step_feedback 1", [&] { failures += work->feedback(advanced.x(i), u) != Status::success; });
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%d points, %d failed calls\n", points.size(), failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace ocpgen::bench
