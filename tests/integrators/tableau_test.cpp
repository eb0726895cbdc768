// The written-out Butcher tableaus satisfy the collocation conditions C(s) (sum_j a_ij c_j^(k-1) =
// c_i^k / k, k <= s) and the quadrature conditions B(p) (sum_i b_i c_i^(k-1) = 1/k, k <= p) with
// p = 2s (Gauss-Legendre) and 2s - 1 (Radau IIA); a mistyped digit breaks one of them.
#include <gtest/gtest.h>

#include <cmath>

#include "ocpgen/integrators/butcher_tableau.hpp"

namespace {

using ocpgen::IntegratorKind;

template <IntegratorKind kind, int s>
void expect_order_conditions(int p) {
  constexpr auto t = ocpgen::CollocationTableau<kind, s>::value;
  for (int k = 1; k <= p; ++k) {
    double sum = 0.0;
    for (int i = 0; i < s; ++i) sum += t.b[i] * std::pow(t.c[i], k - 1);
    EXPECT_NEAR(sum, 1.0 / k, 1e-15) << "B(" << k << "), s = " << s;
  }
  for (int i = 0; i < s; ++i) {
    for (int k = 1; k <= s; ++k) {
      double sum = 0.0;
      for (int j = 0; j < s; ++j) sum += t.A[i][j] * std::pow(t.c[j], k - 1);
      EXPECT_NEAR(sum, std::pow(t.c[i], k) / k, 1e-15) << "C(" << k << "), row " << i;
    }
  }
}

TEST(ButcherTableau, GaussLegendreSatisfiesItsOrderConditions) {
  expect_order_conditions<IntegratorKind::gauss_legendre, 1>(2);
  expect_order_conditions<IntegratorKind::gauss_legendre, 2>(4);
  expect_order_conditions<IntegratorKind::gauss_legendre, 3>(6);
}

TEST(ButcherTableau, RadauIIASatisfiesItsOrderConditions) {
  expect_order_conditions<IntegratorKind::radau_iia, 1>(1);
  expect_order_conditions<IntegratorKind::radau_iia, 2>(3);
  expect_order_conditions<IntegratorKind::radau_iia, 3>(5);
}

}  // namespace
