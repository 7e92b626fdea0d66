// SPDX-License-Identifier: LGPL-3.0-or-later
// Competitive ratios (docs/math.md §5, paper Theorem 4.1) and the worst-case search.
#include "reference.hpp"

#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ponyx::test {
namespace {

const Real sup = (5 + 4 * sqrt(Real(2))) / 7;  // Theorem 4.1

TEST(Ratio, Example42AttainsTheSupremum) {
  Ratio_result r = competitive_ratio(bundled_instance("example-4-2"));
  EXPECT_LT(abs(R(r.ratio.lower) - sup), 1e-18);  // up to the rounding of sqrt 2 in the input
  EXPECT_LT(abs(R(r.ratio.upper) - sup), 1e-18);
  EXPECT_TRUE(r.ratio.relative_width_at_most(64));
}

TEST(Ratio, Theorem41NeverExceededOnRandomInstances) {
  std::mt19937_64 g(41);
  auto rnd = [&](long lo, long hi) { return random_rational(g, lo, hi, 100); };
  Real worst = 0;
  for (int i = 0; i < 300; ++i) {
    Point_2 S{rnd(-300, 300), rnd(-300, 300)};
    Point_2 L = i % 2 ? S : Point_2{rnd(-300, 300), rnd(-300, 300)};
    Instance in{S, {rnd(-300, 300), rnd(-300, 300)},
                {{"a", L, rnd(10, 200)}, {"b", {rnd(-300, 300), rnd(-300, 300)}, rnd(10, 600)}}};
    if (in.source == in.destination) continue;
    Ratio_result r = competitive_ratio(in, Solve_options{});
    EXPECT_LE(R(r.ratio.lower), sup);   // a certified violation would show here
    EXPECT_GE(R(r.ratio.upper), Real(1));  // online is never better than optimal
    if (R(r.ratio.lower) > worst) worst = R(r.ratio.lower);
  }
  std::cout << "  worst random ratio: " << static_cast<double>(worst) << "\n";
}

TEST(Ratio, WorstCaseSearchApproachesButNeverExceeds) {
  Worst_case_options o;
  o.trials = 2;
  o.evaluations = 80;
  o.seed = 3;
  Worst_case_result w = worst_case_search(o);
  EXPECT_LE(R(w.ratio.ratio.lower), sup);
  EXPECT_GT(w.ratio.ratio.value, 1.45);
  // The reported instance reproduces its ratio.
  Ratio_result again = competitive_ratio(w.instance);
  EXPECT_EQ(again.ratio.lower, w.ratio.ratio.lower);
  o.robots = 9;
  EXPECT_THROW(worst_case_search(o), Input_error);
  o.robots = 1;
  EXPECT_THROW(worst_case_search(o), Input_error);
  // Three robots: T_opt from the exact n-robot solver; Theorem 4.3 says < 2.
  o.robots = 3;
  o.trials = 1;
  o.evaluations = 30;
  Worst_case_result w3 = worst_case_search(o);
  EXPECT_EQ(w3.instance.robots.size(), 3u);
  EXPECT_LT(w3.ratio.ratio.upper, 2);
  EXPECT_GT(w3.ratio.ratio.value, 1.0);
}

TEST(Ratio, EverySearchIsDeterministicForASeed) {
  for (Search_algorithm a : {Search_algorithm::multistart, Search_algorithm::crs2, Search_algorithm::isres,
                             Search_algorithm::mlsl}) {
    Worst_case_options o;
    o.robots = 3;
    o.trials = 2;
    o.evaluations = 25;
    o.seed = 11;
    o.algorithm = a;
    Worst_case_result x = worst_case_search(o), y = worst_case_search(o);
    EXPECT_EQ(to_json(x.instance), to_json(y.instance)) << to_string(a);
    EXPECT_EQ(x.convergence, y.convergence) << to_string(a);
    EXPECT_EQ(x.ratio.ratio.lower, y.ratio.ratio.lower) << to_string(a);
    // The convergence trace only climbs, and its last value is the reported instance's
    // (before the 15-digit rounding: within 1e-9).
    for (std::size_t i = 1; i < x.convergence.size(); ++i) {
      EXPECT_GT(x.convergence[i].first, x.convergence[i - 1].first);
      EXPECT_GT(x.convergence[i].second, x.convergence[i - 1].second);
    }
    ASSERT_FALSE(x.convergence.empty());
    EXPECT_NEAR(x.convergence.back().second, x.ratio.ratio.value, 1e-9) << to_string(a);
    EXPECT_LE(x.convergence.back().first, x.evaluations);
  }
}

TEST(Ratio, RelayFamilyStartBeginsAtTheFamily) {
  // Run 0 evaluates the relay family's instance first (docs/math.md §5.1),
  // also where BOBYQA would move a start near a bound (n = 6: robot 0 at
  // a = 0, log v_1 = 0.25): the first point of the trace is its ratio.
  for (std::size_t n : {3u, 6u}) {
    Worst_case_options o;
    o.robots = n;
    o.trials = 1;
    o.evaluations = 2;
    o.start = Search_start::relay_family;
    Worst_case_result w = worst_case_search(o);
    ASSERT_FALSE(w.convergence.empty());
    EXPECT_EQ(w.convergence.front().first, 1u);
    const Rational family = optimise_relay_family(n).ratio_lower;
    EXPECT_NEAR(w.convergence.front().second, family.get_d(), 1e-7) << n;
    EXPECT_GE(w.ratio.ratio.upper, family - Rational(1, 10000000)) << n;
    EXPECT_LT(w.ratio.ratio.upper, 2);
  }
}

TEST(Ratio, UndefinedWhenSourceIsDestination) {
  Instance in{{1, 1}, {1, 1}, {{"a", {0, 0}, 1}, {"b", {2, 2}, 2}}};
  EXPECT_THROW(competitive_ratio(in), Input_error);
}

}  // namespace
}  // namespace ponyx::test
