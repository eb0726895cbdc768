#pragma once
// The closed-loop cost of a run: at every sampling instant, the aircraft OCP's stage cost (its
// least-squares tracking term 1/2 sum w_i r_i^2, the weights already times dt) at the measured
// state and the applied control against node 0's reference, plus the soft rows' penalty at the
// optimal slacks (the model's L1/L2 slack weights), with the same runtime data and weights the
// controllers were given.
#include <memory>

#include "controller.hpp"

namespace rti_vs_nmpc {

struct StageCost {
  double tracking = 0.0;
  double soft_penalty = 0.0;
  double total() const { return tracking + soft_penalty; }
};

class StageCostMeter {
 public:
  StageCostMeter();
  ~StageCostMeter();
  StageCostMeter(const StageCostMeter&) = delete;
  StageCostMeter& operator=(const StageCostMeter&) = delete;

  StageCost operator()(const flight::State& x, const flight::Control& u, const flight::NodeData& node0);

 private:
  struct Translator;  // NodeData to the model's parameter vector
  std::unique_ptr<Translator> translator_;
};

}  // namespace rti_vs_nmpc
