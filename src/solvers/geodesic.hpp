// SPDX-License-Identifier: LGPL-3.0-or-later
// Shortest paths among polygonal obstacles (docs/math.md §4.5): the
// visibility graph of the obstacles' vertices, decided by exact predicates,
// and Dijkstra's algorithm twice, on proved lower and upper bounds of its
// edge lengths, so that every geodesic distance is enclosed.
#ifndef PONYX_SOLVERS_GEODESIC_HPP
#define PONYX_SOLVERS_GEODESIC_HPP

#include <ponyx/export.hpp>
#include <ponyx/instance.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The most obstacle vertices in all (the visibility graph takes O(V^2 E)
/// exact segment tests).
constexpr std::size_t max_obstacle_vertices = 100;

/// Whether the closed segment ab avoids the interior of the simple polygon
/// (its boundary may be touched or followed). Exact.
bool segment_avoids_interior(const Point_2& a, const Point_2& b, const std::vector<Point_2>& polygon);

/// Whether the closed segment ab avoids the interior of the union of the
/// polygons (Geodesic_map::visible without the map). Exact.
bool visible_among(const std::vector<std::vector<Point_2>>& polygons, const Point_2& a, const Point_2& b);

/// Whether robot r may cross the obstacles of `kind`.
bool passes(const Robot& r, const std::string& kind);

/// Input_error when a robot starts strictly inside an obstacle it cannot
/// pass ("robots[i].position: inside obstacle 'id', which it cannot pass").
void check_robots_outside_obstacles(const Instance& instance);

/// Input_error when S or D lies strictly inside an obstacle that no robot
/// passes ("source: inside obstacle 'id', which no robot passes").
void check_endpoints_outside_obstacles(const Instance& instance);

/// Whether p lies in the open interior of the simple polygon. Exact.
bool strictly_inside(const std::vector<Point_2>& polygon, const Point_2& p);

/// A geodesic: its length enclosed in [lower, upper] (the least length over
/// all obstacle-avoiding paths lies in it) and a path of length <= upper.
struct Geodesic {
  Rational lower, upper;
  std::vector<Point_2> path;  ///< from the first point to the second, bends included
};

/// The shortest paths among a fixed set of obstacles (polygons, vertices in
/// order) that avoid the interior of their union: a path may follow an
/// obstacle's boundary, not an edge two obstacles share. Construction builds
/// the visibility graph of their vertices (O(V^2 E) exact segment tests for
/// V vertices, E edges).
class Geodesic_map {
 public:
  explicit Geodesic_map(std::vector<std::vector<Point_2>> obstacles);

  /// The geodesic from a to b; nullopt when no path exists (a or b strictly
  /// inside an obstacle, or enclosed).
  std::optional<Geodesic> between(const Point_2& a, const Point_2& b) const;

  /// Whether the obstacles are empty.
  bool empty() const { return obstacles_.empty(); }

  /// Whether the closed segment ab avoids the interior of the obstacles'
  /// union. Exact.
  bool visible(const Point_2& a, const Point_2& b) const;

  /// The geodesic distance in double precision (infinity when there is no
  /// path): a heuristic's objective, never a certified value.
  double approximate(double ax, double ay, double bx, double by) const;

  /// The obstacles' distinct vertices, and the obstacles themselves.
  const std::vector<Point_2>& vertices() const { return vertices_; }
  const std::vector<std::vector<Point_2>>& obstacles() const { return obstacles_; }
  /// Whether vertex i may be a bend of a path (it is not strictly inside an obstacle).
  bool usable(std::size_t i) const { return usable_[i]; }
  /// Proved lower bounds of the geodesic between every two vertices, as
  /// doubles rounded down (infinity: no path; a vertex that is no bend point
  /// reaches only itself).
  std::vector<std::vector<double>> vertex_lower_bounds() const;
  /// Proved lower bounds, rounded down, of the geodesic from p to every
  /// vertex, given G = vertex_lower_bounds().
  std::vector<double> lower_bounds_from(const Point_2& p, const std::vector<std::vector<double>>& G) const;

 private:
  bool visible_double(double ax, double ay, double bx, double by) const;
  // Dijkstra from every vertex over the visibility graph, each edge's
  // step(d, edge) giving the length through it.
  template <class Step>
  std::vector<std::vector<double>> all_pairs(Step step) const;
  std::vector<std::vector<double>> vertex_distance_;  // all pairs over the graph, double
  std::vector<std::vector<Point_2>> obstacles_;
  std::vector<Point_2> vertices_;
  std::vector<char> usable_;
  // the same in double, for approximate()
  std::vector<std::vector<std::array<double, 2>>> obstacles_double_;
  std::vector<std::array<double, 2>> vertices_double_;
  // Adjacency of the visibility graph: (neighbour, lower, upper length).
  struct Edge {
    std::size_t to;
    Rational lower, upper;
  };
  std::vector<std::vector<Edge>> adjacent_;
};

}  // namespace ponyx::internal
PONYX_END_EXPORTS

#endif
