// SPDX-License-Identifier: LGPL-3.0-or-later
// The two-robot solver on reference instances, every case of docs/math.md §2 and
// the degenerate configurations. Reference values come from the paper
// (Example 4.2), docs/math.md §6 (an independent high-precision solver) and the
// MPFR brute force of tests/reference.hpp.
#include "reference.hpp"

#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/two_robot.hpp>
#include <ponyx/lab/validate.hpp>

#include "fixtures.hpp"
#include "solvers/two_robot_fast.hpp"

#include <gtest/gtest.h>

#include <cfenv>

#include <cmath>
#include <mpfr.h>
#include <random>

namespace ponyx::test {
namespace {

// The exact path with every defining polynomial (the library default is none).
const Solve_options all_values = describing(Algebraic_output::all);

Instance two(Point_2 S, Point_2 D, Point_2 p0, Rational v0, Point_2 p1, Rational v1) {
  return {S, D, {{"r0", p0, v0}, {"r1", p1, v1}}};
}

Point_2 P(const char* x, const char* y) { return {q(x), q(y)}; }

// T and the handover agree with the MPFR reference of tests/reference.hpp.
void expect_matches_reference(const Instance& in, const Result& r) {
  Two_robot_configuration c = make_two_robot_configuration(in);
  Reference ref = reference_two_robot(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed);
  Real tol = 1e-40 * (1 + ref.T);
  EXPECT_LE(R(r.delivery_time.lower) - tol, ref.T);
  EXPECT_GE(R(r.delivery_time.upper) + tol, ref.T);
  EXPECT_TRUE(r.delivery_time.relative_width_at_most(64) || r.delivery_time.exact);
}

TEST(TwoRobot, PaperExample42) {
  // Paper Example 4.2 / docs/math.md §5 with sqrt 2 to 30 digits:
  // T = 3 - sqrt 2, handover (sqrt 2 - 1, 0) at time 1, up to the input rounding.
  Instance in = bundled_instance("example-4-2");
  Solve_options o = all_values;
  o.bits = 200;
  Result r = solve(in, Method::two_robot, o);
  EXPECT_EQ(r.case_label, "tangent");  // KD misses the disk: the fast robot passes D
  EXPECT_EQ(r.chain, (std::vector<std::string>{"slow", "fast"}));
  Real T = 3 - sqrt(Real(2));
  EXPECT_LT(abs(R(r.delivery_time.lower) - T), 1e-29);
  EXPECT_LT(abs(R(r.delivery_time.upper) - T), 1e-29);
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_LT(abs(R(r.handovers[0].x.lower) - (sqrt(Real(2)) - 1)), 1e-29);
  EXPECT_TRUE(r.handovers[0].y.exact);
  EXPECT_EQ(r.handovers[0].y.lower, 0);
  // Here the handover time is exactly 1: s+ = u_s, t = s/u_s (proved: the
  // simplest rational of the isolating interval is a root).
  EXPECT_TRUE(r.handovers[0].time.exact);
  EXPECT_EQ(r.handovers[0].time.lower, 1);
  expect_matches_reference(in, r);
}

TEST(TwoRobot, MathSection6Oval) {
  // docs/math.md §6: case 3b on the oval, T = 6.720201407408..., M = (1.1509733, 0.5744729).
  Instance in = bundled_instance("math-6-oval");
  Result r = solve(in, Method::two_robot, all_values);
  EXPECT_EQ(r.case_label, "tangent");
  EXPECT_NEAR(r.delivery_time.value, 6.720201407408, 1e-12);
  EXPECT_NEAR(r.handovers[0].x.value, 1.1509733, 1e-7);
  EXPECT_NEAR(r.handovers[0].y.value, 0.5744729, 1e-7);
  ASSERT_TRUE(r.parameter.has_value());
  ASSERT_TRUE(r.parameter->algebraic.has_value());
  EXPECT_LE(r.parameter->algebraic->coefficients.size(), 25u);  // degree <= 24
  expect_matches_reference(in, r);
}

TEST(TwoRobot, EveryCase) {
  struct Case {
    const char* name;
    Instance in;
  };
  std::vector<Case> cases = {
      // item 1: the fast robot is at S already
      {"fast-solo", two(P("0", "0"), P("5", "0"), P("1", "1"), 1, P("0", "0"), 3)},
      // item 2: the fast robot is far away
      {"slow-solo", two(P("0", "0"), P("1", "0"), P("0", "0"), 1, P("100", "100"), 2)},
      // item 3a, a = 0: K beyond D, KD crosses the Apollonius disk
      {"straight", two(P("0", "0"), P("-3", "0.5"), P("0", "0"), 1, P("4", "0"), 3)},
      // item 3a, a > 0
      {"straight", two(P("0", "0"), P("-3", "0.5"), P("0.2", "0.1"), 1, P("4", "0"), 3)},
      // item 3b, a = 0
      {"tangent", two(P("0", "0"), P("3", "4"), P("0", "0"), 1, P("4", "-1"), 2)},
      // item 3b, a > 0
      {"tangent", two(P("0", "0"), P("3", "4"), P("-0.5", "0.25"), 1, P("4", "-1"), 2)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Result r = solve(c.in, Method::two_robot, all_values);
    EXPECT_EQ(r.case_label, c.name);
    expect_matches_reference(c.in, r);
    Two_robot_configuration cfg = make_two_robot_configuration(c.in);
    EXPECT_EQ(to_string(classify(cfg)), std::string(c.name));
  }
}

TEST(TwoRobot, Degenerate) {
  // S = D: time 0, nobody moves.
  {
    Result r = solve(two(P("1", "1"), P("1", "1"), P("5", "5"), 1, P("2", "2"), 2), Method::two_robot, all_values);
    EXPECT_EQ(r.case_label, "source-is-destination");
    EXPECT_TRUE(r.delivery_time.exact);
    EXPECT_EQ(r.delivery_time.lower, 0);
    EXPECT_TRUE(r.chain.empty());
  }
  // Equal speeds: the robot nearer to S carries alone: T = (|pS| + |SD|)/u.
  {
    Instance in = two(P("0", "0"), P("4", "0"), P("3", "4"), 2, P("0", "-1"), 2);
    Result r = solve(in, Method::two_robot, all_values);
    EXPECT_EQ(r.chain, (std::vector<std::string>{"r1"}));
    EXPECT_TRUE(r.delivery_time.exact);
    EXPECT_EQ(r.delivery_time.lower, Rational(5, 2));
    EXPECT_EQ(r.notes, (std::vector<std::string>{"equal_speeds"}));
  }
  // Both robots at one point: the fast one reaches S first.
  {
    Instance in = two(P("0", "0"), P("4", "3"), P("1", "1"), 1, P("1", "1"), 2);
    EXPECT_EQ(solve(in, Method::two_robot, all_values).case_label, "fast-solo");
  }
  std::vector<Instance> more = {
      // fast robot at D
      two(P("0", "0"), P("4", "3"), P("-1", "0"), 1, P("4", "3"), 3),
      // slow robot at D
      two(P("0", "0"), P("4", "3"), P("4", "3"), 1, P("9", "-2"), 3),
      // slow robot at S, fast robot at D
      two(P("0", "0"), P("4", "3"), P("0", "0"), 1, P("4", "3"), q("3/2")),
      // D on line SK beyond S, a = 0 and a > 0 (KD passes S: straight)
      two(P("0", "0"), P("-6", "0"), P("0", "0"), 1, P("3", "0"), 2),
      two(P("0", "0"), P("-6", "0"), P("0.5", "0"), 1, P("3", "0"), 2),
      // D on line SK beyond K, a > 0 off the line
      two(P("0", "0"), P("6", "0"), P("0", "0.5"), 1, P("3", "0"), 2),
      // D on line SK between S and K
      two(P("0", "0"), P("1", "0"), P("0", "-0.3"), 1, P("3", "0"), 2),
      // v close to 1
      two(P("0", "0"), P("10", "1"), P("0", "0"), 1, P("-3", "5"), q("1.000000001")),
      two(P("0", "0"), P("10", "1"), P("0.1", "0"), 1, P("-3", "5"), q("1.000000001")),
      // tiny and huge scales, and a large offset with small differences
      two(P("0", "0"), P("10e-9", "0"), P("-1e-9", "0"), 1, P("0", "5e-9"), 2),
      two(P("0", "0"), P("10e9", "0"), P("-1e9", "0"), 1, P("0", "5e9"), 2),
      two(P("1e9", "1e9"), P("1000000010", "1e9"), P("999999999", "1e9"), 1,
          P("1e9", "1000000005"), 2),
  };
  for (std::size_t i = 0; i < more.size(); ++i) {
    SCOPED_TRACE("degenerate instance " + std::to_string(i));
    Result r = solve(more[i], Method::two_robot, all_values);
    expect_matches_reference(more[i], r);
  }
  // D on line SK: KD through S is straight; otherwise the optimum is the
  // oval's vertex on the line (F is symmetric about SK; the reported y is an
  // exact 0, not an enclosure around it).
  EXPECT_EQ(solve(more[3], Method::two_robot, all_values).case_label, "straight");
  for (std::size_t i : {5u, 6u}) {
    Result r = solve(more[i], Method::two_robot, all_values);
    EXPECT_EQ(r.case_label, "tangent");
    EXPECT_TRUE(r.handovers[0].y.exact);
    EXPECT_EQ(r.handovers[0].y.lower, 0);
    EXPECT_TRUE(r.notes.empty());  // no mirror pair: the optimum is on the line
  }
}

// solve_two_robot of an instance (the robots' roles read by reference) and
// of its configuration (make_two_robot_configuration's copy) give the same
// result, for either order of the robots and for equal speeds (the robot
// nearer to S is the fast one; at equal distances, the second).
TEST(TwoRobot, InstanceAndConfigurationAgree) {
  std::mt19937_64 g(41);
  auto coordinate = [&] {
    Rational x(static_cast<long>(g() % 2001) - 1000, 100);
    x.canonicalize();
    return x;
  };
  for (int i = 0; i < 300; ++i) {
    const Point_2 S{coordinate(), coordinate()}, D{coordinate(), coordinate()};
    Point_2 p0{coordinate(), coordinate()}, p1{coordinate(), coordinate()};
    if (i % 10 == 0) p1 = {S.x + (p0.y - S.y), S.y - (p0.x - S.x)};  // equidistant from S
    const Rational v0(1 + static_cast<long>(g() % 5));
    Rational v1 = i % 3 == 0 ? v0 : Rational(1 + static_cast<long>(g() % 5), 2);
    v1.canonicalize();
    for (const Instance& in : {two(S, D, p0, v0, p1, v1), two(S, D, p1, v1, p0, v0)}) {
      const Solve_options o{};
      EXPECT_EQ(to_json(solve_two_robot(in, o)),
                to_json(solve_two_robot(make_two_robot_configuration(in), o)))
          << to_json(in);
    }
  }
}

TEST(TwoRobot, ScaleAndTranslationInvariance) {
  // T(lambda * I) = lambda * T(I) and T(I + t) = T(I): the enclosures must overlap.
  Result base = solve(bundled_instance("math-6-oval"), Method::two_robot, all_values);
  for (const char* lam : {"1e-9", "1e9"}) {
    Rational l = q(lam);
    Instance in = two(P("0", "0"), {10 * l, 0}, {-l, 0}, 1, {0, 5 * l}, 2);
    Result r = solve(in, Method::two_robot, all_values);
    EXPECT_LE(r.delivery_time.lower, base.delivery_time.upper * l);
    EXPECT_GE(r.delivery_time.upper, base.delivery_time.lower * l);
    EXPECT_TRUE(r.delivery_time.relative_width_at_most(64));
  }
  Rational t = q("123456789.123456789");
  Instance shifted = two({t, t}, {t + 10, t}, {t - 1, t}, 1, {t, t + 5}, 2);
  Result r = solve(shifted, Method::two_robot, all_values);
  EXPECT_LE(r.delivery_time.lower, base.delivery_time.upper);
  EXPECT_GE(r.delivery_time.upper, base.delivery_time.lower);
  EXPECT_LE(r.handovers[0].x.lower, base.handovers[0].x.upper + t);
  EXPECT_GE(r.handovers[0].x.upper, base.handovers[0].x.lower + t);
}

// Scales far beyond double (the input allows exponents to +-1000): the
// enclosures keep their relative width 2^-64. Root refinement was absolute
// (width 2^-prec), which at 1e-950 left T 12 % wide at the precision cap.
TEST(TwoRobot, ExtremeScalesKeepTheirRelativeWidth) {
  const Instance paper = parse_instance(data_file("paper/m_cases-right.json"));  // tangent, a = 0
  const Result base = solve(paper, Method::two_robot, Solve_options{});
  for (const char* lam : {"1e-1000", "1e-950", "1e-400", "1e1000"}) {
    const Rational l = q(lam);
    Instance in = paper;
    for (Point_2* p : {&in.source, &in.destination}) *p = {p->x * l, p->y * l};
    for (Robot& rb : in.robots) rb.position = {rb.position.x * l, rb.position.y * l};
    // The exact path's polynomials once (their coefficients grow with the scale's digits).
    const bool exact_path = std::string(lam) == "1e-950";
    for (const Solve_options& o : exact_path ? std::vector<Solve_options>{Solve_options{}, all_values}
                                             : std::vector<Solve_options>{Solve_options{}}) {
      const Result r = solve(in, Method::two_robot, o);
      EXPECT_EQ(r.case_label, base.case_label) << lam;
      EXPECT_TRUE(r.delivery_time.relative_width_at_most(64)) << lam;
      EXPECT_LE(r.delivery_time.lower, base.delivery_time.upper * l) << lam;
      EXPECT_GE(r.delivery_time.upper, base.delivery_time.lower * l) << lam;
      ASSERT_EQ(r.handovers.size(), 1u);
      EXPECT_TRUE(r.handovers[0].x.relative_width_at_most(64)) << lam;
      EXPECT_LE(r.handovers[0].y.lower, base.handovers[0].y.upper * l) << lam;
      EXPECT_GE(r.handovers[0].y.upper, base.handovers[0].y.lower * l) << lam;
    }
  }
}

TEST(TwoRobot, BitsOption) {
  Instance in = bundled_instance("math-6-oval");
  for (int bits : {8, 64, 200, 1000}) {
    Solve_options o = all_values;
    o.bits = bits;
    Result r = solve(in, Method::two_robot, o);
    EXPECT_TRUE(r.delivery_time.relative_width_at_most(bits));
    EXPECT_TRUE(r.handovers[0].x.relative_width_at_most(bits));
    EXPECT_TRUE(r.handovers[0].time.relative_width_at_most(bits));
  }
}

TEST(Predicates, ApolloniusCircle) {
  // Lemma 2.2: |PK|² − v²|PS|² = (1 − v²)(|PC|² − R²) for every P (check at rational points).
  Point_2 S = P("0.5", "-1"), K = P("3", "2.25");
  Rational v = q("7/3");
  Apollonius_circle_2 c = apollonius_circle(S, K, v);
  for (Point_2 X : {P("0", "0"), P("1", "7"), P("-3.5", "2"), P("100", "-0.001")}) {
    Rational lhs = squared_distance(X, K) - v * v * squared_distance(X, S);
    Rational rhs = (1 - v * v) * (squared_distance(X, c.center) - c.squared_radius);
    EXPECT_EQ(lhs, rhs);
  }
}

TEST(Predicates, ArrivalAndRegionF) {
  Two_robot_configuration c{P("0", "0"), P("10", "0"), P("0", "0"), P("3", "0"), 1, 2, "s", "f"};
  // M = (1, 0): |KM| = 2 = v |SM|: an exact tie, decided exactly.
  EXPECT_EQ(compare_arrival(c, P("1", "0")), Sign::zero);
  EXPECT_EQ(compare_arrival(c, P("0.5", "0")), Sign::negative);  // the message arrives first
  EXPECT_EQ(compare_arrival(c, P("2", "0")), Sign::positive);
  EXPECT_TRUE(has_on_region_F(c, c.S));
  EXPECT_FALSE(has_on_region_F(c, c.K));
  EXPECT_FALSE(has_on_region_F(c, c.D));
}

TEST(Predicates, CaseBoundaryExactVersusDouble) {
  // |KS| = 3 |LS| exactly (K = 3 L) and v = 3: the fast robot reaches S exactly
  // when the slow one does, so docs/math.md §2 item 1 (<=) applies: fast-solo.
  Two_robot_configuration c{P("0", "0"), P("5", "5"), P("0.2", "0.7"), P("0.6", "2.1"), 1, 3, "s", "f"};
  EXPECT_TRUE(fast_solo_is_optimal(c));
  EXPECT_EQ(classify(c), Two_robot_case::fast_solo);
  // Plain double arithmetic gets this boundary wrong.
  volatile double lx = 0.2, ly = 0.7, kx = 0.6, ky = 2.1, v = 3;
  bool double_says_fast_solo = std::sqrt(kx * kx + ky * ky) / v <= std::sqrt(lx * lx + ly * ly);
  EXPECT_FALSE(double_says_fast_solo);
  // Just inside the other side, exactly: K moved by 1e-30.
  Two_robot_configuration d = c;
  d.K.y += q("1e-30");
  EXPECT_FALSE(fast_solo_is_optimal(d));
}

TEST(Predicates, SegmentTangentToDisk) {
  // a = 0, S = 0, K = (4, 0), v = 5/3: Apollonius circle C = (-9/4, 0),
  // R = 15/4 (Lemma 2.2); the tangent from K touches it at (0, 3) (sin beta =
  // 1/v = 3/5, cos beta = 4/5, tangent length 5). D = (-4, 6) lies on it.
  Two_robot_configuration c{P("0", "0"), P("-4", "6"), P("0", "0"), P("4", "0"), 1, q("5/3"), "s", "f"};
  Apollonius_circle_2 circle = apollonius_circle(c.S, c.K, c.v());
  EXPECT_EQ(circle.center, P("-9/4", "0"));
  EXPECT_EQ(circle.squared_radius, q("225/16"));
  EXPECT_EQ(compare_arrival(c, P("0", "3")), Sign::zero);  // the tangency point: an exact tie
  EXPECT_TRUE(segment_KD_meets_region_F(c));      // touches F in one point: 3a
  Result r = solve_two_robot(c, all_values);
  EXPECT_EQ(r.case_label, "straight");
  EXPECT_EQ(r.delivery_time.lower, 6);  // |KD| / u_f = 10 / (5/3)
  EXPECT_TRUE(r.delivery_time.exact);
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_TRUE(r.handovers[0].x.exact);
  EXPECT_TRUE(r.handovers[0].y.exact);
  EXPECT_EQ(r.handovers[0].x.lower, 0);
  EXPECT_EQ(r.handovers[0].y.lower, 3);
  // D moved by 1e-25 away from the circle: KD misses F, case 3b, T > 6;
  // moved towards it: two crossings, 3a, T = |KD'| / u_f.
  Two_robot_configuration miss = c, cross = c;
  miss.D.y += q("1e-25");
  cross.D.y -= q("1e-25");
  EXPECT_FALSE(segment_KD_meets_region_F(miss));
  EXPECT_EQ(classify(miss), Two_robot_case::tangent);
  EXPECT_TRUE(segment_KD_meets_region_F(cross));
  EXPECT_EQ(classify(cross), Two_robot_case::straight);
  Result rm = solve_two_robot(miss, all_values);
  Reference ref = reference_two_robot(miss.S, miss.D, miss.L, miss.K, miss.slow_speed, miss.fast_speed);
  EXPECT_LE(R(rm.delivery_time.lower) - 1e-40, ref.T);
  EXPECT_GE(R(rm.delivery_time.upper) + 1e-40, ref.T);
}

// ---- the filtered fast path ----------------------------------------------

std::size_t statistic(const Result& r, const std::string& name) {
  for (const auto& [key, count] : r.statistics)
    if (key == name) return count;
  ADD_FAILURE() << "no statistic " << name;
  return 0;
}

bool overlap(const Certified_number& a, const Certified_number& b) {
  return a.lower <= b.upper && b.lower <= a.upper;
}

TEST(FastPath, MathSection6AndBits) {
  // docs/math.md §6 through the fast path (enclosures only), at several widths.
  Instance in = bundled_instance("math-6-oval");
  // 4000 bits: more than 1000 decimal digits (the enclosures once went
  // through the input parser's literal-length limit and came back as 0).
  for (int bits : {8, 64, 200, 1000, 4000}) {
    Solve_options o;
    o.bits = bits;
    o.statistics = true;
    Result r = solve(in, Method::two_robot, o);
    EXPECT_EQ(r.case_label, "tangent");
    EXPECT_EQ(statistic(r, "exact_fallbacks"), 0u) << bits;
    EXPECT_GT(statistic(r, "filter_evaluations"), 0u);
    const double tol = bits >= 64 ? 1e-12 : 0.1;  // 8 bits: the value is the enclosure's middle
    EXPECT_NEAR(r.delivery_time.value, 6.720201407408, tol);
    EXPECT_NEAR(r.handovers[0].x.value, 1.1509733, std::max(tol, 1e-7));
    EXPECT_NEAR(r.handovers[0].y.value, 0.5744729, std::max(tol, 1e-7));
    EXPECT_FALSE(r.parameter->algebraic.has_value());
    for (const Certified_number* x : {&r.delivery_time, &*r.parameter, &r.handovers[0].x,
                                      &r.handovers[0].y, &r.handovers[0].time})
      EXPECT_TRUE(x->relative_width_at_most(bits)) << bits;
    if (bits >= 64) expect_matches_reference(in, r);
  }
}

TEST(Certified, FromBoundsAtThousandsOfDigits) {
  // 1/3 ± 2^-6000 rounded outward to decimals for 5000 bits (1510 digits).
  Rational third(1, 3), eps(1);
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), 6000);
  Certified_number c = Certified_number::from_bounds(third - eps, third + eps, 5000);
  EXPECT_LE(c.lower, third - eps);
  EXPECT_GE(c.upper, third + eps);
  EXPECT_GT(c.lower, 0);
  EXPECT_TRUE(c.relative_width_at_most(5000));
  EXPECT_FALSE(c.relative_width_at_most(5040));  // decimal rounding: not far tighter
}

TEST(FastPath, AgreesWithTheExactPathOnEveryFamily) {
  // Both paths are proofs, so their enclosures must intersect; they share
  // the case predicates' formulas but not the minimiser (polynomial roots
  // versus interval Newton and branch and bound).
  std::size_t tangent = 0, fast = 0, regular_tangent = 0, regular_fast = 0;
  for (const std::string& family : validation_families()) {
    SCOPED_TRACE(family);
    // Degenerate by construction: a kink (D on the boundary of F), a quartic
    // minimum (KD tangent to F), an axis point (D near line SK).
    const bool degenerate =
        family == "slow-solo-boundary" || family == "tangency" || family == "near-line";
    std::size_t family_fallbacks = 0;
    for (const Instance& in : make_family(family, 24, 99)) {
      Solve_options o{};
      o.statistics = true;
      Result a = solve_two_robot(in, o);
      Result b;
      {
        internal::Tangent_filter_off exact_kernel;
        b = solve_two_robot(in, describing(Algebraic_output::parameter));
      }
      EXPECT_EQ(a.case_label, b.case_label);
      EXPECT_EQ(a.chain, b.chain);
      EXPECT_TRUE(overlap(a.delivery_time, b.delivery_time));
      EXPECT_TRUE(a.delivery_time.relative_width_at_most(64) || a.delivery_time.exact);
      ASSERT_EQ(a.handovers.size(), b.handovers.size());
      if (a.handovers.empty()) continue;
      EXPECT_TRUE(overlap(a.handovers[0].x, b.handovers[0].x));
      EXPECT_TRUE(overlap(a.handovers[0].y, b.handovers[0].y));
      EXPECT_TRUE(overlap(a.handovers[0].time, b.handovers[0].time));
      EXPECT_TRUE(overlap(*a.parameter, *b.parameter));
      if (a.case_label == "tangent") {
        const bool by_fast_path = statistic(a, "exact_fallbacks") == 0;
        ++tangent;
        fast += by_fast_path;
        family_fallbacks += !by_fast_path;
        if (!degenerate) {
          ++regular_tangent;
          regular_fast += by_fast_path;
        }
      }
    }
    if (!degenerate) {
      EXPECT_LE(family_fallbacks, 1u);
    }
  }
  std::cout << "  tangent: " << tangent << ", by the fast path: " << fast << "; outside the degenerate families "
            << regular_fast << " of " << regular_tangent << "\n";
  // Outside the degenerate families the fast path decides (at most one
  // fallback a family, above); the sample must hold enough tangent cases.
  EXPECT_GE(regular_tangent, 80u);
  EXPECT_GE(regular_fast * 100, regular_tangent * 95);
}

// The straight case's rational handovers are exact on the fast path too: at
// data/instances/straight-tangency.json's tangency M = (0, 3), λ = 1/2, t = 3
// (the instance's own note: KD touches the circle at (0, 3)). On random
// integer instances every value the fast path prints exactly lies in the
// algebraic path's enclosure (which proves it from λ's polynomial).
TEST(FastPath, RationalStraightHandoversArePrintedExactly) {
  const Instance tangency{{0, 0}, {-4, 6}, {{"slow", {0, 0}, 1}, {"fast", {4, 0}, Rational(5, 3)}}};
  const Result r = solve(tangency, Method::two_robot, options_with_bits(64));  // algebraic none
  ASSERT_EQ(r.case_label, "straight");
  ASSERT_EQ(r.handovers.size(), 1u);
  EXPECT_TRUE(r.handovers[0].x.exact && r.handovers[0].y.exact && r.handovers[0].time.exact);
  EXPECT_EQ(r.handovers[0].x.lower, 0);
  EXPECT_EQ(r.handovers[0].y.lower, 3);
  EXPECT_EQ(r.handovers[0].time.lower, 3);
  EXPECT_EQ(r.parameter->lower, Rational(1, 2));
  std::mt19937_64 g(21);
  int exact = 0, straight = 0;
  const Rational speeds[] = {2, 3, 4, 5, Rational(5, 3), Rational(5, 4), Rational(13, 5), Rational(3, 2)};
  for (int trial = 0; trial < 3000 && exact < 8; ++trial) {
    auto coord = [&] { return Rational(static_cast<long>(g() % 19) - 9); };
    Instance in{{0, 0}, {coord(), coord()}, {{"s", {0, 0}, Rational(1 + static_cast<long>(g() % 2))},
                                            {"f", {coord(), coord()}, speeds[g() % 8]}}};
    if (in.source == in.destination) continue;
    const Result fast = solve(in, Method::two_robot, options_with_bits(64));
    if (fast.case_label != "straight") continue;
    ++straight;
    const Result proved = solve(in, Method::two_robot, describing(Algebraic_output::all));
    const Handover &a = fast.handovers.at(0), &b = proved.handovers.at(0);
    for (auto [u, w] : {std::pair{&a.x, &b.x}, {&a.y, &b.y}, {&a.time, &b.time}, {&*fast.parameter, &*proved.parameter}})
      if (u->exact) {
        EXPECT_LE(w->lower, u->lower) << trial;
        EXPECT_LE(u->lower, w->upper) << trial;
      }
    exact += a.x.exact;
  }
  EXPECT_GT(straight, 50);
  EXPECT_GE(exact, 8);
}

TEST(FastPath, DegenerateInputsFallBack) {
  // D on line SK behind the oval's vertex (q = 0: both sides of the oval tie):
  // S = (0,0), L = (0,1) (a = 1, slow speed 1), K = (10,0) at speed 3, D = (5,0).
  // The oval meets the axis towards K at s+ = (k - va)/(v + 1) = 7/4, segment
  // KD = [5, 10] misses F, so the case is 3b with the optimum at M = (7/4, 0):
  // both arrive at 11/4, T = 11/4 + (5 - 7/4)/3 = 23/6 (by hand).
  Instance in = two(P("0", "0"), P("5", "0"), P("0", "1"), 1, P("10", "0"), 3);
  Solve_options o{};
  o.statistics = true;
  Result r = solve(in, Method::two_robot, o);
  Result e = solve(in, Method::two_robot, describing(Algebraic_output::parameter));
  ASSERT_EQ(r.case_label, "tangent");
  EXPECT_EQ(e.case_label, "tangent");
  EXPECT_GT(statistic(r, "exact_fallbacks"), 0u);  // the fast path declined
  EXPECT_TRUE(overlap(r.delivery_time, e.delivery_time));
  EXPECT_LE(r.delivery_time.lower, Rational(23, 6));
  EXPECT_GE(r.delivery_time.upper, Rational(23, 6));
  // D on line SK through S (case 3a): both paths agree as well.
  Instance straight = two(P("0", "0"), P("-3", "0"), P("1", "0"), 1, P("4", "0"), 3);
  Result rs = solve(straight, Method::two_robot, o);
  Result es = solve(straight, Method::two_robot, describing(Algebraic_output::parameter));
  EXPECT_EQ(rs.case_label, "straight");
  EXPECT_EQ(rs.case_label, es.case_label);
  EXPECT_TRUE(overlap(rs.delivery_time, es.delivery_time));
  // Without the option there are no statistics (the JSON output is unchanged).
  EXPECT_TRUE(solve(in, Method::two_robot, Solve_options{}).statistics.empty());
}

TEST(TwoRobot, AnyRoundingModeGivesTheSameProofAndIsRestored) {
  // docs/architecture.md: callable in any rounding mode, which it restores.
  const Instance in = bundled_instance("math-6-oval");
  const Result nearest = solve(in, Method::two_robot);
  for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
    ASSERT_EQ(std::fesetround(mode), 0);
    const Result r = solve(in, Method::two_robot);
    const int after = std::fegetround();
    std::fesetround(FE_TONEAREST);
    EXPECT_EQ(after, mode);
    EXPECT_EQ(r.case_label, nearest.case_label);
    EXPECT_TRUE(overlap(r.delivery_time, nearest.delivery_time));
    EXPECT_TRUE(r.delivery_time.relative_width_at_most(64));
    EXPECT_NEAR(r.delivery_time.value, 6.720201407408, 1e-12);  // docs/math.md §6
  }
}

}  // namespace
}  // namespace ponyx::test

namespace ponyx {
namespace {

// A 400-bit MPFR number, for replays far more precise than the enclosures.
struct Big {
  mpfr_t v;
  explicit Big(const Rational& q) {
    mpfr_init2(v, 400);
    mpfr_set_q(v, q.get_mpq_t(), MPFR_RNDN);
  }
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;
  ~Big() { mpfr_clear(v); }
};

// docs/math.md §3 "Replaying a handover point": through any corner M' of the
// handover box, the schedule takes at most upper(T) + δ (1/v_a + 1/v_b), δ
// the box's diagonal. Replayed at 400 bits, for a speed ratio of 1e20 where
// that bound is far above T's width at 64 bits and shrinks with the bits.
TEST(TwoRobot, ReplayedHandoverPointsMeetTheDocumentedBound) {
  const Instance in{{1, 1}, {2, 1}, {{"slow", {1, 1}, Rational(1, 100000000) / Rational("1000000000000")},
                                      {"fast", {Rational(3, 2), 2}, 1}}};
  double excess_64 = 0;
  for (int bits : {64, 130}) {
    const Result r = solve(in, Method::two_robot, options_with_bits(bits));
    ASSERT_EQ(r.handovers.size(), 1u);
    const Handover& h = r.handovers[0];
    const Rational wx = h.x.upper - h.x.lower, wy = h.y.upper - h.y.lower;
    const double bound = std::sqrt(Rational(wx * wx + wy * wy).get_d()) * (1 / in.robots[0].speed.get_d() + 1);
    double worst = 0;
    for (const Rational& x : {h.x.lower, h.x.upper})
      for (const Rational& y : {h.y.lower, h.y.upper}) {
        // T(M') = max(|p_a M'| / v_a, |p_b M'| / v_b) + |M' D| / v_b, v_b = 1
        Big a(squared_distance(in.robots[0].position, {x, y})), b(squared_distance(in.robots[1].position, {x, y})),
            d(squared_distance(in.destination, {x, y})), va(in.robots[0].speed), upper(r.delivery_time.upper);
        for (Big* p : {&a, &b, &d}) mpfr_sqrt(p->v, p->v, MPFR_RNDN);
        mpfr_div(a.v, a.v, va.v, MPFR_RNDN);
        mpfr_max(a.v, a.v, b.v, MPFR_RNDN);
        mpfr_add(a.v, a.v, d.v, MPFR_RNDN);
        mpfr_sub(a.v, a.v, upper.v, MPFR_RNDN);
        worst = std::max(worst, mpfr_get_d(a.v, MPFR_RNDU));
      }
    EXPECT_LE(worst, bound) << bits << " bits";
    if (bits == 64) {
      excess_64 = worst;
      // the bound is needed: far above T's own width
      EXPECT_GT(worst, 1e6 * Rational(r.delivery_time.upper - r.delivery_time.lower).get_d());
    } else {
      EXPECT_LT(worst, 1e-15 * excess_64);  // more bits shrink it
    }
  }
}

}  // namespace
}  // namespace ponyx
