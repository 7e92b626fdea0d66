// SPDX-License-Identifier: LGPL-3.0-or-later
#include "solvers/geodesic.hpp"

#include <ponyx/error.hpp>

#include "core/interval.hpp"
#include "core/polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <functional>
#include <queue>
#include <utility>

namespace ponyx::internal {
namespace {

constexpr mpfr_prec_t kPrec = 128;

// |ab| enclosed: rational lower and upper bounds.
std::pair<Rational, Rational> length(const Point_2& a, const Point_2& b) {
  const Interval d = sqrt_nonneg(Interval(squared_distance(a, b), kPrec));
  return {d.lower(), d.upper()};
}

bool on_segment(const Point_2& p, const Point_2& a, const Point_2& b) {
  return orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

bool on_boundary(const std::vector<Point_2>& poly, const Point_2& p) {
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
    if (on_segment(p, poly[i], poly[(i + 1) % n])) return true;
  return false;
}

// Inside the closed polygon, by the crossing number (exact).
bool inside_closed(const std::vector<Point_2>& poly, const Point_2& p) {
  if (on_boundary(poly, p)) return true;
  bool in = false;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point_2 &a = poly[i], &b = poly[(i + 1) % n];
    if ((a.y > p.y) != (b.y > p.y)) {
      // the edge crosses the horizontal line through p: left of p's x?
      const int o = orientation(a, b, p);
      if ((b.y > a.y) == (o > 0)) in = !in;
    }
  }
  return in;
}

// The parameters t in [0, 1] (0 and 1 included, sorted, repeats kept) of
// the vertices of `polys` that lie on the segment ab (a != b).
template <class Polygons>
std::vector<Rational> cut_parameters(const Point_2& a, const Point_2& b, const Polygons& polys) {
  const Rational dx = b.x - a.x, dy = b.y - a.y, dd = dx * dx + dy * dy;
  std::vector<Rational> t{0, 1};
  for (const std::vector<Point_2>& poly : polys)
    for (const Point_2& v : poly)
      if (on_segment(v, a, b)) t.push_back(((v.x - a.x) * dx + (v.y - a.y) * dy) / dd);
  std::sort(t.begin(), t.end());
  return t;
}


}  // namespace

bool passes(const Robot& r, const std::string& kind) {
  return std::find(r.passes.begin(), r.passes.end(), kind) != r.passes.end();
}

void check_robots_outside_obstacles(const Instance& in) {
  for (std::size_t i = 0; i < in.robots.size(); ++i)
    for (const Obstacle& o : in.obstacles)
      if (!passes(in.robots[i], o.kind) && strictly_inside(o.polygon, in.robots[i].position))
        throw Input_error("robots[" + std::to_string(i) + "].position: inside obstacle '" + o.id +
                          "', which it cannot pass");
}

void check_endpoints_outside_obstacles(const Instance& in) {
  for (const Obstacle& o : in.obstacles) {
    bool nobody = true;
    for (const Robot& rb : in.robots) nobody = nobody && !passes(rb, o.kind);
    for (const auto& [p, name] : {std::pair{&in.source, "source"}, std::pair{&in.destination, "destination"}})
      if (nobody && strictly_inside(o.polygon, *p))
        throw Input_error(std::string(name) + ": inside obstacle '" + o.id + "', which no robot passes");
  }
}

bool strictly_inside(const std::vector<Point_2>& poly, const Point_2& p) {
  return !on_boundary(poly, p) && inside_closed(poly, p);
}

bool segment_avoids_interior(const Point_2& a, const Point_2& b, const std::vector<Point_2>& poly) {
  const std::size_t n = poly.size();
  if (a == b) return !strictly_inside(poly, a);
  // A proper crossing of an edge enters the interior.
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2 &c = poly[i], &d = poly[(i + 1) % n];
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return false;
  }
  // Otherwise the boundary meets ab only at vertices of the polygon on ab
  // (and along edges collinear with it): between consecutive such points the
  // segment is wholly inside or wholly outside; its midpoint decides.
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  const std::vector<Rational> t = cut_parameters(a, b, std::array{std::cref(poly)});
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i] == t[i + 1]) continue;
    const Rational m = (t[i] + t[i + 1]) / 2;
    if (strictly_inside(poly, {a.x + m * dx, a.y + m * dy})) return false;
  }
  return true;
}

Geodesic_map::Geodesic_map(std::vector<std::vector<Point_2>> obstacles) : obstacles_(std::move(obstacles)) {
  for (const auto& poly : obstacles_)
    for (const Point_2& v : poly)
      if (std::find(vertices_.begin(), vertices_.end(), v) == vertices_.end()) vertices_.push_back(v);
  for (const auto& poly : obstacles_) {
    obstacles_double_.emplace_back();
    for (const Point_2& v : poly) obstacles_double_.back().push_back({v.x.get_d(), v.y.get_d()});
  }
  for (const Point_2& v : vertices_) vertices_double_.push_back({v.x.get_d(), v.y.get_d()});
  // A vertex strictly inside another obstacle is no bend point of any path.
  usable_.assign(vertices_.size(), 1);
  std::vector<char>& usable = usable_;
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    for (const auto& poly : obstacles_)
      if (strictly_inside(poly, vertices_[i])) usable[i] = 0;
  adjacent_.assign(vertices_.size(), {});
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    for (std::size_t j = i + 1; j < vertices_.size(); ++j) {
      if (!usable[i] || !usable[j] || !visible(vertices_[i], vertices_[j])) continue;
      const auto [lo, hi] = length(vertices_[i], vertices_[j]);
      adjacent_[i].push_back({j, lo, hi});
      adjacent_[j].push_back({i, lo, hi});
    }
  // All pairs in double, for approximate().
  vertex_distance_ = all_pairs([](double du, const Edge& e) { return du + e.upper.get_d(); });
}

template <class Step>
std::vector<std::vector<double>> Geodesic_map::all_pairs(Step step) const {
  const std::size_t V = vertices_.size();
  std::vector<std::vector<double>> out(V, std::vector<double>(V, std::numeric_limits<double>::infinity()));
  for (std::size_t s = 0; s < V; ++s) {
    std::vector<double>& d = out[s];
    d[s] = 0;
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    q.push({0, s});
    while (!q.empty()) {
      const auto [du, u] = q.top();
      q.pop();
      if (du > d[u]) continue;
      for (const Edge& e : adjacent_[u]) {
        const double nd = step(du, e);
        if (nd < d[e.to]) d[e.to] = nd, q.push({nd, e.to});
      }
    }
  }
  return out;
}

namespace {
// q >= 0 as a double rounded down (mpq_get_d truncates towards zero).
double down(const Rational& q) { return q.get_d(); }
// a + b rounded down (the sum rounded to nearest, then one step down).
double down_sum(double a, double b) {
  const double s = a + b;
  return std::isfinite(s) ? std::nextafter(s, -std::numeric_limits<double>::infinity()) : s;
}
}  // namespace

std::vector<std::vector<double>> Geodesic_map::vertex_lower_bounds() const {
  return all_pairs([](double du, const Edge& e) { return down_sum(du, down(e.lower)); });
}

std::vector<double> Geodesic_map::lower_bounds_from(const Point_2& p,
                                                    const std::vector<std::vector<double>>& G) const {
  const std::size_t V = vertices_.size();
  std::vector<double> first(V, std::numeric_limits<double>::infinity()), out = first;
  for (std::size_t i = 0; i < V; ++i)
    if (usable_[i] && visible(p, vertices_[i])) first[i] = down(length(p, vertices_[i]).first);
  for (std::size_t i = 0; i < V; ++i)
    if (std::isfinite(first[i]))
      for (std::size_t w = 0; w < V; ++w) out[w] = std::min(out[w], down_sum(first[i], G[i][w]));
  return out;
}

bool Geodesic_map::visible(const Point_2& a, const Point_2& b) const { return visible_among(obstacles_, a, b); }

bool visible_among(const std::vector<std::vector<Point_2>>& obstacles_, const Point_2& a, const Point_2& b) {
  for (const auto& poly : obstacles_)
    if (!segment_avoids_interior(a, b, poly)) return false;
  if (obstacles_.size() < 2 || a == b) return true;
  // The interior of the union: a piece of ab that runs along edges of two
  // obstacles lying on its two sides (a shared edge) is inside it. Cut ab at
  // every obstacle vertex on it; at each piece's midpoint see which sides
  // the obstacles with an edge through it (collinear with ab) cover: a
  // counterclockwise polygon lies left of its edges.
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  const std::vector<Rational> t = cut_parameters(a, b, obstacles_);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (t[i] == t[i + 1]) continue;
    const Rational m = (t[i] + t[i + 1]) / 2;
    const Point_2 mid{a.x + m * dx, a.y + m * dy};
    bool left = false, right = false;
    for (const auto& poly : obstacles_) {
      const int turn = sgn(twice_area(poly));
      for (std::size_t e = 0, n = poly.size(); e < n; ++e) {
        const Point_2 &p = poly[e], &q = poly[(e + 1) % n];
        if (orientation(p, q, a) != 0 || orientation(p, q, b) != 0 || !on_segment(mid, p, q)) continue;
        // the edge p -> q runs along ab, in its direction or against it
        const bool along = (q.x - p.x) * dx + (q.y - p.y) * dy > 0;
        ((along == (turn > 0)) ? left : right) = true;
      }
    }
    if (left && right) return false;
  }
  return true;
}

std::optional<Geodesic> Geodesic_map::between(const Point_2& a, const Point_2& b) const {
  for (const auto& poly : obstacles_)
    if (strictly_inside(poly, a) || strictly_inside(poly, b)) return std::nullopt;
  if (visible(a, b)) {
    const auto [lo, hi] = length(a, b);
    return Geodesic{lo, hi, {a, b}};
  }
  // Dijkstra from a over the vertices to b, once on lower bounds of the
  // lengths and once on upper bounds (each exact in rationals): the true
  // least length lies between the two least sums.
  const std::size_t V = vertices_.size(), A = V, B = V + 1;
  std::vector<std::vector<Edge>> extra(V + 2);
  for (std::size_t i = 0; i < V; ++i)
    for (const auto& [end, id] : {std::pair{&a, A}, std::pair{&b, B}})
      if (visible(*end, vertices_[i])) {
        const auto [lo, hi] = length(*end, vertices_[i]);
        extra[id].push_back({i, lo, hi});
        extra[i].push_back({id, lo, hi});
      }
  auto run = [&](bool upper, std::vector<std::size_t>* parent) -> std::optional<Rational> {
    std::vector<std::optional<Rational>> dist(V + 2);
    std::vector<char> done(V + 2, 0);
    using Item = std::pair<Rational, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    dist[A] = Rational(0);
    q.push({0, A});
    if (parent) parent->assign(V + 2, V + 2);
    while (!q.empty()) {
      const auto [d, u] = q.top();
      q.pop();
      if (done[u]) continue;
      done[u] = 1;
      if (u == B) return d;
      auto relax = [&](const Edge& e) {
        const Rational nd = d + (upper ? e.upper : e.lower);
        if (!dist[e.to] || nd < *dist[e.to]) {
          dist[e.to] = nd;
          if (parent) (*parent)[e.to] = u;
          q.push({nd, e.to});
        }
      };
      if (u < V)
        for (const Edge& e : adjacent_[u]) relax(e);
      for (const Edge& e : extra[u]) relax(e);
    }
    return std::nullopt;
  };
  std::vector<std::size_t> parent;
  const std::optional<Rational> hi = run(true, &parent);
  if (!hi) return std::nullopt;
  Geodesic g{*run(false, nullptr), *hi, {}};
  for (std::size_t u = B; u != A; u = parent[u]) g.path.push_back(u == B ? b : vertices_[u]);
  g.path.push_back(a);
  std::reverse(g.path.begin(), g.path.end());
  return g;
}

bool Geodesic_map::visible_double(double ax, double ay, double bx, double by) const {
  auto orient = [](double px, double py, double qx, double qy, double rx, double ry) {
    const double v = (qx - px) * (ry - py) - (qy - py) * (rx - px);
    return v > 0 ? 1 : v < 0 ? -1 : 0;
  };
  for (const auto& poly : obstacles_double_) {
    const std::size_t n = poly.size();
    bool crossing = false;
    for (std::size_t i = 0; i < n && !crossing; ++i) {
      const double cx = poly[i][0], cy = poly[i][1];
      const double dx = poly[(i + 1) % n][0], dy = poly[(i + 1) % n][1];
      crossing = orient(ax, ay, bx, by, cx, cy) * orient(ax, ay, bx, by, dx, dy) < 0 &&
                 orient(cx, cy, dx, dy, ax, ay) * orient(cx, cy, dx, dy, bx, by) < 0;
    }
    if (crossing) return false;
    // No proper crossing: the midpoint decides for the common case (a
    // segment through vertices may be misjudged; the caller re-checks exactly).
    const double mx = (ax + bx) / 2, my = (ay + by) / 2;
    bool in = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double px = poly[i][0], py = poly[i][1];
      const double qx = poly[(i + 1) % n][0], qy = poly[(i + 1) % n][1];
      if ((py > my) != (qy > my) && mx < px + (my - py) * (qx - px) / (qy - py)) in = !in;
    }
    if (in) return false;
  }
  return true;
}

double Geodesic_map::approximate(double ax, double ay, double bx, double by) const {
  if (visible_double(ax, ay, bx, by)) return std::hypot(bx - ax, by - ay);
  const std::size_t V = vertices_.size();
  std::vector<double> from_a(V), to_b(V);
  for (std::size_t i = 0; i < V; ++i) {
    const double vx = vertices_double_[i][0], vy = vertices_double_[i][1];
    from_a[i] = visible_double(ax, ay, vx, vy) ? std::hypot(vx - ax, vy - ay) : std::numeric_limits<double>::infinity();
    to_b[i] = visible_double(vx, vy, bx, by) ? std::hypot(bx - vx, by - vy) : std::numeric_limits<double>::infinity();
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < V; ++i) {
    if (!(from_a[i] < best)) continue;
    for (std::size_t j = 0; j < V; ++j) best = std::min(best, from_a[i] + vertex_distance_[i][j] + to_b[j]);
  }
  return best;
}

}  // namespace ponyx::internal
