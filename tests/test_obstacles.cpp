// SPDX-License-Identifier: LGPL-3.0-or-later
// Obstacles (docs/math.md §4.5): exact segment predicates, geodesics against
// a brute force over bend sequences, by-hand optima (around a square, over
// it), the obstacle-free value where no obstacle matters, certified
// intervals that enclose a sampling reference, schedules replayed against
// the obstacles, and the JSON contract.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/obstacles.hpp>
#include <ponyx/solve.hpp>

#include "fixtures.hpp"
#include "solvers/geodesic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>

namespace ponyx {
namespace {

using internal::Geodesic_map;

Instance obstacle_file(const std::string& name) { return parse_instance(test::data_file("obstacles/" + name + ".json")); }

std::vector<Point_2> box(Rational x0, Rational y0, Rational x1, Rational y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Strictly inside an axis-parallel box: the tests' own predicate.
bool in_open_box(const std::vector<Point_2>& b, const Point_2& p) {
  return b[0].x < p.x && p.x < b[1].x && b[0].y < p.y && p.y < b[2].y;
}

// S, D and every robot's start outside the interior of every (box) obstacle.
bool clear_of_boxes(const Instance& in) {
  for (const Obstacle& o : in.obstacles) {
    if (in_open_box(o.polygon, in.source) || in_open_box(o.polygon, in.destination)) return false;
    for (const Robot& rb : in.robots)
      if (in_open_box(o.polygon, rb.position)) return false;
  }
  return true;
}

// Each robot's geodesic map: the obstacles it cannot pass.
std::vector<Geodesic_map> robot_maps(const Instance& in) {
  std::vector<Geodesic_map> maps;
  for (const Robot& rb : in.robots) {
    std::vector<std::vector<Point_2>> blocking;
    for (const Obstacle& o : in.obstacles)
      if (std::find(rb.passes.begin(), rb.passes.end(), o.kind) == rb.passes.end()) blocking.push_back(o.polygon);
    maps.emplace_back(blocking);
  }
  return maps;
}

// The upper end of the geodesic from p to q (infinity: no path).
double geodesic_upper(const Geodesic_map& map, const Point_2& p, const Point_2& q) {
  const auto g = map.between(p, q);
  return g ? g->upper.get_d() : std::numeric_limits<double>::infinity();
}

// A segment enters a box's interior iff some point of it does; for boxes the
// segment's intersection with the open box is an open interval of t, so
// sampling t = i/N for large N finds it unless the overlap is shorter than
// 1/N (the random instances keep clear of that with integer data).
bool segment_enters_box(const Point_2& a, const Point_2& b, const std::vector<Point_2>& bx) {
  for (int i = 1; i < 512; ++i) {
    const Rational t(i, 512);
    if (in_open_box(bx, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)})) return true;
  }
  return false;
}

// A schedule replayed against the instance: every leg avoids the boxes its
// robot cannot pass (the sampling predicate above), every move fits its
// time (|pq| <= v dt, up to 1e-12 relative: squares compared exactly), and
// the last route ends at D.
void expect_replays(const Instance& in, const Result& r) {
  ASSERT_FALSE(r.trajectories.empty());
  for (const Trajectory& t : r.trajectories) {
    const Robot& rb = *std::find_if(in.robots.begin(), in.robots.end(), [&](const Robot& x) { return x.id == t.robot; });
    for (std::size_t i = 0; i + 1 < t.waypoints.size(); ++i) {
      const Point_2 &p = t.waypoints[i].point, &q = t.waypoints[i + 1].point;
      for (const Obstacle& o : in.obstacles) {
        if (std::find(rb.passes.begin(), rb.passes.end(), o.kind) == rb.passes.end()) {
          EXPECT_FALSE(segment_enters_box(p, q, o.polygon)) << t.robot << " leg " << i;
        }
      }
      const Rational dt = t.waypoints[i + 1].time.upper - t.waypoints[i].time.lower;
      EXPECT_GE(dt, 0) << t.robot << " leg " << i;
      EXPECT_GE(dt * dt * rb.speed * rb.speed * (1 + Rational(1, 500000000000)), squared_distance(p, q))
          << t.robot << " leg " << i;
    }
  }
  EXPECT_EQ(r.trajectories.back().waypoints.back().point, in.destination);
}

// The message of the Input_error that f throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const Input_error& e) {
    return e.what();
  }
  return "";
}

TEST(Obstacles, SegmentPredicates) {
  const std::vector<Point_2> sq = box(4, -1, 6, 1);
  EXPECT_FALSE(internal::segment_avoids_interior({0, 0}, {10, 0}, sq));   // straight through
  EXPECT_TRUE(internal::segment_avoids_interior({0, -1}, {10, -1}, sq));  // along the bottom edge
  EXPECT_TRUE(internal::segment_avoids_interior({3, -2}, {5, 0}, box(4, -1, 6, 1)) == false);
  EXPECT_TRUE(internal::segment_avoids_interior({3, -2}, {7, 2}, box(5, -5, 9, -1)));  // misses
  EXPECT_TRUE(internal::segment_avoids_interior({3, 0}, {5, 2}, sq));     // touches the corner (4, 1)
  EXPECT_FALSE(internal::segment_avoids_interior({4, -1}, {6, 1}, sq));   // the diagonal, corner to corner
  EXPECT_TRUE(internal::segment_avoids_interior({4, -1}, {4, 1}, sq));    // an edge itself
  // A U (non-convex): the segment across the notch stays outside, one
  // through the bottom does not.
  const std::vector<Point_2> u{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(internal::segment_avoids_interior({2, 3}, {4, 3}, u));
  EXPECT_TRUE(internal::segment_avoids_interior({2, 4}, {4, 4}, u));    // the notch's mouth, vertex to vertex
  EXPECT_FALSE(internal::segment_avoids_interior({2, 4}, {4, 0}, u));
  EXPECT_FALSE(internal::segment_avoids_interior({1, 5}, {1, -1}, u));
  EXPECT_TRUE(internal::strictly_inside(u, {1, 1}));
  EXPECT_FALSE(internal::strictly_inside(u, {3, 3}));
  EXPECT_FALSE(internal::strictly_inside(u, {0, 1}));  // on the boundary
}

// The union's interior is forbidden: an edge two obstacles share is no
// passage, an edge of one obstacle is; four walls that only abut enclose.
TEST(Obstacles, SharedEdgesAreNoPassage) {
  const Geodesic_map two({box(0, 0, 1, 1), box(1, 0, 2, 1)});  // share x = 1, 0 <= y <= 1
  const auto along = two.between({1, -1}, {1, 2});
  ASSERT_TRUE(along.has_value());
  EXPECT_GT(along->lower, 3);  // around, not through the seam (length 3)
  const Geodesic_map one({box(0, 0, 1, 1)});
  const auto edge = one.between({1, -1}, {1, 2});
  ASSERT_TRUE(edge.has_value());
  EXPECT_EQ(edge->upper, 3);  // along its edge
  const Instance walled = parse_instance(R"({"source": [20, 0], "destination": [30, 0],
    "obstacles": [{"polygon": [[-1, -1], [11, -1], [11, 0], [-1, 0]]}, {"polygon": [[-1, 10], [11, 10], [11, 11], [-1, 11]]},
                  {"polygon": [[-1, 0], [0, 0], [0, 10], [-1, 10]]}, {"polygon": [[10, 0], [11, 0], [11, 10], [10, 10]]}],
    "robots": [{"position": [5, 5], "speed": 1}]})");
  EXPECT_THROW(solve(walled, Method::automatic, Solve_options{}), Input_error);
}

// Geodesics among boxes against a brute force: every sequence of up to three
// distinct box corners as bends, each leg checked by sampling against the
// interior of the boxes' union, the shortest length in double.
TEST(Obstacles, GeodesicsMatchABruteForceOverBends) {
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> c(-6, 6), s(1, 3);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<std::vector<Point_2>> boxes;
    for (int i = 0; i < 2; ++i) {
      const int x = c(gen), y = c(gen);
      boxes.push_back(box(x, y, x + s(gen), y + s(gen)));
    }
    const Point_2 a{c(gen) - 8, c(gen)}, b{c(gen) + 8, c(gen)};
    bool endpoints_free = true;
    for (const auto& bx : boxes) endpoints_free = endpoints_free && !in_open_box(bx, a) && !in_open_box(bx, b);
    if (!endpoints_free) continue;
    const Geodesic_map map(boxes);
    const auto g = map.between(a, b);
    std::vector<Point_2> corners;
    for (const auto& bx : boxes) corners.insert(corners.end(), bx.begin(), bx.end());
    // Free of the union's interior: no sample strictly inside a box, nor one
    // whose every neighbour at distance 1e-6 lies in a closed box (an edge
    // two boxes share). Integer boxes and samples at multiples of 1/512 keep
    // that neighbourhood test exact.
    auto in_closed = [&](const Point_2& p) {
      for (const auto& bx : boxes)
        if (bx[0].x <= p.x && p.x <= bx[1].x && bx[0].y <= p.y && p.y <= bx[2].y) return true;
      return false;
    };
    auto free_leg = [&](const Point_2& p, const Point_2& q) {
      for (const auto& bx : boxes)
        if (segment_enters_box(p, q, bx)) return false;
      const Rational e(1, 1000000);
      for (int i = 1; i < 512; ++i) {
        const Rational t(i, 512);
        const Point_2 m{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
        bool all = true;
        for (const auto& [ox, oy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}})
          all = all && in_closed({m.x + ox * e, m.y + oy * e});
        if (all) return false;
      }
      return true;
    };
    double best = std::numeric_limits<double>::infinity();
    std::vector<Point_2> path{a};
    std::function<void(double)> extend = [&](double len) {
      if (free_leg(path.back(), b))
        best = std::min(best, len + std::sqrt(squared_distance(path.back(), b).get_d()));
      if (path.size() > 3) return;
      for (const Point_2& v : corners) {
        if (std::find(path.begin(), path.end(), v) != path.end() || !free_leg(path.back(), v)) continue;
        const double step = std::sqrt(squared_distance(path.back(), v).get_d());
        path.push_back(v);
        extend(len + step);
        path.pop_back();
      }
    };
    extend(0);
    ASSERT_TRUE(g.has_value()) << trial;
    EXPECT_LE(g->lower, g->upper);
    EXPECT_LE(g->upper - g->lower, Rational(1, 1000000000));
    EXPECT_NEAR(g->upper.get_d(), best, 1e-9 * (1 + best)) << trial;
    // the returned path is a free path of length <= upper
    double len = 0;
    for (std::size_t i = 0; i + 1 < g->path.size(); ++i) {
      EXPECT_TRUE(free_leg(g->path[i], g->path[i + 1])) << trial;
      len += std::sqrt(squared_distance(g->path[i], g->path[i + 1]).get_d());
    }
    EXPECT_NEAR(len, g->upper.get_d(), 1e-9 * (1 + len));
  }
}

// By hand: around the square [4, 6] x [-1, 1] from (0, 0) to (10, 0) a
// robot of speed 1 needs 2 sqrt 17 + 2; one that passes buildings needs 10.
TEST(Obstacles, AroundAndOverASquare) {
  const Result r = solve(obstacle_file("around-a-square"), Method::automatic, Solve_options{});
  EXPECT_EQ(r.status, "optimal");
  EXPECT_GE(r.delivery_time.lower, 2);
  // lower <= 2 sqrt 17 + 2 <= upper, decided exactly: (T - 2)^2 against 68
  const Rational lo = r.delivery_time.lower - 2, hi = r.delivery_time.upper - 2;
  EXPECT_LE(lo * lo, 68);
  EXPECT_GE(hi * hi, 68);
  EXPECT_LT(r.delivery_time.upper - r.delivery_time.lower, Rational(1, 1000000000));
  ASSERT_EQ(r.trajectories.size(), 1u);
  const auto& w = r.trajectories[0].waypoints;
  ASSERT_EQ(w.size(), 4u);  // S (the robot's start), two bends, D
  EXPECT_EQ(abs(w[1].point.y), 1);
  EXPECT_EQ(w[1].point.x, 4);
  EXPECT_EQ(w[2].point.x, 6);
  EXPECT_EQ(w[2].point.y, w[1].point.y);
  const Result over = solve(obstacle_file("drone-over-a-square"), Method::automatic, Solve_options{});
  EXPECT_EQ(over.delivery_time.lower, 10);
  EXPECT_EQ(over.delivery_time.upper, 10);
  EXPECT_EQ(over.status, "optimal");
}

// An obstacle that touches no path leaves the obstacle-free optimum (docs/math.md §6).
TEST(Obstacles, AnObstacleThatTouchesNothing) {
  const Instance in = obstacle_file("far-obstacle");
  Instance free = in;
  free.obstacles.clear();
  const Result r = solve(in, Method::automatic, Solve_options{});
  const Result f = solve(free, Method::two_robot, Solve_options{});
  EXPECT_EQ(r.status, "optimal");
  EXPECT_LE(*r.relative_gap, 1e-9);
  EXPECT_LE(r.delivery_time.lower, f.delivery_time.upper);
  EXPECT_GE(r.delivery_time.upper, f.delivery_time.lower);
  EXPECT_NEAR(r.delivery_time.value, 6.720201407408502, 1e-12);
}

// Random fleets among boxes: the interval encloses the least time over a
// lattice of handover points (two robots: an upper bound of the optimum,
// so the lower end must be below it), and the returned schedule replays:
// every leg of every route avoids the boxes its robot cannot pass, and its
// times allow the moves.
TEST(Obstacles, RandomIntervalsHoldAndSchedulesReplay) {
  std::mt19937 gen(20261218);
  std::uniform_int_distribution<int> c(-5, 5), s(1, 3), v(1, 4);
  int checked = 0;
  for (int trial = 0; trial < 10; ++trial) {
    Instance in;
    in.source = {-8, c(gen)};
    in.destination = {8, c(gen)};
    for (int i = 0; i < 2; ++i) {
      const int x = c(gen), y = c(gen);
      in.obstacles.push_back({"b" + std::to_string(i), i ? "water" : "building", box(x, y, x + s(gen), y + s(gen))});
    }
    in.robots = {{"a", {c(gen) - 4, c(gen)}, v(gen)}, {"b", {c(gen) + 4, c(gen)}, v(gen) + 4, {"water"}}};
    if (!clear_of_boxes(in)) continue;
    ++checked;
    SCOPED_TRACE(to_json(in));
    const Result r = solve(in, Method::automatic, Solve_options{});
    ASSERT_TRUE(r.certified);
    EXPECT_LE(r.delivery_time.lower, r.delivery_time.upper);
    // the lattice reference, along the library's geodesics (tested above)
    const std::vector<Geodesic_map> maps = robot_maps(in);
    auto geo = [&](std::size_t i, const Point_2& p, const Point_2& q) { return geodesic_upper(maps[i], p, q); };
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < 2; ++i)
      best = std::min(best, (geo(i, in.robots[i].position, in.source) + geo(i, in.source, in.destination)) / in.robots[i].speed.get_d());
    const std::size_t slow = in.robots[0].speed < in.robots[1].speed ? 0 : 1, fast = 1 - slow;
    if (in.robots[0].speed != in.robots[1].speed)
      for (int x = -10; x <= 10; ++x)
        for (int y = -8; y <= 8; ++y) {
          const Point_2 M{x, y};
          const double ws = in.robots[slow].speed.get_d(), wf = in.robots[fast].speed.get_d();
          const double t = std::max((geo(slow, in.robots[slow].position, in.source) + geo(slow, in.source, M)) / ws,
                                    geo(fast, in.robots[fast].position, M) / wf) + geo(fast, M, in.destination) / wf;
          best = std::min(best, t);
        }
    EXPECT_LE(r.delivery_time.lower.get_d(), best * (1 + 1e-12));
    expect_replays(in, r);
  }
  EXPECT_GE(checked, 5);
}

// Fleets beyond the pairs' limit among boxes: the relay from fast delivery
// on the visibility graph of all obstacles is a candidate; whatever wins,
// the schedule replays (legs avoid the boxes, times allow the moves) and
// the interval holds the obstacle-free optimum's bound. The sample must
// contain instances where the graph's relay gave the upper end.
TEST(Obstacles, VisibilityGraphRelayReplays) {
  std::mt19937 gen(20261223);
  std::uniform_int_distribution<int> x(-10, 10), y(-8, 8), v(1, 8), w(1, 4), h(2, 6);
  int checked = 0, graph_best = 0;
  for (int trial = 0; trial < 40 && checked < 12; ++trial) {
    Instance in;
    in.source = {-10, y(gen) / 2};
    in.destination = {10, y(gen) / 2};
    for (int i = 0; i < 3; ++i) {
      const int x0 = x(gen) / 2, y0 = y(gen) / 2;
      in.obstacles.push_back({"b" + std::to_string(i), "building", box(x0, y0, x0 + w(gen), y0 + h(gen))});
    }
    for (int i = 0, k = 9 + static_cast<int>(gen() % 8); i < k; ++i)
      in.robots.push_back({"r" + std::to_string(i), {x(gen), y(gen)}, v(gen)});
    if (!clear_of_boxes(in)) continue;
    ++checked;
    SCOPED_TRACE(to_json(in));
    const Result r = solve(in, Method::automatic, Solve_options{});
    ASSERT_LE(r.delivery_time.lower, r.delivery_time.upper);
    for (const auto& [key, value] : r.statistics)
      if (key == "visibility_graph_relay_best") graph_best += static_cast<int>(value);
    for (const Trajectory& t : r.trajectories) {
      const Robot& rb = *std::find_if(in.robots.begin(), in.robots.end(), [&](const Robot& q) { return q.id == t.robot; });
      EXPECT_EQ(t.waypoints.front().point, rb.position);
    }
    expect_replays(in, r);  // no robot passes anything here
  }
  EXPECT_GE(checked, 8);
  EXPECT_GE(graph_best, 1);
}

// Among obstacles the relay-chain lemma fails: two walls, each passed by one
// of two equally slow robots, and a fast robot that passes neither. By hand:
// a walks 10 to b (at t = 10), b walks the other 10: T = 20; the fast one
// alone must go around walls 200 long. The schedule found must be that relay.
TEST(Obstacles, AnEquallyFastRobotTakesOver) {
  const Instance in = parse_instance(R"({"source": [0, 0], "destination": [20, 0],
    "obstacles": [{"id": "b", "kind": "b", "polygon": [[4, -100], [6, -100], [6, 100], [4, 100]]},
                  {"id": "w", "kind": "w", "polygon": [[14, -100], [16, -100], [16, 100], [14, 100]]}],
    "robots": [{"id": "a", "position": [0, 0], "speed": 1, "passes": ["b"]},
               {"id": "bb", "position": [10, 0], "speed": 1, "passes": ["w"]},
               {"id": "c", "position": [0, 0], "speed": 3}]})");
  const Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_EQ(r.chain, (std::vector<std::string>{"a", "bb"}));
  EXPECT_EQ(r.delivery_time.upper, 20);
  EXPECT_LE(r.delivery_time.lower, 20);
  // Every handover on the segment from (10, 0) to (20, 0) is optimal: the
  // branch and bound closes the interval over that tie all the same.
  EXPECT_EQ(r.status, "optimal");
  EXPECT_GE(r.delivery_time.lower, Rational(20) * (1 - exact_rational(1e-9)));
  Instance walled = in;
  walled.destination = {5, 0};  // inside b, which only a passes: fine
  EXPECT_NO_THROW(solve(walled, Method::automatic, Solve_options{}));
  walled.obstacles[0].kind = "nobody";
  EXPECT_EQ(input_error([&] { solve(walled, Method::automatic, Solve_options{}); }),
            "destination: inside obstacle 'b', which no robot passes");
}

// The branch and bound over handover points (docs/math.md §4.5, "Closing
// the interval") on random boxes (2-3 robots, some passing some kinds): the
// lower end stays below a reference computed without it (every pair of
// robots in both orders over a lattice of handover points, timed along the
// library's geodesics, tested above), the schedule replays, and the interval
// closes to 1e-6 on at least 95 % of the instances (measured: all of 120).
TEST(Obstacles, SearchClosesRandomIntervals) {
  std::mt19937 gen(20261224);
  std::uniform_int_distribution<int> c(-6, 6), s(1, 4), v(1, 5), coin(0, 2);
  int checked = 0, closed = 0, searched = 0;
  for (int trial = 0; trial < 60 && checked < 20; ++trial) {
    Instance in;
    in.source = {-9, c(gen) / 2};
    in.destination = {9, c(gen) / 2};
    for (int i = 0, k = 1 + static_cast<int>(gen() % 3); i < k; ++i) {
      const int x = c(gen), y = c(gen);
      in.obstacles.push_back({"o" + std::to_string(i), i % 2 ? "water" : "building", box(x, y, x + s(gen), y + s(gen))});
    }
    for (int i = 0, k = 2 + static_cast<int>(gen() % 2); i < k; ++i) {
      Robot rb{"r" + std::to_string(i), {c(gen) + c(gen) / 2, c(gen)}, v(gen)};
      if (coin(gen) == 0) rb.passes = {"water"};
      if (coin(gen) == 0) rb.passes.push_back("building");
      in.robots.push_back(rb);
    }
    if (!clear_of_boxes(in)) continue;
    ++checked;
    SCOPED_TRACE(to_json(in));
    Solve_options o;
    o.exact.gap = 1e-6;
    const Result r = solve(in, Method::automatic, o);
    ASSERT_LE(r.delivery_time.lower, r.delivery_time.upper);
    closed += r.status == "optimal";
    for (const auto& [key, value] : r.statistics)
      if (key == "search_nodes") searched += value > 0;
    const std::vector<Geodesic_map> maps = robot_maps(in);
    auto geo = [&](std::size_t i, const Point_2& p, const Point_2& q) { return geodesic_upper(maps[i], p, q); };
    double best = std::numeric_limits<double>::infinity();
    const std::size_t n = in.robots.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double vi = in.robots[i].speed.get_d(), to_s = geo(i, in.robots[i].position, in.source);
      best = std::min(best, (to_s + geo(i, in.source, in.destination)) / vi);
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const double vj = in.robots[j].speed.get_d();
        for (int x = -10; x <= 10; x += 2)
          for (int y = -7; y <= 7; ++y) {
            const Point_2 M{x, y};
            best = std::min(best, std::max((to_s + geo(i, in.source, M)) / vi, geo(j, in.robots[j].position, M) / vj) +
                                      geo(j, M, in.destination) / vj);
          }
      }
    }
    EXPECT_LE(r.delivery_time.lower.get_d(), best * (1 + 1e-12));
    expect_replays(in, r);
  }
  EXPECT_GE(checked, 15);
  EXPECT_GE(searched, 3);  // instances where obstacles matter
  EXPECT_GE(closed * 100, checked * 95);
}

// The city block closes: its interval, [9.0009, 9.0536] from the first
// bounds and schedules alone, shrinks to 1e-9 around a better schedule.
TEST(Obstacles, SearchClosesTheCityBlock) {
  const Result r = solve(obstacle_file("city-block"), Method::automatic, Solve_options{});
  EXPECT_EQ(r.status, "optimal");
  EXPECT_LE(*r.relative_gap, 1e-9);
  EXPECT_LT(r.delivery_time.upper, Rational(905358541, 100000000));
  EXPECT_GT(r.delivery_time.lower, Rational(9000876, 1000000));
}

// Walls of boxes that share edges (docs/math.md §4.5, "Union"): the search's
// bounds treat the shared stretches as inside the union; a U-shaped pocket
// whose lid touches it at two corners (paths through a reflex vertex into
// the interior are blocked by its cap). References: an
// independent float solver (its own visibility graph and a local search over
// every chain; real schedules, so upper bounds of the optimum) and, for the
// robot that starts on a shared edge and cannot move, 3 + 4√5 by hand.
TEST(Obstacles, SearchClosesAtDegenerateWalls) {
  struct Case {
    const char* name;
    double reference;
  };
  for (const Case& k : {Case{"shared-edge-wall", 7.571342885102474}, Case{"split-wall", 10.662458949493796},
                        Case{"start-on-a-shared-edge", 3 + 4 * std::sqrt(5.0)},
                        Case{"u-pocket", 5.0357976987160935}, Case{"t-junction", 7.044206874891435}}) {
    SCOPED_TRACE(k.name);
    const Result r = solve(obstacle_file(k.name), Method::automatic, Solve_options{});
    EXPECT_EQ(r.status, "optimal");
    EXPECT_LE(r.delivery_time.lower.get_d(), k.reference * (1 + 1e-12));
    EXPECT_LE(r.delivery_time.upper.get_d(), k.reference * (1 + 2e-9));
  }
}

// The grid-DP peer's two obstacle cases (data/obstacles/README.md): the
// certified optimum closes to the default gap and beats the times the peer
// reports for its grid (9.57075 and 9.02203).
TEST(Obstacles, PeerCasesCloseBelowThePeersTimes) {
  for (const auto& [name, peer] : {std::pair{"peer-input17", 9.57075}, std::pair{"peer-input18", 9.02203}}) {
    SCOPED_TRACE(name);
    const Result r = solve(obstacle_file(name), Method::automatic, Solve_options{});
    EXPECT_EQ(r.status, "optimal");
    EXPECT_LT(r.delivery_time.upper.get_d(), peer);
  }
}

// Five robots: chains of five carriers (four handover points) are searched
// too; a small budget gives an open interval that still holds the
// independent float reference's schedule time (an upper bound of the
// optimum, 8.2433177730) above its lower end.
TEST(Obstacles, SearchCoversFiveRobotChains) {
  Instance in = obstacle_file("city-block");
  in.robots.push_back({"boat", {11, 0}, Rational(3, 2), {"water"}});
  in.robots.push_back({"runner", {-3, -6}, Rational(5, 2)});
  Solve_options o;
  o.exact.max_nodes = 3000;
  const Result r = solve(in, Method::automatic, o);
  EXPECT_LE(r.delivery_time.lower.get_d(), 8.243317772977532 * (1 + 1e-12));
  EXPECT_LE(r.delivery_time.lower, r.delivery_time.upper);
  for (const auto& [key, value] : r.statistics)
    if (key == "search_chains") {
      EXPECT_GT(value, 15u);  // more than three robots make: sequences of four and five
    }
}

TEST(Obstacles, ParseRoundTripAndErrors) {
  const Instance in = obstacle_file("city-block");
  ASSERT_EQ(in.obstacles.size(), 2u);
  EXPECT_EQ(in.obstacles[1].kind, "water");
  EXPECT_EQ(in.robots[2].passes, (std::vector<std::string>{"building", "water"}));
  EXPECT_EQ(parse_instance(to_json(in)), in);
  auto message = [](const std::string& obstacles, const std::string& passes = "") {
    return test::parse_message(R"({"source": [0, 0], "destination": [10, 0], "obstacles": )" + obstacles +
                               R"(, "robots": [{"id": "a", "position": [0, 0], "speed": 1)" + passes + "}]}");
  };
  EXPECT_EQ(message(R"([{"polygon": [[4, -1], [6, -1], [6, 1]]}])"), "accepted");
  EXPECT_EQ(message(R"({})"), "obstacles: expected an array, got an object");
  EXPECT_EQ(message(R"([{"polygon": [[4, -1], [6, -1]]}])"), "obstacles[0].polygon: a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(message(R"([{"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]}])"),
            "obstacles[0].polygon: the polygon is not simple (two of its edges meet away from a shared vertex)");
  EXPECT_EQ(message(R"([{"kind": "x"}])"), "obstacles[0].polygon: missing");
  EXPECT_EQ(message(R"([{"polygon": [[0, 0], [1, 0], [0, 1]], "kind": 3}])"), "obstacles[0].kind: expected a string, got a number");
  EXPECT_EQ(message(R"([{"id": "w", "polygon": [[0, 0], [1, 0], [0, 1]]}, {"id": "w", "polygon": [[5, 0], [6, 0], [5, 1]]}])"),
            "obstacles[1].id: duplicate id 'w'");
  EXPECT_EQ(message(R"([{"polygon": [[0, 0], [1, 0], [0, 1]], "height": 3}])"), "obstacles[0].height: unknown field");
  EXPECT_EQ(message("[]", R"(, "passes": "building")"), "robots[0].passes: expected an array of strings, got a string");
  EXPECT_EQ(message("[]", R"(, "passes": ["a", "a"])"), "robots[0].passes[1]: 'a' named twice");
  EXPECT_EQ(message("[]", R"(, "passes": [""])"), "robots[0].passes[0]: must not be empty");
}

// The grid method among obstacles (docs/math.md §4.2, "Obstacles"):
// by-hand rectilinear optima (around the square: 10 plus the detour 2 to
// y = +-1 and back; over it, 10), the obstacle-free grid value where the
// obstacle touches no grid route, and on random boxes (S and D on the x
// axis, so the grid frame is the plane's) schedules that replay: every leg
// avoids the boxes its robot cannot pass (the tests' own sampling
// predicate), every move fits its time, and the time is at least the exact
// method's certified lower end.
TEST(Obstacles, GridSchedulesGoAroundAndReplay) {
  Solve_options o;
  const Result around = solve(obstacle_file("around-a-square"), Method::grid, o);
  EXPECT_EQ(around.delivery_time.lower, 12);
  EXPECT_EQ(around.delivery_time.upper, 12);
  EXPECT_EQ(around.method, "grid");
  EXPECT_NE(around.guarantee_bound.find("none among obstacles"), std::string::npos);
  const Result over = solve(obstacle_file("drone-over-a-square"), Method::grid, o);
  EXPECT_EQ(over.delivery_time.upper, 10);
  {
    Instance far = obstacle_file("around-a-square");
    far.obstacles[0].polygon = box(40, 40, 42, 42);
    Instance none = far;
    none.obstacles.clear();
    EXPECT_EQ(solve(far, Method::grid, o).delivery_time.upper, solve(none, Method::grid, o).delivery_time.upper);
  }
  std::mt19937 gen(20261224);
  std::uniform_int_distribution<int> c(-5, 5), s(1, 3), v(1, 4);
  int checked = 0, relays = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Instance in;
    in.source = {-8, 0};
    in.destination = {8, 0};
    for (int i = 0; i < 2; ++i) {
      const int x = c(gen), y = c(gen);
      in.obstacles.push_back({"b" + std::to_string(i), i ? "water" : "building", box(x, y, x + s(gen), y + s(gen))});
    }
    in.robots = {{"a", {c(gen) - 4, c(gen)}, v(gen)}, {"b", {c(gen) + 4, c(gen)}, v(gen) + 4, {"water"}},
                 {"c", {c(gen), c(gen)}, v(gen) + 8, {"building"}}};
    if (!clear_of_boxes(in)) continue;
    ++checked;
    SCOPED_TRACE(to_json(in));
    Solve_options fine;
    fine.grid.epsilon_prime = Rational(1, 2);
    const Result r = solve(in, Method::grid, fine);
    relays += r.chain.size() > 1;
    const Result ex = solve(in, Method::exact, Solve_options{});
    EXPECT_GE(r.delivery_time.upper, ex.delivery_time.lower);
    expect_replays(in, r);
    EXPECT_EQ(r.trajectories.back().waypoints.back().time.upper, r.delivery_time.upper);
  }
  EXPECT_GE(checked, 6);
  EXPECT_GE(relays, 1);
  {  // equal speeds, different passes: each robot dominates its own labels
    const Instance eq =
        parse_instance(test::data_file("validation/adversarial/grid-equal-speeds-different-passes.json"));
    Solve_options quarter;
    quarter.grid.epsilon_prime = Rational(1, 4);
    quarter.grid.max_nodes = 20000;  // the search once needed far more
    Grid_stats st;
    const Result g = solve_grid(eq, quarter, &st);
    EXPECT_LT(st.labels_settled, 5000u);
    EXPECT_EQ(g.delivery_time.upper, 11);  // b, who passes the pond: 1 down to the SD line, 10 along it
  }
  // bad input: a robot inside a box it cannot pass; a wall with no gap
  Instance inside = obstacle_file("around-a-square");
  inside.robots[0].position = {5, 0};
  EXPECT_THROW(solve(inside, Method::grid, o), Input_error);
  Instance walled = obstacle_file("around-a-square");  // D = (10, 0) inside a ring of four walls
  walled.obstacles = {{"w", "building", box(8, -3, 9, 3)}, {"e", "building", box(11, -3, 12, 3)},
                      {"n", "building", box(8, 2, 12, 3)}, {"s", "building", box(8, -3, 12, -2)}};
  EXPECT_THROW(solve(walled, Method::grid, o), Input_error);
}

// Point sets among obstacles: the minimum over the choices, each solved
// among the obstacles. By-hand references: the robot at (10, 6) takes the
// message at (10, 5) and goes around the box [9, 11] x [1, 3] to (10, 0),
// 1 + sqrt 5 + 2 + sqrt 2, where from S = (0, 0) it would need
// sqrt 136 + 10; the walker of around-a-square delivers at (10, 0) in
// 2 sqrt 17 + 2 = 10.246 and at (0, 10.3) in 10.3.
TEST(Obstacles, PointSetsAreTheMinimumOverTheirChoices) {
  Instance in;
  in.source_points = {{0, 0}, {10, 5}};
  in.source = in.source_points[0];
  in.destination = {10, 0};
  in.obstacles = {Obstacle{"b1", "building", box(9, 1, 11, 3)}};
  in.robots = {Robot{"r", {10, 6}, 1, {}}};
  const Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_EQ(r.status, "optimal");
  EXPECT_EQ(r.source_choice, 1u);
  EXPECT_EQ(r.point_set_choices, 2u);
  const double T = 3 + std::sqrt(5.0) + std::sqrt(2.0);
  EXPECT_NEAR(r.delivery_time.lower.get_d(), T, 1e-12);
  EXPECT_NEAR(r.delivery_time.upper.get_d(), T, 1e-12);
  EXPECT_LE(r.delivery_time.lower, r.delivery_time.upper);

  Instance d = obstacle_file("around-a-square");
  d.destination_points = {{0, Rational(103, 10)}, {10, 0}};
  d.destination = d.destination_points[0];
  const Result near = solve(d, Method::automatic, Solve_options{});
  EXPECT_EQ(near.destination_choice, 1u);  // around the square: 10.246 < 10.3
  const Rational lo = near.delivery_time.lower - 2, hi = near.delivery_time.upper - 2;
  EXPECT_LE(lo * lo, 68);
  EXPECT_GE(hi * hi, 68);
  d.destination_points[0] = {0, Rational(102, 10)};
  d.destination = d.destination_points[0];
  const Result straight = solve(d, Method::automatic, Solve_options{});
  EXPECT_EQ(straight.destination_choice, 0u);
  EXPECT_LE(straight.delivery_time.lower, Rational(102, 10));
  EXPECT_GE(straight.delivery_time.upper, Rational(102, 10));
  EXPECT_LT(straight.delivery_time.upper - straight.delivery_time.lower, Rational(1, 1000000000));

  // a point no robot can reach names itself
  Instance walled = in;
  walled.source_points[1] = {10, 2};
  EXPECT_EQ(input_error([&] { solve(walled, Method::automatic, Solve_options{}); }),
            "source.points[1]: inside obstacle 'b1', which no robot passes");
}

// Regions among obstacles (docs/math.md §4.5, "Regions"): a certified
// interval between the obstacle-free optimum over the regions and the best
// schedule from the candidate end points. By hand: the walker of
// around-a-square reaching the square [9, 11] x [-1, 1] goes round the
// building to its corner (6, +-1), then to the region's corner (9, +-1):
// T_opt = sqrt 17 + 5, against 9 without the building.
TEST(Obstacles, RegionsGiveACertifiedInterval) {
  Instance in = obstacle_file("around-a-square");
  in.destination_region = box(9, -1, 11, 1);
  in.destination = in.destination_region[0];
  const Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_EQ(r.delivery_time.lower, 9);
  const Rational hi = r.delivery_time.upper - 5;  // hi^2 >= 17 > lo^2 ...
  EXPECT_GE(hi * hi, 17);
  EXPECT_LT(r.delivery_time.upper, Rational(91232, 10000));  // ... and the schedule is that optimum
  EXPECT_EQ(r.status, "budget");
  ASSERT_TRUE(r.destination_point);
  EXPECT_EQ(r.destination_point->x, 9);
  EXPECT_EQ(abs(r.destination_point->y), 1);
  ASSERT_FALSE(r.trajectories.empty());
  EXPECT_EQ(r.trajectories.back().waypoints.back().point, *r.destination_point);
  for (const Trajectory& t : r.trajectories)
    for (std::size_t i = 0; i + 1 < t.waypoints.size(); ++i)
      EXPECT_FALSE(segment_enters_box(t.waypoints[i].point, t.waypoints[i + 1].point, in.obstacles[0].polygon));
  // a source region: the schedule starts from a point of it
  Instance src = obstacle_file("around-a-square");
  src.source_region = box(-2, -2, -1, -1);
  src.source = src.source_region[0];
  src.robots[0].position = {-3, 0};
  const Result s = solve(src, Method::automatic, Solve_options{});
  ASSERT_TRUE(s.source_point);
  EXPECT_LE(s.delivery_time.lower, s.delivery_time.upper);
  EXPECT_TRUE(s.source_point->x >= -2 && s.source_point->x <= -1 && s.source_point->y >= -2 && s.source_point->y <= -1);
}

TEST(Obstacles, InfeasibleAndUnsupported) {
  Instance in = obstacle_file("around-a-square");
  Instance inside = in;
  inside.robots[0].position = {5, 0};
  EXPECT_EQ(input_error([&] { solve(inside, Method::automatic, Solve_options{}); }),
            "robots[0].position: inside obstacle 'b1', which it cannot pass");
  Instance walled = in;
  walled.destination = {5, 0};  // inside the building nobody passes
  EXPECT_THROW(solve(walled, Method::automatic, Solve_options{}), Input_error);
  for (Method m : {Method::online, Method::two_robot})  // the grid takes obstacles (test above)
    EXPECT_THROW(solve(in, m, Solve_options{}), Unsupported_error);
  EXPECT_THROW(solve_exact(in), Unsupported_error);
  Instance region = in;
  region.destination_region = box(9, -1, 11, 1);
  region.destination = region.destination_region[0];
  EXPECT_THROW(solve(region, Method::grid, Solve_options{}), Unsupported_error);
  Instance big = in;
  std::vector<Point_2> many;
  for (int i = 0; i < 101; ++i) many.push_back({100 + i, i * i});  // a convex chain
  big.obstacles[0].polygon = many;
  EXPECT_THROW(solve(big, Method::automatic, Solve_options{}), Unsupported_error);
}

}  // namespace
}  // namespace ponyx
