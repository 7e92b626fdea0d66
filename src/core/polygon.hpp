// SPDX-License-Identifier: LGPL-3.0-or-later
// Polygon regions (docs/math.md §4.4): exact checks, convex pieces and
// distances. A region is a vertex list; one vertex stands for a point, three
// or more for a closed simple polygon. Every predicate is exact (rational
// orientation tests); every distance is squared, hence rational.
#ifndef PONYX_CORE_POLYGON_HPP
#define PONYX_CORE_POLYGON_HPP

#include <ponyx/instance.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ponyx::internal {

using Region = std::vector<Point_2>;

/// The most vertices a region may have.
constexpr std::size_t max_region_vertices = 1000;

/// The most pairs of convex pieces (source × destination) solve_exact takes.
constexpr std::size_t max_region_piece_pairs = 10000;

/// Throws Input_error naming `field` unless `polygon` has 3 to
/// max_region_vertices vertices and is simple (CGAL's is_simple_2: no
/// repeated vertex, no edge meeting a non-adjacent one) with nonzero area.
void check_region(const Region& polygon, const std::string& field);

/// Sign of the cross product (b - a) x (c - a): > 0 when a, b, c turn left.
int orientation(const Point_2& a, const Point_2& b, const Point_2& c);

/// Twice the signed area of the polygon: > 0 when its vertices run counterclockwise.
Rational twice_area(const Region& polygon);

/// Whether c lies on the segment pq and is neither of its ends. Exact.
bool on_open_segment(const Point_2& p, const Point_2& q, const Point_2& c);

/// The polygon counterclockwise (reversed when given clockwise).
Region counterclockwise(const Region& simple_polygon);

/// Whether a counterclockwise simple polygon is convex (collinear vertices allowed).
bool is_convex(const Region& ccw_polygon);

/// Convex counterclockwise pieces whose union is the closed polygon: the
/// polygon itself when convex, else Hertel–Mehlhorn's partition (CGAL's
/// approx_convex_partition_2, at most four times the optimal number of
/// pieces). The pieces' vertices are vertices of the polygon.
std::vector<Region> convex_pieces(const Region& simple_polygon);

/// Whether p lies in the closed convex region (counterclockwise; a
/// one-vertex region is that point).
bool contains(const Region& convex, const Point_2& p);

/// The least squared distance from p to the closed convex region: 0 inside.
Rational squared_distance(const Point_2& p, const Region& convex);

/// A point common to two closed convex regions, if they meet (exact: a
/// vertex of one in the other, or two edges' crossing).
std::optional<Point_2> common_point(const Region& a, const Region& b);

/// A lower bound of the least squared distance between two closed convex
/// regions: exact when one is a point; otherwise the squared gap between
/// their extents along the direction of their closest pair found in double
/// (separating axis: tight up to that direction's rounding), 0 when they
/// meet. O(n m) in double, O(n + m) exact.
Rational squared_distance(const Region& a, const Region& b);

/// The axis-parallel bounding box, counterclockwise: a convex superset of
/// the region (a one-vertex region is its own box).
Region bounding_box(const Region& region);

/// A proved lower bound of every delivery of the instance (points or
/// regions): some robot must reach the source, and the message travels from
/// the source to the destination no faster than the fastest robot. A
/// non-convex region is bounded through its bounding box.
Rational delivery_lower_bound(const Instance& instance);

/// The mean of the vertices: a point strictly inside a convex polygon of
/// nonzero area.
Point_2 vertex_mean(const Region& region);

}  // namespace ponyx::internal

#endif
