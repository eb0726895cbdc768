// Studies of RiccatiIpm on the aircraft QP (tests/qp/data/aircraft_N20.txt): the cold start
// without the scaled mu0, the price of the KKT residual, and the QP cut or padded to other state
// dimensions. The aircraft QP itself at N = 20, 50, 100 is ocpgen_bench's BM_QP (bench/ocpgen_bench).
#include <benchmark/benchmark.h>

#include <memory>

#include "ocp_qp_text.hpp"
#include "ocpgen/qp/ocp_qp_residual.hpp"
#include "ocpgen/qp/riccati_ipm.hpp"
#include "solve_repeatedly.hpp"

namespace ocpgen::qp::test {
namespace {

using bench::solve_repeatedly;


// The same cold start without IpmOptions::scale_mu0 (mu0 = 1 instead of the largest linear cost
// term; the default before 2026-12-13).
void BM_AircraftUnscaledMu0(benchmark::State& state) {
  constexpr Dims dm = aircraft_dims(20);
  auto qp = std::make_unique<OcpQp<dm>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp);
  IpmOptions options;
  options.scale_mu0 = false;
  solve_repeatedly(state, *qp, options);
}
BENCHMARK(BM_AircraftUnscaledMu0)->Name("aircraft_unscaled_mu0/N:20")->Unit(benchmark::kMicrosecond);

// The public KKT residual (ocp_qp_residual.hpp) at the IPM's solution: the price of evaluating it
// once per IPM iteration, against the IPM's per-iteration time above.
void BM_Residual(benchmark::State& state) {
  constexpr Dims dm = aircraft_dims(20);
  auto qp = std::make_unique<OcpQp<dm>>();
  auto sol = std::make_unique<OcpQpSolution<dm>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *qp);
  auto solver = std::make_unique<RiccatiIpm<dm>>();
  solver->solve(*qp, *sol);
  for (auto _ : state) benchmark::DoNotOptimize(ocp_qp_residual(*qp, *sol).max());
}
BENCHMARK(BM_Residual)->Name("aircraft_residual/N:20")->Unit(benchmark::kMicrosecond);

// Scaling in nx: the aircraft QP with nx states; the first min(nx, 22) states keep the aircraft's
// data, the others are decoupled, stable, unconstrained states with a quadratic cost.
template <int nx>
void BM_AircraftStates(benchmark::State& state) {
  constexpr Dims big = aircraft_dims(20);
  constexpr Dims dm{20, nx, 4, 4, 4, 8, 7, 7, 7};
  constexpr int n = nx < 22 ? nx : 22;
  auto full = std::make_unique<OcpQp<big>>();
  fill_aircraft_qp(read_ocpqp_text(aircraft_qp_path()), *full);
  auto qp = std::make_unique<OcpQp<dm>>();
  auto pad = [](auto& dst, const auto& src, double diagonal) {
    dst.setZero();
    dst.template topLeftCorner<n, (std::decay_t<decltype(dst)>::ColsAtCompileTime == nx ? n : 4)>() =
        src.template topLeftCorner<n, (std::decay_t<decltype(dst)>::ColsAtCompileTime == nx ? n : 4)>();
    for (int i = n; i < nx; ++i) dst(i, i) = diagonal;
  };
  auto pad_q = [&pad](const auto& src) {  // Q is stored packed: padded as a full matrix
    Mat<nx, nx> q;
    pad(q, src.full(), 1.0);
    return q;
  };
  qp->x0.setZero();
  qp->x0.template head<n>() = full->x0.template head<n>();
  for (int k = 0; k <= 20; ++k) {
    qp->Q[k] = pad_q(full->Q[k]);
    qp->q[k].setZero();
    qp->q[k].template head<n>() = full->q[k].template head<n>();
    for (int i = 0; i < 4; ++i) qp->idxbx[k](i) = (full->idxbx[k](i) - 22 + n + nx) % nx;
    qp->lbx[k] = full->lbx[k];
    qp->ubx[k] = full->ubx[k];
    if (k == 20) break;
    pad(qp->A[k], full->A[k], 0.9);
    qp->B[k].setZero();
    qp->B[k].template topRows<n>() = full->B[k].template topRows<n>();
    qp->b[k].setZero();
    qp->S[k].setZero();
    qp->R[k] = full->R[k];
    qp->r[k] = full->r[k];
    qp->idxbu[k] = full->idxbu[k];
    qp->lbu[k] = full->lbu[k];
    qp->ubu[k] = full->ubu[k];
    qp->C[k].setZero();
    qp->C[k].template leftCols<n>() = full->C[k].template leftCols<n>();
    qp->D[k] = full->D[k];
    qp->lg[k] = full->lg[k];
    qp->ug[k] = full->ug[k];
    qp->idxs[k] = full->idxs[k];
    qp->Zl[k] = full->Zl[k];
    qp->Zu[k] = full->Zu[k];
    qp->zl[k] = full->zl[k];
    qp->zu[k] = full->zu[k];
  }
  qp->CN.setZero();
  qp->CN.template leftCols<n>() = full->CN.template leftCols<n>();
  qp->lgN = full->lgN;
  qp->ugN = full->ugN;
  qp->idxsN = full->idxsN;
  qp->ZlN = full->ZlN;
  qp->ZuN = full->ZuN;
  qp->zlN = full->zlN;
  qp->zuN = full->zuN;
  solve_repeatedly(state, *qp);
}
BENCHMARK(BM_AircraftStates<8>)->Name("aircraft_states/nx:8")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AircraftStates<16>)->Name("aircraft_states/nx:16")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AircraftStates<22>)->Name("aircraft_states/nx:22")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AircraftStates<32>)->Name("aircraft_states/nx:32")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AircraftStates<48>)->Name("aircraft_states/nx:48")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ocpgen::qp::test

BENCHMARK_MAIN();
