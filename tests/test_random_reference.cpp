// SPDX-License-Identifier: LGPL-3.0-or-later
// Enclosure soundness and accuracy against the independent MPFR reference
// (tests/reference.hpp) on random instances with a fixed seed, a = 0 and a > 0.
#include "reference.hpp"

#include <ponyx/two_robot.hpp>

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace ponyx::test {
namespace {

Two_robot_configuration random_configuration(std::mt19937_64& g, bool at_source) {
  Two_robot_configuration c;
  c.S = {random_rational(g, -5000, 5000, 1000), random_rational(g, -5000, 5000, 1000)};
  c.D = {random_rational(g, -5000, 5000, 1000), random_rational(g, -5000, 5000, 1000)};
  c.K = {random_rational(g, -5000, 5000, 1000), random_rational(g, -5000, 5000, 1000)};
  // a > 0: L near S (at a random scale), so every case occurs with a > 0 too.
  const long scale = 1 + static_cast<long>(g() % 4);
  c.L = at_source ? c.S
                  : Point_2{c.S.x + random_rational(g, -500 * scale, 500 * scale, 1000),
                            c.S.y + random_rational(g, -500 * scale, 500 * scale, 1000)};
  c.slow_speed = random_rational(g, 1, 400, 100);
  c.fast_speed = c.slow_speed * random_rational(g, 1010, 6000, 1000);
  c.slow_id = "slow";
  c.fast_id = "fast";
  return c;
}

// The reference is accurate to far better than 1e-40 relative; allow that.
void expect_encloses(const Certified_number& c, const Real& x, const char* what) {
  Real tol = 1e-40 * (1 + abs(x));
  EXPECT_LE(R(c.lower) - tol, x) << what;
  EXPECT_GE(R(c.upper) + tol, x) << what;
}

// An algebraic description is checked independently of the solver's own
// Descartes test: P changes sign between the ends of the isolating interval
// (so it has a root there), and that interval lies within the enclosure.
int described = 0;
void expect_valid_description(const Certified_number& c, const char* what) {
  if (!c.algebraic) return;
  ++described;
  const auto& a = *c.algebraic;
  auto eval = [&](const Rational& x) {
    Rational acc = 0;
    for (auto it = a.coefficients.rbegin(); it != a.coefficients.rend(); ++it) acc = acc * x + Rational(*it);
    return acc;
  };
  EXPECT_LT(sgn(eval(a.lower)) * sgn(eval(a.upper)), 0) << what;
  EXPECT_LE(c.lower, a.lower) << what;
  EXPECT_GE(c.upper, a.upper) << what;
}

TEST(RandomReference, EnclosuresContainIndependentValues) {
  std::mt19937_64 g(20261213);
  std::map<std::string, int> seen;
  int points_checked = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    Two_robot_configuration c = random_configuration(g, i % 2 == 0);
    SCOPED_TRACE("instance " + std::to_string(i));
    Solve_options options;  // every 8th with all polynomials (resultants: slower)
    options.algebraic = i % 8 == 0 ? Algebraic_output::all : Algebraic_output::parameter;
    Result r = solve_two_robot(c, options);
    expect_valid_description(r.delivery_time, "T");
    if (r.parameter) expect_valid_description(*r.parameter, "parameter");
    for (const Handover& h : r.handovers) {
      expect_valid_description(h.time, "t");
      expect_valid_description(h.x, "x");
      expect_valid_description(h.y, "y");
    }
    Reference ref = reference_two_robot(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed, 2048);
    seen[r.case_label + (c.L == c.S ? " a=0" : " a>0")]++;
    expect_encloses(r.delivery_time, ref.T, "delivery time");
    EXPECT_TRUE(r.delivery_time.relative_width_at_most(64));
    // 12 significant digits (in fact ~19): the printed value agrees.
    EXPECT_NEAR(r.delivery_time.value, static_cast<double>(ref.T), 1e-12 * static_cast<double>(ref.T));
    // Case labels are consistent with the independent values.
    if (r.case_label == "fast-solo") {
      EXPECT_LT(abs(ref.T - ref.T_fast), 1e-40);
    }
    if (r.case_label == "slow-solo") {
      EXPECT_LT(abs(ref.T - ref.T_slow), 1e-40);
    }
    if (r.case_label == "straight" || r.case_label == "tangent") {
      ASSERT_TRUE(ref.T_hand.has_value());
      EXPECT_LT(ref.T, ref.T_fast);
      EXPECT_LT(ref.T, ref.T_slow);
      Real kd = sqrt(R(squared_distance(c.K, c.D))) / R(c.fast_speed);
      if (r.case_label == "straight") {
        EXPECT_LT(abs(ref.T - kd), 1e-40);
      }
      if (r.case_label == "tangent") {
        EXPECT_GT(ref.T, kd);
      }
      ASSERT_EQ(r.handovers.size(), 1u);
      const Handover& h = r.handovers[0];
      // The handover point is a meeting point: both arrive at h.time.
      Real mx = R(h.x.lower), my = R(h.y.lower);
      Real slow_t = (sqrt(R(squared_distance(c.L, c.S))) +
                     sqrt((mx - R(c.S.x)) * (mx - R(c.S.x)) + (my - R(c.S.y)) * (my - R(c.S.y)))) /
                    R(c.slow_speed);
      Real fast_t = sqrt((mx - R(c.K.x)) * (mx - R(c.K.x)) + (my - R(c.K.y)) * (my - R(c.K.y))) /
                    R(c.fast_speed);
      EXPECT_NEAR(static_cast<double>(slow_t), h.time.value, 1e-12 * (1 + h.time.value));
      EXPECT_NEAR(static_cast<double>(fast_t), h.time.value, 1e-12 * (1 + h.time.value));
      if (r.case_label == "tangent" && ref.second_best_gap > 1e-6) {
        expect_encloses(h.x, ref.Mx, "handover x");
        expect_encloses(h.y, ref.My, "handover y");
        ++points_checked;
      }
    }
  }
  for (auto& [k, v] : seen) std::cout << "  " << k << ": " << v << "\n";
  std::cout << "  handover points checked against the reference: " << points_checked << "\n";
  std::cout << "  algebraic descriptions checked: " << described << "\n";
  EXPECT_GT(described, 400);
  for (const char* k : {"fast-solo a>0", "slow-solo a=0", "slow-solo a>0", "straight a=0",
                        "straight a>0", "tangent a=0", "tangent a>0"})
    EXPECT_GT(seen[k], 0) << "no random instance of case " << k;
}

// The filtered fast path (enclosures only: Algebraic_output::none)
// against the same independent reference: interval Newton on f' and the
// branch and bound share no code with the exact path's polynomials.
TEST(RandomReference, FastPathEnclosuresContainIndependentValues) {
  std::mt19937_64 g(20261214);
  int tangent = 0, fast = 0, points_checked = 0, straight = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    Two_robot_configuration c = random_configuration(g, i % 2 == 0);
    SCOPED_TRACE("instance " + std::to_string(i));
    Solve_options options{};
    options.statistics = true;
    Result r = solve_two_robot(c, options);
    Reference ref = reference_two_robot(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed, 2048);
    expect_encloses(r.delivery_time, ref.T, "delivery time");
    EXPECT_TRUE(r.delivery_time.relative_width_at_most(64));
    if (r.case_label == "straight") {  // λ, M and t from balls: against MPFI
      ++straight;
      const Result mp = solve_two_robot(c, describing(Algebraic_output::parameter));
      ASSERT_EQ(r.handovers.size(), 1u);
      ASSERT_EQ(mp.handovers.size(), 1u);
      auto meet = [](const Certified_number& a, const Certified_number& b) {
        return !(a.upper < b.lower || b.upper < a.lower);
      };
      EXPECT_TRUE(meet(*r.parameter, *mp.parameter));
      EXPECT_TRUE(meet(r.handovers[0].x, mp.handovers[0].x));
      EXPECT_TRUE(meet(r.handovers[0].y, mp.handovers[0].y));
      EXPECT_TRUE(meet(r.handovers[0].time, mp.handovers[0].time));
      for (const Certified_number* x : {&*r.parameter, &r.handovers[0].x, &r.handovers[0].y,
                                        &r.handovers[0].time})
        EXPECT_TRUE(x->relative_width_at_most(64) || x->exact || abs(R(x->lower)) < 1e-15);
    }
    if (r.case_label != "tangent") continue;
    ++tangent;
    std::size_t fallbacks = 1;
    for (const auto& [name, count] : r.statistics)
      if (name == "exact_fallbacks") fallbacks = count;
    if (fallbacks == 0) ++fast;
    ASSERT_EQ(r.handovers.size(), 1u);
    for (const Certified_number* x : {&r.handovers[0].x, &r.handovers[0].y, &r.handovers[0].time})
      EXPECT_TRUE(x->relative_width_at_most(64) || abs(R(x->lower)) < 1e-15);
    if (ref.second_best_gap > 1e-6) {
      expect_encloses(r.handovers[0].x, ref.Mx, "handover x");
      expect_encloses(r.handovers[0].y, ref.My, "handover y");
      ++points_checked;
    }
  }
  std::cout << "  tangent instances: " << tangent << ", by the fast path: " << fast
            << ", handover points checked: " << points_checked << ", straight: " << straight
            << "\n";
  EXPECT_GT(tangent, 100);
  EXPECT_GT(straight, 5);
  EXPECT_GE(fast, tangent * 95 / 100);  // on random instances the exact kernel is rare
}

}  // namespace
}  // namespace ponyx::test
