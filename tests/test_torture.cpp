// SPDX-License-Identifier: LGPL-3.0-or-later
// Degenerate-geometry torture suite (ctest label `torture`): exact case
// boundaries and 1e-30 either side, collinear and coincident points, 40-digit
// decimals, magnitudes 1e-30 .. 1e30, many robots, deep nesting, big files.
// Every instance gets a correct answer (checked against the MPFR reference of
// tests/reference.hpp) or an Input_error; nothing crashes or hangs.
#include "reference.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

namespace ponyx::test {
namespace {

Point_2 P(const char* x, const char* y) { return {q(x), q(y)}; }
Two_robot_configuration cfg(Point_2 S, Point_2 D, Point_2 L, Rational us, Point_2 K, Rational uf) {
  return {S, D, L, K, us, uf, "slow", "fast"};
}

// Solves and checks the delivery time against the independent reference.
Result solve_checked(const Two_robot_configuration& c) {
  Result r = solve_two_robot(c);
  Reference ref = reference_two_robot(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed);
  Real tol = 1e-45 * (1 + ref.T);
  EXPECT_LE(R(r.delivery_time.lower) - tol, ref.T) << r.case_label;
  EXPECT_GE(R(r.delivery_time.upper) + tol, ref.T) << r.case_label;
  EXPECT_TRUE(r.delivery_time.exact || r.delivery_time.relative_width_at_most(64));
  return r;
}

TEST(Torture, FastSoloBoundary) {
  // |KS| = v |LS| exactly (K = 3 L, v = 3), then K moved 1e-30 out / in.
  auto c = cfg(P("0", "0"), P("5", "5"), P("0.2", "0.7"), 1, P("0.6", "2.1"), 3);
  EXPECT_EQ(solve_checked(c).case_label, "fast-solo");
  auto out = c, in = c;
  out.K.x += q("1e-30");
  in.K.x -= q("1e-30");
  EXPECT_NE(solve_checked(out).case_label, "fast-solo");
  EXPECT_EQ(solve_checked(in).case_label, "fast-solo");
}

TEST(Torture, SlowSoloBoundary) {
  // |SD| = 5, a = 1, v = 2, |KD| = 12 = v (a + |SD|): an exact tie, slow-solo.
  auto c = cfg(P("0", "0"), P("3", "4"), P("0", "-1"), 1, P("15", "4"), 2);
  EXPECT_EQ(solve_checked(c).case_label, "slow-solo");
  auto far = c, near = c;
  far.K.x += q("1e-30");
  near.K.x -= q("1e-30");
  EXPECT_EQ(solve_checked(far).case_label, "slow-solo");
  EXPECT_NE(solve_checked(near).case_label, "slow-solo");
}

TEST(Torture, StraightTangentBoundary) {
  std::filesystem::remove("Core_Diagnostics");
  // KD tangent to the Apollonius circle at (0, 3) (see test_two_robot.cpp).
  auto c = cfg(P("0", "0"), P("-4", "6"), P("0", "0"), 1, P("4", "0"), q("5/3"));
  EXPECT_EQ(solve_checked(c).case_label, "straight");
  auto miss = c, cross = c;
  miss.D.y += q("1e-30");
  cross.D.y -= q("1e-30");
  EXPECT_EQ(solve_checked(miss).case_label, "tangent");
  EXPECT_EQ(solve_checked(cross).case_label, "straight");
  // Regression: CORE::sqrt of a near-zero discriminant made CORE append
  // warnings to ./Core_Diagnostics (and exit(1) where it cannot write).
  EXPECT_FALSE(std::filesystem::exists("Core_Diagnostics"));
}

TEST(Torture, CollinearAndCoincident) {
  std::vector<Two_robot_configuration> all = {
      // everything on the x-axis, in various orders
      cfg(P("0", "0"), P("10", "0"), P("-1", "0"), 1, P("3", "0"), 2),
      cfg(P("0", "0"), P("10", "0"), P("1", "0"), 1, P("12", "0"), 2),
      cfg(P("0", "0"), P("-10", "0"), P("1", "0"), 1, P("12", "0"), 2),
      cfg(P("0", "0"), P("4", "0"), P("-2", "0"), 1, P("2", "0"), 3),
      cfg(P("0", "0"), P("1", "0"), P("-5", "0"), 1, P("7", "0"), 4),
      // coincident points
      cfg(P("0", "0"), P("3", "4"), P("0", "0"), 1, P("0", "0"), 2),    // L = K = S
      cfg(P("0", "0"), P("3", "4"), P("3", "4"), 1, P("3", "4"), 2),    // L = K = D
      cfg(P("0", "0"), P("3", "4"), P("3", "4"), 1, P("-1", "2"), 2),   // L = D
      cfg(P("0", "0"), P("3", "4"), P("1", "1"), 1, P("3", "4"), 2),    // K = D
      cfg(P("2", "2"), P("2", "2"), P("2", "2"), 1, P("2", "2"), 2),    // all four
      cfg(P("0", "0"), P("3", "4"), P("1", "-1"), 1, P("1", "-1"), 1),  // L = K, equal speeds
      cfg(P("0", "0"), P("3", "4"), P("0", "0"), 1, P("3", "4"), 1),    // equal speeds, L = S, K = D
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    SCOPED_TRACE("configuration " + std::to_string(i));
    solve_checked(all[i]);
  }
}

TEST(Torture, LongDecimalsAndMagnitudes) {
  // 40-digit decimals
  solve_checked(cfg(P("0.1234567890123456789012345678901234567890", "-0.9876543210987654321098765432109876543210"),
                    P("3.1415926535897932384626433832795028841971", "2.7182818284590452353602874713526624977572"),
                    P("-0.5772156649015328606065120900824024310422", "0.3010299956639811952137388947244930267682"),
                    q("1.4142135623730950488016887242096980785697"),
                    P("1.6180339887498948482045868343656381177203", "-1.2020569031595942853997381615114499907650"),
                    q("2.2360679774997896964091736687312762354406")));
  // the docs/math.md §6 instance at scales 1e-30 and 1e30, and offset by 1e30
  for (const char* scale : {"1e-30", "1e30"}) {
    Rational l = q(scale);
    solve_checked(cfg({0, 0}, {10 * l, 0}, {-l, 0}, 1, {0, 5 * l}, 2));
  }
  Rational t = q("1e30");
  solve_checked(cfg({t, t}, {t + 10, t}, {t - 1, t}, 1, {t, t + 5}, 2));
  // speeds 1e-30 and 1e30
  solve_checked(cfg(P("0", "0"), P("10", "0"), P("-1", "0"), q("1e-30"), P("0", "5"), q("2e-30")));
  solve_checked(cfg(P("0", "0"), P("10", "0"), P("-1", "0"), q("1e30"), P("0", "5"), q("2e30")));
  // speed ratio 1 + 1e-30
  solve_checked(cfg(P("0", "0"), P("10", "1"), P("0.5", "0"), 1, P("-3", "5"), q("1.000000000000000000000000000001")));
}

std::string robots_json(std::size_t n) {
  std::string s = R"({"source":[0,0],"destination":[1,0],"robots":[)";
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ',';
    s += R"({"position":[)" + std::to_string(i % 1000) + "," + std::to_string(i / 1000) +
         R"(],"speed":")" + std::to_string(1 + i % 7) + "/3\"}";
  }
  return s + "]}";
}

TEST(Torture, HundredThousandRobots) {
  std::string text = robots_json(100000);
  Instance in = parse_instance(text);
  EXPECT_EQ(in.robots.size(), 100000u);
  // two-robot refuses clearly; exact (auto) solves it: robot r0 at S with
  // speed 1/3 hands over to a fastest robot (speed 7/3) next to S.
  EXPECT_THROW(solve(in, Method::two_robot), Input_error);
  const Result r = solve(in, Method::automatic);
  EXPECT_EQ(r.method, "exact");
  EXPECT_TRUE(r.certified);
  EXPECT_LE(r.delivery_time.lower, r.delivery_time.upper);
  EXPECT_GE(r.delivery_time.value, 3.0 / 7 - 1e-12);  // |SD| / v_max
  // Beyond its robot limit, or its budget of robot checks: a clear refusal.
  Solve_options few_robots;
  few_robots.exact.max_robots = 99999;
  EXPECT_THROW(solve(in, Method::exact, few_robots), Unsupported_error);
  Solve_options few_checks;
  few_checks.exact.max_nodes = 500;  // 50 000 robot checks: not one node of 100 000 robots
  EXPECT_THROW(solve(in, Method::exact, few_checks), Budget_error);
  Parse_limits few;
  few.max_robots = 1000;
  EXPECT_THROW(parse_instance(text, few), Input_error);
}

TEST(Torture, DeepNestingAndBigInputs) {
  EXPECT_THROW(parse_instance(std::string(1 << 20, '[')), Input_error);
  EXPECT_THROW(parse_instance(std::string(1 << 20, '{')), Input_error);
  // A 50 MB comment is fine; a file over the byte limit is refused.
  std::string big = R"({"comment":")" + std::string(50u << 20, 'x') +
                    R"(","source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})";
  EXPECT_EQ(parse_instance(big).robots.size(), 1u);
  Parse_limits small;
  small.max_bytes = 1 << 20;
  EXPECT_THROW(parse_instance(big, small), Input_error);
  // Numbers: 1000 characters are fine, more are refused; so are huge exponents.
  std::string digits(998, '7');
  EXPECT_NO_THROW(parse_instance(R"({"source":[")" + digits + R"(",0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})"));
  EXPECT_THROW(parse_instance(R"({"source":[")" + digits + R"(777",0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})"), Input_error);
  EXPECT_THROW(parse_instance(R"({"source":["1e1001",0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}]})"), Input_error);
}

TEST(Torture, ExtremeButLegalNumbersFinish) {
  // 300-digit coordinates and 1e±300 magnitudes: slow arithmetic, but it ends.
  std::string d(300, '3');
  Instance in = parse_instance(R"({"source":["0.)" + d + R"(",0],"destination":["1e300","1e-300"],)"
                               R"("robots":[{"position":[")" + d + R"(e-300",1],"speed":1},{"position":[1,"-)" + d + R"("],"speed":"7/3"}]})");
  auto t0 = std::chrono::steady_clock::now();
  Result r = solve(in, Method::automatic, describing(Algebraic_output::parameter));
  EXPECT_LE(r.delivery_time.lower, r.delivery_time.upper);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
}

}  // namespace
}  // namespace ponyx::test
