#pragma once
// The adapter from the simulator's Controller to a generated RTI solver (docs/architecture.md,
// "The generated solver"): every NodeData field goes to the parameter of the same name, then one
// real-time iteration: preparation(), feedback(x0, u0), shift(). Preparation is run after the
// new parameters are set, so it linearises with the data of the current instant; both phases are
// timed with a steady clock.
//
// The first plan: the spec's known trap ("the rotation matrix leaves SO(3)") is an initial guess
// far from the U-turn's first plan. RtiControllerOptions chooses how the first iterate is made
// and whether a full SQP solve converges it before the first feedback, and again when the
// obstacle flags change (a new obstacle is a new problem for the plan; docs/rti.md, measured).
//
// What only the problem knows comes from the Policy (aircraft_rti_policy.hpp is the aircraft's):
//   Control hold_control(const State& x)          every interval's control in a first iterate
//   bool new_problem(const Horizon& h)             called every step: the data changed so much
//                                                  that the plan is stale (then an SQP solve)
//   void prepare_event_guess(Solver&, const Horizon&)  adjusts the iterate before that solve
//   void read_slacks(const Solver&, ControlResult&)    node 0's slacks into the result
#include <chrono>
#include <optional>
#include <string>
#include <utility>

#include <ocpgen/integrators/integrator.hpp>
#include <ocpgen/rti.hpp>

#include "controller.hpp"
#include "node_parameters.hpp"

namespace flight {

enum class InitialGuess {
  measured_state,    // the measured state at every node, surfaces still, thrust held
  trim_simulation,   // the measured state flown forward with those controls by the model
  reference,         // the state reference of every node (position, velocity, attitude from gamma)
};

struct RtiControllerOptions {
  InitialGuess initial_guess = InitialGuess::reference;
  int initial_sqp_iterations = 3;  // > 0: sqp(x0) with this many iterations before the first step
  int event_sqp_iterations = 10;   // > 0: the same when the policy sees a new problem
  // After a non-zero status: re-initialise the iterate as at the first step and iterate again.
  bool restart_after_failure = true;
  // The solver's RTI scheme (rti_options.hpp); unset keeps the solver's own choice.
  std::optional<ocpgen::RtiScheme> scheme;
};

namespace detail {
template <class M>
M model_of(const ocpgen::RtiSolver<M>&);
}  // namespace detail

template <class Solver, class Policy>
class RtiController final : public Controller {
 public:
  // `solver` must outlive the controller (a generated solver is large: its owner keeps it).
  RtiController(Solver& solver, std::string name, RtiControllerOptions options = {},
                Policy policy = {})
      : solver_(solver), name_(std::move(name)), options_(options), policy_(std::move(policy)) {
    if (options_.scheme) solver_.options().scheme = *options_.scheme;
  }

  std::string name() const override { return name_; }

  ControlResult control(double, const State& x, const Horizon& horizon) override {
    for (int k = 0; k <= N; ++k) set_node(k, horizon[k]);
    const bool new_problem = policy_.new_problem(horizon);
    if (first_) {
      initialise(x, horizon);
      first_ = false;
    } else if (options_.event_sqp_iterations > 0 && new_problem) {
      policy_.prepare_event_guess(solver_, horizon);
      run_sqp(x, options_.event_sqp_iterations);
    }
    ControlResult r = iterate(x);
    if (r.status != 0 && options_.restart_after_failure) {
      // The iterate after a failed step may hold NaN or garbage that every later step inherits:
      // start again from the reference as at the first step, and report what the retry gave.
      const auto t0 = std::chrono::steady_clock::now();
      initialise(x, horizon);
      const std::int64_t restart_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now() - t0)
                                          .count();
      const int failed = r.status;
      const std::int64_t spent = r.preparation_ns + r.feedback_ns + restart_ns;
      r = iterate(x);
      r.failed_status = failed;
      r.preparation_ns += spent;
    }
    solver_.shift();
    return r;
  }

 private:
  using Model = decltype(detail::model_of(std::declval<Solver&>()));

  // One real-time iteration at x: preparation() and feedback(), timed; node 0's slacks.
  ControlResult iterate(const State& x) {
    using clock = std::chrono::steady_clock;
    ControlResult r;
    const auto t0 = clock::now();
    const auto prepared = solver_.preparation();
    const auto t1 = clock::now();
    const auto fed_back = solver_.feedback(x, r.u);
    const auto t2 = clock::now();
    r.preparation_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    r.feedback_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t2 - t1).count();
    r.status =
        static_cast<int>(prepared) != 0 ? static_cast<int>(prepared) : static_cast<int>(fed_back);
    r.qp_iterations = solver_.stats().qp_iterations;
    policy_.read_slacks(solver_, r);
    return r;
  }

  // The policy's held control at every interval; the states as the options say. A failed
  // initial SQP solve leaves its iterate, which the first real-time iteration starts from.
  void initialise(const State& x, const Horizon& horizon) {
    const Control hold = policy_.hold_control(x);
    for (int k = 0; k < N; ++k) solver_.set_control_guess(k, hold);
    State xk = x;
    ocpgen::Integrator<Model> integrator;
    for (int k = 0; k <= N; ++k) {
      switch (options_.initial_guess) {
        case InitialGuess::measured_state: solver_.set_state_guess(k, x); break;
        case InitialGuess::reference: solver_.set_state_guess(k, horizon[k].x_ref); break;
        case InitialGuess::trim_simulation:
          solver_.set_state_guess(k, xk);
          if (k < N) {
            State next{};
            integrator.integrate(xk.data(), hold.data(), solver_.parameters(k).data(), next.data(),
                                 nullptr, nullptr);
            xk = next;
          }
          break;
      }
    }
    if (options_.initial_sqp_iterations > 0) run_sqp(x, options_.initial_sqp_iterations);
  }

  void run_sqp(const State& x, int iterations) {
    const int saved = solver_.sqp_options().max_iterations;
    solver_.sqp_options().max_iterations = iterations;
    solver_.sqp(x);
    solver_.sqp_options().max_iterations = saved;
  }

  void set_node(int k, const NodeData& d) { set_node_parameters(solver_, k, d); }

  Solver& solver_;
  std::string name_;
  RtiControllerOptions options_;
  Policy policy_;
  bool first_ = true;
};

}  // namespace flight
