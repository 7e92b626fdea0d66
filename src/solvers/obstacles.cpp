// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/graph_delivery.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/obstacles.hpp>

#include "core/interval.hpp"
#include "core/polygon.hpp"
#include "core/stop.hpp"
#include "solvers/geodesic.hpp"
#include "solvers/obstacle_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

namespace ponyx {
namespace {

using internal::Geodesic;
using internal::Geodesic_map;
using internal::Interval;
constexpr mpfr_prec_t kPrec = 128;

// The length of a polygonal path, enclosed.
Interval path_length(const std::vector<Point_2>& path, mpfr_prec_t prec) {
  Interval sum(Rational(0), prec);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    sum = sum + sqrt_nonneg(Interval(squared_distance(path[i], path[i + 1]), prec));
  return sum;
}

// Whether the robot may cross obstacles of this kind.
using internal::passes;

// One geodesic map per set of obstacles a robot cannot pass.
class Worlds {
 public:
  explicit Worlds(const Instance& in) : in_(in) {}
  // The map of what robot i cannot pass.
  const Geodesic_map& of(std::size_t i) {
    std::vector<std::size_t> blocking;
    const Robot& r = in_.robots[i];
    for (std::size_t o = 0; o < in_.obstacles.size(); ++o)
      if (!passes(r, in_.obstacles[o].kind)) blocking.push_back(o);
    return map_of(blocking);
  }
  // The map of every obstacle: its paths avoid all of them, so every robot
  // may take them.
  const Geodesic_map& all() {
    std::vector<std::size_t> blocking(in_.obstacles.size());
    for (std::size_t o = 0; o < blocking.size(); ++o) blocking[o] = o;
    return map_of(blocking);
  }
  // The map of the obstacles no robot passes.
  const Geodesic_map& common() {
    std::vector<std::size_t> blocking;
    for (std::size_t o = 0; o < in_.obstacles.size(); ++o) {
      bool all = true;
      for (const Robot& r : in_.robots)
        all = all && !passes(r, in_.obstacles[o].kind);
      if (all) blocking.push_back(o);
    }
    return map_of(blocking);
  }

 private:
  const Geodesic_map& map_of(const std::vector<std::size_t>& blocking) {
    auto it = maps_.find(blocking);
    if (it != maps_.end()) return it->second;
    std::vector<std::vector<Point_2>> polys;
    for (std::size_t o : blocking) polys.push_back(in_.obstacles[o].polygon);
    return maps_.emplace(blocking, Geodesic_map(std::move(polys))).first->second;
  }
  const Instance& in_;
  std::map<std::vector<std::size_t>, Geodesic_map> maps_;
};

// A schedule along geodesics: the chain, its handover points and every
// carrier's path (start -> where it takes the message -> where it hands on).
struct Schedule {
  std::vector<std::size_t> chain;
  std::vector<Point_2> points;                      // k - 1 handover points
  std::vector<std::vector<Point_2>> to_take, carry;  // per carrier
  std::vector<Interval> h;                          // departures h_0..h_{k-1} of the carriers, then T
};

// The schedule of `chain` through `points` along each carrier's geodesics,
// or nullopt when a carrier cannot reach a point.
std::optional<Schedule> along_geodesics(const Instance& in, Worlds& worlds, const std::vector<std::size_t>& chain,
                                        const std::vector<Point_2>& points) {
  Schedule s{chain, points, {}, {}, {}};
  const std::size_t k = chain.size();
  auto at = [&](std::size_t j) { return j == 0 ? in.source : j == k ? in.destination : points[j - 1]; };
  Interval delivered(Rational(0), kPrec);  // when the message reaches at(j)
  for (std::size_t j = 0; j < k; ++j) {
    const Robot& r = in.robots[chain[j]];
    const Geodesic_map& w = worlds.of(chain[j]);
    const std::optional<Geodesic> take = w.between(r.position, at(j));
    const std::optional<Geodesic> carry = w.between(at(j), at(j + 1));
    if (!take || !carry) return std::nullopt;
    s.to_take.push_back(take->path);
    s.carry.push_back(carry->path);
    const Interval v(r.speed, kPrec);
    const Interval arrives = path_length(take->path, kPrec) / v;
    s.h.push_back(j == 0 ? arrives : max(delivered, arrives));  // carrier j leaves at(j)
    delivered = s.h.back() + path_length(carry->path, kPrec) / v;
  }
  s.h.push_back(delivered);
  return s;
}

// The time of `chain` through the handover points x (x0, y0, x1, y1, ...)
// in double precision (geodesics by Geodesic_map::approximate): a
// heuristic's objective, never a certified value; infinity when a carrier
// cannot reach a point.
double approximate_time(const Instance& in, Worlds& worlds, const std::vector<std::size_t>& chain,
                        const std::vector<double>& x) {
  const std::size_t k = chain.size();
  const double Sx = in.source.x.get_d(), Sy = in.source.y.get_d();
  const double Dx = in.destination.x.get_d(), Dy = in.destination.y.get_d();
  double h = 0;
  for (std::size_t j = 0; j < k; ++j) {
    const Robot& r = in.robots[chain[j]];
    const Geodesic_map& map = worlds.of(chain[j]);
    const double v = r.speed.get_d();
    const double fx = j == 0 ? Sx : x[2 * j - 2], fy = j == 0 ? Sy : x[2 * j - 1];
    const double tx = j + 1 == k ? Dx : x[2 * j], ty = j + 1 == k ? Dy : x[2 * j + 1];
    const double arrive = map.approximate(r.position.x.get_d(), r.position.y.get_d(), fx, fy) / v;
    h = std::max(j == 0 ? 0.0 : h, arrive) + map.approximate(fx, fy, tx, ty) / v;
  }
  return std::isfinite(h) ? h : std::numeric_limits<double>::infinity();
}

// A compass search on the handover points of `chain` in double precision
// (approximate_time): a heuristic that only proposes points;
// along_geodesics then times them exactly.
std::vector<Point_2> improved(const Instance& in, Worlds& worlds, const std::vector<std::size_t>& chain,
                              const std::vector<Point_2>& start) {
  const std::size_t k = chain.size();
  if (k < 2) return start;
  const double Sx = in.source.x.get_d(), Sy = in.source.y.get_d();
  const double Dx = in.destination.x.get_d(), Dy = in.destination.y.get_d();
  auto time_of = [&](const std::vector<double>& x) { return approximate_time(in, worlds, chain, x); };
  std::vector<double> x;
  for (const Point_2& p : start) x.push_back(p.x.get_d()), x.push_back(p.y.get_d());
  double scale = std::hypot(Dx - Sx, Dy - Sy);
  for (std::size_t c : chain)
    scale = std::max(scale, std::hypot(in.robots[c].position.x.get_d() - Sx, in.robots[c].position.y.get_d() - Sy));
  double best = time_of(x), step = 0.1 * scale;
  for (int evaluations = 0; step > 1e-10 * scale && evaluations < 20000;) {
    bool better = false;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (double sign : {1.0, -1.0}) {
        std::vector<double> y = x;
        y[i] += sign * step;
        const double t = time_of(y);
        ++evaluations;
        if (t < best) best = t, x = y, better = true;
      }
    if (!better) step /= 2;
  }
  std::vector<Point_2> out;
  for (std::size_t j = 0; j + 1 < k; ++j) out.push_back({exact_rational(x[2 * j]), exact_rational(x[2 * j + 1])});
  return out;
}

// A relay proposed by fast delivery on a graph (docs/math.md §4.5, "A relay
// on the visibility graph"): nodes S, D, the robots' starts and every
// obstacle vertex; an edge wherever the segment avoids every obstacle (so
// every robot may take it), its length rounded up to a multiple of a unit
// |SD| 2^-30 (robots on it are then no later than the graph says). The
// graph's optimum, handovers inside edges included, gives a chain and its
// handover points; along_geodesics times them exactly. Nullopt when the
// graph is too large or has no delivery.
std::optional<std::pair<std::vector<std::size_t>, std::vector<Point_2>>> relay_on_visibility_graph(
    const Instance& in, Worlds& worlds) {
  std::vector<Point_2> nodes{in.source, in.destination};
  for (const Robot& r : in.robots) nodes.push_back(r.position);
  for (const Obstacle& o : in.obstacles) nodes.insert(nodes.end(), o.polygon.begin(), o.polygon.end());
  if (nodes.size() > 300) return std::nullopt;  // O(nodes^2 E) exact segment tests
  const Geodesic_map& everything = worlds.all();
  const Interval sd = sqrt_nonneg(Interval(squared_distance(in.source, in.destination), kPrec));
  const Rational unit = sd.upper() / Rational(Integer(1) << 30);
  const Rational most = Rational(Integer(1) << 50);  // lengths in units stay far below 2^62 in all
  Graph_edges edges;
  std::vector<Rational> lengths;  // in units, exact integers
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      if (nodes[a] == nodes[b] || !everything.visible(nodes[a], nodes[b])) continue;
      const Rational up = sqrt_nonneg(Interval(squared_distance(nodes[a], nodes[b]), kPrec)).upper() / unit;
      if (up > most) return std::nullopt;
      Integer m = up.get_num() / up.get_den() + 1;  // > up: strictly above the length
      edges.push_back(a, b, m.get_si());
    }
  std::vector<Graph_agent> agents;
  for (std::size_t i = 0; i < in.robots.size(); ++i)
    agents.push_back({in.robots[i].id, 2 + i, in.robots[i].speed / unit});
  const Graph_delivery d = fast_delivery(nodes.size(), edges, agents, 0, 1);
  if (!d.reachable || d.chain.empty()) return std::nullopt;
  // A handover is where a leg of a new carrier begins.
  std::vector<Point_2> points;
  for (std::size_t i = 1; i < d.legs.size(); ++i) {
    const Graph_leg& leg = d.legs[i];
    if (leg.agent == d.legs[i - 1].agent) continue;
    const Point_2 &p = nodes[leg.u], &q = nodes[leg.v];
    const Rational f = leg.enter_offset / leg.length;
    points.push_back({p.x + f * (q.x - p.x), p.y + f * (q.y - p.y)});
  }
  return std::make_pair(d.chain, points);
}

Result points_with_obstacles(const Instance& in, const Solve_options& so, Worlds& worlds);

// Regions among obstacles (docs/math.md §4.5, "Regions"): the lower end is
// the obstacle-free optimum over the regions (obstacles only lengthen
// paths); the upper end the best schedule of the point instances from the
// obstacle-free optimum's source and destination points and from the
// regions' vertices (points of the closed regions).
Result regions_with_obstacles(const Instance& in, const Solve_options& so, Worlds& worlds) {
  validate_instance(in);
  Instance free = in;
  free.obstacles.clear();
  for (Robot& rb : free.robots) rb.passes.clear();
  Solve_options inner = so;
  inner.exact.progress = nullptr;
  const Result unobstructed = solve_exact(free, inner);
  std::vector<std::pair<Point_2, Point_2>> ends;
  const Point_2 s0 = in.source_region.empty() ? in.source : unobstructed.source_point.value_or(in.source_region[0]);
  const Point_2 d0 =
      in.destination_region.empty() ? in.destination : unobstructed.destination_point.value_or(in.destination_region[0]);
  ends.push_back({s0, d0});
  // the vertices too (regions of at most 12; the first 12 otherwise)
  for (std::size_t i = 0; i < in.source_region.size() && i < 12; ++i) ends.push_back({in.source_region[i], d0});
  for (std::size_t i = 0; i < in.destination_region.size() && i < 12; ++i) ends.push_back({s0, in.destination_region[i]});
  std::optional<Result> best;
  std::string first_error;
  // Each point instance gives only a schedule here (its lower end is not
  // used): a small search each.
  Solve_options each = so;
  each.exact.max_nodes = std::min<std::size_t>(so.exact.max_nodes, 2000);
  for (const auto& [S, D] : ends) {
    internal::check_stop(so);
    Instance at = in;
    at.source = S, at.destination = D;
    at.source_region.clear(), at.destination_region.clear();
    try {
      Result r = points_with_obstacles(at, each, worlds);  // the same obstacles and robots: the same maps
      if (!in.source_region.empty()) r.source_point = S;
      if (!in.destination_region.empty()) r.destination_point = D;
      if (!best || r.delivery_time.upper < best->delivery_time.upper) best = std::move(r);
    } catch (const Input_error& e) {  // that point is walled in or unreachable: the next one
      if (first_error.empty()) first_error = e.what();
    }
  }
  if (!best)
    throw Input_error("obstacles: no point of the regions tried gives a delivery (" + first_error + ")");
  Result r = std::move(*best);
  const Rational upper = r.delivery_time.upper;
  const Rational lower = std::min(unobstructed.delivery_time.lower, upper);
  r.delivery_time = Certified_number::from_bounds(lower, upper, so.bits);
  r.relative_gap = upper == 0 ? 0.0 : Rational((upper - lower) / upper).get_d();
  r.status = upper == 0 || (upper - lower) <= upper * exact_rational(so.exact.gap) ? "optimal" : "budget";
  return r;
}

}  // namespace

Result solve_with_obstacles(const Instance& in, const Solve_options& so) {
  if (in.has_point_sets())
    throw Unsupported_error("obstacles: take a single source and destination point or regions here (solve() takes "
                            "point sets among obstacles)");
  Worlds worlds(in);
  return in.has_regions() ? regions_with_obstacles(in, so, worlds) : points_with_obstacles(in, so, worlds);
}

namespace {

// Single source and destination points; `worlds` of in's obstacles and robots.
Result points_with_obstacles(const Instance& in, const Solve_options& so, Worlds& worlds) {
  validate_instance(in);
  if (!(so.exact.gap > 0 && so.exact.gap < 1)) throw Input_error("--gap: must be in (0, 1)");
  std::size_t vertices = 0;
  for (const Obstacle& o : in.obstacles) vertices += o.polygon.size();
  if (vertices > internal::max_obstacle_vertices)
    throw Unsupported_error("obstacles: " + std::to_string(vertices) + " vertices in all, more than the limit of " +
                            std::to_string(internal::max_obstacle_vertices) + " (the visibility graph is built exactly)");
  internal::check_robots_outside_obstacles(in);
  Result r;
  r.method = "exact";
  r.certified = true;
  r.status = "optimal";
  if (in.source == in.destination) {
    r.case_label = "source-is-destination";
    r.delivery_time = Certified_number::from_rational(0);
    r.relative_gap = 0.0;
    return r;
  }
  Rational v_max = 0;
  for (const Robot& rb : in.robots) v_max = std::max(v_max, rb.speed);
  internal::check_endpoints_outside_obstacles(in);

  // Lower bounds. Obstacles only lengthen paths: the obstacle-free optimum.
  Instance free = in;  // (the chain solver refuses obstacles)
  free.obstacles.clear();
  for (Robot& rb : free.robots) rb.passes.clear();
  Solve_options inner = so;  // its progress is not this search's
  inner.exact.progress = nullptr;
  const Result unobstructed = solve_exact(free, inner);
  Rational lower = unobstructed.delivery_time.lower;
  // Some robot reaches S, then the message goes around the obstacles no
  // robot passes at most at v_max.
  {
    std::optional<Rational> reach;
    for (std::size_t i = 0; i < in.robots.size(); ++i)
      if (const auto g = worlds.of(i).between(in.robots[i].position, in.source)) {
        const Rational t = g->lower / in.robots[i].speed;
        if (!reach || t < *reach) reach = t;
      }
    const auto sd = worlds.common().between(in.source, in.destination);
    if (!reach || !sd) throw Input_error("obstacles: no robot can bring the message from the source to the destination");
    lower = std::max(lower, Rational(*reach + sd->lower / v_max));
  }

  // Schedules: every robot alone, and the obstacle-free chain along geodesics.
  std::optional<Schedule> best;
  auto consider = [&](std::optional<Schedule> s) {
    if (s && (!best || s->h.back().upper() < best->h.back().upper())) best = std::move(s);
  };
  std::size_t tried = 0;
  bool graph_relay_best = false;  // the visibility graph's relay gave the best schedule
  // Solos in the order of their obstacle-free time (a lower bound of their
  // time among obstacles): once that reaches the best, no later one is faster.
  {
    std::vector<std::pair<Rational, std::size_t>> order;
    for (std::size_t i = 0; i < in.robots.size(); ++i) {
      const Interval t = (sqrt_nonneg(Interval(squared_distance(in.robots[i].position, in.source), kPrec)) +
                          sqrt_nonneg(Interval(squared_distance(in.source, in.destination), kPrec))) /
                         Interval(in.robots[i].speed, kPrec);
      order.push_back({t.lower(), i});
    }
    std::sort(order.begin(), order.end());
    for (const auto& [bound, i] : order) {
      if (best && bound >= best->h.back().upper()) break;
      internal::check_stop(so);
      consider(along_geodesics(in, worlds, {i}, {}));
      ++tried;
    }
  }
  // Chains: the obstacle-free optimum's, and (small fleets) every pair of
  // robots with increasing speeds, each from its obstacle-free handover
  // points, then improved by the compass search.
  auto try_chain = [&](const std::vector<std::size_t>& chain, const std::vector<Point_2>& points) {
    internal::check_stop(so);
    consider(along_geodesics(in, worlds, chain, points));
    consider(along_geodesics(in, worlds, chain, improved(in, worlds, chain, points)));
    tried += 2;
  };
  {
    std::vector<std::size_t> chain;
    for (const std::string& id : unobstructed.chain)
      for (std::size_t i = 0; i < in.robots.size(); ++i)
        if (in.robots[i].id == id) chain.push_back(i);
    std::vector<Point_2> points;
    for (const Handover& h : unobstructed.handovers) points.push_back({h.x.lower, h.y.lower});  // exact points
    if (chain.size() > 1) try_chain(chain, points);
  }
  // Among obstacles a robot that is not faster may still take over (it may
  // pass what the other cannot): pairs in both orders, those without an
  // obstacle-free chain from the midpoint of S and D.
  if (in.robots.size() <= 8)
    for (std::size_t a = 0; a < in.robots.size(); ++a)
      for (std::size_t b = 0; b < in.robots.size(); ++b) {
        if (a == b) continue;
        if (in.robots[a].speed < in.robots[b].speed) {
          try_chain({a, b}, solve_chain(free, {a, b}).points);
        } else {
          try_chain({a, b}, {Point_2{(in.source.x + in.destination.x) / 2, (in.source.y + in.destination.y) / 2}});
        }
      }
  // A relay from fast delivery on the visibility graph of every obstacle.
  if (in.robots.size() > 1)
    if (const auto relay = relay_on_visibility_graph(in, worlds)) {
      const std::optional<Rational> before = best ? std::optional<Rational>(best->h.back().upper()) : std::nullopt;
      if (relay->first.size() == 1) {
        internal::check_stop(so);
        consider(along_geodesics(in, worlds, relay->first, {}));
        ++tried;
      } else {
        try_chain(relay->first, relay->second);
      }
      graph_relay_best = best && (!before || best->h.back().upper() < *before);
    }
  if (!best) throw Input_error("obstacles: no robot can bring the message from the source to the destination");
  // One robot: its lone geodesic delivery is the optimum, so its own lower
  // bound (the geodesics' lower ends) applies.
  if (in.robots.size() == 1) {
    const Geodesic_map& w = worlds.of(0);
    const auto a = w.between(in.robots[0].position, in.source), b = w.between(in.source, in.destination);
    lower = std::max(lower, Rational((a->lower + b->lower) / in.robots[0].speed));
  }
  // The branch and bound over handover points (docs/math.md §4.5, "Closing
  // the interval"): a lower bound over every chain, and better schedules.
  internal::Obstacle_search_result searched;
  if (in.robots.size() > 1 && lower < best->h.back().upper() * (1 - exact_rational(so.exact.gap))) {
    internal::Obstacle_search_options opt;
    opt.gap = so.exact.gap;
    // Exact_options' default budget is the chain search's; this search's
    // default is its own, an explicit one is taken as it is
    opt.max_nodes = so.exact.max_nodes == Exact_options{}.max_nodes ? internal::max_obstacle_search_nodes
                                                                     : so.exact.max_nodes;
    opt.deadline = so.deadline;
    opt.check_cancel = [&so] {
      if (so.cancel && so.cancel->load(std::memory_order_relaxed)) throw Cancelled_error();
    };
    const internal::Schedule_proposer propose = [&](const std::vector<std::size_t>& chain,
                                                    const std::vector<Point_2>& points,
                                                    bool screen) -> std::optional<Rational> {
      // screened: timed exactly only where the double estimate may beat the best
      std::vector<double> x;
      for (const Point_2& p : points) x.push_back(p.x.get_d()), x.push_back(p.y.get_d());
      if (screen && !(approximate_time(in, worlds, chain, x) < best->h.back().upper().get_d() * (1 + 1e-6)))
        return std::nullopt;
      std::optional<Schedule> s = along_geodesics(in, worlds, chain, points);
      ++tried;
      if (!s) return std::nullopt;
      const Rational u = s->h.back().upper();
      consider(std::move(s));
      return u;
    };
    searched = internal::search_obstacles(
        in, [&](std::size_t i) -> const Geodesic_map& { return worlds.of(i); }, best->h.back().upper(), propose,
        opt);
    if (searched.chains > 0) lower = std::max(lower, searched.lower);
  }
  const Rational upper = best->h.back().upper();
  if (lower > upper) throw Internal_error("obstacles: a lower bound above a schedule");
  r.delivery_time = Certified_number::from_bounds(lower, upper, so.bits);
  r.relative_gap = upper == 0 ? 0.0 : Rational((upper - lower) / upper).get_d();
  if (!(upper == 0 || (upper - lower) <= upper * exact_rational(so.exact.gap))) r.status = "budget";
  const Schedule& s = *best;
  const std::size_t k = s.chain.size();
  r.case_label = k == 1 ? "solo" : "relay-chain";
  for (std::size_t j = 0; j < k; ++j) r.chain.push_back(in.robots[s.chain[j]].id);
  for (std::size_t j = 0; j + 1 < k; ++j) {
    Handover ho;
    ho.from = in.robots[s.chain[j]].id;
    ho.to = in.robots[s.chain[j + 1]].id;
    ho.time = Certified_number::from_bounds(s.h[j + 1].lower(), s.h[j + 1].upper(), so.bits);
    ho.x = Certified_number::from_rational(s.points[j].x);
    ho.y = Certified_number::from_rational(s.points[j].y);
    r.handovers.push_back(ho);
  }
  // Every carrier's route with its bends: to where it takes the message
  // (waiting there until h_j), then carrying it to the next point.
  for (std::size_t j = 0; j < k; ++j) {
    const Robot& rb = in.robots[s.chain[j]];
    const Interval v(rb.speed, kPrec);
    Trajectory t;
    t.robot = rb.id;
    // A waypoint equal to the one before (same point, same time) is left out.
    auto add = [&](const Point_2& p, const Interval& at) {
      const Certified_number c = Certified_number::from_bounds(at.lower(), at.upper(), so.bits);
      if (!t.waypoints.empty() && t.waypoints.back().point == p && t.waypoints.back().time.lower == c.lower &&
          t.waypoints.back().time.upper == c.upper)
        return;
      t.waypoints.push_back({p, c});
    };
    Interval clock(Rational(0), kPrec);
    for (std::size_t i = 0; i < s.to_take[j].size(); ++i) {
      if (i > 0) clock = clock + sqrt_nonneg(Interval(squared_distance(s.to_take[j][i - 1], s.to_take[j][i]), kPrec)) / v;
      add(s.to_take[j][i], clock);
    }
    clock = s.h[j];
    for (std::size_t i = 0; i < s.carry[j].size(); ++i) {
      if (i > 0) clock = clock + sqrt_nonneg(Interval(squared_distance(s.carry[j][i - 1], s.carry[j][i]), kPrec)) / v;
      add(s.carry[j][i], clock);
    }
    r.trajectories.push_back(t);
  }
  r.statistics = {{"obstacles", in.obstacles.size()},
                  {"schedules_tried", tried},
                  {"visibility_graph_relay_best", graph_relay_best ? 1 : 0},
                  {"search_chains", searched.chains},
                  {"search_nodes", searched.nodes},
                  {"search_complete", searched.complete ? 1 : 0}};
  return r;
}

}  // namespace
}  // namespace ponyx
