#pragma once
// Ipopt as the reference solver for a dense FullSpaceQp (host test code).
#include <Eigen/Dense>

#include "full_space_qp.hpp"

namespace ocpgen::qp::test {

struct IpoptQpResult {
  bool solved = false;
  Eigen::VectorXd z, z_lower, z_upper, lambda;  // Ipopt's convention: grad f + G'lambda - zL + zU = 0
  double objective = 0.0;                       // including c0
};

IpoptQpResult solve_with_ipopt(const FullSpaceQp& qp);

}  // namespace ocpgen::qp::test
