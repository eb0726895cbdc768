#include "nmpc_controller.hpp"

#include <aircraft_solver.hpp>

#include "aircraft_rti_policy.hpp"

namespace flight {
namespace {

// Owns the solver (hundreds of KB: on the heap here, a static object in firmware).
class NmpcController final : public Controller {
 public:
  explicit NmpcController(const RtiControllerOptions& options)
      : solver_(std::make_unique<::aircraft::Solver>()), rti_(*solver_, "nmpc", options) {}
  std::string name() const override { return rti_.name(); }
  ControlResult control(double t, const State& x, const Horizon& horizon) override {
    return rti_.control(t, x, horizon);
  }

 private:
  std::unique_ptr<::aircraft::Solver> solver_;
  AircraftRtiController rti_;
};

}  // namespace

std::unique_ptr<Controller> make_nmpc_controller(const RtiControllerOptions& options) {
  return std::make_unique<NmpcController>(options);
}

}  // namespace flight
