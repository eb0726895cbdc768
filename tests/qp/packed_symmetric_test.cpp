// PackedSymmetric, the storage of RiccatiIpm's cost matrices P between the factorisation and the
// sweeps: packing the lower triangle and unpacking gives back the symmetric matrix exactly, the
// rows beyond n of a padded destination are not written, and the packed form has n (n + 1) / 2
// entries.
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

}  // namespace
