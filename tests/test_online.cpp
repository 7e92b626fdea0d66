// SPDX-License-Identifier: LGPL-3.0-or-later
// Algorithm 4 (docs/math.md §5): T_on = min_i (|p_i S| + |SD|) / v_i, exactly.
#include "reference.hpp"

#include <ponyx/online.hpp>
#include <ponyx/solve.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ponyx::test {
namespace {

// The exact path with every defining polynomial (the library default is none).
const Solve_options all_values = describing(Algebraic_output::all);

TEST(Online, PaperExample42AndItsRatio) {
  // docs/math.md §5: T_on = 1 + √2, T_opt = 3 − √2, ratio (5 + 4√2)/7.
  const Instance in = bundled_instance("example-4-2");
  const Rational r2 = in.robots[1].position.x;  // √2 to 30 digits
  Result on = solve(in, Method::online, all_values);
  // √2 is truncated in the input, so |KS| + |SD| = r2 + 1 exactly, and it beats
  // the slow robot's 1/(r2 − 1) by about 1e-33: decided exactly.
  EXPECT_EQ(on.chain, (std::vector<std::string>{"fast"}));
  EXPECT_TRUE(on.delivery_time.exact);
  EXPECT_EQ(on.delivery_time.lower, r2 + 1);
  Result opt = solve(in, Method::two_robot, all_values);
  Real ratio_lo = R(on.delivery_time.lower) / R(opt.delivery_time.upper);
  Real ratio_hi = R(on.delivery_time.upper) / R(opt.delivery_time.lower);
  Real sup = (5 + 4 * sqrt(Real(2))) / 7;
  EXPECT_LT(abs(ratio_lo - sup), 1e-18);
  EXPECT_LT(abs(ratio_hi - sup), 1e-18);
}

TEST(Online, AgreesWithDirectEvaluation) {
  std::mt19937_64 g(7);
  auto rnd = [&](long lo, long hi) { return random_rational(g, lo, hi, 100); };
  for (int t = 0; t < 100; ++t) {
    Instance in{{rnd(-500, 500), rnd(-500, 500)}, {rnd(-500, 500), rnd(-500, 500)}, {}};
    std::size_t n = 1 + g() % 12;
    for (std::size_t i = 0; i < n; ++i)
      in.robots.push_back({"r" + std::to_string(i), {rnd(-900, 900), rnd(-900, 900)}, rnd(1, 900)});
    for (auto& r : in.robots) r.speed.canonicalize();
    Result on = solve(in, Method::online, all_values);
    Real best = -1;
    for (const Robot& r : in.robots) {
      Real Ti = (sqrt(R(squared_distance(r.position, in.source))) +
                 sqrt(R(squared_distance(in.source, in.destination)))) / R(r.speed);
      if (best < 0 || Ti < best) best = Ti;
    }
    EXPECT_LE(R(on.delivery_time.lower) - 1e-50, best);
    EXPECT_GE(R(on.delivery_time.upper) + 1e-50, best);
    ASSERT_EQ(on.chain.size(), 1u);
    if (in.robots.size() == 2) {  // online can never beat the optimum
      Result opt = solve(in, Method::two_robot, all_values);
      EXPECT_GE(on.delivery_time.upper, opt.delivery_time.lower);
    }
  }
}

TEST(Online, ExactTieGoesToTheFirstRobot) {
  // a: (5 + 5)/1 = 10; b: (10 + 5)/(3/2) = 10: an exact tie.
  Instance in{{0, 0}, {3, 4}, {{"a", {0, 5}, 1}, {"b", {-6, 8}, Rational(3, 2)}}};
  Result on = solve(in, Method::online, all_values);
  EXPECT_EQ(on.chain, (std::vector<std::string>{"a"}));
  EXPECT_EQ(on.delivery_time.lower, 10);
}

TEST(Online, HundredThousandRobots) {
  Instance in{{0, 0}, {10, 0}, {}};
  for (int i = 0; i < 100000; ++i)
    in.robots.push_back({"r" + std::to_string(i), {Rational(i % 1000, 7), Rational(i / 1000, 3)},
                         Rational(1 + i % 13, 5)});
  Result on = solve(in, Method::online, all_values);
  ASSERT_EQ(on.chain.size(), 1u);
  EXPECT_TRUE(on.delivery_time.relative_width_at_most(64) || on.delivery_time.exact);
}

TEST(Results, GuaranteeSaysWhatDeliveryTimeEncloses) {
  const Instance in = bundled_instance("example-4-2");
  EXPECT_EQ(solve(in, Method::two_robot).guarantee, Guarantee::optimal);
  EXPECT_EQ(solve(in, Method::exact).guarantee, Guarantee::optimal);
  const Result on = solve(in, Method::online);
  EXPECT_EQ(on.guarantee, Guarantee::algorithm_value);
  EXPECT_TRUE(on.certified);
  Solve_options coarse;
  coarse.grid.epsilon_prime = Rational(1, 2);
  const Result grid = solve(in, Method::grid, coarse);
  EXPECT_EQ(grid.guarantee, Guarantee::approximation);
  EXPECT_FALSE(grid.certified);
  EXPECT_FALSE(grid.guarantee_bound.empty());
  EXPECT_STREQ(to_string(Guarantee::algorithm_value), "algorithm-value");
}

}  // namespace
}  // namespace ponyx::test
