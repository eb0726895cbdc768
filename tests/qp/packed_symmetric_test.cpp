// PackedSymmetric, the storage of the QP's cost blocks Q and of RiccatiIpm's cost matrices P
// between the factorisation and the sweeps: packing the lower triangle and unpacking gives back the
// symmetric matrix exactly, the rows beyond n of a padded destination are not written, the packed
// form has n (n + 1) / 2 entries, element (i, j) and (j, i) are one entry, assigning or adding a
// full matrix takes its lower triangle, and the product sums as the full matrix's.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "ocpgen/linalg/packed_symmetric.hpp"

namespace {

constexpr int n = 22, ld = 24;  // rows padded as the QP's workspace pads them with AVX
using Full = Eigen::Matrix<double, ld, n>;

Full random_symmetric(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Full a = Full::Zero();
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) a(i, j) = a(j, i) = value(rng);
  return a;
}

TEST(PackedSymmetric, UnpacksToTheMatrixItPacked) {
  const Full a = random_symmetric(7);
  ocpgen::linalg::PackedSymmetric<n> p;
  p.pack<ld>(a.data());
  Full b = Full::Constant(-3.0);
  p.unpack<ld>(b.data());
  EXPECT_EQ(b.topRows<n>(), a.topRows<n>());
  EXPECT_TRUE((b.bottomRows<ld - n>().array() == -3.0).all()) << "padding rows written";
}

TEST(PackedSymmetric, ReadsOnlyTheLowerTriangle) {
  Full a = random_symmetric(11);
  Full upper_spoilt = a;
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < j; ++i) upper_spoilt(i, j) = 1e300;
  ocpgen::linalg::PackedSymmetric<n> p;
  p.pack<ld>(upper_spoilt.data());
  Full b = Full::Zero();
  p.unpack<ld>(b.data());
  EXPECT_EQ(b, a);
}

TEST(PackedSymmetric, HoldsTheTriangleOnly) {
  EXPECT_EQ(ocpgen::linalg::PackedSymmetric<n>::size, n * (n + 1) / 2);
  EXPECT_LE(sizeof(ocpgen::linalg::PackedSymmetric<n>), sizeof(double) * (n * (n + 1) / 2 + 1));
}

using Square = Eigen::Matrix<double, n, n>;

TEST(PackedSymmetric, ElementsIJAndJIAreOneEntry) {
  ocpgen::linalg::PackedSymmetric<n> p;
  p.setZero();
  p(3, 17) = 2.5;
  EXPECT_EQ(p(17, 3), 2.5);
  p(17, 3) += 1.0;
  EXPECT_EQ(p(3, 17), 3.5);
  EXPECT_EQ(p.lower.sum(), 3.5) << "one stored entry";
  p.setIdentity();
  p.add_to_diagonal(0.5);
  EXPECT_EQ(p.full(), 1.5 * Square::Identity());
}

TEST(PackedSymmetric, AssignsAndAddsTheLowerTriangleOfAFullMatrix) {
  const Square a = random_symmetric(5).topRows<n>();
  Square spoilt = a;
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < j; ++i) spoilt(i, j) = 1e300;
  ocpgen::linalg::PackedSymmetric<n> p;
  p = spoilt;
  EXPECT_EQ(p.full(), a);
  p += spoilt;
  EXPECT_EQ(p.full(), Square(a + a));
}

TEST(PackedSymmetric, ProductSumsAsTheFullMatrix) {
  const Square a = random_symmetric(3).topRows<n>();
  ocpgen::linalg::PackedSymmetric<n> p;
  p = a;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::Matrix<double, n, 1> x;
  for (int i = 0; i < n; ++i) x(i) = value(rng);
  const Eigen::Matrix<double, n, 1> expected = a * x;
  EXPECT_EQ(p * x, expected);
}

}  // namespace
