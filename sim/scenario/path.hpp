#pragma once
// The position reference gamma(t) of docs/spec/scenarios.md: a chain of lines and circular
// arcs flown at constant speed, each starting where the previous one ends and tangent to it.
// A horizontal turn and a vertical loop are the same arc in different planes. gamma is only C0 in
// its derivatives, so gamma' and gamma'' are taken piece by piece (spec: "Attitude reference").
#include <vector>

#include "airframe.hpp"

namespace flight {

struct PathPoint {
  Vec3 position;
  Vec3 velocity;      // gamma'
  Vec3 acceleration;  // gamma''
};

// Which way an arc bends, relative to the current direction of flight.
enum class Turn { left, right, up, down };

struct Segment {
  enum class Kind { line, arc } kind;
  double t0;        // start time, s
  double duration;  // s
  double speed;     // m/s
  Vec3 start;
  Vec3 direction;  // unit tangent at the start
  Vec3 centre;     // arc only
  Vec3 outward;    // arc only: unit vector from the centre to the start point
  double radius;   // arc only

  PathPoint at(double t) const;  // also beyond [t0, t0 + duration]: the segment continues
};

class Path {
 public:
  Path(Vec3 start, Vec3 direction);

  void add_line(double length, double speed);
  // Throws std::invalid_argument if the turn's plane is undefined (left/right while climbing
  // vertically).
  void add_arc(Turn turn, double radius, double sweep_rad, double speed);

  // gamma and its derivatives at time t; before the first segment's start and after the last
  // segment's end, the first and last segments continue.
  PathPoint at(double t) const;

  const std::vector<Segment>& segments() const { return segments_; }
  Vec3 end_position() const { return end_; }
  Vec3 end_direction() const { return direction_; }

 private:
  std::vector<Segment> segments_;
  Vec3 end_;
  Vec3 direction_;
  double end_time_ = 0.0;
};

// Distance from p to the infinite line carrying a line segment (or to the circle of an arc).
double distance_to_segment_carrier(const Segment& s, const Vec3& p);

}  // namespace flight
