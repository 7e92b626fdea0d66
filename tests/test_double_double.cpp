// SPDX-License-Identifier: LGPL-3.0-or-later
// Double-double balls (src/internal/double_double.hpp) against MPFR at 2000
// bits: every result ball must contain the exact result of the operation at
// every tested point of its operands' balls (ends, centre, inner points),
// including cancellation, extreme exponents and the poisoned cases. Then the
// tangent point in balls, and the outputs certified from them, against MPFI
// at 96 and at 600 bits on random frames.
#include "reference.hpp"

#include "core/ball_decimal.hpp"
#include "core/double_double.hpp"
#include "solvers/frame.hpp"
#include "solvers/two_robot_fast.hpp"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <cfenv>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace ponyx::test {
namespace {

using internal::dd::Ball;

struct Big {  // an MPFR number at 2000 bits: exact for every sum and product here
  mpfr_t x;
  Big() { mpfr_init2(x, 2000); mpfr_set_zero(x, 1); }
  explicit Big(double d) : Big() { mpfr_set_d(x, d, MPFR_RNDN); }
  Big(const Big& o) : Big() { mpfr_set(x, o.x, MPFR_RNDN); }
  Big& operator=(const Big& o) { mpfr_set(x, o.x, MPFR_RNDN); return *this; }
  ~Big() { mpfr_clear(x); }
};
Big centre(const Ball& b) {
  Big c(b.hi);
  mpfr_add_d(c.x, c.x, b.lo, MPFR_RNDN);  // exact at 2000 bits
  return c;
}
// centre + t r, t in [-1, 1] (exact: t is a dyadic fraction)
Big point(const Ball& b, double t) {
  Big p = centre(b);
  Big tr(b.r);
  mpfr_mul_d(tr.x, tr.x, t, MPFR_RNDN);
  mpfr_add(p.x, p.x, tr.x, MPFR_RNDN);
  return p;
}
// Whether [lo, hi] (the exact value's enclosure at 2000 bits) lies in the ball.
bool inside(const Ball& b, const Big& lo, const Big& hi) {
  Big c = centre(b), l = c, u = c;
  mpfr_sub_d(l.x, c.x, b.r, MPFR_RNDD);
  mpfr_add_d(u.x, c.x, b.r, MPFR_RNDU);
  return mpfr_lessequal_p(l.x, lo.x) && mpfr_lessequal_p(hi.x, u.x);
}

Ball random_ball(std::mt19937_64& g, int max_exp) {
  std::uniform_real_distribution<double> mant(1, 2);
  std::uniform_int_distribution<int> ex(-max_exp, max_exp);
  double hi = std::ldexp(mant(g), ex(g));
  if (g() % 2) hi = -hi;
  double lo = g() % 4 == 0 ? 0.0 : hi * 0x1p-53 * std::uniform_real_distribution<double>(-1, 1)(g);
  const double s = hi + lo;  // normalise (fast two-sum)
  lo = lo - (s - hi);
  double r = 0;
  const int kind = static_cast<int>(g() % 4);
  if (kind == 1) r = std::abs(s) * std::ldexp(1.0, -40 - static_cast<int>(g() % 70));
  if (kind == 2) r = std::abs(s) * std::ldexp(1.0, -2 - static_cast<int>(g() % 10));
  return Ball(s, lo, r);
}

using Exact = std::function<void(Big&, Big&, const Big&, const Big&)>;  // lo, hi of op(x, y)

// Checks op's ball at 3 x 3 points of the operands' balls; false if poisoned.
bool check(const Ball& out, const Ball& a, const Ball& b, const Exact& exact, const char* what) {
  if (!out.ok()) return false;
  for (double ta : {-1.0, -0.375, 0.0, 0.5, 1.0})
    for (double tb : {-1.0, 0.0, 0.625, 1.0}) {
      Big lo, hi;
      exact(lo, hi, point(a, ta), point(b, tb));
      EXPECT_TRUE(inside(out, lo, hi)) << what << " a=(" << a.hi << "," << a.lo << "," << a.r
                                       << ") b=(" << b.hi << "," << b.lo << "," << b.r << ") at "
                                       << ta << "," << tb;
    }
  return true;
}

// An MPFR operation rounded down and up: the exact result's enclosure.
Exact both_ways(int (*op)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t)) {
  return [op](Big& lo, Big& hi, const Big& x, const Big& y) {
    op(lo.x, x.x, y.x, MPFR_RNDD);
    op(hi.x, x.x, y.x, MPFR_RNDU);
  };
}
const Exact add = both_ways(mpfr_add), sub = both_ways(mpfr_sub), mul = both_ways(mpfr_mul),
            divide = both_ways(mpfr_div);
const Exact root = [](Big& lo, Big& hi, const Big& x, const Big&) {
  mpfr_sqrt(lo.x, x.x, MPFR_RNDD);
  mpfr_sqrt(hi.x, x.x, MPFR_RNDU);
};

TEST(DoubleDouble, BallsContainTheExactResults) {
  std::mt19937_64 g(2718);
  int poisoned = 0, checked = 0;
  for (int i = 0; i < 20000; ++i) {
    Ball a = random_ball(g, 60), b = random_ball(g, 60);
    if (i % 5 == 0) b = Ball(-a.hi, -a.lo * 0.5, b.r * 0x1p-30);  // cancellation in a + b
    if (i % 7 == 0) b = Ball(a.hi * (1 + 0x1p-40), 0, 0);        // a − b tiny
    if (i % 11 == 0) a = Ball(std::ldexp(1.0, 870 + static_cast<int>(g() % 60)), 0, 0);
    if (i % 13 == 0) a = Ball(std::ldexp(1.0, -870 - static_cast<int>(g() % 60)), 0, 0);
    for (const auto& [out, exact, what] :
         {std::tuple{a + b, add, "a + b"}, std::tuple{a - b, sub, "a - b"},
          std::tuple{a * b, mul, "a * b"}, std::tuple{a / b, divide, "a / b"},
          std::tuple{internal::dd::sqrt(a), root, "sqrt(a)"}}) {
      // sqrt of a ball reaching below 0, or a quotient by a ball around 0:
      // must be poisoned (the exact result is undefined somewhere)
      if (std::string(what) == "sqrt(a)" && !(a.hi - a.r > 0)) {
        EXPECT_FALSE(out.ok()) << "sqrt of a ball reaching 0 or below";
        continue;
      }
      if (std::string(what) == "a / b" && !(std::abs(b.hi) - b.r > 0)) {
        EXPECT_FALSE(out.ok()) << "quotient by a ball around 0";
        continue;
      }
      if (check(out, a, b, exact, what)) ++checked;
      else ++poisoned;
    }
  }
  std::cout << "  ball results checked: " << checked << ", poisoned: " << poisoned << "\n";
  EXPECT_GT(checked, 80000);
  EXPECT_LT(poisoned, 15000);  // the extreme exponents only
}

TEST(DoubleDouble, TightAndPoisoned) {
  // point operands: about 100 bits
  const Ball third = Ball(1) / Ball(3), r2 = internal::dd::sqrt(Ball(2));
  EXPECT_LT(third.r, 0x1p-98);
  EXPECT_LT(r2.r, 0x1p-97);
  EXPECT_LT((third * Ball(3) - Ball(1)).r, 0x1p-96);
  // poison: underflow and overflow ranges, 0 in a divisor, sqrt of a ball at 0; it propagates
  EXPECT_FALSE((Ball(0x1p-600) * Ball(0x1p-400)).ok());
  EXPECT_FALSE((Ball(0x1p600) * Ball(0x1p400)).ok());
  EXPECT_FALSE((Ball(1) / Ball(1e-3, 0, 2e-3)).ok());
  EXPECT_FALSE(internal::dd::sqrt(Ball(1e-3, 0, 1e-3)).ok());
  const Ball bad = Ball(1) / Ball(0);
  EXPECT_FALSE(bad.ok());
  EXPECT_FALSE((bad + Ball(1)).ok());
  EXPECT_FALSE((Ball(2) * bad).ok());
  EXPECT_TRUE(internal::dd::sqrt_nn(Ball(0)).ok());  // exact zero
  EXPECT_EQ(internal::dd::sqrt_nn(Ball(0)).hi, 0);
}

// The tangent point in balls (tangent_point_dd) against MPFI: at 600 bits
// (the reference; its enclosures are ~2^-590 wide and must lie inside the
// balls' intervals) and at 96 bits (the MPFI path the balls replace: the
// widths must be comparable).
TEST(DoubleDouble, TangentPointAgreesWithMpfi) {
  std::mt19937_64 g(606);
  int compared = 0, declined = 0, certified = 0;
  for (int i = 0; i < 3000 && compared < 600; ++i) {
    auto rq = [&](long lo, long hi) { return random_rational(g, lo, hi, 1000); };
    Two_robot_configuration c{{rq(-5000, 5000), rq(-5000, 5000)}, {rq(-5000, 5000), rq(-5000, 5000)},
                              {rq(-5000, 5000), rq(-5000, 5000)}, {rq(-5000, 5000), rq(-5000, 5000)},
                              rq(1000, 3000), rq(3100, 9000), "slow", "fast"};
    if (i % 4 == 0) c.fast_speed = c.slow_speed * Rational(1001 + static_cast<long>(g() % 50), 1000);
    const internal::Frame f(c);
    if (f.q == 0 || f.W == 0) continue;
    const int side = f.q > 0 ? +1 : -1;
    const auto iso = internal::isolate_tangent_minimiser(f, side);
    if (!iso) continue;
    const auto fast = internal::tangent_point_dd(f, side, *iso, 96);
    if (!fast) {
      ++declined;
      continue;
    }
    ++compared;
    const internal::Tangent_point ref = internal::tangent_point(f, side, *iso, 600);
    const internal::Tangent_point mp = internal::tangent_point(f, side, *iso, 96);
    const internal::Interval* got[] = {&fast->s, &fast->x, &fast->y, &fast->T, &fast->t};
    const internal::Interval* exact[] = {&ref.s, &ref.x, &ref.y, &ref.T, &ref.t};
    const internal::Interval* mpfi[] = {&mp.s, &mp.x, &mp.y, &mp.T, &mp.t};
    // the certified outputs straight from the balls: decimal ends around the reference
    Certified_number out[5];
    if (internal::tangent_outputs_dd(f, side, *iso, 64, {&out[0], &out[1], &out[2], &out[3], &out[4]})) {
      const Certified_number* c[] = {&out[0], &out[1], &out[2], &out[3], &out[4]};
      for (int k = 0; k < 5; ++k) {
        EXPECT_LE(c[k]->lower, exact[k]->lower()) << "output " << k << " of frame " << i;
        EXPECT_GE(c[k]->upper, exact[k]->upper()) << "output " << k << " of frame " << i;
        EXPECT_TRUE(c[k]->relative_width_at_most(64));
      }
      ++certified;
    }
    for (int k = 0; k < 5; ++k) {
      EXPECT_TRUE(mpfr_lessequal_p(&got[k]->get()->left, &exact[k]->get()->left) &&
                  mpfr_lessequal_p(&exact[k]->get()->right, &got[k]->get()->right))
          << "output " << k << " of frame " << i;
      // width: at most 2^16 times MPFI's at the same precision, and below 2^-70 relative
      const Rational w = got[k]->upper() - got[k]->lower(), wm = mpfi[k]->upper() - mpfi[k]->lower();
      EXPECT_LE(w, wm * 65536 + abs(exact[k]->lower()) / Rational(Integer(1) << 90)) << k;
      EXPECT_LE(w, abs(exact[k]->lower()) / Rational(Integer(1) << 70) + Rational(1, Integer(1) << 100)) << k;
    }
  }
  std::cout << "  tangent points compared: " << compared << ", declined by the balls: " << declined
            << ", certified from the balls at 64 bits: " << certified << "\n";
  EXPECT_GE(compared, 300);
  EXPECT_GE(certified, compared * 9 / 10);
  EXPECT_LE(declined, compared / 20);
}

// The solo cases' (√p + √q)/c from balls against 600-bit MPFI.
TEST(DoubleDouble, RootSumAgreesWithMpfi) {
  std::mt19937_64 g(17);
  int certified = 0;
  for (int i = 0; i < 2000; ++i) {
    const Rational p = i % 10 == 0 ? Rational(0) : random_rational(g, 0, 10000000, 1000000);
    const Rational q = random_rational(g, 1, 10000000, 1000000);
    const Rational c = random_rational(g, 1, 100000, 1000);
    std::optional<Certified_number> got(std::in_place);
    if (!internal::root_sum_dd(p, q, c, 64, *got)) continue;
    ++certified;
    const internal::Interval ref =
        (sqrt_nonneg(internal::Interval(p, 600)) + sqrt_nonneg(internal::Interval(q, 600))) /
        internal::Interval(c, 600);
    EXPECT_LE(got->lower, ref.lower()) << p << " " << q << " " << c;
    EXPECT_GE(got->upper, ref.upper()) << p << " " << q << " " << c;
    EXPECT_TRUE(got->relative_width_at_most(64));
  }
  EXPECT_GE(certified, 1900);
}

// integer_quotient (the frame's rationals as balls) against MPFR: the
// ball contains n/d and its radius is about 2^-104 relative.
TEST(DoubleDouble, IntegerQuotientContainsTheQuotient) {
  std::mt19937_64 g(31);
  for (int i = 0; i < 20000; ++i) {
    const int nb = 1 + static_cast<int>(g() % 53), db = 1 + static_cast<int>(g() % 53);
    double n = static_cast<double>(g() >> (64 - nb)), d = static_cast<double>(g() >> (64 - db));
    if (d == 0) d = 1;
    if (g() % 2) n = -n;
    const Ball q = internal::dd::integer_quotient(n, d);
    ASSERT_TRUE(q.ok()) << n << "/" << d;
    Big lo, hi, bn(n), bd(d);
    mpfr_div(lo.x, bn.x, bd.x, MPFR_RNDD);
    mpfr_div(hi.x, bn.x, bd.x, MPFR_RNDU);
    EXPECT_TRUE(inside(q, lo, hi)) << n << "/" << d;
    EXPECT_LE(q.r, std::abs(q.hi) * 0x1p-103 + 0x1p-999);
  }
  EXPECT_EQ(internal::dd::integer_quotient(0, 7).r, 0.0);
}

// hw_sqrt follows the rounding mode (the interval square roots of the
// filters rely on it): against MPFR's directed roundings.
TEST(DoubleDouble, HardwareSqrtFollowsTheRoundingMode) {
  std::mt19937_64 g(29);
  mpfr_t x, r;
  mpfr_inits2(53, x, r, static_cast<mpfr_ptr>(nullptr));
  const std::pair<int, mpfr_rnd_t> modes[] = {
      {FE_TONEAREST, MPFR_RNDN}, {FE_UPWARD, MPFR_RNDU}, {FE_DOWNWARD, MPFR_RNDD}};
  for (int i = 0; i < 20000; ++i) {
    const double v = std::ldexp(std::uniform_real_distribution<double>(1, 4)(g),
                                static_cast<int>(g() % 400) - 200);
    mpfr_set_d(x, v, MPFR_RNDN);
    for (const auto& [mode, rnd] : modes) {
      mpfr_sqrt(r, x, rnd);
      std::fesetround(mode);
      const double got = internal::hw_sqrt(v);
      std::fesetround(FE_TONEAREST);
      ASSERT_EQ(got, mpfr_get_d(r, MPFR_RNDN)) << v << " in mode " << mode;
    }
  }
  mpfr_clears(x, r, static_cast<mpfr_ptr>(nullptr));
}

std::optional<Certified_number> ball_decimals(const Ball& b, int bits) {
  std::optional<Certified_number> c(std::in_place);
  if (!internal::certified_ball(b, bits, *c)) c.reset();
  return c;
}

// Balls to decimals in machine integers (internal::certified_ball) against
// the exact rounding of the ball's ends (round_to_decimal of the rationals
// hi + lo -+ r, as Certified_number::from_bounds rounds them): always an
// enclosure of the ends, the same decimals except where a scaled end lies
// within the scaled ball's rounding radius (~2^-20) of an integer.
TEST(DoubleDouble, BallDecimalsAgreeWithExactRounding) {
  std::mt19937_64 g(23);
  int compared = 0, same = 0, tight = 0;
  for (int i = 0; i < 40000; ++i) {
    const int bits = std::vector<int>{1, 16, 32, 53, 64, 70}[g() % 6];
    std::uniform_real_distribution<double> mant(1, 2);
    double hi = std::ldexp(mant(g), static_cast<int>(g() % 200) - 80);
    if (i % 7 == 0) hi = std::ldexp(std::round(std::ldexp(hi, 20)), -20);  // short binary
    if (g() % 2) hi = -hi;
    double lo = g() % 3 == 0 ? 0.0 : hi * 0x1p-53 * std::uniform_real_distribution<double>(-1, 1)(g);
    const double c = hi + lo;
    lo = lo - (c - hi);
    hi = c;
    const double r = std::abs(hi) * std::ldexp(mant(g), -bits + 1 - static_cast<int>(g() % 40));
    const Ball b(hi, lo, r);
    const Rational centre = exact_rational(hi) + exact_rational(lo);
    const int digits = decimal_digits_for_bits(bits);
    Certified_number ref;
    ref.lower = round_to_decimal(centre - exact_rational(r), digits, true);
    ref.upper = round_to_decimal(centre + exact_rational(r), digits, false);
    const std::optional<Certified_number> got = ball_decimals(b, bits);
    ++compared;
    if (!got) {
      EXPECT_FALSE(ref.relative_width_at_most(bits)) << hi << " " << lo << " " << r << " " << bits;
      continue;
    }
    ++tight;
    EXPECT_TRUE(got->relative_width_at_most(bits));
    EXPECT_LE(got->lower, centre - exact_rational(r)) << hi << " " << lo << " " << r << " " << bits;
    EXPECT_GE(got->upper, centre + exact_rational(r)) << hi << " " << lo << " " << r << " " << bits;
    EXPECT_EQ(got->value, hi + lo);
    if (got->lower == ref.lower && got->upper == ref.upper) ++same;
  }
  std::cout << "  balls: " << compared << ", tight: " << tight << ", same decimals: " << same << "\n";
  EXPECT_GE(tight, compared * 8 / 10);
  EXPECT_LT(tight, compared);
  EXPECT_GE(same, tight - tight / 1000);
  // Exact decimal ends stay exact: 1.25 -+ 0.25 is [1, 1.5] at 1 bit.
  const auto exact = ball_decimals(Ball(1.25, 0, 0.25), 1);
  ASSERT_TRUE(exact.has_value());
  EXPECT_EQ(exact->lower, Rational(1));
  EXPECT_EQ(exact->upper, Rational(3, 2));
  // Poisoned, containing 0, not tight: declined.
  EXPECT_FALSE(ball_decimals(Ball(1, 0, HUGE_VAL), 64).has_value());
  EXPECT_FALSE(ball_decimals(Ball(1e-3, 0, 1e-2), 8).has_value());
  EXPECT_FALSE(ball_decimals(Ball(1, 0, 0x1p-40), 64).has_value());
  // An exact ball is its rational.
  const auto point = ball_decimals(Ball(0.1, 0x1p-60, 0), 64);
  ASSERT_TRUE(point.has_value());
  EXPECT_TRUE(point->exact);
  EXPECT_EQ(point->lower, exact_rational(0.1) + exact_rational(0x1p-60));
}

}  // namespace
}  // namespace ponyx::test
