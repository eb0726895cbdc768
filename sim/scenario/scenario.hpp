#pragma once
// One closed-loop experiment as read from its data file (docs/scenarios.md describes the format).
#include <optional>
#include <string>
#include <vector>

#include "path.hpp"

namespace flight {

// Surface `surface` (0 = aileron u1, 1 = elevator u2, 2 = rudder u3) fails at `time`.
struct Failure {
  int surface;
  double time;
};

// From `time` on, the level-flight, free-heading reference at `altitude`.
struct LevelFlight {
  double time;
  double altitude;
};

// A ball the controller learns about at `reveal_time`.
struct Obstacle {
  Vec3 centre;
  double radius;
  double reveal_time;
};

// Position weights drop to zero at `off_time` and, once the aircraft's x exceeds `restore_x`,
// return linearly over `restore_duration`.
struct PositionWeightsOff {
  double off_time;
  double restore_x;
  double restore_duration;
};

// A completion check of docs/spec/scenarios.md, asserted on the finished run.
struct Check {
  enum class Kind {
    final_distance,       // arg: metres from the final segment at the end
    final_heading,        // arg: minimum cosine between v and the final segment's direction
    inverted,             // arg: minimum airspeed while passing inverted (e3_z < 0 somewhere)
    upright_at_end,       // arg: maximum |e3 - 1z| at the end
    wings_level_within,   // args: seconds after the failure, tolerance on |e3 - 1z|
    altitude_loss_below,  // arg: metres
    rate_within_bound,    // the failed surface's commanded rate never exceeds its bound
    obstacle_ratio,       // args: obstacle number (1-based), minimum of |p - pO| / RO
    envelope_within,      // arg: maximum of every quantity over its physical limit
    solver_success,       // no non-zero solver status
    escape_ratio,         // args: obstacle number, minimum of the closest approach over the best escape
  };
  Kind kind;
  std::vector<double> args;
  std::string text;  // the line as written, for reports
};

// Ask for the best escape the plant can fly from obstacle `obstacle` (0-based) over `window`
// seconds after its reveal (best_escape.hpp), to compare the controller's closest approach with.
struct EscapeRequest {
  int obstacle;
  double window;  // s
};

// The solver's soft rows: the envelope's (CL_max ... TR_min, in the model's order), then one per
// obstacle (NO of models/aircraft.ocp).
using SoftRowIndex = ::aircraft::SoftRowIndex;
inline constexpr int n_envelope_rows = SoftRowIndex::TR_min - SoftRowIndex::CL_max + 1;
inline constexpr int max_obstacles = SoftRowIndex::obstacle_count;
static_assert(n_envelope_rows == ::aircraft::NodeData::W_env_l1_size, "one L1 weight per envelope row");

// The L1 and L2 weights of a family of soft rows (every row of the family gets the same);
// an absent one keeps the model file's value.
struct SlackWeights {
  std::optional<double> l1;
  std::optional<double> l2;
};

struct Scenario {
  std::string name;
  std::string description;
  double duration = 0.0;  // s
  double airspeed = 0.0;  // initial trim and default reference speed, m/s
  Path path{{0, 0, 0}, {1, 0, 0}};
  std::optional<Failure> failure;
  std::optional<LevelFlight> level_flight;
  std::vector<Obstacle> obstacles;
  std::optional<PositionWeightsOff> position_weights_off;
  Vec3 wind{0, 0, 0};
  std::optional<double> qbeta;  // absent: the model file's value
  SlackWeights envelope_slack;   // the n_envelope_rows envelope rows
  SlackWeights obstacle_slack;   // the NO obstacle rows
  std::vector<EscapeRequest> escapes;
  std::vector<Check> checks;
};

}  // namespace flight
