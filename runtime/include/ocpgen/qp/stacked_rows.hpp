#pragma once
// What the interior-point method's inequality state (stage_inequalities.hpp) reads about a stage's
// stacked rows instead of storing it: their bounds, read in place in the QP, and which sides are
// present, one bit a row.
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace ocpgen::qp {

// The bounds of the stacked rows: three consecutive segments of the QP's vectors, of n0, n1 and
// n2 rows (lbx, lbu, lg of a stage k < N; lbx, lgN of stage N).
template <int n0, int n1, int n2, class Scalar = double>
struct StackedBounds {
  using VecC = Eigen::Matrix<Scalar, n0 + n1 + n2, 1>;
  std::array<const Scalar*, 3> lower, upper;

  static VecC stacked(const std::array<const Scalar*, 3>& side) noexcept {
    VecC out;
    out.template head<n0>() = Eigen::Map<const Eigen::Matrix<Scalar, n0, 1>>(side[0]);
    out.template segment<n1>(n0) = Eigen::Map<const Eigen::Matrix<Scalar, n1, 1>>(side[1]);
    out.template tail<n2>() = Eigen::Map<const Eigen::Matrix<Scalar, n2, 1>>(side[2]);
    return out;
  }
};

// One bit per row: whether the row's side is present. Its factors (1 present, 0 absent) multiply
// the masked sums; they are formed four rows at a time from a table, as cheap as reading them.
template <int n>
class RowMask {
 public:
  bool operator()(int i) const noexcept {
    const unsigned r = static_cast<unsigned>(i);
    return (bits_[r / 32] >> (r % 32)) & 1u;
  }
  void set(int i, bool on) noexcept {
    const unsigned r = static_cast<unsigned>(i);
    const std::uint32_t bit = std::uint32_t(1) << (r % 32);
    bits_[r / 32] = on ? bits_[r / 32] | bit : bits_[r / 32] & ~bit;
  }

  template <class Scalar>
  Eigen::Matrix<Scalar, n, 1> factors() const noexcept {
    Eigen::Matrix<Scalar, n, 1> out;
    constexpr int whole = n / 4 * 4;
    if constexpr (whole > 0) {
      for (int i = 0; i < whole; i += 4)
        out.template segment<4>(i) = Eigen::Map<const Eigen::Matrix<Scalar, 4, 1>>(nibble<Scalar>(i).data());
    }
    for (int r = 0; r < n - whole; ++r) out(whole + r) = nibble<Scalar>(whole)[r];
    return out;
  }

 private:
  template <class Scalar>
  const std::array<Scalar, 4>& nibble(int i) const noexcept {
    const unsigned r = static_cast<unsigned>(i);
    return kNibbles<Scalar>[(bits_[r / 32] >> (r % 32)) & 15u];
  }
  template <class Scalar>
  static constexpr std::array<std::array<Scalar, 4>, 16> kNibbles = [] {
    std::array<std::array<Scalar, 4>, 16> t{};
    for (int v = 0; v < 16; ++v)
      for (int r = 0; r < 4; ++r) t[v][r] = (v >> r) & 1 ? Scalar(1) : Scalar(0);
    return t;
  }();
  std::array<std::uint32_t, (n + 31) / 32> bits_{};
};

}  // namespace ocpgen::qp
