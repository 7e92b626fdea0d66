// SPDX-License-Identifier: LGPL-3.0-or-later
// The pony-express instance: source S, destination D, robots (docs/math.md §1).
#ifndef PONYX_INSTANCE_HPP
#define PONYX_INSTANCE_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A point of the plane with exact rational coordinates.
struct Point_2 {
  Rational x, y;
  friend bool operator==(const Point_2& a, const Point_2& b) {
    return a.x == b.x && a.y == b.y;
  }
  friend bool operator!=(const Point_2& a, const Point_2& b) { return !(a == b); }
};

/// Exact squared Euclidean distance.
inline Rational squared_distance(const Point_2& a, const Point_2& b) {
  Rational dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

/// A robot: start position and maximum speed (> 0); `passes` names the
/// kinds of obstacles it may cross (none by default).
struct Robot {
  std::string id;
  Point_2 position;
  Rational speed;
  std::vector<std::string> passes{};
  friend bool operator==(const Robot& a, const Robot& b) {
    return a.id == b.id && a.position == b.position && a.speed == b.speed && a.passes == b.passes;
  }
  friend bool operator!=(const Robot& a, const Robot& b) { return !(a == b); }
};

/// An obstacle (docs/cli.md "The instance", docs/math.md §4.5): a closed
/// simple polygon whose interior no robot may enter unless it passes the
/// obstacle's kind; its boundary may be travelled.
struct Obstacle {
  std::string id, kind;
  std::vector<Point_2> polygon;  ///< vertices in order, either orientation
  friend bool operator==(const Obstacle& a, const Obstacle& b) {
    return a.id == b.id && a.kind == b.kind && a.polygon == b.polygon;
  }
  friend bool operator!=(const Obstacle& a, const Obstacle& b) { return !(a == b); }
};

struct Instance {
  Point_2 source;
  Point_2 destination;
  std::vector<Robot> robots;
  /// Point sets (docs/cli.md "The instance"): the message may be picked up at
  /// any one of `source_points` and delivered to any one of
  /// `destination_points`. Empty: the single `source` (`destination`);
  /// otherwise `source` is `source_points[0]`. solve() takes the minimum over
  /// the choices; the single solvers (solve_exact, …) take single points
  /// only and throw Unsupported_error otherwise.
  std::vector<Point_2> source_points{}, destination_points{};
  bool has_point_sets() const { return !source_points.empty() || !destination_points.empty(); }
  /// Regions (docs/cli.md "The instance", docs/math.md §4.4): the message may
  /// be picked up anywhere in the closed simple polygon `source_region` and
  /// delivered anywhere in `destination_region` (vertices in order, either
  /// orientation; 3 to 1000 of them). Empty: the point (or point set) of
  /// that side; otherwise `source` is `source_region[0]`. A side is a point,
  /// a point set or a region, never two of them. solve() and solve_exact()
  /// take regions; the other single solvers throw Unsupported_error.
  std::vector<Point_2> source_region{}, destination_region{};
  bool has_regions() const { return !source_region.empty() || !destination_region.empty(); }
  /// Obstacles; solve() takes them with single source and destination points
  /// (method auto or exact), the single solvers refuse them.
  std::vector<Obstacle> obstacles{};
  /// The same data (ids, exact values, robots in the same order).
  friend bool operator==(const Instance& a, const Instance& b) {
    return a.source == b.source && a.destination == b.destination && a.robots == b.robots &&
           a.source_points == b.source_points && a.destination_points == b.destination_points &&
           a.source_region == b.source_region && a.destination_region == b.destination_region &&
           a.obstacles == b.obstacles;
  }
  friend bool operator!=(const Instance& a, const Instance& b) { return !(a == b); }
};

/// What every solver requires beyond what the parser checks: at least one
/// robot, speeds > 0, distinct ids. Throws Input_error naming the field
/// (e.g. "robots[1].speed: must be positive, got -2").
void validate_instance(const Instance& instance);

/// Unsupported_error naming `method` unless the instance has a single source
/// point and a single destination point (no point set, no region).
void require_single_endpoints(const Instance& instance, const char* method);

/// The instance of one choice: source_points[i] and destination_points[j]
/// (each index 0 when that side is a single point or a region; regions are
/// kept).
Instance with_endpoints(const Instance& instance, std::size_t i, std::size_t j);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
