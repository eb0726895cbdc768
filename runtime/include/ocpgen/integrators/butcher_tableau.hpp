#pragma once
// Butcher tableaus of the collocation methods, s = 1..3 (Hairer & Wanner, Solving ODEs II,
// Tables IV.5.1 (Gauss) and IV.5.5-5.6 (Radau IIA)). Gauss-Legendre has order 2s and is
// A-stable but not L-stable; Radau IIA has order 2s-1 and is L-stable (its stability function
// vanishes at infinity), which is what damps stiff modes in one large step.
#include <array>

#include "ocpgen/model.hpp"

namespace ocpgen {

template <int s, class Scalar = double>
struct ButcherTableau {
  std::array<std::array<Scalar, s>, s> A;
  std::array<Scalar, s> b;
  std::array<Scalar, s> c;
};

// The coefficients (given in double) rounded to the integrator's scalar.
template <class Scalar, int s>
constexpr ButcherTableau<s, Scalar> tableau_in(const ButcherTableau<s>& t) noexcept {
  ButcherTableau<s, Scalar> out{};
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j) out.A[i][j] = static_cast<Scalar>(t.A[i][j]);
    out.b[i] = static_cast<Scalar>(t.b[i]);
    out.c[i] = static_cast<Scalar>(t.c[i]);
  }
  return out;
}

namespace tableau_detail {
// Square roots written out (std::sqrt is not constexpr in C++20).
inline constexpr double sqrt3 = 1.7320508075688772935;
inline constexpr double sqrt6 = 2.4494897427831780982;
inline constexpr double sqrt15 = 3.8729833462074168852;
}  // namespace tableau_detail

template <IntegratorKind kind, int s>
struct CollocationTableau;

template <>
struct CollocationTableau<IntegratorKind::gauss_legendre, 1> {
  static constexpr ButcherTableau<1> value{{{{0.5}}}, {1.0}, {0.5}};
};

template <>
struct CollocationTableau<IntegratorKind::gauss_legendre, 2> {
  static constexpr double r = tableau_detail::sqrt3 / 6.0;
  static constexpr ButcherTableau<2> value{
      {{{0.25, 0.25 - r}, {0.25 + r, 0.25}}}, {0.5, 0.5}, {0.5 - r, 0.5 + r}};
};

template <>
struct CollocationTableau<IntegratorKind::gauss_legendre, 3> {
  static constexpr double q = tableau_detail::sqrt15;
  static constexpr ButcherTableau<3> value{
      {{{5.0 / 36.0, 2.0 / 9.0 - q / 15.0, 5.0 / 36.0 - q / 30.0},
        {5.0 / 36.0 + q / 24.0, 2.0 / 9.0, 5.0 / 36.0 - q / 24.0},
        {5.0 / 36.0 + q / 30.0, 2.0 / 9.0 + q / 15.0, 5.0 / 36.0}}},
      {5.0 / 18.0, 4.0 / 9.0, 5.0 / 18.0},
      {0.5 - q / 10.0, 0.5, 0.5 + q / 10.0}};
};

template <>
struct CollocationTableau<IntegratorKind::radau_iia, 1> {  // implicit Euler
  static constexpr ButcherTableau<1> value{{{{1.0}}}, {1.0}, {1.0}};
};

template <>
struct CollocationTableau<IntegratorKind::radau_iia, 2> {
  static constexpr ButcherTableau<2> value{
      {{{5.0 / 12.0, -1.0 / 12.0}, {0.75, 0.25}}}, {0.75, 0.25}, {1.0 / 3.0, 1.0}};
};

template <>
struct CollocationTableau<IntegratorKind::radau_iia, 3> {
  static constexpr double w = tableau_detail::sqrt6;
  static constexpr ButcherTableau<3> value{
      {{{(88.0 - 7.0 * w) / 360.0, (296.0 - 169.0 * w) / 1800.0, (-2.0 + 3.0 * w) / 225.0},
        {(296.0 + 169.0 * w) / 1800.0, (88.0 + 7.0 * w) / 360.0, (-2.0 - 3.0 * w) / 225.0},
        {(16.0 - w) / 36.0, (16.0 + w) / 36.0, 1.0 / 9.0}}},
      {(16.0 - w) / 36.0, (16.0 + w) / 36.0, 1.0 / 9.0},
      {(4.0 - w) / 10.0, (4.0 + w) / 10.0, 1.0}};
};

}  // namespace ocpgen
