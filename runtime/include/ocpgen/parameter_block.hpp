#pragma once
// Typed access to one named block of a solver's per-node parameter vectors, as the generated
// wrappers expose it (`set_x_ref(k, v)`, `set_x_ref_all(v)`, `x_ref(k)`): the block's place in the
// vector is a compile-time constant, so a setter is a fixed-size copy with no name lookup.
#include <array>

namespace ocpgen {

template <int offset, int size>
struct ParameterBlock {
  // In the solver's scalar (Solver::Scalar).
  template <class Solver>
  using Value = std::array<typename Solver::Scalar, size>;

  // Writes the block of node k (0..N); false, and nothing written, for a node out of range.
  template <class Solver>
  static bool set(Solver& solver, int k, const Value<Solver>& value) noexcept {
    if (k < 0 || k > Solver::N) return false;
    auto& p = solver.parameters(k);
    for (int i = 0; i < size; ++i) p[offset + i] = value[i];
    return true;
  }

  template <class Solver>
  static void set_all(Solver& solver, const Value<Solver>& value) noexcept {
    for (int k = 0; k <= Solver::N; ++k) set(solver, k, value);
  }

  // The block of node k, clamped into 0..N.
  template <class Solver>
  static Value<Solver> get(const Solver& solver, int k) noexcept {
    const auto& p = solver.parameters(k < 0 ? 0 : (k > Solver::N ? Solver::N : k));
    Value<Solver> value{};
    for (int i = 0; i < size; ++i) value[i] = p[offset + i];
    return value;
  }
};

}  // namespace ocpgen
