#pragma once
// The fully converged NMPC: at every sampling instant Ipopt solves the aircraft OCP (the same
// multiple-shooting NLP the generated RTI solver linearises, reference/ and docs/reference.md)
// to its tolerance, with the same runtime data, and the first control is applied. The yardstick
// the real-time iteration is measured against (apps/rti_vs_nmpc). Host only: allocates,
// throws, seconds per step.
#include <memory>
#include <string>
#include <vector>

#include "controller.hpp"

namespace flight {

enum class IpoptStart {
  cold,                 // every step from the state reference (the RTI controller's first guess)
  shifted_primal,       // from the previous solution shifted one interval, primal only
  shifted_primal_dual,  // the same with its multipliers (Ipopt's warm_start_init_point)
};

struct IpoptNmpcOptions {
  IpoptStart start = IpoptStart::shifted_primal;
  double tol = 1e-10;  // Ipopt's tol, as in the acceptance tests (docs/reference.md)
};

// One step's Ipopt run.
struct IpoptSolveRecord {
  double t = 0.0;
  bool warm = false;       // started from the previous step's solution
  bool retried = false;    // the warm start failed and the cold start was used
  bool converged = false;  // Ipopt's Solve_Succeeded
  std::string status;      // Ipopt's return status, by name
  int iterations = 0;      // of the run whose control was applied
  double cpu_time = 0.0;   // s, Ipopt's count, all runs of the step
  double wall_time = 0.0;  // s, the whole step
};

class IpoptNmpcController final : public Controller {
 public:
  explicit IpoptNmpcController(IpoptNmpcOptions options = {});
  ~IpoptNmpcController() override;
  IpoptNmpcController(const IpoptNmpcController&) = delete;
  IpoptNmpcController& operator=(const IpoptNmpcController&) = delete;

  std::string name() const override { return "ipopt-nmpc"; }
  // status: 0 if Ipopt converged, else Ipopt's return status (its control is still applied).
  ControlResult control(double t, const State& x, const Horizon& horizon) override;

  const std::vector<IpoptSolveRecord>& solves() const { return solves_; }

 private:
  struct Plan;  // the previous solution, in the reference's types
  IpoptNmpcOptions options_;
  std::unique_ptr<Plan> plan_;
  std::vector<IpoptSolveRecord> solves_;
};

}  // namespace flight
