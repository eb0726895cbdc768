#pragma once
// What one closed-loop run leaves behind: one record per controller step and the plant's state at
// finer samples in between (envelope peaks fall between sampling instants).
#include <string>
#include <vector>

#include "controller.hpp"
#include "envelope.hpp"
#include "trim.hpp"

namespace flight {

struct StepRecord {
  double t;
  State x;               // measured state handed to the controller
  ControlResult result;  // what the controller returned
};

struct PlantSample {
  double t;
  int step;  // index into RunRecord::steps of the control being held
  State x;
  State x_ref;             // the reference the controller sees for this time (node 0 view)
  double position_weight;  // factor on the position weights at this time
  bool level_flight;       // the level-flight, free-heading reference is in force
  Vec3 rate_bound;         // the plant's actuator rate bounds at t
  Vec3 applied_rates;      // surface rates the actuators deliver at t
  EnvelopeValues envelope;
};

struct RunRecord {
  std::string scenario;
  std::string controller;
  Trim trim;
  std::vector<StepRecord> steps;
  std::vector<PlantSample> samples;
  bool diverged = false;  // the plant state became NaN/Inf and the run stopped there
};

}  // namespace flight
