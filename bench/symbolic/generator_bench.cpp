// The generator on the aircraft ODE: building f, its 22 x 26 Jacobian, and emitting the functions
// (counters: operation nodes of f, of the Jacobian's nonzeros, structural nonzeros).
#include <benchmark/benchmark.h>

#include "ad/derivatives.hpp"
#include "aircraft_ode.hpp"
#include "emit/cpp_function.hpp"
#include "emit/model_emitter.hpp"
#include "expr/evaluator.hpp"
#include "test_functions.hpp"

namespace {

using namespace ocpgen;

std::vector<expr::Expr> state_and_control(const test::AircraftOde& a) { return expr::vertcat({a.x, a.u}).entries(); }

void BM_BuildOde(benchmark::State& state) {
  for (auto _ : state) {
    expr::Graph g;
    benchmark::DoNotOptimize(test::build_aircraft_ode(g).f.size());
  }
  expr::Graph g;
  const test::AircraftOde a = test::build_aircraft_ode(g);
  const expr::OperationCount c = expr::count_operations(a.f);
  state.counters["f_nodes"] = c.nodes;
  state.counters["f_flops"] = c.flops;
}
BENCHMARK(BM_BuildOde)->Unit(benchmark::kMillisecond);

void BM_Jacobian(benchmark::State& state) {
  for (auto _ : state) {
    expr::Graph g;
    const test::AircraftOde a = test::build_aircraft_ode(g);
    benchmark::DoNotOptimize(ad::jacobian(a.f, state_and_control(a)).values.size());
  }
  expr::Graph g;
  const test::AircraftOde a = test::build_aircraft_ode(g);
  const ad::SparseMatrix J = ad::jacobian(a.f, state_and_control(a));
  std::vector<expr::Expr> both = a.f;
  both.insert(both.end(), J.values.begin(), J.values.end());
  const expr::OperationCount fc = expr::count_operations(a.f), jc = expr::count_operations(J.values),
                             all = expr::count_operations(both);
  state.counters["J_nonzeros"] = J.pattern.nnz();
  state.counters["J_nodes"] = jc.nodes;
  state.counters["f_and_J_nodes"] = all.nodes;
  state.counters["f_and_J_flops_over_f"] = static_cast<double>(all.flops) / fc.flops;
}
BENCHMARK(BM_Jacobian)->Unit(benchmark::kMillisecond);

void BM_VariationalProduct(benchmark::State& state) {
  expr::Graph g;
  const test::AircraftOde a = test::build_aircraft_ode(g);
  const ad::SparseMatrix J = ad::jacobian(a.f, state_and_control(a));
  const expr::Matrix S = expr::Matrix::variables(g, "S", 22, 26);
  for (auto _ : state) benchmark::DoNotOptimize(test::variational_rhs(a, S, J).size());
  std::vector<expr::Expr> both = a.f;
  const expr::Matrix dS = test::variational_rhs(a, S, J);
  both.insert(both.end(), dS.entries().begin(), dS.entries().end());
  state.counters["f_and_dS_flops_over_f"] =
      static_cast<double>(expr::count_operations(both).flops) / expr::count_operations(a.f).flops;
}
BENCHMARK(BM_VariationalProduct)->Unit(benchmark::kMillisecond);

// Everything `ocpgen` does for the model header of a small aircraft problem: build, differentiate,
// emit, render.
void BM_EmitModel(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) bytes = emit::emit_model(test::aircraft_problem()).front().content.size();
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EmitModel)->Unit(benchmark::kMillisecond);

}  // namespace
