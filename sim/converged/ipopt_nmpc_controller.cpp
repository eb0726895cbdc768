#include "ipopt_nmpc_controller.hpp"

#include <aircraft_solver.hpp>
#include <algorithm>
#include <chrono>
#include <ocpgen_reference/shifted_solution.hpp>
#include <ocpgen_reference/solve.hpp>
#include <optional>

#include "node_parameters.hpp"

namespace flight {

namespace ref = ocpgen::reference;
using Model = ::aircraft::Model;

namespace {

static_assert(Model::N == N && Model::nx == StateIndex::u4 + 1 && Model::nu == 4, "the simulator's sizes");

// The cold start, the RTI controller's first iterate (InitialGuess::reference): each node's state
// reference with the measured actuator states, surfaces still and thrust held.
ref::Guess<Model> reference_guess(const State& x, const Horizon& horizon) {
  ref::Guess<Model> g = ref::constant_guess<Model>(x);
  for (int k = 1; k <= N; ++k) {
    for (int i = 0; i < StateIndex::u1; ++i) g.x[k][i] = horizon[k].x_ref[i];
  }
  for (int k = 0; k < N; ++k) g.u[k] = {0.0, 0.0, 0.0, x[StateIndex::u4]};
  return g;
}

// Newton steps with the exact Hessian (the default for a generated model: docs/reference.md).
ref::Options ipopt_options(double tol) {
  ref::Options o;
  o.tol = tol;
  return o;
}

}  // namespace

struct IpoptNmpcController::Plan {
  std::optional<ref::Solution<Model>> previous;

  // The same translation of the runtime data as the RTI controller's (node_parameters.hpp): both
  // solve with the same parameters.
  static ref::Parameters<Model> parameters(const Horizon& horizon) {
    ref::Parameters<Model> p(Model::N + 1);
    for (int k = 0; k <= N; ++k) model_node_data(horizon[k]).to_parameters(p[k]);
    return p;
  }
};

IpoptNmpcController::IpoptNmpcController(IpoptNmpcOptions options)
    : options_(options), plan_(std::make_unique<Plan>()) {}

IpoptNmpcController::~IpoptNmpcController() = default;

ControlResult IpoptNmpcController::control(double t, const State& x, const Horizon& horizon) {
  const auto start = std::chrono::steady_clock::now();
  const ref::Parameters<Model> p = plan_->parameters(horizon);
  const ref::Options o = ipopt_options(options_.tol);
  IpoptSolveRecord record;
  record.t = t;
  record.warm = plan_->previous.has_value() && options_.start != IpoptStart::cold;
  ref::Solution<Model> s;
  if (record.warm) {
    const ref::Solution<Model> shifted = ref::shifted_solution<Model>(*plan_->previous, p);
    s = options_.start == IpoptStart::shifted_primal_dual
            ? ref::solve<Model>(x, p, shifted, o)
            : ref::solve<Model>(x, p, ref::Guess<Model>{shifted.x, shifted.u}, o);
    record.cpu_time += s.cpu_time;
  }
  if (!record.warm || !s.converged) {
    record.retried = record.warm;
    s = ref::solve<Model>(x, p, reference_guess(x, horizon), o);
    record.cpu_time += s.cpu_time;
  }
  record.converged = s.converged;
  record.status = s.status_name;
  record.iterations = s.iterations;

  ControlResult r;
  r.u = s.u[0];
  r.status = s.converged ? 0 : (s.status != 0 ? s.status : -1);
  r.qp_iterations = s.iterations;
  read_node0_slacks(s.sl[0], s.su[0], r);
  plan_->previous = std::move(s);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  r.feedback_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count();
  record.wall_time = 1e-9 * static_cast<double>(r.feedback_ns);
  solves_.push_back(record);
  return r;
}

}  // namespace flight
