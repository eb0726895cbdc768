#pragma once
// The solver of one horizon at the representative points (uturn_flight.hpp): the U-turn's
// measured states replayed through a generated aircraft solver of N intervals, one real-time
// iteration per step as the simulator's RtiController makes it (node data set, preparation,
// feedback, shift; the first step from the state reference with 3 SQP iterations), and at each
// representative point a copy of the solver before its preparation (parameters set, warm from
// the previous step) and after it. The benchmarks run each phase on a copy of these, so every
// call starts from the same point. A generated solver is fixed-size storage, but not trivially
// copyable (Eigen's fixed-size matrices define their own copy constructor): copies are made by
// its copy assignment, and since no member points into the object, a copy is an independent
// solver (checked by ocpgen_bench --check: point_checks.hpp).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <type_traits>
#include <vector>

#include "node_parameters.hpp"
#include "uturn_flight.hpp"

namespace ocpgen::bench {

// The RTI schemes the points are replayed with (RtiOptions::scheme), each with the options' QP
// start or a cold one (RtiOptions::qp_warm_start): each has its own replay,
// since the options decide the iterate every later step starts from. The measured states are the
// standard scheme's closed loop's in all.
enum class RtiVariant { standard, advanced_step, standard_cold_qp, advanced_step_cold_qp };
inline constexpr int rti_variants = 4;

template <class Solver>
class RepresentativePoints {
 public:
  using State = typename Solver::State;
  using Control = typename Solver::Control;
  static constexpr int N = Solver::N;
  static_assert(N < max_nodes, "uturn_flight.hpp keeps node data for N <= 100");
  static_assert(std::is_copy_assignable_v<Solver> && std::is_copy_constructible_v<Solver>);

  // Replayed on first use.
  static const RepresentativePoints& get(RtiVariant variant = RtiVariant::standard) {
    static std::array<std::unique_ptr<const RepresentativePoints>, rti_variants> replays;
    auto& replay = replays[static_cast<std::size_t>(variant)];
    if (!replay) replay.reset(new RepresentativePoints(variant));
    return *replay;
  }

  static constexpr int size() { return points; }
  // Point i's solver with the step's node data set, before its preparation.
  const Solver& before(int i) const { return *before_[static_cast<std::size_t>(i)]; }
  // The same after preparation().
  const Solver& prepared(int i) const { return *prepared_[static_cast<std::size_t>(i)]; }
  // The measured state of point i.
  const State& x(int i) const { return UturnFlight::get().steps()[static_cast<std::size_t>(first_point + i)].x; }
  // The control the replay applied at flight step s (every step up to the last point).
  const Control& replayed_control(int s) const { return u_[static_cast<std::size_t>(s)]; }

 private:
  explicit RepresentativePoints(RtiVariant variant) {
    const UturnFlight& flight = UturnFlight::get();
    auto solver = std::make_unique<Solver>();
    configure(*solver, variant);
    const int steps = static_cast<int>(flight.steps().size());
    for (int s = 0; s < steps; ++s) {
      for (int k = 0; k <= N; ++k) flight::set_node_parameters(*solver, k, flight.node(s, k));
      const State& x = flight.steps()[static_cast<std::size_t>(s)].x;
      if (s == 0) start(*solver, x);
      const bool point = s >= first_point;
      if (point) before_.push_back(std::make_unique<Solver>(*solver));
      bool ok = solver->preparation() == Status::success;
      if (point) prepared_.push_back(std::make_unique<Solver>(*solver));
      ok = solver->feedback(x, u_.emplace_back()) == Status::success && ok;
      if (!ok) {
        std::fprintf(stderr, "ocpgen_bench: the N = %d replay failed at t = %g s\n", N, flight.steps()[static_cast<std::size_t>(s)].t);
        std::exit(1);
      }
      solver->shift();
    }
  }

  // The simulator's first iterate (RtiControllerOptions' defaults: InitialGuess::reference,
  // 3 SQP iterations; AircraftRtiPolicy's held control: surfaces still, thrust held).
  static void start(Solver& solver, const State& x) {
    const UturnFlight& flight = UturnFlight::get();
    Control hold{};
    hold[flight::ControlIndex::u4ref] = x[flight::StateIndex::u4];
    for (int k = 0; k < N; ++k) solver.set_control_guess(k, hold);
    for (int k = 0; k <= N; ++k) solver.set_state_guess(k, flight.node(0, k).x_ref);
    const int saved = solver.sqp_options().max_iterations;
    solver.sqp_options().max_iterations = 3;
    solver.sqp(x);
    solver.sqp_options().max_iterations = saved;
  }

  // The scheme's options on a fresh solver.
  static void configure(Solver& solver, RtiVariant variant) {
    const bool advanced = variant == RtiVariant::advanced_step || variant == RtiVariant::advanced_step_cold_qp;
    solver.options().scheme = advanced ? RtiScheme::advanced_step : RtiScheme::standard;
    // the options' own QP start otherwise: the N = 20 replay must be the closed loop's (--check)
    if (variant == RtiVariant::standard_cold_qp || variant == RtiVariant::advanced_step_cold_qp)
      solver.options().qp_warm_start = false;
  }

  std::vector<std::unique_ptr<Solver>> before_, prepared_;
  std::vector<Control> u_;
};

}  // namespace ocpgen::bench
