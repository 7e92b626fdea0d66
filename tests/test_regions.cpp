// SPDX-License-Identifier: LGPL-3.0-or-later
// Polygon regions for the source and the destination (docs/math.md §4.4):
// optima by hand, against an independent reference (the point-set optimum
// over a lattice of the region, lowered by the proved Lipschitz bound), the
// JSON contract (parse, errors, round trip) and the methods' routing.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/solve.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>

namespace ponyx {
namespace {

Instance region(const std::string& name) { return parse_instance(test::data_file("regions/" + name + ".json")); }

// Whether p lies in the closed simple polygon (even-odd rule, boundary
// included): exact, independent of the library's convex pieces.
bool in_polygon(const std::vector<Point_2>& poly, const Point_2& p) {
  bool inside = false;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point_2 &a = poly[i], &b = poly[(i + 1) % n];
    const Rational cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (cross == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
        p.y <= std::max(a.y, b.y))
      return true;  // on an edge
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

// The lattice points of step h of the polygon's bounding box that lie in it,
// its vertices, and points at most h apart along each edge. A region point
// at distance d >= h sqrt 2 from the boundary lies in a lattice cell inside
// the region (within h / sqrt 2 of a corner); a nearer one is within d + h / 2
// of a boundary sample: every point is within h (sqrt 2 + 1/2) of a sample,
// within h / sqrt 2 when the edges run along the lattice.
std::vector<Point_2> lattice(const std::vector<Point_2>& poly, const Rational& h) {
  Rational x0 = poly[0].x, x1 = x0, y0 = poly[0].y, y1 = y0;
  for (const Point_2& p : poly)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  std::vector<Point_2> out;
  auto add = [&](const Point_2& p) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  for (Rational x = x0; x <= x1; x += h)
    for (Rational y = y0; y <= y1; y += h)
      if (in_polygon(poly, {x, y})) add({x, y});
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point_2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const long m = static_cast<long>(std::ceil(std::sqrt(squared_distance(a, b).get_d()) / h.get_d()));
    for (long j = 0; j < m; ++j) {
      const Rational t(j, m);
      add({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

// The region optimum against the lattice reference. Every region point is
// within delta of a lattice point, and moving the source by delta costs at
// most 2 delta / v_min (the first carrier detours there and back), the
// destination at most delta / v_min (docs/math.md §4.4), so
//   min over the lattice - (2 delta_S + delta_D) / v_min <= T <= min over the lattice.
void expect_between_lattice_bounds(const Instance& in, const Rational& h, double delta_s, double delta_d) {
  const Result r = solve(in, Method::automatic, Solve_options{});
  ASSERT_TRUE(r.certified);
  ASSERT_TRUE(r.relative_gap);
  EXPECT_LE(*r.relative_gap, 1e-9);
  Instance lat;
  lat.robots = in.robots;
  lat.source = in.source;
  lat.destination = in.destination;
  if (!in.source_region.empty()) lat.source_points = lattice(in.source_region, h), lat.source = lat.source_points[0];
  if (!in.destination_region.empty())
    lat.destination_points = lattice(in.destination_region, h), lat.destination = lat.destination_points[0];
  const Result l = solve(lat, Method::exact, Solve_options{});
  double v_min = std::numeric_limits<double>::infinity();
  for (const Robot& rb : in.robots) v_min = std::min(v_min, rb.speed.get_d());
  EXPECT_LE(r.delivery_time.lower, l.delivery_time.upper);
  EXPECT_LE(r.delivery_time.upper.get_d(), l.delivery_time.upper.get_d() * (1 + 1e-9));
  EXPECT_GE(r.delivery_time.lower.get_d(), l.delivery_time.lower.get_d() - (2 * delta_s + delta_d) / v_min - 1e-12);
  // The schedule is a real one from a point of the source region to a point
  // of the destination region.
  if (!in.source_region.empty()) {
    ASSERT_TRUE(r.source_point);
    EXPECT_TRUE(in_polygon(in.source_region, *r.source_point));
  }
  if (!in.destination_region.empty()) {
    ASSERT_TRUE(r.destination_point);
    EXPECT_TRUE(in_polygon(in.destination_region, *r.destination_point));
  }
}

// By hand: the robot walks from (0, 0) to the nearest point (9, 0) of the square.
TEST(Regions, DestinationSquareByHand) {
  const Instance in = region("destination-square");
  EXPECT_THROW(solve(in, Method::two_robot, Solve_options{}), Unsupported_error);  // one robot
  for (Method m : {Method::automatic, Method::exact}) {
    const Result r = solve(in, m, Solve_options{});
    EXPECT_TRUE(r.delivery_time.contains(9)) << r.method;
    EXPECT_LE(r.delivery_time.upper - r.delivery_time.lower, Rational(1, 1000000000));
    ASSERT_TRUE(r.destination_point);
    EXPECT_EQ(r.destination_point->x, 9);
    EXPECT_LT(abs(r.destination_point->y), Rational(1, 1000000));
    EXPECT_FALSE(r.source_point);
  }
}

// By hand: a robot that starts inside the source region picks the message
// up where it stands; one that walks through the region picks it up on its way.
TEST(Regions, RobotInsideOrThroughTheSource) {
  Instance in = parse_instance(R"({"source": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]}, "destination": [5, 1],
      "robots": [{"id": "a", "position": [1, 1], "speed": 2}]})");
  Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_TRUE(r.delivery_time.contains(2));  // |(1,1)(5,1)| / 2
  EXPECT_LE(r.delivery_time.upper - r.delivery_time.lower, Rational(1, 1000000000));
  in.robots[0].position = {-4, 1};
  r = solve(in, Method::automatic, Solve_options{});
  EXPECT_TRUE(r.delivery_time.contains(Rational(9, 2)));  // straight through: 9 / 2
  EXPECT_LE(r.delivery_time.upper - r.delivery_time.lower, Rational(1, 1000000000));
}

// Regions that meet: the message is at a destination point at time 0.
TEST(Regions, RegionsThatMeetGiveZero) {
  const Instance in = parse_instance(R"({"source": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]},
      "destination": {"polygon": [[1, 1], [5, 1], [5, 5]]}, "robots": [{"id": "a", "position": [9, 9], "speed": 1}]})");
  const Result r = solve(in, Method::automatic, Solve_options{});
  EXPECT_EQ(r.delivery_time.upper, 0);
  ASSERT_TRUE(r.source_point && r.destination_point);
  EXPECT_EQ(*r.source_point, *r.destination_point);
  EXPECT_TRUE(in_polygon(in.source_region, *r.source_point));
  EXPECT_TRUE(in_polygon(in.destination_region, *r.destination_point));
}

TEST(Regions, BundledAgainstTheLattice) {
  // Lattice step h: every region point is within h / sqrt 2 of a sample for
  // the square and the L (edges along the lattice), within h (sqrt 2 + 1/2)
  // for the triangle and the pentagon.
  expect_between_lattice_bounds(region("destination-square"), Rational(1, 4), 0, 0.25 / std::sqrt(2.0));
  expect_between_lattice_bounds(region("l-shaped-source"), Rational(1, 4), 0.25 / std::sqrt(2.0), 0);
  const double slanted = 0.25 * (std::sqrt(2.0) + 0.5);
  expect_between_lattice_bounds(region("two-regions"), Rational(1, 4), slanted, slanted);
}

// Random convex and non-convex regions with 1 to 3 robots.
TEST(Regions, RandomAgainstTheLattice) {
  std::mt19937 gen(20261218);
  std::uniform_int_distribution<int> coord(-8, 8), size(2, 4), speed(1, 4), robots(1, 3);
  for (int trial = 0; trial < 8; ++trial) {
    Instance in;
    for (int i = robots(gen); i > 0; --i)
      in.robots.push_back({"r" + std::to_string(in.robots.size()), {coord(gen), coord(gen)}, speed(gen)});
    const int sx = coord(gen), sy = coord(gen), w = size(gen), h = size(gen);
    if (trial % 2)  // an L: the square minus its upper right quarter
      in.source_region = {{sx, sy}, {sx + 2 * w, sy}, {sx + 2 * w, sy + h}, {sx + w, sy + h}, {sx + w, sy + 2 * h}, {sx, sy + 2 * h}};
    else
      in.source_region = {{sx, sy}, {sx + w, sy}, {sx + w, sy + h}, {sx, sy + h}};
    in.source = in.source_region[0];
    const int dx = coord(gen) + 10, dy = coord(gen);
    in.destination_region = {{dx, dy}, {dx + 2, dy}, {dx + 2, dy + 2}, {dx, dy + 2}};
    in.destination = in.destination_region[0];
    SCOPED_TRACE(to_json(in));
    expect_between_lattice_bounds(in, Rational(1, 2), 0.5 / std::sqrt(2.0), 0.5 / std::sqrt(2.0));
  }
}

TEST(Regions, ParseRoundTripAndErrors) {
  const Instance in = region("two-regions");
  ASSERT_EQ(in.source_region.size(), 3u);
  ASSERT_EQ(in.destination_region.size(), 5u);
  EXPECT_EQ(in.source, in.source_region[0]);
  EXPECT_EQ(parse_instance(to_json(in)), in);
  auto message = [](const std::string& source) {
    return test::parse_message(R"({"source": )" + source +
                               R"(, "destination": [30, 40], "robots": [{"id": "a", "position": [0, 0], "speed": 1}]})");
  };
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [1, 0], [0, 1]]})"), "accepted");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [1, 0]]})"), "source.polygon: a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(message(R"({"polygon": []})"), "source.polygon: a polygon needs at least 3 vertices, got 0");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [1, 0], [2, 0]]})"), "source.polygon: the polygon has zero area (its vertices are collinear)");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]})"),
            "source.polygon: the polygon is not simple (two of its edges meet away from a shared vertex)");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [2, 0], [2, 2], [0, 0], [0, 2]]})"),
            "source.polygon[3]: the same vertex as source.polygon[0]");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [2, 0], ["x", 2]]})"), "source.polygon[2][0]: 'x' is not a number");
  EXPECT_EQ(message(R"({"polygon": [[0, 0], [2, 0], [2, 2]], "points": [[0, 0]]})"),
            "source: both \"points\" and \"polygon\" (one of them)");
  EXPECT_EQ(message(R"({"polygon": {"a": 1}})"), "source.polygon: expected an array of [x, y], got an object");
  std::string many = R"({"polygon": [)";
  for (int i = 0; i <= 1000; ++i) many += (i ? "," : "") + std::string("[") + std::to_string(i) + ", " + std::to_string(i * i) + "]";
  EXPECT_EQ(message(many + "]}"), "source.polygon: more than 1000 vertices");
  // The library's own check, for instances built in code.
  Instance bad = in;
  bad.source_region.pop_back();
  bad.source_region.pop_back();
  EXPECT_THROW(validate_instance(bad), Input_error);
  bad = in;
  bad.source_points = {in.source, {100, 100}};
  EXPECT_THROW(validate_instance(bad), Input_error);
}

TEST(Regions, MethodsRouteOrRefuse) {
  const Instance in = region("two-regions");
  EXPECT_THROW(solve(in, Method::grid, Solve_options{}), Unsupported_error);
  EXPECT_THROW(solve(in, Method::online, Solve_options{}), Unsupported_error);
  const Result r = solve(in, Method::two_robot, Solve_options{});
  EXPECT_EQ(r.method, "exact");
  // solve_exact takes non-convex regions (convex pieces); solve_chain only convex ones.
  const Instance l = region("l-shaped-source");
  const Result e = solve_exact(l);
  EXPECT_TRUE(e.certified);
  EXPECT_THROW(solve_chain(l, {0}), Unsupported_error);
  const Chain_bound c = solve_chain(in, {0, 1});
  EXPECT_LE(c.lower, e.delivery_time.upper + 100);  // a sanity bound: both finite
  EXPECT_LE(c.lower, c.upper);
}

}  // namespace
}  // namespace ponyx
