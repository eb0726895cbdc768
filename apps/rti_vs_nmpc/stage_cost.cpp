#include "stage_cost.hpp"

#include <aircraft_solver.hpp>
#include <array>
#include <ocpgen/nlp/evaluation.hpp>

#include "node_parameters.hpp"

namespace rti_vs_nmpc {

using Model = ::aircraft::Model;

// Node 0's parameters from the node data, by the translation both controllers use
// (node_parameters.hpp), without a solver to hold them.
struct StageCostMeter::Translator {
  std::array<double, Model::np> p{};

  const std::array<double, Model::np>& parameters(const flight::NodeData& d) {
    flight::model_node_data(d).to_parameters(p);
    return p;
  }
};

StageCostMeter::StageCostMeter() : translator_(std::make_unique<Translator>()) {}
StageCostMeter::~StageCostMeter() = default;

StageCost StageCostMeter::operator()(const flight::State& x, const flight::Control& u,
                                     const flight::NodeData& node0) {
  const double* p = translator_->parameters(node0).data();
  ocpgen::nlp::NlpValue v;
  ocpgen::nlp::add_stage_value<Model>(v, x.data(), u.data(), p);
  StageCost c;
  c.tracking = v.least_squares;
  c.soft_penalty = v.soft_penalty;
  return c;
}

}  // namespace rti_vs_nmpc
