#pragma once
// The constraint half of the Model concept (runtime/include/ocpgen/model.hpp) for a hand-written
// test model that has no path constraints, no bounds and no soft rows (nh = nhN = nbx = nbu =
// nsh = nshN = 0): such a model derives from this and writes only its dynamics and cost.

namespace ocpgen::testing {

struct WithoutConstraints {
  static void stage_constraint(const double*, const double*, const double*, double*, double*,
                               double*) noexcept {}
  static void stage_constraint_bounds(const double*, double*, double*) noexcept {}
  static void terminal_constraint(const double*, const double*, double*, double*) noexcept {}
  static void terminal_constraint_bounds(const double*, double*, double*) noexcept {}
  static void state_bounds(const double*, double*, double*) noexcept {}
  static void control_bounds(const double*, double*, double*) noexcept {}
  static void stage_slack_weights(const double*, double*, double*, double*, double*) noexcept {}
  static void terminal_slack_weights(const double*, double*, double*, double*, double*) noexcept {}
};

}  // namespace ocpgen::testing
