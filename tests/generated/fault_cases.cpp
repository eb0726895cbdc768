// The cases of the run-time fault matrix (fault_matrix_test.cpp runs them), by family. Each
// names the status the solver must give and what its recovery must look like.
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "fault_harness.hpp"

namespace fault_matrix {

namespace {

using Index = ::aircraft::StateIndex;
constexpr int N = Solver::N;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

const std::pair<const char*, double> nonfinite_values[] = {{"nan", nan}, {"inf", inf}, {"minus_inf", -inf}};

// The last entry of one parameter block at node k set to `value`.
template <class Block>
void poke(Solver& s, int k, double value) {
  auto v = Block::get(s, k);
  v.back() = value;
  Block::set(s, k, v);
}

template <class Block>
void add_family(std::vector<FaultCase>& cases, const std::string& family) {
  for (const int k : {0, N / 2, N}) {
    for (const auto& [what, value] : nonfinite_values) {
      cases.push_back({family + "_" + what + "_at_node_" + std::to_string(k),
                       [k, value = value](Solver& s, State&) { poke<Block>(s, k, value); },
                       Status::nonfinite_input, Recovery::equal_to_fresh});
    }
  }
}

// Rotates the body axes of x by `angle` about e1 (a roll).
void roll(State& x, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < 3; ++i) {
    const double e2 = x[Index::e2 + i], e3 = x[Index::e3 + i];
    x[Index::e2 + i] = c * e2 + s * e3;
    x[Index::e3 + i] = -s * e2 + c * e3;
  }
}

// The velocity along the body's forward axis e1 at `airspeed`.
void set_airspeed(State& x, double airspeed) {
  for (int i = 0; i < 3; ++i) x[Index::v + i] = airspeed * x[Index::e1 + i];
}

FaultCase impossible(std::string name, void (*change)(State&), Status expected) {
  return {std::move(name), [change](Solver&, State& x) { change(x); }, expected, Recovery::succeeds, 3};
}

}  // namespace

std::vector<FaultCase> state_cases() {
  const std::pair<const char*, int> blocks[] = {
      {"p", Index::p},         {"v", Index::v},   {"e1", Index::e1}, {"e2", Index::e2}, {"e3", Index::e3},
      {"omega", Index::omega}, {"u1", Index::u1}, {"u2", Index::u2}, {"u3", Index::u3}, {"u4", Index::u4}};
  std::vector<FaultCase> cases;
  for (const auto& [block, i] : blocks) {
    for (const auto& [what, value] : nonfinite_values) {
      cases.push_back({std::string("state_") + block + "_" + what,
                       [i = i, value = value](Solver&, State& x) { x[i] = value; }, Status::nonfinite_input,
                       Recovery::equal_to_fresh});
    }
  }
  return cases;
}

std::vector<FaultCase> parameter_cases() {
  std::vector<FaultCase> cases;
  add_family<Solver::x_ref_block>(cases, "x_ref");
  add_family<Solver::u_ref_block>(cases, "u_ref");
  add_family<Solver::Q_block>(cases, "Q");
  add_family<Solver::R_block>(cases, "R");
  add_family<Solver::Q_N_block>(cases, "Q_N");
  add_family<Solver::Qbeta_block>(cases, "Qbeta");
  add_family<Solver::W_env_l1_block>(cases, "W_env_l1");
  add_family<Solver::W_env_l2_block>(cases, "W_env_l2");
  add_family<Solver::W_obs_l1_block>(cases, "W_obs_l1");
  add_family<Solver::W_obs_l2_block>(cases, "W_obs_l2");
  add_family<Solver::du_max_block>(cases, "du_max");
  add_family<Solver::obstacle_center_block>(cases, "obstacle_center");
  add_family<Solver::obstacle_radius_block>(cases, "obstacle_radius");
  add_family<Solver::obstacle_active_block>(cases, "obstacle_active");
  add_family<Solver::wind_block>(cases, "wind");
  return cases;
}

// Hard bounds with lower > upper: the surface rate bound du_max negative (-du_max > du_max).
std::vector<FaultCase> bound_cases() {
  std::vector<FaultCase> cases;
  for (const int k : {0, N / 2, N - 1}) {
    cases.push_back({"du_max_negative_at_node_" + std::to_string(k),
                     [k](Solver& s, State&) { s.set_du_max(k, {-1.0, 10.0, 10.0}); }, Status::infeasible,
                     Recovery::equal_to_fresh});
  }
  cases.push_back({"du_max_negative_everywhere", [](Solver& s, State&) { s.set_du_max_all({-1.0, -1.0, -1.0}); },
                   Status::infeasible, Recovery::equal_to_fresh});
  return cases;
}

// States no aircraft in this envelope can be in, measured for three steps in a row.
std::vector<FaultCase> impossible_state_cases() {
  return {
      impossible("upside_down", [](State& x) { roll(x, M_PI); }, Status::success),
      impossible("zero_airspeed", [](State& x) { set_airspeed(x, 0.0); }, Status::numerical_failure),
      impossible("beyond_vne", [](State& x) { set_airspeed(x, 80.0); }, Status::success),
      impossible("far_beyond_vne", [](State& x) { set_airspeed(x, 300.0); }, Status::success),
      impossible("flying_backwards", [](State& x) { set_airspeed(x, -50.0); }, Status::max_iterations),
      impossible("attitude_axes_scaled", [](State& x) { for (int i = 0; i < 9; ++i) x[Index::e1 + i] *= 2.0; },
                 Status::success),
      impossible("attitude_axes_skewed", [](State& x) { for (int i = 0; i < 3; ++i) x[Index::e2 + i] += 0.5 * x[Index::e1 + i]; },
                 Status::success),
      impossible("attitude_axes_parallel", [](State& x) { for (int i = 0; i < 3; ++i) x[Index::e2 + i] = x[Index::e1 + i]; },
                 Status::numerical_failure),
      impossible("attitude_zero", [](State& x) { for (int i = 0; i < 9; ++i) x[Index::e1 + i] = 0.0; },
                 Status::numerical_failure),
      impossible("aileron_beyond_its_limit", [](State& x) { x[Index::u1] = 45.0; }, Status::infeasible),
      impossible("thrust_beyond_its_limit", [](State& x) { x[Index::u4] = 2.0; }, Status::infeasible),
  };
}

std::vector<FaultCase> qp_cap_cases() {
  const auto cap = [](int iterations, bool accept) {
    return [iterations, accept](Solver& s, State&) {
      s.options().qp_max_iterations = iterations;
      s.options().accept_capped_qp = accept;
    };
  };
  return {
      {"qp_cap_0_refused", cap(0, false), Status::max_iterations, Recovery::close_to_fresh},
      {"qp_cap_1_refused", cap(1, false), Status::max_iterations, Recovery::close_to_fresh},
      {"qp_cap_0_accepted", cap(0, true), Status::max_iterations, Recovery::succeeds},
      {"qp_cap_1_accepted", cap(1, true), Status::max_iterations, Recovery::succeeds},
      {"qp_cap_3_accepted", cap(3, true), Status::max_iterations, Recovery::succeeds},
      {"qp_cap_2_accepted_for_5_steps", cap(2, true), Status::max_iterations, Recovery::succeeds, 5},
  };
}

// Each of the N integrations fails on its own: a wind equal to the aircraft's velocity at node k
// (airspeed 0, where the angle of attack is 0/0), and a NaN wind at node k.
std::vector<FaultCase> integration_cases() {
  std::vector<FaultCase> cases;
  for (int k = 0; k < N; ++k) {
    cases.push_back({"integration_" + std::to_string(k) + "_at_zero_airspeed",
                     [k](Solver& s, State&) {
                       const State& x = s.state(k);
                       s.set_wind(k, {x[Index::v], x[Index::v + 1], x[Index::v + 2]});
                     },
                     Status::numerical_failure, Recovery::equal_to_fresh});
    cases.push_back({"integration_" + std::to_string(k) + "_with_nan_wind",
                     [k](Solver& s, State&) { s.set_wind(k, {nan, 0.0, 0.0}); }, Status::nonfinite_input,
                     Recovery::equal_to_fresh});
  }
  return cases;
}

}  // namespace fault_matrix
