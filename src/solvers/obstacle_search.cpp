// SPDX-License-Identifier: LGPL-3.0-or-later
// The branch and bound over handover points among obstacles (docs/math.md
// §4.5, "Closing the interval"). Every bound is computed in double intervals
// (CGAL's Interval_nt inside Upward_rounding) or rounded down by hand; the
// interior-point solver in plain double only proposes the multipliers and
// points that the bounds are then evaluated at.
#include "solvers/obstacle_search.hpp"

#include "core/double_interval.hpp"
#include "core/polygon.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace ponyx::internal {
namespace {

using I = Double_interval;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxBranches = 64;  // kept branches of a term for the convex bound
constexpr std::size_t kMaxTuples = 4096;   // tuples of candidate points
constexpr std::size_t kMaxProposals = 2000;  // schedules proposed

struct IP {  // an enclosed point
  I x, y;
};

int sign_of(const I& v) { return v.inf() > 0 ? 1 : v.sup() < 0 ? -1 : 0; }  // 0: not decided
I orient(const IP& p, const IP& q, const IP& r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); }

struct Edge {
  IP a, b;
  double x0, x1, y0, y1;  // its bounding box (outward)
  // parameter ranges (rounded inwards) where it lies on another obstacle's
  // edge, the two on either side: inside the union
  std::vector<std::pair<double, double>> shared;
};

// The segment pq crosses the open edge e properly (each orientation decided):
// it then enters the interior of e's obstacle.
bool crosses(const IP& p, const IP& q, const Edge& e) {
  const int o1 = sign_of(orient(p, q, e.a)), o2 = sign_of(orient(p, q, e.b));
  if (o1 == 0 || o2 == 0 || o1 == o2) return false;
  const int o3 = sign_of(orient(e.a, e.b, p)), o4 = sign_of(orient(e.a, e.b, q));
  return o3 != 0 && o4 != 0 && o3 != o4;
}

// Every segment from a point of the convex hull of `from` to one of `to`
// crosses one and the same edge properly (the set of segments through an open
// edge is convex in each end: the corners decide). Inside Upward_rounding.
template <std::size_t A, std::size_t B>
bool all_blocked(const std::array<IP, A>& from, const std::array<IP, B>& to, const std::vector<Edge>& edges) {
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (const auto* set : {&from[0], &to[0]}) {
    const std::size_t n = set == &from[0] ? A : B;
    for (std::size_t i = 0; i < n; ++i) {
      x0 = std::min(x0, set[i].x.inf()), x1 = std::max(x1, set[i].x.sup());
      y0 = std::min(y0, set[i].y.inf()), y1 = std::max(y1, set[i].y.sup());
    }
  }
  for (const Edge& e : edges) {
    if (e.x1 < x0 || e.x0 > x1 || e.y1 < y0 || e.y0 > y1) continue;
    bool all = true;
    for (std::size_t i = 0; i < A && all; ++i)
      for (std::size_t j = 0; j < B && all; ++j) all = crosses(from[i], to[j], e);
    if (all) return true;
  }
  return false;
}

// Whether the open segment pq lies in the interior of the simple polygon
// (a chord): no edge crosses it, no vertex lies on it, its midpoint is
// strictly inside. Exact.
bool chord_inside(const std::vector<Point_2>& poly, const Point_2& p, const Point_2& q) {
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point_2 &c = poly[i], &d = poly[(i + 1) % n];
    if (orientation(p, q, c) * orientation(p, q, d) < 0 && orientation(c, d, p) * orientation(c, d, q) < 0)
      return false;
    if (on_open_segment(p, q, c)) return false;
  }
  return strictly_inside(poly, {(p.x + q.x) / 2, (p.y + q.y) / 2});
}

// +1 for a counterclockwise polygon, -1 for a clockwise one. Exact.
int orientation_of(const std::vector<Point_2>& poly) { return twice_area(poly) > 0 ? 1 : -1; }

// One robot's world: what it cannot pass.
struct World {
  const Geodesic_map* map = nullptr;
  std::vector<IP> vertex;
  std::vector<char> usable;
  std::vector<std::vector<double>> G;  // vertex-to-vertex lower bounds
  std::vector<Edge> edges;
  // The edges and chords inside the obstacles: a segment that crosses one
  // properly enters an interior (the blocking tests).
  std::vector<Edge> walls;
  // Open stretches common to two obstacles' edges, the two on either side:
  // inside the union.
  std::vector<std::pair<Point_2, Point_2>> shared;
  std::vector<std::array<double, 4>> polygon_box;  // x0, x1, y0, y1 per obstacle
  // per obstacle: its vertices in double and +1 (counterclockwise) or -1,
  // for the programs' half-planes (a heuristic)
  std::vector<std::pair<std::vector<std::array<double, 2>>, int>> polygon_double;
  std::map<int, std::vector<double>> from;          // lower bounds from S (0), D (1), robot i's start (2 + i)
  std::map<int, bool> immobile;                     // of those fixed points (Search::immobile)
};

// |X_i − X_j| (j >= 0) or |X_i − P|.
struct Atom {
  int i = -1, j = -1;
  IP P;
};
struct Branch {
  double c = 0;  // a lower bound of the branch's constant part
  int n = 0;
  Atom atom[2];
  double lb = 0, ub = 0;  // over the node's boxes
};

// A geodesic term of the delivery time: robot `robot` from the fixed point
// `fixed` to X_i (j < 0), or from X_i to X_j.
struct Term {
  int world = 0;
  std::size_t robot = 0;
  int fixed = -1;
  int i = -1, j = -1;
  int slot_i = 0, slot_j = 0;  // which of the variable's two worlds (its carrier's: 0, its receiver's: 1)
};

struct Chain {
  std::vector<std::size_t> robots;
  std::vector<Term> terms;
  std::vector<std::vector<int>> pieces;  // E_k's terms
  double a0 = 0;                          // lower bound of robot 1's arrival at S
};

struct Node {
  double lb = 0;
  std::uint32_t chain = 0;
  std::vector<double> box;                   // per variable: x0, x1, y0, y1
  std::vector<double> x;                     // a point to start the convex program from (or empty)
  std::vector<std::vector<char>> invisible;  // per (variable, slot): vertices proved unseen from the box
  std::vector<char> blocked;                 // per term: the straight branch proved blocked
};

// The convex program of one branch combination: minimise max_k E_k(x) over
// the boxes, E_k = c_k + Σ_{a ∈ k} w_a |z_a(x)| (norms smoothed by η).
struct Program {
  int d = 0;
  std::vector<double> lo, hi, c;
  struct A {
    int i, j;
    double px, py, w;
  };
  std::vector<A> atoms;
  std::vector<std::vector<int>> piece_atoms;
  struct Half_plane {  // ax X_i.x + ay X_i.y <= b
    int i;
    double ax, ay, b;
  };
  std::vector<Half_plane> half_planes;
};

struct Solution {
  std::vector<double> x, lambda;
  std::vector<std::array<double, 2>> g;  // per atom: z/|z|_η
  double value = kInf;                     // max_k E_k(x), unsmoothed
};

// Up to 5 robots: 4 handover points and the epigraph variable.
constexpr int kMaxUnknowns = 2 * 4 + 1;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;

// A path-following barrier method in round-to-nearest double (a heuristic:
// the caller certifies what it returns).
std::optional<Solution> solve_program(const Program& P, std::vector<double> x, double T, double vmin,
                                      double nu_end, double nu_start) {
  const int d = P.d, n = d + 1, m = static_cast<int>(P.c.size());
  if (n > kMaxUnknowns) return std::nullopt;
  for (int i = 0; i < d; ++i) {
    const double w = P.hi[i] - P.lo[i];
    if (!(w > 0)) return std::nullopt;
    x[i] = std::min(std::max(x[i], P.lo[i] + 1e-3 * w), P.hi[i] - 1e-3 * w);
  }
  std::vector<double> r(P.atoms.size());
  std::vector<std::array<double, 2>> z(P.atoms.size());
  std::vector<double> E(m);
  auto pieces = [&](const double* xs, double eta) {
    for (std::size_t a = 0; a < P.atoms.size(); ++a) {
      const Program::A& at = P.atoms[a];
      const double zx = xs[2 * at.i] - (at.j >= 0 ? xs[2 * at.j] : at.px);
      const double zy = xs[2 * at.i + 1] - (at.j >= 0 ? xs[2 * at.j + 1] : at.py);
      z[a] = {zx, zy};
      r[a] = std::sqrt(zx * zx + zy * zy + eta * eta);
    }
    for (int k = 0; k < m; ++k) {
      E[k] = P.c[k];
      for (int a : P.piece_atoms[k]) E[k] += P.atoms[a].w * r[a];
    }
  };
  Vec v(n);
  for (int i = 0; i < d; ++i) v[i] = x[i];
  double nu = nu_start * T;
  pieces(x.data(), nu * vmin);
  v[d] = *std::max_element(E.begin(), E.end()) + nu * m;
  auto phi = [&](const Vec& u, double nu_, double eta) {
    for (int i = 0; i < d; ++i)
      if (!(u[i] > P.lo[i] && u[i] < P.hi[i])) return kInf;
    pieces(u.data(), eta);
    double f = u[d];
    for (int k = 0; k < m; ++k) {
      const double s = u[d] - E[k];
      if (!(s > 0)) return kInf;
      f -= nu_ * std::log(s);
    }
    for (int i = 0; i < d; ++i) f -= nu_ * (std::log(u[i] - P.lo[i]) + std::log(P.hi[i] - u[i]));
    for (const Program::Half_plane& h : P.half_planes) {
      const double sl = h.b - h.ax * u[2 * h.i] - h.ay * u[2 * h.i + 1];
      if (!(sl > 0)) return kInf;
      f -= nu_ * std::log(sl);
    }
    return f;
  };
  std::vector<double> inv_s(m);
  for (; nu >= nu_end * 0.999; nu /= 10) {
    const double eta = nu * vmin;
    for (int it = 0; it < 50; ++it) {
      const double f0 = phi(v, nu, eta);
      if (!std::isfinite(f0)) return std::nullopt;
      Vec g = Vec::Zero(n);
      Mat H = Mat::Zero(n, n);
      g[d] = 1;
      std::vector<double> atom_weight(P.atoms.size(), 0.0);
      for (int k = 0; k < m; ++k) {
        const double s = v[d] - E[k];
        inv_s[k] = 1 / s;
        Vec q = Vec::Zero(n);  // gradient of s_k = t − E_k
        q[d] = 1;
        for (int a : P.piece_atoms[k]) {
          const Program::A& at = P.atoms[a];
          const double gx = P.atoms[a].w * z[a][0] / r[a], gy = P.atoms[a].w * z[a][1] / r[a];
          q[2 * at.i] -= gx, q[2 * at.i + 1] -= gy;
          if (at.j >= 0) q[2 * at.j] += gx, q[2 * at.j + 1] += gy;
          atom_weight[a] += nu * inv_s[k] * at.w;
        }
        g -= nu * inv_s[k] * q;
        H += (nu * inv_s[k] * inv_s[k]) * q * q.transpose();
      }
      for (std::size_t a = 0; a < P.atoms.size(); ++a) {
        if (atom_weight[a] == 0) continue;
        const Program::A& at = P.atoms[a];
        const double zx = z[a][0], zy = z[a][1], rr = r[a], f = atom_weight[a] / rr;
        const double mxx = f * (1 - zx * zx / (rr * rr)), mxy = f * (-zx * zy / (rr * rr)),
                     myy = f * (1 - zy * zy / (rr * rr));
        auto add = [&](int p, int q, double sgn) {
          H(2 * p, 2 * q) += sgn * mxx, H(2 * p, 2 * q + 1) += sgn * mxy;
          H(2 * p + 1, 2 * q) += sgn * mxy, H(2 * p + 1, 2 * q + 1) += sgn * myy;
        };
        add(at.i, at.i, 1);
        if (at.j >= 0) add(at.j, at.j, 1), add(at.i, at.j, -1), add(at.j, at.i, -1);
      }
      for (int i = 0; i < d; ++i) {
        const double a = 1 / (v[i] - P.lo[i]), b = 1 / (P.hi[i] - v[i]);
        g[i] += nu * (b - a);
        H(i, i) += nu * (a * a + b * b);
      }
      for (const Program::Half_plane& h : P.half_planes) {
        const double sl = h.b - h.ax * v[2 * h.i] - h.ay * v[2 * h.i + 1], f = nu / sl;
        const int a = 2 * h.i, b = a + 1;
        g[a] += f * h.ax, g[b] += f * h.ay;
        H(a, a) += f / sl * h.ax * h.ax, H(a, b) += f / sl * h.ax * h.ay;
        H(b, a) += f / sl * h.ax * h.ay, H(b, b) += f / sl * h.ay * h.ay;
      }
      const Eigen::LDLT<Mat> ldlt(H);
      const Vec step = ldlt.solve(-g);
      const double dec = -g.dot(step);
      if (!(dec >= 0) || !step.allFinite()) break;
      if (dec < (nu / 10 < nu_end * 0.999 ? 1e-10 : 1e-4) * nu) break;  // the last stage: closer
      double alpha = 1;
      bool moved = false;
      for (int h = 0; h < 50; ++h, alpha /= 2) {
        const Vec next = v + alpha * step;
        if (phi(next, nu, eta) <= f0 - 1e-4 * alpha * dec) {
          v = next;
          moved = true;
          break;
        }
      }
      if (!moved) break;
    }
  }
  nu *= 10;  // the last stage's
  const double eta = nu * vmin;
  if (!std::isfinite(phi(v, nu, eta))) return std::nullopt;
  Solution out;
  out.x.assign(v.data(), v.data() + d);
  out.lambda.resize(m);
  for (int k = 0; k < m; ++k) out.lambda[k] = nu / (v[d] - E[k]);
  out.g.resize(P.atoms.size());
  for (std::size_t a = 0; a < P.atoms.size(); ++a) out.g[a] = {z[a][0] / r[a], z[a][1] / r[a]};
  pieces(v.data(), 0);
  out.value = *std::max_element(E.begin(), E.end());
  return out;
}

// The part of a variable's box that is free space for both of its robots
// is bounded by the box's edges and the obstacles' edges: a linear function's
// least value over it is at least its least over the box's corners not
// strictly inside an obstacle and over the obstacle edges' pieces in the box
// (points a + t d, t in T).
struct Candidate {
  IP a, d;
  I t;
};
struct Region {
  bool constrained = false;  // some obstacle meets the box
  std::vector<Candidate> candidates;
};

class Search {
 public:
  Search(const Instance& in, const std::function<const Geodesic_map&(std::size_t)>& world, Rational upper,
         const Schedule_proposer& propose, const Obstacle_search_options& o)
      : in_(in), propose_(propose), o_(o), upper_(std::move(upper)) {
    const std::size_t n = in.robots.size();
    vmin_ = kInf;
    for (std::size_t i = 0; i < n; ++i) {
      const Geodesic_map* m = &world(i);
      auto it = std::find_if(worlds_.begin(), worlds_.end(), [&](const World& w) { return w.map == m; });
      if (it == worlds_.end()) {
        worlds_.push_back(make_world(*m));
        it = worlds_.end() - 1;
      }
      robot_world_.push_back(static_cast<int>(it - worlds_.begin()));
      speed_.push_back(in.robots[i].speed.get_d());
      vmin_ = std::min(vmin_, speed_.back());
    }
    {
      Upward_rounding guard;
      fixed_.push_back({to_I(in.source.x), to_I(in.source.y)});
      fixed_.push_back({to_I(in.destination.x), to_I(in.destination.y)});
      for (const Robot& r : in.robots) fixed_.push_back({to_I(r.position.x), to_I(r.position.y)});
      for (const Robot& r : in.robots) inv_speed_.push_back(I(1) / to_I(r.speed));
    }
  }

  Obstacle_search_result run();

 private:
  World make_world(const Geodesic_map& m) {
    World w;
    w.map = &m;
    w.G = m.vertex_lower_bounds();
    Upward_rounding guard;
    for (std::size_t i = 0; i < m.vertices().size(); ++i) {
      w.vertex.push_back({to_I(m.vertices()[i].x), to_I(m.vertices()[i].y)});
      w.usable.push_back(m.usable(i) ? 1 : 0);
    }
    for (const auto& poly : m.obstacles()) {
      std::array<double, 4> b{kInf, -kInf, kInf, -kInf};
      for (std::size_t k = 0, s = poly.size(); k < s; ++k) {
        const Edge e = make_edge(poly[k], poly[(k + 1) % s]);
        b = {std::min(b[0], e.x0), std::max(b[1], e.x1), std::min(b[2], e.y0), std::max(b[3], e.y1)};
        w.edges.push_back(e);
      }
      w.polygon_box.push_back(b);
      std::vector<std::array<double, 2>> pd;
      for (const Point_2& q : poly) pd.push_back({q.x.get_d(), q.y.get_d()});
      w.polygon_double.push_back({pd, orientation_of(poly)});
    }
    w.walls = w.edges;
    // Chords: diagonals (all of them up to 12 vertices, else to the next
    // but one and the opposite vertex) and the segments between the
    // midpoints of two adjacent edges, where inside.
    for (const auto& poly : m.obstacles()) {
      const std::size_t k = poly.size();
      std::vector<std::pair<Point_2, Point_2>> chords;
      for (std::size_t i = 0; i < k; ++i) {
        for (std::size_t j = i + 2; j < k; ++j)
          if ((i > 0 || j + 1 < k) && (k <= 12 || j == i + 2 || j == i + k / 2)) chords.push_back({poly[i], poly[j]});
        const Point_2 &a = poly[(i + k - 1) % k], &v = poly[i], &b = poly[(i + 1) % k];
        chords.push_back({{(a.x + v.x) / 2, (a.y + v.y) / 2}, {(v.x + b.x) / 2, (v.y + b.y) / 2}});
      }
      for (const auto& [p, q] : chords)
        if (chord_inside(poly, p, q)) add_wall(w, p, q);
      // Caps: a short chord across the interior next to each vertex (between
      // its edges near a convex vertex, between their extensions beyond a
      // reflex one), which a segment entering the interior through the
      // vertex crosses.
      for (std::size_t i = 0; i < k; ++i) {
        const Point_2 &a = poly[(i + k - 1) % k], &v = poly[i], &b = poly[(i + 1) % k];
        const int o = orientation(a, v, b);
        if (o == 0) continue;
        const Rational sign = o == orientation_of(poly) ? 1 : -1;  // convex: towards the neighbours
        for (Rational t(1, 4), h = 0; h < 12; t /= 2, h += 1) {
          const Point_2 p{v.x + sign * t * (a.x - v.x), v.y + sign * t * (a.y - v.y)};
          const Point_2 q{v.x + sign * t * (b.x - v.x), v.y + sign * t * (b.y - v.y)};
          if (chord_inside(poly, p, q)) {
            add_wall(w, p, q);
            break;
          }
        }
      }
    }
    // Across an edge two obstacles share (the union's interior): from a point
    // inside one through the middle of the common stretch to a point inside
    // the other.
    const auto& polys = m.obstacles();
    std::vector<int> turn;  // +1: counterclockwise (interior left of each edge)
    std::vector<std::size_t> first_edge;
    for (const auto& poly : polys) {
      turn.push_back(orientation_of(poly));
      first_edge.push_back(first_edge.empty() ? 0 : first_edge.back() + polys[first_edge.size() - 1].size());
    }
    for (std::size_t a = 0; a < polys.size(); ++a)
      for (std::size_t b = 0; b < polys.size(); ++b)
        for (std::size_t i = 0, na = polys[a].size(); i < na; ++i)
          for (std::size_t j = 0, nb = polys[b].size(); j < nb; ++j) {
            const Point_2 &e0 = polys[a][i], &e1 = polys[a][(i + 1) % na];
            const Point_2 &f0 = polys[b][j], &f1 = polys[b][(j + 1) % nb];
            if (orientation(e0, e1, f0) != 0 || orientation(e0, e1, f1) != 0) continue;
            const Rational dx = e1.x - e0.x, dy = e1.y - e0.y, len2 = dx * dx + dy * dy;
            auto param = [&](const Point_2& p) -> Rational { return ((p.x - e0.x) * dx + (p.y - e0.y) * dy) / len2; };
            const Rational u = param(f0), v = param(f1);
            const Rational t0 = std::max(Rational(0), std::min(u, v)), t1 = std::min(Rational(1), std::max(u, v));
            if (a == b || !(t0 < t1)) continue;
            // interiors on either side: a's left of e0 -> e1 iff a turns left; b's left of it iff
            // b turns left and f runs along e
            const bool along = (f1.x - f0.x) * dx + (f1.y - f0.y) * dy > 0;
            if ((turn[a] > 0) == ((turn[b] > 0) == along)) continue;
            {
              double lo = t0.get_d(), hi = t1.get_d();  // (truncated: hi <= t1)
              if (Rational(lo) < t0) lo = std::nextafter(lo, 2.0);
              if (lo <= hi) w.edges[first_edge[a] + i].shared.push_back({lo, hi});
            }
            if (b < a) continue;  // each stretch and its chord once
            w.shared.push_back({{e0.x + t0 * dx, e0.y + t0 * dy}, {e0.x + t1 * dx, e0.y + t1 * dy}});
            const Rational tm = (t0 + t1) / 2;
            const Point_2 mid{e0.x + tm * dx, e0.y + tm * dy};
            Rational step = (t1 - t0) / 4;
            for (int halving = 0; halving < 20; ++halving, step /= 2) {
              const Point_2 p{mid.x - step * dy, mid.y + step * dx}, q{mid.x + step * dy, mid.y - step * dx};
              if ((chord_inside(polys[a], p, mid) && chord_inside(polys[b], mid, q)) ||
                  (chord_inside(polys[b], p, mid) && chord_inside(polys[a], mid, q))) {
                add_wall(w, p, q);
                break;
              }
            }
          }
    return w;
  }
  // The segment pq enclosed, with its bounding box. Inside Upward_rounding.
  static Edge make_edge(const Point_2& p, const Point_2& q) {
    Edge e;
    e.a = {to_I(p.x), to_I(p.y)};
    e.b = {to_I(q.x), to_I(q.y)};
    e.x0 = std::min(e.a.x.inf(), e.b.x.inf()), e.x1 = std::max(e.a.x.sup(), e.b.x.sup());
    e.y0 = std::min(e.a.y.inf(), e.b.y.inf()), e.y1 = std::max(e.a.y.sup(), e.b.y.sup());
    return e;
  }
  static void add_wall(World& w, const Point_2& p, const Point_2& q) { w.walls.push_back(make_edge(p, q)); }
  const Point_2& fixed_point(int f) const {
    return f == 0 ? in_.source : f == 1 ? in_.destination : in_.robots[static_cast<std::size_t>(f - 2)].position;
  }
  const std::vector<double>& from(int world, int f) {
    World& w = worlds_[static_cast<std::size_t>(world)];
    auto it = w.from.find(f);
    if (it == w.from.end()) it = w.from.emplace(f, w.map->lower_bounds_from(fixed_point(f), w.G)).first;
    return it->second;
  }
  // Whether fixed point f lies on an open stretch that two obstacles of the
  // world share (inside their union: every path from it enters the interior).
  bool immobile(int world, int f) {
    World& w = worlds_[static_cast<std::size_t>(world)];
    auto it = w.immobile.find(f);
    if (it != w.immobile.end()) return it->second;
    const Point_2& c = fixed_point(f);
    bool on = false;
    for (const auto& [p, q] : w.shared) on = on || on_open_segment(p, q, c);
    return w.immobile.emplace(f, on).first->second;
  }
  double threshold() const { return upper_d_ * (1 - o_.gap / 2); }

  std::optional<Chain> make_chain(const std::vector<std::size_t>& robots);
  // The node's bound (inside: the relaxation of docs/math.md §4.5); fills
  // the node's inherited proofs and its start point. `primal`: the least
  // value of the convex programs, with its point.
  double bound(Node& node, double parent_lb, std::vector<double>& best_x, double& primal, bool& resolved);
  Region region(const Chain& c, const Node& node, int var);

  const Instance& in_;
  const Schedule_proposer& propose_;
  const Obstacle_search_options& o_;
  Rational upper_;
  double upper_d_ = kInf;
  double vmin_ = kInf;
  std::vector<World> worlds_;
  std::vector<int> robot_world_;
  std::vector<double> speed_;
  std::vector<I> inv_speed_;
  std::vector<IP> fixed_;
  std::vector<Chain> chains_;
  std::size_t proposals_ = 0;
};

std::optional<Chain> Search::make_chain(const std::vector<std::size_t>& robots) {
  Chain c;
  c.robots = robots;
  const int m = static_cast<int>(robots.size());
  {
    const auto g = worlds_[static_cast<std::size_t>(robot_world_[robots[0]])].map->between(
        in_.robots[robots[0]].position, in_.source);
    if (!g) return std::nullopt;
    // (lower / v) rounded down: the quotient of rationals, then truncated
    c.a0 = Rational(g->lower / in_.robots[robots[0]].speed).get_d();
  }
  auto world_of = [&](int chain_index) { return robot_world_[robots[static_cast<std::size_t>(chain_index)]]; };
  // walks: robot k (k >= 1) from its start to X_{k-1}
  std::vector<int> walk(static_cast<std::size_t>(m), -1), leg(static_cast<std::size_t>(m), -1);
  for (int k = 1; k < m; ++k) {
    Term t;
    t.world = world_of(k);
    t.robot = robots[static_cast<std::size_t>(k)];
    t.fixed = 2 + static_cast<int>(t.robot);
    t.i = k - 1;
    t.slot_i = 1;
    walk[static_cast<std::size_t>(k)] = static_cast<int>(c.terms.size());
    c.terms.push_back(t);
  }
  // legs: carrier j from X_{j-1} (S) to X_j (D)
  for (int j = 0; j < m; ++j) {
    Term t;
    t.world = world_of(j);
    t.robot = robots[static_cast<std::size_t>(j)];
    if (j == 0) {
      t.fixed = 0, t.i = 0, t.slot_i = 0;
    } else if (j == m - 1) {
      t.fixed = 1, t.i = m - 2, t.slot_i = 1;
    } else {
      t.i = j - 1, t.slot_i = 1, t.j = j, t.slot_j = 0;
    }
    leg[static_cast<std::size_t>(j)] = static_cast<int>(c.terms.size());
    c.terms.push_back(t);
  }
  // E_0 = a0 + Σ_j legs; E_k = walk_k + Σ_{j >= k} legs (docs/math.md §4.5)
  for (int k = 0; k < m; ++k) {
    std::vector<int> p;
    if (k > 0) p.push_back(walk[static_cast<std::size_t>(k)]);
    for (int j = k; j < m; ++j) p.push_back(leg[static_cast<std::size_t>(j)]);
    c.pieces.push_back(p);
  }
  return c;
}

Region Search::region(const Chain& c, const Node& node, int var) {
  Region out;
  const double* b = &node.box[4 * static_cast<std::size_t>(var)];
  std::vector<const World*> ws{&worlds_[static_cast<std::size_t>(robot_world_[c.robots[static_cast<std::size_t>(var)]])]};
  const World* second = &worlds_[static_cast<std::size_t>(robot_world_[c.robots[static_cast<std::size_t>(var) + 1]])];
  if (second != ws[0]) ws.push_back(second);
  std::vector<const std::vector<Point_2>*> polys;
  for (const World* w : ws)
    for (std::size_t p = 0; p < w->polygon_box.size(); ++p) {
      const auto& pb = w->polygon_box[p];
      if (pb[1] < b[0] || pb[0] > b[1] || pb[3] < b[2] || pb[2] > b[3]) continue;
      polys.push_back(&w->map->obstacles()[p]);
    }
  if (polys.empty()) return out;
  out.constrained = true;
  for (int k = 0; k < 4; ++k) {
    const double x = b[k & 1], y = b[2 + (k >> 1)];
    const Point_2 corner{exact_rational(x), exact_rational(y)};
    bool inside = false;
    for (const auto* p : polys) inside = inside || strictly_inside(*p, corner);
    for (const World* w : ws)
      for (const auto& [p, q] : w->shared) inside = inside || on_open_segment(p, q, corner);
    if (!inside) out.candidates.push_back({{I(x), I(y)}, {I(0), I(0)}, I(0)});
  }
  Upward_rounding guard;
  for (const World* w : ws)
    for (const Edge& e : w->edges) {
      if (e.x1 < b[0] || e.x0 > b[1] || e.y1 < b[2] || e.y0 > b[3]) continue;
      const IP d{e.b.x - e.a.x, e.b.y - e.a.y};
      double t0 = 0, t1 = 1;
      for (int axis = 0; axis < 2; ++axis) {
        const I& da = axis == 0 ? d.x : d.y;
        const I& aa = axis == 0 ? e.a.x : e.a.y;
        if (sign_of(da) == 0) continue;  // (no restriction: a superset)
        const I u = (I(b[2 * axis]) - aa) / da, v = (I(b[2 * axis + 1]) - aa) / da;
        t0 = std::max(t0, std::min(u.inf(), v.inf()));
        t1 = std::min(t1, std::max(u.sup(), v.sup()));
      }
      // the pieces off the stretches it shares
      std::vector<std::pair<double, double>> pieces{{t0, t1}};
      for (const auto& [s0, s1] : e.shared) {
        std::vector<std::pair<double, double>> rest;
        for (const auto& [p0, p1] : pieces) {
          if (s1 <= p0 || s0 >= p1) {
            rest.push_back({p0, p1});
            continue;
          }
          if (p0 < s0) rest.push_back({p0, s0});
          if (s1 < p1) rest.push_back({s1, p1});
        }
        pieces = rest;
      }
      for (const auto& [p0, p1] : pieces)
        if (p0 <= p1) out.candidates.push_back({e.a, d, I(p0, p1)});
    }
  // and the vertices in the box: where obstacles meet all around a vertex,
  // it may be a free point whose edges are all shared (skipped above)
  for (const World* w : ws)
    for (const IP& v : w->vertex)
      if (!(v.x.sup() < b[0] || v.x.inf() > b[1] || v.y.sup() < b[2] || v.y.inf() > b[3]))
        out.candidates.push_back({v, {I(0), I(0)}, I(0)});
  return out;
}

double Search::bound(Node& node, double parent_lb, std::vector<double>& best_x, double& primal, bool& resolved) {
  const Chain& c = chains_[node.chain];
  const int m = static_cast<int>(c.robots.size()), nv = m - 1;
  const std::size_t T = c.terms.size();
  std::vector<std::vector<Branch>> kept(T);
  std::vector<double> term_lb(T);
  std::vector<std::size_t> count(T);
  double lb1 = -kInf;
  {
    Upward_rounding guard;
    std::vector<std::array<IP, 4>> corner(static_cast<std::size_t>(nv));
    for (int v = 0; v < nv; ++v) {
      const double* b = &node.box[4 * static_cast<std::size_t>(v)];
      for (int k = 0; k < 4; ++k) corner[static_cast<std::size_t>(v)][static_cast<std::size_t>(k)] = {I(b[k & 1]), I(b[2 + (k >> 1)])};
    }
    // Vertices seen from no point of a box (inherited from the parent's box).
    for (int v = 0; v < nv; ++v)
      for (int slot = 0; slot < 2; ++slot) {
        const World& w = worlds_[static_cast<std::size_t>(robot_world_[c.robots[static_cast<std::size_t>(v + slot)]])];
        std::vector<char>& inv = node.invisible[2 * static_cast<std::size_t>(v) + static_cast<std::size_t>(slot)];
        for (std::size_t u = 0; u < w.vertex.size(); ++u)
          if (!inv[u] && w.usable[u] && all_blocked(corner[static_cast<std::size_t>(v)], std::array<IP, 1>{w.vertex[u]}, w.walls))
            inv[u] = 1;
      }
    auto lower_to = [&](const Atom& a) {  // least |z| over the boxes (rounded down)
      const double* bi = &node.box[4 * static_cast<std::size_t>(a.i)];
      I gx, gy;
      if (a.j < 0) {
        gx = I(std::max({0.0, (I(bi[0]) - a.P.x).inf(), (a.P.x - I(bi[1])).inf()}));
        gy = I(std::max({0.0, (I(bi[2]) - a.P.y).inf(), (a.P.y - I(bi[3])).inf()}));
      } else {
        const double* bj = &node.box[4 * static_cast<std::size_t>(a.j)];
        gx = I(std::max({0.0, (I(bi[0]) - I(bj[1])).inf(), (I(bj[0]) - I(bi[1])).inf()}));
        gy = I(std::max({0.0, (I(bi[2]) - I(bj[3])).inf(), (I(bj[2]) - I(bi[3])).inf()}));
      }
      return sqrt_nn(gx * gx + gy * gy).inf();
    };
    auto upper_to = [&](const Atom& a) {  // greatest |z| over the boxes (rounded up)
      const double* bi = &node.box[4 * static_cast<std::size_t>(a.i)];
      I fx, fy;
      if (a.j < 0) {
        fx = I(std::max(abs(a.P.x - I(bi[0])).sup(), abs(a.P.x - I(bi[1])).sup()));
        fy = I(std::max(abs(a.P.y - I(bi[2])).sup(), abs(a.P.y - I(bi[3])).sup()));
      } else {
        const double* bj = &node.box[4 * static_cast<std::size_t>(a.j)];
        fx = I(std::max((I(bi[1]) - I(bj[0])).sup(), (I(bj[1]) - I(bi[0])).sup()));
        fy = I(std::max((I(bi[3]) - I(bj[2])).sup(), (I(bj[3]) - I(bi[2])).sup()));
      }
      return sqrt_nn(fx * fx + fy * fy).sup();
    };
    for (std::size_t t = 0; t < T; ++t) {
      const Term& term = c.terms[t];
      const World& w = worlds_[static_cast<std::size_t>(term.world)];
      const std::vector<char>& inv_i = node.invisible[2 * static_cast<std::size_t>(term.i) + static_cast<std::size_t>(term.slot_i)];
      std::vector<Branch> all;
      double min_ub = kInf;
      auto add = [&](Branch b) {
        double lo = b.c, hi = b.c;
        for (int k = 0; k < b.n; ++k) {
          lo = (I(lo) + I(lower_to(b.atom[k]))).inf();
          hi = (I(hi) + I(upper_to(b.atom[k]))).sup();
        }
        b.lb = lo, b.ub = hi;
        min_ub = std::min(min_ub, hi);
        all.push_back(b);
      };
      if (term.j < 0) {
        const IP& P = fixed_[static_cast<std::size_t>(term.fixed)];
        if (!node.blocked[t] && all_blocked(std::array<IP, 1>{P}, corner[static_cast<std::size_t>(term.i)], w.walls))
          node.blocked[t] = 1;
        // A point on a stretch two obstacles share cannot be left: only the
        // box that holds it keeps the straight branch.
        const double* bx = &node.box[4 * static_cast<std::size_t>(term.i)];
        const bool away = P.x.sup() < bx[0] || P.x.inf() > bx[1] || P.y.sup() < bx[2] || P.y.inf() > bx[3];
        if (!node.blocked[t] && !(away && immobile(term.world, term.fixed))) {
          Branch b;
          b.n = 1, b.atom[0] = {term.i, -1, P};
          add(b);
        }
        const std::vector<double>& L = from(term.world, term.fixed);
        for (std::size_t u = 0; u < w.vertex.size(); ++u) {
          if (inv_i[u] || !w.usable[u] || !std::isfinite(L[u])) continue;
          Branch b;
          b.c = L[u], b.n = 1, b.atom[0] = {term.i, -1, w.vertex[u]};
          add(b);
        }
      } else {
        const std::vector<char>& inv_j =
            node.invisible[2 * static_cast<std::size_t>(term.j) + static_cast<std::size_t>(term.slot_j)];
        if (!node.blocked[t] && all_blocked(corner[static_cast<std::size_t>(term.i)], corner[static_cast<std::size_t>(term.j)], w.walls))
          node.blocked[t] = 1;
        if (!node.blocked[t]) {
          Branch b;
          b.n = 1, b.atom[0] = {term.i, term.j, {}};
          add(b);
        }
        // pairs (u, w): first bend u seen from X_i's box, last bend w from X_j's
        const std::size_t V = w.vertex.size();
        std::vector<double> ulo(V, kInf), uhi(V, kInf), wlo(V, kInf), whi(V, kInf);
        for (std::size_t u = 0; u < V; ++u) {
          if (!w.usable[u]) continue;
          const Atom ai{term.i, -1, w.vertex[u]}, aj{term.j, -1, w.vertex[u]};
          if (!inv_i[u]) ulo[u] = lower_to(ai), uhi[u] = upper_to(ai);
          if (!inv_j[u]) wlo[u] = lower_to(aj), whi[u] = upper_to(aj);
        }
        for (std::size_t u = 0; u < V; ++u)
          if (std::isfinite(uhi[u]))
            for (std::size_t v = 0; v < V; ++v)
              if (std::isfinite(whi[v]) && std::isfinite(w.G[u][v]))
                min_ub = std::min(min_ub, (I(uhi[u]) + I(w.G[u][v]) + I(whi[v])).sup());
        for (std::size_t u = 0; u < V; ++u)
          if (std::isfinite(ulo[u]))
            for (std::size_t v = 0; v < V; ++v) {
              if (!std::isfinite(wlo[v]) || !std::isfinite(w.G[u][v])) continue;
              const double lo = (I(ulo[u]) + I(w.G[u][v]) + I(wlo[v])).inf();
              if (lo > min_ub) continue;
              Branch b;
              b.c = w.G[u][v], b.n = 2;
              b.atom[0] = {term.i, -1, w.vertex[u]};
              b.atom[1] = {term.j, -1, w.vertex[v]};
              b.lb = lo, b.ub = (I(uhi[u]) + I(w.G[u][v]) + I(whi[v])).sup();
              all.push_back(b);
            }
      }
      // Keep the branches that may be least somewhere on the boxes.
      double lo = kInf;
      for (const Branch& b : all)
        if (b.lb <= min_ub) {
          lo = std::min(lo, b.lb);
          ++count[t];
          if (count[t] <= kMaxBranches) kept[t].push_back(b);
        }
      if (count[t] == 0) return kInf;  // no path between the boxes
      term_lb[t] = lo;
    }
    for (std::size_t p = 0; p < c.pieces.size(); ++p) {
      I e = p == 0 ? I(c.a0) : I(0);
      for (int t : c.pieces[p])
        e += I(term_lb[static_cast<std::size_t>(t)]) * inv_speed_[c.terms[static_cast<std::size_t>(t)].robot];
      lb1 = std::max(lb1, e.inf());
    }
  }
  double lb = std::max(parent_lb, lb1);
  if (lb >= threshold()) return lb;
  std::vector<Region> regions;
  for (int v = 0; v < nv; ++v) {
    regions.push_back(region(c, node, v));
    if (regions.back().constrained && regions.back().candidates.empty()) return kInf;  // no free point in the box
  }
  resolved = true;
  for (std::size_t t = 0; t < T; ++t) {
    if (count[t] > kMaxBranches) return lb;
    resolved = resolved && count[t] == 1;  // one branch a term: the relaxation's geodesics
  }
  // The convex program of the branches least at the start point (docs/math.md
  // §4.5): its point x0 and multipliers. Every kept branch is then bounded
  // below by a linear function through x0 (|z| >= g·z for |g| <= 1), each
  // term by the least of its branches' (concave), and their sum weighted by
  // the multipliers is least at a tuple of the regions' candidate points.
  std::vector<double> start = node.x;
  if (start.size() != 2 * static_cast<std::size_t>(nv)) {
    start.clear();
    for (int v = 0; v < nv; ++v) {
      const double* b = &node.box[4 * static_cast<std::size_t>(v)];
      start.push_back(b[0] / 2 + b[1] / 2), start.push_back(b[2] / 2 + b[3] / 2);
    }
  }
  for (int v = 0; v < nv; ++v) {
    const double* b = &node.box[4 * static_cast<std::size_t>(v)];
    start[2 * static_cast<std::size_t>(v)] = std::min(std::max(start[2 * static_cast<std::size_t>(v)], b[0]), b[1]);
    start[2 * static_cast<std::size_t>(v) + 1] = std::min(std::max(start[2 * static_cast<std::size_t>(v) + 1], b[2]), b[3]);
  }
  auto z_at = [](const Atom& at, const std::vector<double>& x) {
    const std::size_t i = 2 * static_cast<std::size_t>(at.i);
    const double ax = at.j >= 0 ? x[2 * static_cast<std::size_t>(at.j)] : at.P.x.inf();
    const double ay = at.j >= 0 ? x[2 * static_cast<std::size_t>(at.j) + 1] : at.P.y.inf();
    return std::array<double, 2>{x[i] - ax, x[i + 1] - ay};
  };
  auto value_at = [&](const Branch& b, const std::vector<double>& x) {
    double v = b.c;
    for (int a = 0; a < b.n; ++a) {
      const auto z = z_at(b.atom[a], x);
      v += std::hypot(z[0], z[1]);
    }
    return v;
  };
  std::vector<std::size_t> pick(T, 0);
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t k = 1; k < kept[t].size(); ++k)
      if (value_at(kept[t][k], start) < value_at(kept[t][pick[t]], start)) pick[t] = k;
  Program P;
  P.d = 2 * nv;
  for (int v = 0; v < nv; ++v) {
    const double* b = &node.box[4 * static_cast<std::size_t>(v)];
    P.lo.push_back(b[0]), P.hi.push_back(b[1]), P.lo.push_back(b[2]), P.hi.push_back(b[3]);
  }
  std::vector<std::vector<int>> term_atoms(T);
  for (std::size_t t = 0; t < T; ++t) {
    const Branch& b = kept[t][pick[t]];
    for (int a = 0; a < b.n; ++a) {
      term_atoms[t].push_back(static_cast<int>(P.atoms.size()));
      P.atoms.push_back({b.atom[a].i, b.atom[a].j, b.atom[a].j < 0 ? b.atom[a].P.x.inf() : 0,
                         b.atom[a].j < 0 ? b.atom[a].P.y.inf() : 0, 1 / speed_[c.terms[t].robot]});
    }
  }
  for (std::size_t p = 0; p < c.pieces.size(); ++p) {
    double e = p == 0 ? c.a0 : 0;
    std::vector<int> atoms;
    for (int t : c.pieces[p]) {
      e += kept[static_cast<std::size_t>(t)][pick[static_cast<std::size_t>(t)]].c / speed_[c.terms[static_cast<std::size_t>(t)].robot];
      for (int a : term_atoms[static_cast<std::size_t>(t)]) atoms.push_back(a);
    }
    P.c.push_back(e);
    P.piece_atoms.push_back(atoms);
  }
  const double nu_end = std::max(1e-15, 1e-3 * o_.gap / (m + 2 * nv + 1)) * upper_d_;
  const double nu_start = node.x.empty() ? 1e-2 : 1e-4;  // a child starts near its parent's point
  std::optional<Solution> sol = solve_program(P, start, upper_d_, vmin_, nu_end, nu_start);
  // Where the program's point lies inside an obstacle of one of its robots,
  // it is solved again on the outer side of that obstacle's nearest edge
  // (a convex piece of the free part of the box), up to twice.
  for (int round = 0; round < 2 && sol; ++round) {
    bool added = false;
    std::vector<double> x = sol->x;
    for (int v = 0; v < nv; ++v) {
      if (!regions[static_cast<std::size_t>(v)].constrained) continue;
      const std::size_t iv = static_cast<std::size_t>(v);
      const double px = x[2 * iv], py = x[2 * iv + 1];
      for (int slot = 0; slot < 2 && !added; ++slot) {
        const World& w = worlds_[static_cast<std::size_t>(robot_world_[c.robots[iv + static_cast<std::size_t>(slot)]])];
        for (const auto& [poly, orient_sign] : w.polygon_double) {
          bool in = false;
          for (std::size_t k = 0, n = poly.size(); k < n; ++k) {
            const auto &a = poly[k], &b = poly[(k + 1) % n];
            if ((a[1] > py) != (b[1] > py) && px < a[0] + (py - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
          }
          if (!in) continue;
          double best = kInf;
          Program::Half_plane hp{v, 0, 0, 0};
          for (std::size_t k = 0, n = poly.size(); k < n; ++k) {
            const auto &a = poly[k], &b = poly[(k + 1) % n];
            const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
            const double t = std::min(1.0, std::max(0.0, ((px - a[0]) * dx + (py - a[1]) * dy) / len2));
            const double dist = std::hypot(px - a[0] - t * dx, py - a[1] - t * dy);
            if (dist < best) {
              best = dist;
              const double sg = orient_sign;  // outside: orient(a, b, X) <= 0 for a counterclockwise polygon
              hp = {v, -sg * dy, sg * dx, -sg * dy * a[0] + sg * dx * a[1]};
            }
          }
          // a strictly feasible start: the point moved across the line, inside the box
          const double* b = &node.box[4 * iv];
          const double norm2 = hp.ax * hp.ax + hp.ay * hp.ay, margin = 1e-3 * std::min(b[1] - b[0], b[3] - b[2]);
          const double over = (hp.ax * px + hp.ay * py - hp.b) / std::sqrt(norm2) + margin;
          double nx = px - over * hp.ax / std::sqrt(norm2), ny = py - over * hp.ay / std::sqrt(norm2);
          nx = std::min(std::max(nx, b[0] + margin), b[1] - margin);
          ny = std::min(std::max(ny, b[2] + margin), b[3] - margin);
          if (!(hp.ax * nx + hp.ay * ny < hp.b)) continue;
          x[2 * iv] = nx, x[2 * iv + 1] = ny;
          P.half_planes.push_back(hp);
          added = true;
          break;
        }
      }
    }
    if (!added) break;
    if (auto again = solve_program(P, x, upper_d_, vmin_, nu_end, 1e-2)) sol = again;
    else break;
  }
  if (!sol) return lb;
  primal = sol->value;
  best_x = sol->x;
  // The regions' candidate points (a superset of their convex hulls' extreme
  // points, enclosed).
  std::vector<std::vector<IP>> cand(static_cast<std::size_t>(nv));
  std::size_t tuples = 1;
  Upward_rounding guard;
  for (int v = 0; v < nv; ++v) {
    const double* b = &node.box[4 * static_cast<std::size_t>(v)];
    const Region& reg = regions[static_cast<std::size_t>(v)];
    std::vector<IP>& cv = cand[static_cast<std::size_t>(v)];
    if (!reg.constrained) {
      for (int k = 0; k < 4; ++k) cv.push_back({I(b[k & 1]), I(b[2 + (k >> 1)])});
    } else {
      for (const Candidate& cd : reg.candidates) {
        cv.push_back({cd.a.x + I(cd.t.inf()) * cd.d.x, cd.a.y + I(cd.t.inf()) * cd.d.y});
        if (cd.t.sup() != cd.t.inf()) cv.push_back({cd.a.x + I(cd.t.sup()) * cd.d.x, cd.a.y + I(cd.t.sup()) * cd.d.y});
      }
    }
    tuples *= cv.size();
    if (tuples > kMaxTuples) return lb;
  }
  // multipliers: T >= Σ λ_k E_k / Σ λ_k
  I Lambda(0);
  std::vector<I> lam(c.pieces.size()), weight(T, I(0));  // weight: Σ_{k ∋ τ} λ_k / v_τ
  for (std::size_t p = 0; p < c.pieces.size(); ++p) {
    lam[p] = I(std::max(0.0, sol->lambda[p]));
    Lambda += lam[p];
    for (int t : c.pieces[p]) weight[static_cast<std::size_t>(t)] += lam[p];
  }
  if (!(Lambda.inf() > 0)) return lb;
  for (std::size_t t = 0; t < T; ++t) weight[t] *= inv_speed_[c.terms[t].robot];
  // Each term's least linear bound at each candidate (pair) of its variables.
  std::vector<std::vector<double>> table(T);
  for (std::size_t t = 0; t < T; ++t) {
    const Term& term = c.terms[t];
    const std::vector<IP>& ci = cand[static_cast<std::size_t>(term.i)];
    const std::vector<IP>* cj = term.j >= 0 ? &cand[static_cast<std::size_t>(term.j)] : nullptr;
    const std::size_t ni = ci.size(), nj = cj ? cj->size() : 1;
    table[t].assign(ni * nj, kInf);
    for (std::size_t k = 0; k < kept[t].size(); ++k) {
      const Branch& b = kept[t][k];
      IP g[2];
      for (int a = 0; a < b.n; ++a) {
        double gx, gy;
        if (k == pick[t]) {
          gx = sol->g[static_cast<std::size_t>(term_atoms[t][static_cast<std::size_t>(a)])][0];
          gy = sol->g[static_cast<std::size_t>(term_atoms[t][static_cast<std::size_t>(a)])][1];
        } else {  // the unit direction at x0 (nothing where z vanishes)
          const auto z = z_at(b.atom[a], sol->x);
          const double nz = std::hypot(z[0], z[1]);
          gx = nz > 0 ? z[0] / nz : 0, gy = nz > 0 ? z[1] / nz : 0;
        }
        const I Gx(gx), Gy(gy);
        const double norm = sqrt_nn(Gx * Gx + Gy * Gy).sup();
        const I f = norm > 1 ? I(std::min(1.0, (I(1) / I(norm)).inf()), 1.0) : I(1);
        g[a] = {Gx * f, Gy * f};
      }
      for (std::size_t ii = 0; ii < ni; ++ii)
        for (std::size_t jj = 0; jj < nj; ++jj) {
          I val(b.c);
          for (int a = 0; a < b.n; ++a) {
            const Atom& at = b.atom[a];
            const IP& X = at.i == term.i ? ci[ii] : (*cj)[jj];
            const IP& Y = at.j < 0 ? at.P : (at.j == term.i ? ci[ii] : (*cj)[jj]);
            val += g[a].x * (X.x - Y.x) + g[a].y * (X.y - Y.y);
          }
          double& cell = table[t][ii * nj + jj];
          cell = std::min(cell, val.inf());
        }
    }
  }
  // The least weighted sum over the tuples of candidates.
  double least = kInf;
  std::vector<std::size_t> idx(static_cast<std::size_t>(nv), 0);
  for (std::size_t k = 0; k < tuples; ++k) {
    std::size_t r = k;
    for (int v = 0; v < nv; ++v) idx[static_cast<std::size_t>(v)] = r % cand[static_cast<std::size_t>(v)].size(), r /= cand[static_cast<std::size_t>(v)].size();
    I sum = lam[0] * I(c.a0);
    for (std::size_t t = 0; t < T; ++t) {
      const Term& term = c.terms[t];
      const std::size_t nj = term.j >= 0 ? cand[static_cast<std::size_t>(term.j)].size() : 1;
      const std::size_t cell = idx[static_cast<std::size_t>(term.i)] * nj + (term.j >= 0 ? idx[static_cast<std::size_t>(term.j)] : 0);
      sum += weight[t] * I(table[t][cell]);
    }
    least = std::min(least, sum.inf());
  }
  return std::max(lb, (I(least) / Lambda).inf());
}

Obstacle_search_result Search::run() {
  Obstacle_search_result res;
  const std::size_t n = in_.robots.size();
  upper_d_ = std::nextafter(upper_.get_d(), kInf);
  double closed = kInf;  // least bound of the boxes and chains closed
  // Chains: every sequence of distinct robots (a robot carries at most once:
  // it might as well have kept the message).
  std::vector<std::vector<std::size_t>> sequences;
  std::vector<std::size_t> cur;
  std::vector<char> used(n, 0);
  std::function<void()> grow = [&] {
    if (!cur.empty()) sequences.push_back(cur);
    for (std::size_t i = 0; i < n; ++i)
      if (!used[i]) {
        used[i] = 1, cur.push_back(i);
        grow();
        used[i] = 0, cur.pop_back();
      }
  };
  grow();
  struct Item {
    double lb;
    std::uint32_t id;
    bool operator>(const Item& o) const { return lb > o.lb; }
  };
  std::vector<Node> nodes;
  std::vector<std::uint32_t> free_ids;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto store = [&](Node&& nd) {
    std::uint32_t id;
    if (!free_ids.empty()) {
      id = free_ids.back();
      free_ids.pop_back();
      nodes[id] = std::move(nd);
    } else {
      id = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back(std::move(nd));
    }
    queue.push({nodes[id].lb, id});
  };
  auto settle = [&](Node&& nd, double parent_lb) {
    std::vector<double> x;
    double primal = kInf;
    bool resolved = false;
    nd.lb = bound(nd, parent_lb, x, primal, resolved);
    ++res.nodes;
    if (!x.empty()) nd.x = x;
    // A schedule through the program's point, where the node's bound is
    // close to it (its branches then describe the real geodesics).
    const double gain = upper_d_ - primal;
    if (gain > upper_d_ * o_.gap / 4 && primal - nd.lb <= gain / 2 && proposals_ < kMaxProposals && !x.empty()) {
      std::vector<Point_2> points;
      for (std::size_t v = 0; v + 1 < chains_[nd.chain].robots.size(); ++v)
        points.push_back({exact_rational(x[2 * v]), exact_rational(x[2 * v + 1])});
      ++proposals_;
      const auto u = propose_(chains_[nd.chain].robots, points, !resolved);
      if (u && *u < upper_) {
        upper_ = *u;
        upper_d_ = std::nextafter(upper_.get_d(), kInf);
      }
    }
    if (nd.lb >= threshold()) {
      closed = std::min(closed, nd.lb);
      return;
    }
    store(std::move(nd));
  };
  // A robot that takes over from one at least as fast that may go wherever
  // it may is no help (docs/math.md §4.5): that one follows its route.
  auto useless = [&](const std::vector<std::size_t>& s) {
    for (std::size_t j = 1; j < s.size(); ++j) {
      const Robot &a = in_.robots[s[j - 1]], &b = in_.robots[s[j]];
      if (a.speed < b.speed) continue;
      bool follows = true;
      for (const Obstacle& o : in_.obstacles) follows = follows && (passes(a, o.kind) || !passes(b, o.kind));
      if (follows) return true;
    }
    return false;
  };
  for (const std::vector<std::size_t>& s : sequences) {
    if (useless(s)) continue;
    const auto c = make_chain(s);
    if (!c) continue;
    ++res.chains;
    if (s.size() == 1) {  // one robot: its geodesic walk p -> S -> D, enclosed
      const Geodesic_map& w = *worlds_[static_cast<std::size_t>(robot_world_[s[0]])].map;
      const auto a = w.between(in_.robots[s[0]].position, in_.source), b = w.between(in_.source, in_.destination);
      if (a && b) closed = std::min(closed, Rational((a->lower + b->lower) / in_.robots[s[0]].speed).get_d());
      continue;
    }
    chains_.push_back(*c);
    // Every handover point lies within reach of its two robots by the best time.
    Node nd;
    nd.chain = static_cast<std::uint32_t>(chains_.size() - 1);
    bool empty = false;
    for (std::size_t v = 0; v + 1 < s.size(); ++v) {
      double x0 = -kInf, x1 = kInf, y0 = -kInf, y1 = kInf;
      for (std::size_t r : {s[v], s[v + 1]}) {
        Upward_rounding guard;
        const I reach = to_I(in_.robots[r].speed) * to_I(upper_);
        const IP& p = fixed_[2 + r];
        x0 = std::max(x0, (p.x - reach).inf()), x1 = std::min(x1, (p.x + reach).sup());
        y0 = std::max(y0, (p.y - reach).inf()), y1 = std::min(y1, (p.y + reach).sup());
      }
      empty = empty || !(x0 <= x1 && y0 <= y1);
      nd.box.insert(nd.box.end(), {x0, x1, y0, y1});
      for (std::size_t r : {s[v], s[v + 1]})
        nd.invisible.emplace_back(worlds_[static_cast<std::size_t>(robot_world_[r])].vertex.size(), 0);
    }
    if (empty) continue;
    nd.blocked.assign(c->terms.size(), 0);
    settle(std::move(nd), -kInf);
  }
  while (!queue.empty()) {
    const Item top = queue.top();
    if (top.lb >= threshold()) {
      closed = std::min(closed, top.lb);
      queue.pop();
      free_ids.push_back(top.id);
      continue;
    }
    if (res.nodes >= o_.max_nodes || std::chrono::steady_clock::now() > o_.deadline) break;
    if (o_.check_cancel && res.nodes % 64 == 0) o_.check_cancel();
    queue.pop();
    Node parent = std::move(nodes[top.id]);
    free_ids.push_back(top.id);
    // halve the widest side
    std::size_t widest = 0;
    for (std::size_t k = 0; k < parent.box.size(); k += 2)
      if (parent.box[k + 1] - parent.box[k] > parent.box[widest + 1] - parent.box[widest]) widest = k;
    const double mid = parent.box[widest] + (parent.box[widest + 1] - parent.box[widest]) / 2;
    Node left = parent, right = std::move(parent);
    left.box[widest + 1] = mid;
    right.box[widest] = mid;
    settle(std::move(left), top.lb);
    settle(std::move(right), top.lb);
  }
  res.complete = queue.empty();
  const double lower = std::min(closed, queue.empty() ? kInf : queue.top().lb);
  res.lower = std::isfinite(lower) ? exact_rational(lower) : upper_;
  res.proposals = proposals_;
  return res;
}

}  // namespace

Obstacle_search_result search_obstacles(const Instance& in,
                                        const std::function<const Geodesic_map&(std::size_t)>& world,
                                        Rational upper, const Schedule_proposer& propose,
                                        const Obstacle_search_options& options) {
  std::size_t chains = 0, per = 1;
  const std::size_t n = in.robots.size();
  for (std::size_t m = 1; m <= n; ++m) {
    per *= n - m + 1;
    chains += per;
    if (chains > max_searched_chains) return {};
  }
  Search s(in, world, std::move(upper), propose, options);
  return s.run();
}

}  // namespace ponyx::internal
