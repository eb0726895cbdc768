#pragma once
// One finiteness test for every runtime part, so NaN/Inf detection is spelled the same way
// everywhere (the integrators, the RTI driver's input and iterate checks, the QP's data check).
//
// x * 0 is 0 for finite x and NaN for +-inf and NaN, so one sum of the products decides: a
// vectorised reduction instead of a test per entry (the QP checks all of its data on every solve).
#include <Eigen/Core>

namespace ocpgen::linalg {

template <class Derived>
bool all_finite(const Eigen::DenseBase<Derived>& v) noexcept {
  if constexpr (Derived::SizeAtCompileTime == 0) return true;
  else return !Eigen::numext::isnan((v.derived().array() * typename Derived::Scalar(0)).sum());
}

template <class Scalar>
bool all_finite(const Scalar* v, int n) noexcept {
  return all_finite(Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(v, n));
}

// Bounds may be infinite but never NaN.
template <class Derived>
bool no_nan(const Eigen::DenseBase<Derived>& v) noexcept {
  return !v.hasNaN();
}

}  // namespace ocpgen::linalg

namespace ocpgen {
// The integrators and the RTI driver name it unqualified.
using linalg::all_finite;
}  // namespace ocpgen
