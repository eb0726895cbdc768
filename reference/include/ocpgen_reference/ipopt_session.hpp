#pragma once
// One configured Ipopt application: the options every reference solve uses (limited-memory
// Hessian, silent unless asked), optional warm start, optional capture of Ipopt's log.
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <memory>
#include <ocpgen_reference/solution.hpp>
#include <string>

namespace ocpgen::reference {

// Bounds at or beyond this are infinite for Ipopt (its nlp_*_bound_inf default to +-1e19).
inline constexpr double ipopt_infinity = 1e20;

struct RunStatistics {
  int status = -1;  // Ipopt::ApplicationReturnStatus
  std::string status_name;
  bool converged = false;
  int iterations = 0;
  double cpu_time = 0.0;
};

// How to run Ipopt's derivative checker: at a random point within `radius` of the starting point,
// relative tolerance `tolerance`; second order also checks eval_h, computed as `hessian` says
// (automatic: exact where the model has second derivatives, else finite differences).
struct DerivativeTest {
  double radius = 0.1;
  double tolerance = 1e-4;
  bool second_order = false;
  Hessian hessian = Hessian::automatic;
};

// What Ipopt's derivative checker reported.
struct DerivativeCheck {
  int errors = 0;   // entries of grad f, jac g (and the Hessian) outside derivative_test_tol
  std::string log;  // the checker's own lines, for the reader of a failing test
};

class IpoptSession {
 public:
  explicit IpoptSession(const Options& options);
  ~IpoptSession();
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;

  // Start from the primal-dual point the TNLP gives (a previous solution), pushed only slightly
  // into the interior, with a small initial barrier parameter.
  void enable_warm_start();
  // Run the derivative checker before iterating.
  void enable_derivative_check(const DerivativeTest& test);
  RunStatistics optimize(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp);
  // Parses the captured log; throws std::runtime_error if the checker did not run.
  DerivativeCheck derivative_check() const;

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  std::shared_ptr<std::string> log_;  // filled by a journal once the derivative check is on
};

std::string status_name(Ipopt::ApplicationReturnStatus status);

}  // namespace ocpgen::reference
