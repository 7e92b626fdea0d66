// SPDX-License-Identifier: LGPL-3.0-or-later
// The relay family (docs/math.md §5.1): bad instances for the online
// algorithm with n robots, checked against the exact solver, the paper's
// two-robot supremum and a replay of the schedule.
#include "reference.hpp"

#include <ponyx/error.hpp>
#include <ponyx/online.hpp>
#include <ponyx/lab/ratio.hpp>
#include <ponyx/lab/relay_family.hpp>
#include <ponyx/solve.hpp>

#include "fixtures.hpp"

#include <gtest/gtest.h>

namespace ponyx::test {
namespace {

TEST(RelayFamily, TwoRobotsGiveTheorem41sSupremum) {
  // Paper Theorem 4.1 / Example 4.2: the two-robot supremum (5 + 4√2)/7,
  // attained at v = 1 + √2; the family's optimum must approach it from below.
  const Real sup = (5 + 4 * sqrt(Real(2))) / 7;
  Relay_family_result r = optimise_relay_family(2);
  ASSERT_EQ(r.speeds.size(), 2u);
  EXPECT_LE(R(r.ratio_lower), sup);
  EXPECT_LT(sup - R(r.ratio_lower), 1e-12);
  EXPECT_LT(abs(R(r.speeds[1]) - (1 + sqrt(Real(2)))), 1e-5);
  // The paper's closed form for this geometry: (v^2 + v) / (v^2 - v + 2).
  const Rational& v = r.speeds[1];
  EXPECT_EQ(r.ratio_lower, (v * v + v) / (v * v - v + 2));
}

TEST(RelayFamily, EveryRobotAloneNeedsTimeOne) {
  Relay_family_result r = optimise_relay_family(5);
  Result on = solve_online(r.instance, Solve_options{});
  EXPECT_EQ(on.delivery_time.lower, 1);
  EXPECT_EQ(on.delivery_time.upper, 1);
}

TEST(RelayFamily, ScheduleReplays) {
  // Each handover: robot i, walking towards S from v_i - 1, is at x at time
  // t, and the carrier covered x - x_prev at its speed since t_prev.
  for (std::size_t n : {3u, 8u, 20u}) {
    Relay_family_result r = optimise_relay_family(n);
    const Relay_schedule& s = r.schedule;
    ASSERT_EQ(s.carriers, n) << "every robot carries in the optimised family";
    Rational t_prev = 0, x_prev = 0;
    for (std::size_t i = 1; i < s.carriers; ++i) {
      const Rational& t = s.handover_time[i - 1];
      const Rational& x = s.handover_x[i - 1];
      EXPECT_EQ((r.speeds[i] - 1) - r.speeds[i] * t, x) << "robot " << i;
      EXPECT_EQ(x - x_prev, r.speeds[i - 1] * (t - t_prev)) << "carrier " << i - 1;
      EXPECT_GT(t, t_prev);
      EXPECT_LT(x, 1);
      t_prev = t;
      x_prev = x;
    }
    EXPECT_EQ(s.time, t_prev + (1 - x_prev) / r.speeds[s.carriers - 1]);
  }
}

TEST(RelayFamily, RelayIsTheExactOptimum) {
  // The exact n-robot solver (branch and bound over all chains and meeting
  // points in the plane) finds nothing faster than the backward relay: its
  // certified T_opt encloses the relay's rational time, so 1 / time is the
  // instance's ratio, not only a bound.
  for (std::size_t n = 3; n <= 6; ++n) {
    Relay_family_result r = optimise_relay_family(n);
    Ratio_result rr = competitive_ratio(r.instance);
    EXPECT_LE(rr.optimum.delivery_time.lower, r.schedule.time) << n;
    EXPECT_GE(rr.optimum.delivery_time.upper, r.schedule.time) << n;
    EXPECT_LE(rr.ratio.lower, r.ratio_lower) << n;
    EXPECT_GE(rr.ratio.upper, r.ratio_lower) << n;
    EXPECT_EQ(rr.optimum.chain.size(), n) << n;
  }
}

TEST(RelayFamily, GrowsTowardsTwo) {
  // Theorem 4.3: every ratio is < 2. The family's increases with n and its
  // gap to 2 shrinks like 1/n (docs/math.md §5.1).
  EXPECT_EQ(optimise_relay_family(1).ratio_lower, 1);
  Rational previous = 1;
  for (std::size_t n = 2; n <= 32; ++n) {
    Relay_family_result r = optimise_relay_family(n);
    EXPECT_GT(r.ratio_lower, previous) << n;
    EXPECT_LT(r.ratio_lower, 2) << n;
    // docs/math.md §5.1's table: 0.954 < n (2 - ratio) < 0.962.
    EXPECT_GT(r.ratio_lower, 2 - Rational(962, 1000) / n) << n;
    EXPECT_LT(r.ratio_lower, 2 - Rational(954, 1000) / n) << n;
    previous = r.ratio_lower;
  }
  EXPECT_GT(optimise_relay_family(64).ratio_lower, Rational(198, 100));
}

TEST(RelayFamily, StoredInstancesAreTheOptimisersOutput) {
  // data/paper/online/relay-family-n<N>.json are written by this optimiser; it is
  // deterministic, so they must agree.
  for (std::size_t n : {2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u, 11u, 12u, 13u, 14u, 15u, 16u, 32u, 64u}) {
    Instance stored = parse_instance(data_file("paper/online/relay-family-n" + std::to_string(n) + ".json"));
    Relay_family_result r = optimise_relay_family(n);
    ASSERT_EQ(stored.robots.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(stored.robots[i].speed, r.instance.robots[i].speed) << n << " " << i;
      EXPECT_EQ(stored.robots[i].position, r.instance.robots[i].position) << n << " " << i;
    }
  }
}

TEST(RelayFamily, RefusesOtherSpeeds) {
  EXPECT_THROW(relay_family_instance({}), Input_error);
  EXPECT_THROW(relay_family_instance({Rational(2), Rational(3)}), Input_error);
  EXPECT_THROW(relay_family_instance({Rational(1), Rational(1)}), Input_error);
  EXPECT_THROW(relay_family_schedule({Rational(1), Rational(3), Rational(2)}), Input_error);
  EXPECT_THROW(optimise_relay_family(0), Input_error);
  EXPECT_THROW(optimise_relay_family(257), Input_error);
  EXPECT_THROW(optimise_relay_family(4, 3), Input_error);
}

}  // namespace
}  // namespace ponyx::test
