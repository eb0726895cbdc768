#include "stage_cost.hpp"

#include <aircraft_solver.hpp>
#include <array>

#include "node_parameters.hpp"

namespace rti_vs_nmpc {

using Model = ::aircraft::Model;

// Node 0's parameters written by the generated solver's named setters, through the function both
// controllers use (node_parameters.hpp).
struct StageCostMeter::Translator {
  std::unique_ptr<::aircraft::Solver> solver = std::make_unique<::aircraft::Solver>();

  const std::array<double, Model::np>& parameters(const flight::NodeData& d) {
    flight::set_node_parameters(*solver, 0, d);
    return solver->parameters(0);
  }
};

StageCostMeter::StageCostMeter() : translator_(std::make_unique<Translator>()) {}
StageCostMeter::~StageCostMeter() = default;

StageCost StageCostMeter::operator()(const flight::State& x, const flight::Control& u,
                                     const flight::NodeData& node0) {
  const double* p = translator_->parameters(node0).data();
  StageCost c;
  std::array<double, Model::ny> r{}, w{};
  std::array<double, Model::ny * Model::nx> rx{};
  std::array<double, Model::ny * Model::nu> ru{};
  Model::stage_residual(x.data(), u.data(), p, r.data(), rx.data(), ru.data());
  Model::stage_weights(p, w.data());
  for (int i = 0; i < Model::ny; ++i) c.tracking += 0.5 * w[i] * r[i] * r[i];
  std::array<double, Model::nh> h{}, lh{}, uh{};
  std::array<double, Model::nh * Model::nx> hx{};
  std::array<double, Model::nh * Model::nu> hu{};
  std::array<double, Model::nsh> zl{}, zu{}, Zl{}, Zu{};
  Model::stage_constraint(x.data(), u.data(), p, h.data(), hx.data(), hu.data());
  Model::stage_constraint_bounds(p, lh.data(), uh.data());
  Model::stage_slack_weights(p, zl.data(), zu.data(), Zl.data(), Zu.data());
  for (int j = 0; j < Model::nsh; ++j) {
    const int i = Model::idxsh[j];
    c.soft_penalty += ocpgen::rti_detail::soft_penalty(h[i], lh[i], uh[i], zl[j], zu[j], Zl[j], Zu[j]);
  }
  return c;
}

}  // namespace rti_vs_nmpc
