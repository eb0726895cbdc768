#pragma once
// One node's runtime data onto the generated aircraft solver's parameter vector: every NodeData
// field to the generated aircraft::NodeData field of the same name (controller.hpp), an absent
// optional as the model file's value, then the generated to_parameters() lays them out.
#include "controller.hpp"

namespace flight {

// The model's node data for d: the model file's defaults where d leaves a field absent.
inline ::aircraft::NodeData model_node_data(const NodeData& d) {
  auto m = ::aircraft::NodeData::from_parameters(::aircraft::Model::default_parameters);
  m.x_ref = d.x_ref;
  m.u_ref = d.u_ref;
  m.Q = d.Q;
  m.R = d.R;
  m.Q_N = d.Q_N;
  if (d.Qbeta) m.Qbeta = *d.Qbeta;
  if (d.W_env_l1) m.W_env_l1 = *d.W_env_l1;
  if (d.W_env_l2) m.W_env_l2 = *d.W_env_l2;
  if (d.W_obs_l1) m.W_obs_l1 = *d.W_obs_l1;
  if (d.W_obs_l2) m.W_obs_l2 = *d.W_obs_l2;
  m.du_max = d.du_max;
  m.obstacle_center = d.obstacle_center;
  m.obstacle_radius = d.obstacle_radius;
  m.obstacle_active = d.obstacle_active;
  m.wind = d.wind;
  return m;
}

// Node k's parameters of a generated aircraft solver from d.
template <class Solver>
void set_node_parameters(Solver& solver, int k, const NodeData& d) {
  model_node_data(d).to_parameters(solver.parameters(k));
}

}  // namespace flight
