// BM_Ipopt_Solve/aircraft: Ipopt solving the same NLP as the RTI (N = 20; reference/, exact
// Hessian, tol 1e-10, as apps/rti_vs_nmpc's converged controller) at each representative point,
// warm-started from its own converged solution of the previous step shifted one interval,
// primal and dual (IpoptStart::shifted_primal_dual). That previous solve starts from the RTI's
// plan of the previous step; it is done once, outside the timing.
#include <benchmark/benchmark.h>

#include <aircraft_solver.hpp>
#include <cstdio>
#include <cstdlib>
#include <ocpgen_reference/shifted_solution.hpp>
#include <ocpgen_reference/solve.hpp>
#include <vector>

#include "benchmarks.hpp"
#include "representative_points.hpp"

namespace ocpgen::bench {
namespace {

namespace ref = ocpgen::reference;
using Solver = ::aircraft::Solver;
using Model = ::aircraft::Model;
constexpr int N = Model::N;

ref::Parameters<Model> parameters(int step) {
  ref::Parameters<Model> p(N + 1);
  for (int k = 0; k <= N; ++k) flight::model_node_data(UturnFlight::get().node(step, k)).to_parameters(p[static_cast<std::size_t>(k)]);
  return p;
}

// The RTI's plan at step s - 1, after its feedback: the point's solver before its shift, i.e.
// node k - 1 of the shifted iterate the point starts from, and the applied control at node 0.
ref::Guess<Model> previous_rti_plan(const Solver& point, int s) {
  const FlightStep& previous = UturnFlight::get().steps()[static_cast<std::size_t>(s - 1)];
  ref::Guess<Model> g = ref::constant_guess<Model>(previous.x);
  for (int k = 1; k <= N; ++k) g.x[static_cast<std::size_t>(k)] = point.state(k - 1);
  g.u[0] = previous.u;
  for (int k = 1; k < N; ++k) g.u[static_cast<std::size_t>(k)] = point.control(k - 1);
  return g;
}

struct IpoptPoint {
  ref::Parameters<Model> p;
  ref::Solution<Model> warm;  // the previous step's solution, shifted
};

const std::vector<IpoptPoint>& ipopt_points() {
  static const std::vector<IpoptPoint> all = [] {
    const auto& rti = RepresentativePoints<Solver>::get();
    std::vector<IpoptPoint> v;
    for (int i = 0; i < rti.size(); ++i) {
      const int s = first_point + i;
      const ref::Solution<Model> previous =
          ref::solve<Model>(UturnFlight::get().steps()[static_cast<std::size_t>(s - 1)].x, parameters(s - 1),
                            previous_rti_plan(rti.before(i), s));
      if (!previous.converged) {
        std::fprintf(stderr, "ocpgen_bench: Ipopt did not converge at step %d (%s)\n", s - 1, previous.status_name.c_str());
        std::exit(1);
      }
      IpoptPoint point{parameters(s), {}};
      point.warm = ref::shifted_solution<Model>(previous, point.p);
      v.push_back(std::move(point));
    }
    return v;
  }();
  return all;
}

void ipopt_solve(benchmark::State& state) {
  const auto& all = ipopt_points();
  const auto& rti = RepresentativePoints<Solver>::get();
  double iterations = 0.0, converged = 0.0, calls = 0.0;
  int i = 0;
  for (auto _ : state) {
    const ref::Solution<Model> s = ref::solve<Model>(rti.x(i), all[static_cast<std::size_t>(i)].p, all[static_cast<std::size_t>(i)].warm);
    iterations += s.iterations;
    converged += s.converged;
    calls += 1.0;
    i = (i + 1) % rti.size();
  }
  state.counters["ipopt_iterations"] = iterations / calls;
  state.counters["converged"] = converged / calls;
}

}  // namespace

void register_ipopt() {
  // Google Benchmark's own iteration count (a fixed one would enter the name): about 6 solves
  // per repetition at its default minimum time, cycling over the points.
  benchmark::RegisterBenchmark("BM_Ipopt_Solve/aircraft", ipopt_solve)->Unit(benchmark::kMicrosecond);
}

}  // namespace ocpgen::bench
