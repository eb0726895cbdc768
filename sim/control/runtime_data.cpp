#include "runtime_data.hpp"

#include "attitude_reference.hpp"

namespace flight {

State nominal_Q() {
  State q{};
  q[0] = q[1] = 0.1;
  q[2] = 1.0;
  for (int i = StateIndex::v; i < StateIndex::e1; ++i) q[i] = 1.0;
  for (int i = StateIndex::e1; i < StateIndex::omega; ++i) q[i] = 10.0;
  for (int i = StateIndex::omega; i < StateIndex::u1; ++i) q[i] = 1.0;
  return q;
}

Control nominal_R() { return {0.1, 0.1, 0.1, 1.0}; }

RuntimeData::RuntimeData(const Scenario& scenario)
    : scenario_(scenario), weights_(scenario.position_weights_off) {}

void RuntimeData::observe(double t, const State& x) { weights_.observe(t, x); }

bool RuntimeData::level_flight(double now) const {
  return scenario_.level_flight && now >= scenario_.level_flight->time;
}

bool RuntimeData::failure_known(double now) const {
  return scenario_.failure && now >= scenario_.failure->time;
}

double RuntimeData::position_weight(double now, double node_time) const {
  return weights_.factor(now, node_time);
}

State RuntimeData::reference(double now, double node_time) const {
  const PathPoint gamma = scenario_.path.at(node_time);
  return level_flight(now) ? level_flight_reference(gamma, scenario_.level_flight->altitude)
                           : path_reference(gamma);
}

NodeData RuntimeData::node(double now, double node_time) const {
  NodeData d;
  d.x_ref = reference(now, node_time);
  d.Q = nominal_Q();
  if (level_flight(now)) {
    // Free heading: x, y, x', y', (e1)x, (e1)y, (e2)x, (e2)y carry no weight.
    for (int i :
         {StateIndex::p, StateIndex::p + 1, StateIndex::v, StateIndex::v + 1, StateIndex::e1, StateIndex::e1 + 1, StateIndex::e2, StateIndex::e2 + 1})
      d.Q[i] = 0.0;
  }
  const double w = position_weight(now, node_time);
  for (int i = StateIndex::p; i < StateIndex::v; ++i) d.Q[i] *= w;
  d.Q_N = d.Q;
  d.R = nominal_R();
  if (level_flight(now)) d.R[3] = level_flight_thrust_weight;
  d.Qbeta = scenario_.qbeta;
  if (!d.Qbeta && failure_known(now)) d.Qbeta = failure_qbeta;
  // A slack weight the file gives goes to every row of its family; absent, the model's stays.
  const auto every_row = [](const std::optional<double>& weight, auto& field) {
    if (weight) field.emplace().fill(*weight);
  };
  every_row(scenario_.envelope_slack.l1, d.W_env_l1);
  every_row(scenario_.envelope_slack.l2, d.W_env_l2);
  every_row(scenario_.obstacle_slack.l1, d.W_obs_l1);
  every_row(scenario_.obstacle_slack.l2, d.W_obs_l2);
  d.du_max = rate_bound(failure_known(now) ? scenario_.failure : std::nullopt, node_time);
  for (std::size_t j = 0; j < scenario_.obstacles.size(); ++j) {
    const Obstacle& o = scenario_.obstacles[j];
    for (int i = 0; i < 3; ++i) d.obstacle_center[3 * j + i] = o.centre[i];
    d.obstacle_radius[j] = o.radius;
    d.obstacle_active[j] = now >= o.reveal_time ? 1.0 : 0.0;
  }
  // An unused slot keeps the model file's defaults (far away, inactive).
  static const auto defaults = ::aircraft::NodeData::from_parameters(::aircraft::Model::default_parameters);
  for (std::size_t j = scenario_.obstacles.size(); j < max_obstacles; ++j) {
    for (int i = 0; i < 3; ++i) d.obstacle_center[3 * j + i] = defaults.obstacle_center[3 * j + i];
    d.obstacle_radius[j] = defaults.obstacle_radius[j];
    d.obstacle_active[j] = defaults.obstacle_active[j];
  }
  d.wind = scenario_.wind;
  return d;
}

Horizon RuntimeData::horizon(double now) const {
  Horizon h;
  for (int k = 0; k <= N; ++k) h[k] = node(now, now + k * sampling);
  return h;
}

}  // namespace flight
