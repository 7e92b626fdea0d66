// SPDX-License-Identifier: LGPL-3.0-or-later
// Point sets for the source and the destination: the minimum over the
// choices, the choice named, pruning by a proved lower bound, the JSON
// contract (parse, errors, round trip) and the single solvers' refusal.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/n_robot.hpp>
#include <ponyx/solve.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace ponyx {
namespace {

Instance point_set(const std::string& name) { return parse_instance(test::data_file("point-sets/" + name + ".json")); }

// By hand: from source (5, 0) the robot at (6, 0) of speed 1 needs 1 + 5;
// from (0, 0) it needs 6 + 10, which the lower bound max(6, 10) >= 6 prunes.
TEST(PointSets, TwoSourcesByHand) {
  const Instance in = point_set("two-sources");
  ASSERT_EQ(in.source_points.size(), 2u);
  for (Method m : {Method::automatic, Method::exact, Method::grid}) {
    Solve_options o;
    o.grid.epsilon_prime = 1;
    const Result r = solve(in, m, o);
    EXPECT_TRUE(r.delivery_time.contains(6)) << r.method;
    if (m != Method::grid) {
      EXPECT_LE(r.delivery_time.upper - r.delivery_time.lower, Rational(1, 1000000)) << r.method;
    }
    ASSERT_TRUE(r.source_choice);
    EXPECT_EQ(*r.source_choice, 1u);
    EXPECT_FALSE(r.destination_choice);
    EXPECT_EQ(r.point_set_choices, 2u);
    EXPECT_EQ(r.point_set_choices_solved, 1u) << r.method;
  }
}

// The optimum over three destinations is the least of the three single
// optima (each solved alone), at the destination that attains it.
TEST(PointSets, LeastOfTheSingleOptima) {
  const Instance in = point_set("three-destinations");
  ASSERT_EQ(in.destination_points.size(), 3u);
  const Result r = solve(in, Method::automatic, Solve_options{});
  ASSERT_TRUE(r.destination_choice);
  Rational best_upper = -1;
  std::size_t best = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    const Result one = solve(with_endpoints(in, 0, j), Method::exact, Solve_options{});
    if (best_upper < 0 || one.delivery_time.upper < best_upper) best_upper = one.delivery_time.upper, best = j;
    EXPECT_LE(r.delivery_time.lower, one.delivery_time.upper) << j;  // no choice is faster than the minimum
  }
  EXPECT_EQ(*r.destination_choice, best);
  EXPECT_LE(r.delivery_time.upper, best_upper);
  EXPECT_GE(r.delivery_time.upper, r.delivery_time.lower);
  // Its schedule is a real schedule to that destination.
  const Result again = solve(with_endpoints(in, 0, best), Method::exact, Solve_options{});
  EXPECT_EQ(r.chain, again.chain);
}

// Two robots, sources mirrored across the line through D and the robots:
// by symmetry both choices are equally fast, so neither can be proved the
// faster; the enclosure still holds the common value.
TEST(PointSets, TiedChoicesStayEnclosed) {
  Instance in{{-1, 0}, {0, -5}, {{"a", {0, 1}, 1}, {"b", {0, 3}, 2}}};
  in.source_points = {{-1, 0}, {1, 0}};
  const Result r = solve(in, Method::automatic, Solve_options{});
  const Result left = solve(with_endpoints(in, 0, 0), Method::automatic, Solve_options{});
  const Result right = solve(with_endpoints(in, 1, 0), Method::automatic, Solve_options{});
  EXPECT_NEAR(left.delivery_time.value, right.delivery_time.value, 1e-15);
  EXPECT_LE(r.delivery_time.lower, left.delivery_time.lower);
  EXPECT_GE(r.delivery_time.upper, left.delivery_time.lower);
  EXPECT_EQ(r.point_set_choices, 2u);
}

TEST(PointSets, ParseRoundTripAndErrors) {
  const Instance in = point_set("three-destinations");
  EXPECT_EQ(parse_instance(to_json(in, -1)), in);
  // One point in a set is the plain form.
  const Instance one = parse_instance(R"({"source": {"points": [[1, 2]]}, "destination": [3, 4],
      "robots": [{"id": "a", "position": [0, 0], "speed": 1}]})");
  EXPECT_FALSE(one.has_point_sets());
  EXPECT_EQ(one.source, (Point_2{1, 2}));
  auto message = [](const std::string& source) {
    return test::parse_message(R"({"source": )" + source +
                               R"(, "destination": [3, 4], "robots": [{"id": "a", "position": [0, 0], "speed": 1}]})");
  };
  EXPECT_EQ(message(R"({"points": []})"), "source.points: at least one point is required");
  EXPECT_EQ(message(R"({"points": [[0, 0], [1, 1], [0, 0]]})"), "source.points[2]: the same point as source.points[0]");
  EXPECT_EQ(message(R"({"points": [[0, 0], [1]]})"), "source.points[1]: expected [x, y] (2 coordinates), got 1");
  EXPECT_EQ(message(R"({"points": 3})"), "source.points: expected an array of [x, y], got a number");
  EXPECT_EQ(message(R"({"pts": [[0, 0]]})"), "source.pts: unknown field");
  EXPECT_EQ(message(R"({})"), "source: expected {\"points\": [...]} or {\"polygon\": [...]}");
  EXPECT_EQ(message("\"x\""), "source: expected [x, y], {\"points\": [...]} or {\"polygon\": [...]}, got a string");
  std::string many = R"({"points": [)";
  for (int i = 0; i <= 10000; ++i) many += (i ? "," : "") + std::string("[") + std::to_string(i) + ", 0]";
  EXPECT_EQ(message(many + "]}"), "source.points: more than 10000 points");
}

TEST(PointSets, SingleSolversAndOnlineRefuse) {
  const Instance in = point_set("two-sources");
  EXPECT_THROW(solve(in, Method::online, Solve_options{}), Unsupported_error);
  EXPECT_THROW(solve_exact(in), Unsupported_error);
  Instance bad = in;
  bad.source = {7, 7};  // not the first point of the set
  EXPECT_THROW(validate_instance(bad), Input_error);
}

}  // namespace
}  // namespace ponyx
