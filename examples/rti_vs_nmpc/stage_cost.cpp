#include "stage_cost.hpp"

#include <aircraft_solver.hpp>
#include <algorithm>
#include <array>

namespace rti_vs_nmpc {

using Model = ::aircraft::Model;

// Node 0's parameters written by the generated solver's named setters, as both controllers do
// (rti_controller.hpp, ipopt_nmpc_controller.cpp).
struct StageCostMeter::Translator {
  std::unique_ptr<::aircraft::Solver> solver = std::make_unique<::aircraft::Solver>();

  const std::array<double, Model::np>& parameters(const flight::NodeData& d) {
    ::aircraft::Solver& s = *solver;
    s.set_x_ref(0, d.x_ref);
    s.set_u_ref(0, d.u_ref);
    s.set_Q(0, d.Q);
    s.set_R(0, d.R);
    s.set_Q_N(0, d.Q_N);
    if (d.Qbeta) s.set_Qbeta(0, *d.Qbeta);
    if (d.W_env_l1) s.set_W_env_l1(0, *d.W_env_l1);
    if (d.W_env_l2) s.set_W_env_l2(0, *d.W_env_l2);
    if (d.W_obs_l1) s.set_W_obs_l1(0, *d.W_obs_l1);
    if (d.W_obs_l2) s.set_W_obs_l2(0, *d.W_obs_l2);
    s.set_du_max(0, d.du_max);
    s.set_obstacle_center(0, d.obstacle_center);
    s.set_obstacle_radius(0, d.obstacle_radius);
    s.set_obstacle_active(0, d.obstacle_active);
    s.set_wind(0, d.wind);
    return s.parameters(0);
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
    const double sl = std::max(0.0, lh[i] - h[i]), su = std::max(0.0, h[i] - uh[i]);
    c.soft_penalty += zl[j] * sl + 0.5 * Zl[j] * sl * sl + zu[j] * su + 0.5 * Zu[j] * su * su;
  }
  return c;
}

}  // namespace rti_vs_nmpc
