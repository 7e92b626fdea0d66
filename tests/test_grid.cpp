// SPDX-License-Identifier: LGPL-3.0-or-later
// The grid approximation (paper Algorithm 3, Theorem 3.2) against the
// certified solvers: T_opt <= T_grid <= sqrt(2) T_opt + eps' (4 neighbours)
// and <= sqrt(4 - 2 sqrt 2) T_opt + eps' (8 neighbours), with T_opt from the
// two-robot solver (n = 2) and the exact n-robot solver (n = 3, 4). The
// returned trajectories are replayed: speeds respected, handovers face to
// face, the message at D at the reported time.
#include <ponyx/error.hpp>
#include <ponyx/grid.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/lab/validate.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace ponyx {
namespace {

Solve_options with_grid(const Grid_options& g) {
  Solve_options o;
  o.grid = g;
  return o;
}

double d(const Rational& q) { return q.get_d(); }

// Points in [0, 10]^2, speeds in [1, 6], one decimal (src/validate.cpp).
Instance random_instance(std::mt19937_64& g, std::size_t n) {
  return ponyx::random_instance(g, n, 0, 100, 10, 60, 10);
}

// Replays the trajectories in double (tolerance 1e-9 relative): every move
// within the robot's speed, times increasing, each handover point and time
// on both robots' routes, the last carrier at D at the delivery time.
void expect_valid_schedule(const Instance& in, const Result& r) {
  std::map<std::string, const Robot*> robot;
  for (const Robot& rb : in.robots) robot[rb.id] = &rb;
  std::map<std::string, const Trajectory*> route;
  for (const Trajectory& t : r.trajectories) route[t.robot] = &t;
  ASSERT_EQ(route.size(), r.chain.size());
  for (const Trajectory& t : r.trajectories) {
    const Robot& rb = *robot.at(t.robot);
    ASSERT_FALSE(t.waypoints.empty());
    EXPECT_EQ(t.waypoints.front().point, rb.position);
    for (std::size_t i = 1; i < t.waypoints.size(); ++i) {
      const Waypoint &a = t.waypoints[i - 1], &b = t.waypoints[i];
      double dt = b.time.value - a.time.value;
      double dist = std::sqrt(d(squared_distance(a.point, b.point)));
      EXPECT_GE(dt * d(rb.speed), dist * (1 - 1e-9) - 1e-12) << t.robot << " waypoint " << i;
    }
  }
  auto visits = [&](const std::string& id, const Point_2& p, double time) {
    for (const Waypoint& w : route.at(id)->waypoints)
      if (w.point == p && std::fabs(w.time.value - time) <= 1e-9 * (1 + time)) return true;
    return false;
  };
  for (const Handover& h : r.handovers) {
    Point_2 p{h.x.lower, h.y.lower};
    EXPECT_TRUE(visits(h.from, p, h.time.value)) << h.from;
    EXPECT_TRUE(visits(h.to, p, h.time.value)) << h.to;
  }
  const Waypoint& end = route.at(r.chain.back())->waypoints.back();
  EXPECT_EQ(end.point, in.destination);
  EXPECT_NEAR(end.time.value, r.delivery_time.value, 1e-9 * r.delivery_time.value);
}

void expect_guarantee(const Instance& in, const Certified_number& opt, int neighbours, const Rational& eps) {
  Grid_options o;
  o.epsilon_prime = eps;
  o.neighbours = neighbours;
  Result grid = solve_grid(in, with_grid(o));
  EXPECT_FALSE(grid.certified);
  const double stretch = neighbours == 4 ? std::sqrt(2.0) : std::sqrt(4 - 2 * std::sqrt(2.0));
  EXPECT_GE(d(grid.delivery_time.upper), d(opt.lower) * (1 - 1e-12));  // a real schedule
  EXPECT_LE(d(grid.delivery_time.lower), stretch * d(opt.upper) + d(eps)) << neighbours;
  expect_valid_schedule(in, grid);
}

TEST(Grid, GuaranteeOnRandomTwoRobotInstances) {
  std::mt19937_64 g(20261214);
  for (int trial = 0; trial < 40; ++trial) {
    Instance in = random_instance(g, 2);
    if (in.source == in.destination) continue;
    Result opt = solve(in, Method::automatic, Solve_options{});
    for (int nb : {4, 8}) expect_guarantee(in, opt.delivery_time, nb, Rational(1, 10));
  }
}

TEST(Grid, GuaranteeAgainstTheExactNRobotOptimum) {
  std::mt19937_64 g(77);
  for (int trial = 0; trial < 12; ++trial) {
    Instance in = random_instance(g, 3 + trial % 2);
    if (in.source == in.destination) continue;
    Result opt = solve_exact(in, Solve_options{});
    for (int nb : {4, 8}) expect_guarantee(in, opt.delivery_time, nb, Rational(1, 4));
  }
}

TEST(Grid, FinerGridsAndDiagonalsApproachTheOptimum) {
  // Example 4.2 with sqrt 2 to 6 digits: slow robot at S, fast one on line SD.
  Instance in{{0, 0}, {1, 0}, {{"slow", {0, 0}, Rational(414214, 1000000)}, {"fast", {Rational(1414214, 1000000), 0}, 1}}};
  Result opt = solve(in, Method::two_robot, Solve_options{});
  double prev = INFINITY;
  for (Rational eps : {Rational(1, 4), Rational(1, 40), Rational(1, 400)}) {
    Grid_options o;
    o.epsilon_prime = eps;
    Result r = solve_grid(in, with_grid(o));
    double gap = r.delivery_time.value - opt.delivery_time.value;
    EXPECT_GE(gap, -1e-12);
    EXPECT_LE(gap, prev + 1e-12);  // never worse on a finer grid here (all on line SD)
    prev = gap;
  }
  EXPECT_LT(prev, 1e-2);
}

TEST(Grid, GoalDirectedSearchAgreesWithDijkstraAndVisitsLess) {
  std::mt19937_64 g(3);
  for (int trial = 0; trial < 6; ++trial) {
    Instance in = random_instance(g, 4);
    if (in.source == in.destination) continue;
    for (int nb : {4, 8}) {
      Grid_options o;
      o.epsilon_prime = Rational(1, 2);
      o.neighbours = nb;
      Grid_stats a, b;
      Result astar = solve_grid(in, with_grid(o), &a);
      o.goal_directed = false;
      Result plain = solve_grid(in, with_grid(o), &b);
      EXPECT_EQ(astar.delivery_time.lower, plain.delivery_time.lower);  // both optimal on the grid
      EXPECT_LE(a.nodes_labelled, b.nodes_labelled);
    }
  }
}

TEST(Grid, DegenerateInputsAndBudget) {
  Grid_options o;
  o.epsilon_prime = Rational(1, 4);
  Instance base{{0, 0}, {3, 4}, {{"a", {0, 0}, 1}, {"b", {1, 1}, 2}}};
  {  // S = D
    Instance in = base;
    in.destination = in.source;
    EXPECT_EQ(solve_grid(in, with_grid(o)).delivery_time.upper, 0);
  }
  {  // all robots at S on a grid vertex: the fastest walks, |SD| = 5 at speed 3 (4-grid: L1 7)
    Instance in = base;
    for (Robot& r : in.robots) r.position = in.source;
    in.robots[1].speed = 3;
    Result r = solve_grid(in, with_grid(o));
    EXPECT_EQ(r.chain, std::vector<std::string>{"b"});
    // The grid runs along SD: the walk is 5 long exactly.
    EXPECT_NEAR(r.delivery_time.value, 5.0 / 3, 1e-15);
  }
  {  // equal speeds: no handover
    Instance in = base;
    in.robots[1].speed = 1;
    Result r = solve_grid(in, with_grid(o));
    EXPECT_EQ(r.chain.size(), 1u);
    expect_valid_schedule(in, r);
  }
  {  // the budget: a clear error, not an out-of-memory crash
    Grid_options tiny = o;
    tiny.epsilon_prime = Rational(1, 100000);
    tiny.max_nodes = 1000;
    EXPECT_THROW(solve_grid(base, with_grid(tiny)), Budget_error);
    tiny.neighbours = 6;
    EXPECT_THROW(solve_grid(base, with_grid(tiny)), Input_error);
    tiny.neighbours = 4;
    tiny.epsilon_prime = 0;
    EXPECT_THROW(solve_grid(base, with_grid(tiny)), Input_error);
  }
}

// The rule that leaves robots out (docs/math.md §4.2) never changes the
// delivery time: the full search on random instances, with robots spread far
// enough that some are left out, finds exactly the same time.
TEST(Grid, LeftOutRobotsNeverChangeTheTime) {
  std::mt19937_64 g(17);
  std::size_t left_out = 0, runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 2 + g() % 6;
    Instance in = ponyx::random_instance(g, n, -60, 60, 10, 40, 10);  // coordinates -6..6, speeds 1..4
    if (in.source == in.destination) continue;
    Grid_options o;
    o.epsilon_prime = Rational(1, 2);
    o.neighbours = trial % 2 ? 8 : 4;
    Grid_stats pruned, full;
    const Result a = solve_grid(in, with_grid(o), &pruned);
    o.leave_out_robots = false;
    const Result b = solve_grid(in, with_grid(o), &full);
    EXPECT_EQ(a.delivery_time.lower, b.delivery_time.lower) << trial;
    EXPECT_EQ(a.delivery_time.upper, b.delivery_time.upper) << trial;
    EXPECT_EQ(a.notes, b.notes) << trial;  // the exact time A + B sqrt 2
    EXPECT_EQ(full.robots_left_out, 0u);
    left_out += pruned.robots_left_out;
    ++runs;
  }
  EXPECT_GT(runs, 250u);
  EXPECT_GT(left_out, 100u);  // the rule is exercised
  // Built to trigger it: a slow robot far from S and D is left out, and the
  // lone fast robot's delivery is the answer.
  Instance in{{0, 0}, {1, 0}, {{"fast", {0, 0}, 2}, {"far", {-50, 40}, 1}}};
  Grid_options o;
  o.epsilon_prime = Rational(1, 2);
  Grid_stats st;
  const Result r = solve_grid(in, with_grid(o), &st);
  EXPECT_EQ(st.robots_left_out, 1u);
  EXPECT_EQ(r.chain, std::vector<std::string>{"fast"});
  EXPECT_NEAR(r.delivery_time.value, 0.5, 1e-15);
}

// Fleets bound the grid's work and memory by --max-nodes: a clear
// Budget_error, soon, whatever the number of robots and of distinct speeds.
TEST(Grid, LargeFleetsMeetABudgetNotAHang) {
  std::mt19937_64 g(5);
  // speeds: integers 1..10, or p / 10^4 (p < 3·10^4), or p / 10^9 (p < 2·10^9)
  enum Speeds { whole, decimal, long_decimal };
  auto fleet = [&](std::size_t n, Speeds speeds) {
    Instance in{{0, 0}, {1, 0}, {}};
    for (std::size_t i = 0; i < n; ++i) {
      Rational x(static_cast<long>(g() % 20001) - 10000, 1000), y(static_cast<long>(g() % 20001) - 10000, 1000);
      Rational v = speeds == whole     ? Rational(static_cast<long>(1 + g() % 10))
                   : speeds == decimal ? Rational(static_cast<long>(5000 + g() % 25000), 10000)
                                       : Rational(static_cast<long>(1000000000 + g() % 1000000000), 1000000000);
      v.canonicalize();
      in.robots.push_back({"r" + std::to_string(i), {x, y}, v});
    }
    return in;
  };
  Grid_options o;
  o.max_nodes = 20000;
  // Integer speeds (short ticks): the work budget.
  try {
    solve_grid(fleet(3000, whole), with_grid(o));
    ADD_FAILURE() << "3000 robots on a grid of N = 30000 solved within 20000 vertices";
  } catch (const Budget_error& e) {
    EXPECT_NE(std::string(e.what()).find("--max-nodes=20000"), std::string::npos) << e.what();
  }
  // Many distinct long speeds: the common tick is refused before the search.
  try {
    solve_grid(fleet(5000, long_decimal), with_grid(o));
    ADD_FAILURE() << "20000 distinct decimal speeds accepted";
  } catch (const Budget_error& e) {
    EXPECT_NE(std::string(e.what()).find("common tick"), std::string::npos) << e.what();
  }
  // A large fleet whose tick integers would not fit the memory budget.
  try {
    solve_grid(fleet(20000, decimal), with_grid(o));
    ADD_FAILURE() << "3000 robots with long ticks accepted";
  } catch (const Budget_error& e) {
    EXPECT_NE(std::string(e.what()).find("--max-nodes=20000"), std::string::npos) << e.what();
  }
}

TEST(Grid, WideIntegersAgree) {
  // Speeds with 12-digit numerators push the tick beyond 64 bits (and with
  // more robots beyond 128); the answer must not depend on the integer width.
  Instance in{{0, 0}, {5, 0}, {{"a", {0, 1}, Rational("100000000003/100000000000")},
                               {"b", {2, 3}, Rational("200000000009/100000000000")},
                               {"c", {4, -2}, Rational("300000000007/100000000000")}}};
  Grid_options o;
  o.epsilon_prime = Rational(1, 2);
  Grid_stats st;
  Result r = solve_grid(in, with_grid(o), &st);
  expect_valid_schedule(in, r);
  Result opt = solve_exact(in, Solve_options{});
  EXPECT_LE(r.delivery_time.value, std::sqrt(2.0) * opt.delivery_time.value + 0.5);
  EXPECT_GE(r.delivery_time.value, opt.delivery_time.value);
}

}  // namespace
}  // namespace ponyx

#include <ponyx/lab/compare.hpp>

namespace ponyx {
namespace {

TEST(Compare, OnlineAndGridAgainstTheExactOptimum) {
  Compare_options o;
  o.robots = {3, 5};
  o.instances = 8;
  std::vector<Compare_row> rows = compare_methods(o);
  ASSERT_EQ(rows.size(), 2u);
  for (const Compare_row& r : rows) {
    EXPECT_EQ(r.instances, 8u);
    // Every method's schedule is real: never faster than the optimum (up to
    // the exact interval's gap), online within Theorem 4.3's 2.
    EXPECT_GE(r.online_mean, 1 - 1e-9);
    EXPECT_LT(r.online_max, 2);
    EXPECT_GE(r.grid4_mean, 1 - 1e-9);
    EXPECT_GE(r.grid8_mean, 1 - 1e-9);
    EXPECT_LE(r.worst_gap, 1e-9);
  }
  std::string md = compare_markdown(rows, o);
  EXPECT_NE(md.find("| 5 | 8 |"), std::string::npos);
}

}  // namespace
}  // namespace ponyx
