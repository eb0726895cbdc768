#pragma once
// The data a reference solve takes and gives: per-node parameters, an initial guess, the options,
// and the solution with Ipopt's statistics and multipliers.
#include <array>
#include <map>
#include <ocpgen/model.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocpgen::reference {

// Parameter vectors of the N+1 shooting nodes.
template <OcpModel M>
using Parameters = std::vector<std::array<double, M::np>>;

template <OcpModel M>
Parameters<M> default_parameters() {
  return Parameters<M>(M::N + 1, M::default_parameters);
}

// A primal initial guess; slacks are started at zero (Ipopt pushes them inside their bounds).
template <OcpModel M>
struct Guess {
  std::vector<std::array<double, M::nx>> x;  // N+1
  std::vector<std::array<double, M::nu>> u;  // N
};

// x_k = x0 at every node, u_k = 0.
template <OcpModel M>
Guess<M> constant_guess(const std::array<double, M::nx>& x0) {
  return {std::vector<std::array<double, M::nx>>(M::N + 1, x0),
          std::vector<std::array<double, M::nu>>(M::N, std::array<double, M::nu>{})};
}

// Ipopt's Hessian of the Lagrangian:
// - limited_memory: Ipopt's limited-memory BFGS update;
// - finite_difference: central differences of the exact gradient (Newton-like steps, ~1e-10
//   accurate, 2 (nx+nu) integrations per node and Hessian);
// - exact: the model's second derivatives and the integrator's second-order adjoint
//   (exact_node_hessian.hpp), for models with ocpgen::HasSecondDerivatives;
// - automatic: exact where the model has second derivatives, else limited_memory.
enum class Hessian { limited_memory, finite_difference, exact, automatic };

// What `requested` means for model M: automatic becomes exact where M has second derivatives, else
// `fallback`. Throws std::invalid_argument for exact on a model without them.
template <OcpModel M>
Hessian resolve_hessian(Hessian requested, Hessian fallback = Hessian::limited_memory) {
  if (requested == Hessian::exact && !HasSecondDerivatives<M>)
    throw std::invalid_argument("exact Hessian: the model has no second derivatives");
  if (requested != Hessian::automatic) return requested;
  return HasSecondDerivatives<M> ? Hessian::exact : fallback;
}

struct Options {
  double tol = 1e-10;  // Ipopt's scaled NLP error tolerance (1e-11 can stall at "acceptable")
  int max_iter = 3000;
  int print_level = 0;  // Ipopt's console verbosity: 0 is silent, 5 is Ipopt's default
  Hessian hessian = Hessian::automatic;
  // Pairs kept by the limited-memory Hessian: Ipopt's default 6 leaves a 10x larger primal error
  // on the LQ test at the same tol (5e-9 instead of 5e-10).
  int lbfgs_history = 20;
  // Any further Ipopt option, by type, e.g. strings["mu_strategy"] = "adaptive".
  std::map<std::string, std::string> strings;
  std::map<std::string, double> numbers;
  std::map<std::string, int> integers;
};

// Multipliers follow Ipopt's sign convention: the Lagrangian is f + lambda' g - z_L'(w - w_L) +
// z_U'(w - w_U), with g the constraint rows of NlpLayout.
template <OcpModel M>
struct Solution {
  int status = -1;  // Ipopt::ApplicationReturnStatus
  std::string status_name;
  bool converged = false;  // Ipopt reported Solve_Succeeded
  int iterations = 0;
  double objective = 0.0;
  double cpu_time = 0.0;                           // seconds, Ipopt's own count
  std::vector<std::array<double, M::nx>> x;        // N+1
  std::vector<std::array<double, M::nu>> u;        // N
  std::vector<std::array<double, M::nsh>> sl, su;  // N, soft stage rows
  std::array<double, M::nshN> slN{}, suN{};        // soft terminal rows
  std::vector<std::array<double, M::nx>> pi;       // N+1: pi[0] of x_0 = x0, pi[k+1] of Phi_k - x_{k+1}
  std::vector<std::array<double, M::nh>> lam_h;    // N: d(Lagrangian)/dh_k, both rows of a soft row summed
  std::array<double, M::nhN> lam_hN{};
  // Ipopt's raw vectors, for a warm start
  std::vector<double> w, z_lower, z_upper, lambda;
};

}  // namespace ocpgen::reference
