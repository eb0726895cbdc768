#include "path.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace flight {

namespace {
Eigen::Vector3d vec(const Vec3& a) { return {a[0], a[1], a[2]}; }
Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

PathPoint Segment::at(double t) const {
  const double tau = t - t0;
  const Eigen::Vector3d d = vec(direction);
  if (kind == Kind::line) return {arr(vec(start) + speed * tau * d), arr(speed * d), {0, 0, 0}};
  // c + r (cos(phi) a + sin(phi) d), phi = speed tau / r: a circle through `start`, tangent to d.
  const double phi = speed * tau / radius;
  const Eigen::Vector3d a = vec(outward);
  const Eigen::Vector3d radial = std::cos(phi) * a + std::sin(phi) * d;
  const Eigen::Vector3d tangent = -std::sin(phi) * a + std::cos(phi) * d;
  return {arr(vec(centre) + radius * radial), arr(speed * tangent),
          arr(-(speed * speed / radius) * radial)};
}

Path::Path(Vec3 start, Vec3 direction) : end_(start) {
  direction_ = arr(vec(direction).normalized());
}

void Path::add_line(double length, double speed) {
  Segment s{Segment::Kind::line, end_time_, length / speed, speed, end_,
            direction_,          {0, 0, 0}, {0, 0, 0},      0.0};
  segments_.push_back(s);
  end_ = s.at(end_time_ + s.duration).position;
  end_time_ += s.duration;
}

void Path::add_arc(Turn turn, double radius, double sweep_rad, double speed) {
  const Eigen::Vector3d d = vec(direction_), up(0, 0, 1);
  Eigen::Vector3d n;  // unit normal from the start point towards the centre
  if (turn == Turn::left || turn == Turn::right) {
    n = up.cross(d);
    if (n.norm() < 1e-9)
      throw std::invalid_argument("a left/right turn needs a non-vertical heading");
    n.normalize();
    if (turn == Turn::right) n = -n;
  } else {
    n = up - up.dot(d) * d;
    if (n.norm() < 1e-9) throw std::invalid_argument("an up/down arc needs a non-vertical heading");
    n.normalize();
    if (turn == Turn::down) n = -n;
  }
  Segment s{Segment::Kind::arc,
            end_time_,
            sweep_rad * radius / speed,
            speed,
            end_,
            direction_,
            arr(vec(end_) + radius * n),
            arr(-n),
            radius};
  segments_.push_back(s);
  const PathPoint end = s.at(end_time_ + s.duration);
  end_ = end.position;
  direction_ = arr(vec(end.velocity).normalized());
  end_time_ += s.duration;
}

PathPoint Path::at(double t) const {
  if (segments_.empty()) throw std::logic_error("Path::at on an empty path");
  // Piece by piece: a join time belongs to the later segment.
  for (std::size_t i = segments_.size(); i-- > 1;)
    if (t >= segments_[i].t0) return segments_[i].at(t);
  return segments_.front().at(t);
}

double distance_to_segment_carrier(const Segment& s, const Vec3& p) {
  const Eigen::Vector3d r = vec(p) - (s.kind == Segment::Kind::line ? vec(s.start) : vec(s.centre));
  if (s.kind == Segment::Kind::line) {
    const Eigen::Vector3d d = vec(s.direction);
    return (r - r.dot(d) * d).norm();
  }
  // The arc's plane holds `outward` and `direction`; distance to the circle of radius r in it.
  const Eigen::Vector3d a = vec(s.outward), d = vec(s.direction);
  const Eigen::Vector3d in_plane = r.dot(a) * a + r.dot(d) * d;
  return std::hypot((r - in_plane).norm(), in_plane.norm() - s.radius);
}

}  // namespace flight
