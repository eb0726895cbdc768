#pragma once
// A controller that holds the trim controls: exercises the closed loop without a solver, and keeps
// straight flight in trim.
#include "controller.hpp"

namespace flight {

class HoldTrimController final : public Controller {
 public:
  explicit HoldTrimController(const Control& trim) : trim_(trim) {}
  std::string name() const override { return "hold-trim"; }
  ControlResult control(double, const State&, const Horizon&) override {
    ControlResult r;
    r.u = trim_;
    return r;
  }

 private:
  Control trim_;
};

}  // namespace flight
