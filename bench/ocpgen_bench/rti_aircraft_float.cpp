// BM_RTI_Step/aircraft_float (and its preparation and feedback): the aircraft generated with
// PRECISION float (aircraft_f, tests/generated) at the representative points, behind the double
// interface the replay speaks (states, controls and node data rounded to float on the way in),
// beside BM_RTI_*/aircraft: the float / double ratio of the RTI step on this host. Registered
// statically, so only this file and its CMake lines know about the float solver.
#include <aircraft_f_solver.hpp>

#include <algorithm>
#include <array>

#include "rti_phases.hpp"

namespace ocpgen::bench {
namespace {

// aircraft_f::Solver with aircraft::Solver's double State, Control and parameters. The parameters
// are kept in double (set_node_parameters writes them) and copied into the solver before every
// call that reads them; the conversions are a few hundred numbers per step.
class FloatAircraft {
 public:
  using Solver = ::aircraft_f::Solver;
  using State = ::aircraft::Solver::State;
  using Control = ::aircraft::Solver::Control;
  using Model = ::aircraft::Model;
  static constexpr int N = Solver::N;

  FloatAircraft() {
    for (auto& p : parameters_) p = Model::default_parameters;
  }

  std::array<double, Model::np>& parameters(int k) { return parameters_[static_cast<std::size_t>(k)]; }
  RtiOptions& options() { return solver_.options(); }
  SqpOptions& sqp_options() { return solver_.sqp_options(); }
  const RtiStats& stats() const { return solver_.stats(); }
  const auto& qp() const { return solver_.qp(); }
  const auto& multipliers() const { return solver_.multipliers(); }

  void set_state_guess(int k, const State& x) { solver_.set_state_guess(k, narrow(x)); }
  void set_control_guess(int k, const Control& u) { solver_.set_control_guess(k, narrow(u)); }
  Status sqp(const State& x0) {
    sync();
    return solver_.sqp(narrow(x0));
  }
  Status preparation() {
    sync();
    return solver_.preparation();
  }
  Status feedback(const State& x0, Control& u0) {
    sync();
    Solver::Control u{};
    const Status s = solver_.feedback(narrow(x0), u);
    std::copy(u.begin(), u.end(), u0.begin());
    return s;
  }
  void shift() { solver_.shift(); }

 private:
  template <std::size_t n>
  static std::array<float, n> narrow(const std::array<double, n>& a) {
    std::array<float, n> f{};
    std::transform(a.begin(), a.end(), f.begin(), [](double v) { return static_cast<float>(v); });
    return f;
  }
  void sync() {
    for (int k = 0; k <= N; ++k) solver_.parameters(k) = narrow(parameters_[static_cast<std::size_t>(k)]);
  }

  Solver solver_;
  std::array<std::array<double, Model::np>, N + 1> parameters_{};
};

const bool registered = [] {
  register_rti<FloatAircraft>("aircraft_float");
  return true;
}();

}  // namespace
}  // namespace ocpgen::bench
