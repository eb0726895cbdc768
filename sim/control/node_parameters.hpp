#pragma once
// One node's runtime data onto a generated aircraft solver's parameters: every NodeData field to
// the parameter of the same name (controller.hpp); an absent optional keeps the model's value.
#include "controller.hpp"

namespace flight {

template <class Solver>
void set_node_parameters(Solver& solver, int k, const NodeData& d) {
  solver.set_x_ref(k, d.x_ref);
  solver.set_u_ref(k, d.u_ref);
  solver.set_Q(k, d.Q);
  solver.set_R(k, d.R);
  solver.set_Q_N(k, d.Q_N);
  if (d.Qbeta) solver.set_Qbeta(k, *d.Qbeta);
  if (d.W_env_l1) solver.set_W_env_l1(k, *d.W_env_l1);
  if (d.W_env_l2) solver.set_W_env_l2(k, *d.W_env_l2);
  if (d.W_obs_l1) solver.set_W_obs_l1(k, *d.W_obs_l1);
  if (d.W_obs_l2) solver.set_W_obs_l2(k, *d.W_obs_l2);
  solver.set_du_max(k, d.du_max);
  solver.set_obstacle_center(k, d.obstacle_center);
  solver.set_obstacle_radius(k, d.obstacle_radius);
  solver.set_obstacle_active(k, d.obstacle_active);
  solver.set_wind(k, d.wind);
}

}  // namespace flight
