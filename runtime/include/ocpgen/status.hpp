#pragma once
// Status codes shared by the QP solver, the integrators and the RTI driver.
// Zero is success, so a firmware loop can test `status != Status::success` or the integer.

namespace ocpgen {

enum class Status : int {
  success = 0,
  max_iterations = 1,     // iteration cap reached; the best iterate so far is returned
  infeasible = 2,         // hard constraints cannot be met
  numerical_failure = 3,  // NaN/Inf appeared in an iterate or a factorisation broke down
  nonfinite_input = 4,    // the caller passed NaN/Inf (state, parameters or QP data)
  deadline = 5,           // a user clock said time is up; the best iterate so far is returned
};

constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::success: return "success";
    case Status::max_iterations: return "max_iterations";
    case Status::infeasible: return "infeasible";
    case Status::numerical_failure: return "numerical_failure";
    case Status::nonfinite_input: return "nonfinite_input";
    case Status::deadline: return "deadline";
  }
  return "unknown";
}

}  // namespace ocpgen
