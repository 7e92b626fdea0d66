// SPDX-License-Identifier: LGPL-3.0-or-later
// CGAL's polygon predicates and convex partition on exact rationals; the one
// translation unit that instantiates them.
#include "core/polygon.hpp"

#include <ponyx/error.hpp>

#include "core/double_interval.hpp"
#include "core/interval.hpp"

#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/gmpxx.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <tuple>
#include <list>

namespace ponyx::internal {
namespace {

using K = CGAL::Simple_cartesian<mpq_class>;

std::vector<K::Point_2> to_cgal(const Region& r) {
  std::vector<K::Point_2> v;
  v.reserve(r.size());
  for (const Point_2& p : r) v.emplace_back(p.x, p.y);
  return v;
}

// Squared distance from p to the segment ab (a != b): rational, since the
// foot of the perpendicular is.
Rational squared_distance_to_segment(const Point_2& p, const Point_2& a, const Point_2& b) {
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  const Rational t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  if (t <= 0) return squared_distance(p, a);
  if (t >= 1) return squared_distance(p, b);
  return squared_distance(p, Point_2{a.x + t * dx, a.y + t * dy});
}

// The crossing of segments ab and cd, if they meet (a point of both).
std::optional<Point_2> segment_meet(const Point_2& a, const Point_2& b, const Point_2& c, const Point_2& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 > 0 || o3 * o4 > 0) return std::nullopt;
  if (o1 == 0 && o2 == 0) {  // collinear: an endpoint of one inside the other
    auto within = [](const Point_2& p, const Point_2& s, const Point_2& t) {
      return std::min(s.x, t.x) <= p.x && p.x <= std::max(s.x, t.x) && std::min(s.y, t.y) <= p.y &&
             p.y <= std::max(s.y, t.y);
    };
    for (const Point_2* p : {&c, &d})
      if (within(*p, a, b)) return *p;
    for (const Point_2* p : {&a, &b})
      if (within(*p, c, d)) return *p;
    return std::nullopt;
  }
  // Not parallel: the lines cross at a + s (b - a).
  const Rational rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
  const Rational den = rx * sy - ry * sx;
  const Rational s = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
  return Point_2{a.x + s * rx, a.y + s * ry};
}

}  // namespace

int orientation(const Point_2& a, const Point_2& b, const Point_2& c) {
  {  // filter: the determinant in double intervals decides unless it may be 0
    const Upward_rounding upward;
    const Double_interval ax = to_I(a.x), ay = to_I(a.y);
    const Double_interval d = (to_I(b.x) - ax) * (to_I(c.y) - ay) - (to_I(b.y) - ay) * (to_I(c.x) - ax);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
  }
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

void check_region(const Region& polygon, const std::string& field) {
  if (polygon.size() < 3)
    throw Input_error(field + ": a polygon needs at least 3 vertices, got " + std::to_string(polygon.size()));
  if (polygon.size() > max_region_vertices)
    throw Input_error(field + ": more than " + std::to_string(max_region_vertices) + " vertices");
  for (std::size_t i = 0; i < polygon.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (polygon[i] == polygon[j])
        throw Input_error(field + "[" + std::to_string(i) + "]: the same vertex as " + field + "[" +
                          std::to_string(j) + "]");
  bool collinear = true;
  for (const Point_2& p : polygon) collinear = collinear && orientation(polygon[0], polygon[1], p) == 0;
  if (collinear) throw Input_error(field + ": the polygon has zero area (its vertices are collinear)");
  const std::vector<K::Point_2> v = to_cgal(polygon);
  if (!CGAL::is_simple_2(v.begin(), v.end(), K()))
    throw Input_error(field + ": the polygon is not simple (two of its edges meet away from a shared vertex)");
  if (twice_area(polygon) == 0) throw Input_error(field + ": the polygon has zero area");  // simple: unreachable
}

Rational twice_area(const Region& r) {
  Rational a = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const Point_2 &p = r[i], &q = r[(i + 1) % n];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

bool on_open_segment(const Point_2& p, const Point_2& q, const Point_2& c) {
  return !(c == p) && !(c == q) && orientation(p, q, c) == 0 && std::min(p.x, q.x) <= c.x &&
         c.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= c.y && c.y <= std::max(p.y, q.y);
}

Region counterclockwise(const Region& p) {
  Region r = p;
  if (twice_area(r) < 0) std::reverse(r.begin(), r.end());
  return r;
}

bool is_convex(const Region& p) {
  for (std::size_t i = 0, n = p.size(); i < n; ++i)
    if (orientation(p[i], p[(i + 1) % n], p[(i + 2) % n]) < 0) return false;
  return true;
}

std::vector<Region> convex_pieces(const Region& polygon) {
  const Region ccw = counterclockwise(polygon);
  if (is_convex(ccw)) return {ccw};
  using Traits = CGAL::Partition_traits_2<K>;
  const std::vector<K::Point_2> v = to_cgal(ccw);
  std::list<Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(v.begin(), v.end(), std::back_inserter(parts), Traits());
  std::vector<Region> out;
  for (const Traits::Polygon_2& part : parts) {
    Region r;
    for (const K::Point_2& q : part.container()) r.push_back({q.x(), q.y()});
    out.push_back(counterclockwise(r));
    if (!is_convex(out.back())) throw Internal_error("convex partition: a piece is not convex");
  }
  return out;
}

bool contains(const Region& c, const Point_2& p) {
  if (c.size() == 1) return c[0] == p;
  for (std::size_t i = 0, n = c.size(); i < n; ++i)
    if (orientation(c[i], c[(i + 1) % n], p) < 0) return false;
  return true;
}

Rational squared_distance(const Point_2& p, const Region& c) {
  if (contains(c, p)) return 0;
  if (c.size() == 1) return ponyx::squared_distance(p, c[0]);
  Rational best = -1;
  for (std::size_t i = 0, n = c.size(); i < n; ++i) {
    const Rational d = squared_distance_to_segment(p, c[i], c[(i + 1) % n]);
    if (best < 0 || d < best) best = d;
  }
  return best;
}

std::optional<Point_2> common_point(const Region& a, const Region& b) {
  for (const Point_2& p : a)
    if (contains(b, p)) return p;
  for (const Point_2& p : b)
    if (contains(a, p)) return p;
  if (a.size() < 3 || b.size() < 3) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (auto m = segment_meet(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return m;
  return std::nullopt;
}

Rational squared_distance(const Region& a, const Region& b) {
  if (a.size() < 3 || b.size() < 3) {  // a point: exact
    if (a.size() == 1) return squared_distance(a[0], b);
    if (b.size() == 1) return squared_distance(b[0], a);
  }
  // The closest pair in double (a vertex of one, a point of an edge of the
  // other) gives a direction u; the gap between the two regions' extents
  // along u, computed exactly, bounds their distance below: |gap| / |u|.
  auto d = [](const Rational& q) { return q.get_d(); };
  double best = std::numeric_limits<double>::infinity(), ux = 0, uy = 0;
  for (const auto& [from, to, sign] : {std::tuple{&a, &b, 1.0}, std::tuple{&b, &a, -1.0}})
    for (const Point_2& p : *from) {
      const double px = d(p.x), py = d(p.y);
      for (std::size_t i = 0, n = to->size(); i < n; ++i) {
        const double ax = d((*to)[i].x), ay = d((*to)[i].y);
        const double bx = d((*to)[(i + 1) % n].x), by = d((*to)[(i + 1) % n].y);
        const double ex = bx - ax, ey = by - ay, ee = ex * ex + ey * ey;
        const double t = ee > 0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / ee, 0.0, 1.0) : 0.0;
        const double qx = ax + t * ex - px, qy = ay + t * ey - py, dd = qx * qx + qy * qy;
        if (dd < best) best = dd, ux = sign * qx, uy = sign * qy;  // from a towards b
      }
    }
  if (std::isfinite(ux) && std::isfinite(uy) && (ux != 0 || uy != 0)) {
    const Rational gx = exact_rational(ux), gy = exact_rational(uy);
    Rational hi_a = gx * a[0].x + gy * a[0].y, lo_b = gx * b[0].x + gy * b[0].y;
    for (const Point_2& p : a) hi_a = std::max(hi_a, Rational(gx * p.x + gy * p.y));
    for (const Point_2& p : b) lo_b = std::min(lo_b, Rational(gx * p.x + gy * p.y));
    const Rational gap = lo_b - hi_a;
    if (gap > 0) return gap * gap / (gx * gx + gy * gy);
  }
  return 0;  // they meet, or nearly: 0 is a lower bound
}

Region bounding_box(const Region& r) {
  Rational x0 = r[0].x, x1 = r[0].x, y0 = r[0].y, y1 = r[0].y;
  for (const Point_2& p : r) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (x0 == x1 || y0 == y1) {  // a point (regions of nonzero area have a box of nonzero area)
    if (r.size() != 1) throw Internal_error("bounding box: a region of zero area");
    return r;
  }
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A proved lower bound of every delivery of `in` (single points or convex
// regions): some robot must reach the source, and the message travels from
// the source to the destination no faster than the fastest robot.
Rational delivery_lower_bound(const Instance& in) {
  constexpr mpfr_prec_t prec = 64;
  // A convex region is itself; a non-convex one is bounded through its
  // bounding box, a convex superset.
  auto box = [](const std::vector<Point_2>& r, const Point_2& point) {
    if (r.empty()) return Region{point};
    Region c = counterclockwise(r);
    return is_convex(c) ? c : bounding_box(r);
  };
  const Region s = box(in.source_region, in.source), d = box(in.destination_region, in.destination);
  Rational fastest = 0, reach = -1;
  for (const Robot& r : in.robots) {
    fastest = std::max(fastest, r.speed);
    const Rational t = sqrt_nonneg(Interval(squared_distance(r.position, s), prec)).lower() / r.speed;
    if (reach < 0 || t < reach) reach = t;
  }
  const Rational carry = sqrt_nonneg(Interval(squared_distance(s, d), prec)).lower() / fastest;
  return std::max(reach, carry);
}

Point_2 vertex_mean(const Region& r) {
  Rational x = 0, y = 0;
  for (const Point_2& p : r) x += p.x, y += p.y;
  const Rational n(static_cast<long>(r.size()));
  return {x / n, y / n};
}

}  // namespace ponyx::internal
