// SPDX-License-Identifier: LGPL-3.0-or-later
// The tangent-case proof of the filtered fast path (src/two_robot_fast.cpp)
// called directly, on arcs where f(s) = v(a + s) + |MD(s)| has two local
// minima (D behind S, near line SK: such frames occur in the straight case,
// where the solver itself never asks for this proof, and in 1.2 million
// random tangent-case frames sampled in double none had two). Whenever the
// proof answers, its claim (the unique global minimiser of f on D's half of
// the oval lies in [lo, hi]) must hold against an independent MPFR brute force
// (tests/reference.hpp's 120-digit reals): if the sweep accepted a box by
// comparing the wrong quantities, a guess in the wrong basin would be
// certified and this test would see it.
#include "reference.hpp"

#include "solvers/frame.hpp"
#include "core/interval.hpp"
#include "solvers/two_robot_fast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace ponyx::test {
namespace {

struct Arc {
  double k, dx, dy, v, a;  // S = 0, K = (k, 0), D = (dx, dy), dy > 0, a = |LS|
};

// f on the arc in double, for the prescreen only.
double f_double(const Arc& c, double s) {
  const double k2 = c.k * c.k, p = c.k * c.dx, q = c.k * c.dy;
  const double al = (k2 + s * s - c.v * c.v * (c.a + s) * (c.a + s)) / (2 * k2);
  const double be = std::sqrt(std::max(0.0, s * s / k2 - al * al));
  const double x = al * k2 - p, y = be * k2 - q;
  return c.v * (c.a + s) + std::sqrt((x * x + y * y) / k2);
}

// The same in 120-digit reals (docs/math.md §2.2, written independently of the solver).
Real f_real(const Rational& k, const Rational& dx, const Rational& dy, const Rational& v,
            const Rational& a, const Real& s) {
  const Real K = R(k), Dx = R(dx), Dy = R(dy), V = R(v), A = R(a);
  const Real alpha = (K * K + s * s - V * V * (A + s) * (A + s)) / (2 * K * K);
  Real B = s * s / (K * K) - alpha * alpha;
  if (B < 0) B = 0;
  const Real mx = alpha * K, my = sqrt(B) * K;  // M = S + αe + βe⊥, e = (k, 0)
  return V * (A + s) + sqrt((mx - Dx) * (mx - Dx) + (my - Dy) * (my - Dy));
}

TEST(FastPathProof, ClaimsHoldWhereTheArcHasTwoLocalMinima) {
  std::mt19937_64 g(20261214);
  auto r = [&](long lo, long hi) { return random_rational(g, lo, hi, 1000); };
  int frames = 0, certified = 0, declined = 0, forced_certified = 0, local_declined = 0;
  for (int it = 0; it < 400000 && frames < 30; ++it) {
    const Rational k = r(100, 10000), dx = r(-10000, 10000), dy = r(1, 10000), v = r(1010, 8000),
                   a = it % 2 ? Rational(0) : r(0, 3000);
    const Arc c{k.get_d(), dx.get_d(), dy.get_d(), v.get_d(), a.get_d()};
    if (c.k <= c.v * c.a) continue;  // fast solo: no arc
    const double sp = (c.k - c.v * c.a) / (c.v + 1), sm = (c.k - c.v * c.a) / (c.v - 1);
    constexpr int n = 3000;
    std::vector<double> fs(n + 1);
    for (int i = 0; i <= n; ++i) fs[i] = f_double(c, sp + (sm - sp) * i / n);
    std::vector<int> minima;
    for (int i = 1; i < n; ++i)
      if (fs[i] < fs[i - 1] * (1 - 1e-12) && fs[i] < fs[i + 1] * (1 - 1e-12)) minima.push_back(i);
    if (minima.size() < 2) continue;
    // minima apart in value (a near tie is, rightly, left to the exact kernel)
    double lo_f = fs[minima[0]], hi_f = fs[minima[0]];
    for (int i : minima) lo_f = std::min(lo_f, fs[i]), hi_f = std::max(hi_f, fs[i]);
    if (hi_f - lo_f < 1e-4 * lo_f) continue;
    ++frames;
    SCOPED_TRACE("frame " + std::to_string(frames));

    Two_robot_configuration conf{{0, 0}, {dx, dy}, {-a, 0}, {k, 0}, 1, v, "slow", "fast"};
    const internal::Frame f(conf);
    const auto iso = internal::isolate_tangent_minimiser(f, +1);
    if (!iso) {
      ++declined;
      continue;
    }
    ++certified;
    // Reference: golden section in 120-digit reals around every sampled
    // local minimum; the least one is the global minimiser.
    Real best_s = 0, best_f = 0;
    bool have = false;
    for (int i : minima) {
      Real lo = sp + (sm - sp) * (i - 1) / n, hi = sp + (sm - sp) * (i + 1) / n;
      const Real gr = (sqrt(Real(5)) - 1) / 2;
      for (int step = 0; step < 300; ++step) {
        Real x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
        if (f_real(k, dx, dy, v, a, x1) <= f_real(k, dx, dy, v, a, x2)) hi = x2;
        else lo = x1;
      }
      const Real s = (lo + hi) / 2, fv = f_real(k, dx, dy, v, a, s);
      if (!have || fv < best_f) {
        best_s = s;
        best_f = fv;
        have = true;
      }
    }
    // golden section stops at ~sqrt(eps) of f's flatness: 1e-40 of 120 digits
    const Real tol = 1e-30 * (1 + abs(best_s));
    EXPECT_LE(Real(iso->lo) - tol, best_s) << "certified [" << iso->lo << ", " << iso->hi << "]";
    EXPECT_GE(Real(iso->hi) + tol, best_s) << "certified [" << iso->lo << ", " << iso->hi << "]";
    // Started at every local minimum (refined in double), the proof either
    // certifies the global one or declines: never a local one.
    for (int i : minima) {
      double lo = sp + (sm - sp) * (i - 1) / n, hi = sp + (sm - sp) * (i + 1) / n;
      for (int step = 0; step < 100; ++step) {
        const double x1 = hi - 0.618034 * (hi - lo), x2 = lo + 0.618034 * (hi - lo);
        if (f_double(c, x1) <= f_double(c, x2)) hi = x2;
        else lo = x1;
      }
      const auto forced = internal::isolate_tangent_minimiser(f, +1, nullptr, (lo + hi) / 2);
      const bool global = abs(Real((lo + hi) / 2) - best_s) < 1e-6 * (1 + abs(best_s));
      if (forced) {
        EXPECT_LE(Real(forced->lo) - tol, best_s) << "a local minimum was certified";
        EXPECT_GE(Real(forced->hi) + tol, best_s) << "a local minimum was certified";
        ++forced_certified;
      } else if (!global) {
        ++local_declined;
      }
    }
  }
  std::cout << "  frames with two local minima: " << frames << ", certified: " << certified
            << ", declined: " << declined << "; started at each local minimum: " << forced_certified
            << " certified (the global one), " << local_declined << " declined (local ones)\n";
  EXPECT_GE(frames, 20);
  EXPECT_GT(certified, 0);
  EXPECT_GE(local_declined, frames);  // every frame has a local, not global, minimum
}

// decimal_bound (the fast path's outputs, in integers) against
// round_to_decimal of the MPFR number's exact rational value (mpfr_get_q:
// an independent route through rationals) and against mpfr_get_str, which
// rounds in the given direction itself.
TEST(DecimalBound, AgreesWithRationalRoundingAndMpfr) {
  std::mt19937_64 rng(515);
  mpfr_t x;
  mpfr_init2(x, 200);
  Rational exact;
  for (int i = 0; i < 3000; ++i) {
    const mpfr_prec_t prec = 2 + static_cast<mpfr_prec_t>(rng() % 199);
    mpfr_set_prec(x, prec);
    mpfr_set_ui(x, 1 + rng() % 1000003, MPFR_RNDN);
    mpfr_div_ui(x, x, 1 + rng() % 999983, MPFR_RNDN);
    mpfr_mul_2si(x, x, static_cast<long>(rng() % 2001) - 1000, MPFR_RNDN);
    if (i % 5 == 0) mpfr_set_ui_2exp(x, 1 + rng() % 16, static_cast<long>(rng() % 41) - 20, MPFR_RNDN);
    if (i % 7 == 0) mpfr_set_ui(x, static_cast<unsigned long>(std::pow(10.0, rng() % 15)), MPFR_RNDN);
    if (rng() % 2) mpfr_neg(x, x, MPFR_RNDN);
    mpfr_get_q(exact.get_mpq_t(), x);
    // up to 40 digits, and past the cached powers of 5 and 10 (160)
    const int digits = i % 10 == 0 ? 150 + static_cast<int>(rng() % 300) : 1 + static_cast<int>(rng() % 40);
    for (bool down : {true, false}) {
      const Rational got = internal::decimal_bound(x, digits, down);
      ASSERT_EQ(got, round_to_decimal(exact, digits, down)) << exact << " " << digits;
      ASSERT_TRUE(down ? got <= exact : got >= exact);
      if (digits >= 2) {
        mpfr_exp_t e = 0;
        char* text = mpfr_get_str(nullptr, &e, 10, static_cast<std::size_t>(digits), x,
                                  down ? MPFR_RNDD : MPFR_RNDU);
        std::string literal = text;
        mpfr_free_str(text);
        const bool neg = literal[0] == '-';
        literal.insert(neg ? 1 : 0, "0.");
        Rational from_mpfr;
        std::string why;
        ASSERT_TRUE(parse_rational(literal + "e" + std::to_string(e), from_mpfr, why));
        ASSERT_EQ(got, from_mpfr) << literal << "e" << e;
      }
    }
  }
  mpfr_clear(x);
}

// The frame's integer construction over one denominator against plain
// rational arithmetic (docs/math.md §2.2's definitions), on decimal, fractional
// and mixed coordinates.
TEST(Frame, CommonDenominatorMatchesRationalArithmetic) {
  std::mt19937_64 g(31);
  for (int i = 0; i < 6000; ++i) {
    // Even i: no big coordinate, so that most frames take the machine-word
    // construction (src/frame.cpp), some near its 2^61 limit.
    const bool words = i % 2 == 0;
    auto coordinate = [&]() -> Rational {
      switch (g() % (words ? 3 : 4)) {
        case 0: return random_rational(g, -100000, 100000, 1000);
        case 1: {
          Rational x(static_cast<long>(g() % 2001) - 1000, 1 + static_cast<long>(g() % 97));
          x.canonicalize();
          return x;
        }
        case 2:
          if (g() % 4 == 0) return Rational(static_cast<long>(g() >> 3) * (g() % 2 ? 1 : -1));
          return Rational(static_cast<long>(g() % 21) - 10);
        default: {
          Rational big(Integer(static_cast<unsigned long>(g())) * Integer(static_cast<unsigned long>(g())),
                       Integer(static_cast<unsigned long>(1 + g() % 1000000007)));
          big.canonicalize();
          return g() % 2 ? big : Rational(-big);
        }
      }
    };
    Two_robot_configuration c{{coordinate(), coordinate()}, {coordinate(), coordinate()},
                              {coordinate(), coordinate()}, {coordinate(), coordinate()},
                              Rational(1 + static_cast<long>(g() % 9)),
                              Rational(10 + static_cast<long>(g() % 9), 7), "slow", "fast"};
    const internal::Frame f(c);
    const Rational ex = c.K.x - c.S.x, ey = c.K.y - c.S.y, wx = c.D.x - c.S.x, wy = c.D.y - c.S.y;
    const Rational hx = c.D.x - c.K.x, hy = c.D.y - c.K.y;
    const Rational ax = c.L.x - c.S.x, ay = c.L.y - c.S.y;
    const Rational v = c.fast_speed / c.slow_speed;
    // (frames reuse the numbers of earlier ones: src/frame.cpp's pool)
    for (const auto& [got, want] :
         {std::pair<Rational, Rational>{f.ex, ex}, {f.ey, ey}, {f.wx, wx}, {f.wy, wy}, {f.hx, hx},
          {f.hy, hy}, {f.k2, ex * ex + ey * ey}, {f.A, ax * ax + ay * ay}, {f.W, wx * wx + wy * wy},
          {f.d2, hx * hx + hy * hy}, {f.p, ex * wx + ey * wy}, {f.q, ex * wy - ey * wx},
          {f.eh, ex * hx + ey * hy}, {f.v, c.fast_speed / c.slow_speed},
          {f.v2, v * v}, {f.gap, (ex * ex + ey * ey) - v * v * (ax * ax + ay * ay)},
          {f.v_minus, v - 1}, {f.v_plus, v + 1}}) {
      ASSERT_EQ(got, want);
      ASSERT_EQ(mpz_cmp(got.get_den_mpz_t(), want.get_den_mpz_t()), 0);  // canonical
    }
  }
}

}  // namespace
}  // namespace ponyx::test

#include "core/algebraic.hpp"

namespace ponyx {
namespace {

// A repeated factor with coefficients beyond CGAL's table of 2000 primes:
// its modular gcd never ended ("primes in the array exhausted"); the
// square-free part is now taken by FLINT first. Roots of
// (x - a)^2 (x - 1), a = 10^16000 + 7: exactly 1 and a.
TEST(Algebraic, RepeatedFactorWithHugeCoefficientsIsIsolated) {
  using internal::Polynomial_1;
  CGAL::Gmpz a;
  mpz_ui_pow_ui(a.mpz(), 10, 16000);
  a += 7;
  const Polynomial_1 x_minus_a(-a, CGAL::Gmpz(1)), x_minus_1(CGAL::Gmpz(-1), CGAL::Gmpz(1));
  const auto roots = internal::real_roots(x_minus_a * x_minus_a * x_minus_1);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0].compare(internal::Algebraic_real_1(1)), CGAL::EQUAL);
  EXPECT_EQ(roots[1].compare(internal::Algebraic_real_1(CGAL::Gmpq(a))), CGAL::EQUAL);
}

// Enclosures of algebraic reals by interval Newton (bisection while P'
// holds 0): each must contain the root, decided exactly by CGAL's
// comparison, and be 2^-prec tight (relative below 1, absolute above, plus
// the outward rounding of the ends to prec + 16 bits), also for roots
// 10^-40 apart, near 10^-300 and near 10^300.
TEST(Algebraic, EnclosuresHoldTheRootAndAreTight) {
  using internal::Polynomial_1;
  std::mt19937_64 g(1712);
  std::uniform_int_distribution<int> coeff(-30, 30);
  std::vector<Polynomial_1> polys;
  for (int t = 0; t < 20; ++t) {
    std::vector<CGAL::Gmpz> c;
    for (int i = 0; i <= 3 + t % 6; ++i) c.emplace_back(coeff(g));
    if (c.back() == 0) c.back() = 1;
    polys.emplace_back(c.begin(), c.end());
  }
  CGAL::Gmpz big;
  mpz_ui_pow_ui(big.mpz(), 10, 40);
  const Polynomial_1 x2m2(CGAL::Gmpz(-2), CGAL::Gmpz(0), CGAL::Gmpz(1));  // x² − 2
  // (x² − 2)(10^40 (x² − 2) − 1): roots √2 and √(2 + 10^-40), 3.5e-41 apart
  polys.push_back(x2m2 * (x2m2 * Polynomial_1(big) - Polynomial_1(CGAL::Gmpz(1))));
  CGAL::Gmpz tiny;
  mpz_ui_pow_ui(tiny.mpz(), 10, 600);
  polys.push_back(Polynomial_1(CGAL::Gmpz(-2), CGAL::Gmpz(0), tiny));  // ±√2 · 10^-300
  polys.push_back(Polynomial_1(-2 * tiny, CGAL::Gmpz(0), CGAL::Gmpz(1)));  // ±√2 · 10^300
  std::size_t checked = 0;
  for (const Polynomial_1& P : polys) {
    const Polynomial_1 sf = CGAL::Polynomial_traits_d<Polynomial_1>::Make_square_free()(P);
    for (const auto& root : internal::real_roots(sf)) {
      for (mpfr_prec_t prec : {64, 300, 2000}) {
        const internal::Interval I = internal::enclosure(root, prec);
        const Rational lo = I.lower(), hi = I.upper();
        EXPECT_NE(root.compare(internal::to_bound(lo)), CGAL::SMALLER);
        EXPECT_NE(root.compare(internal::to_bound(hi)), CGAL::LARGER);
        const Rational magnitude = lo * hi > 0 ? (abs(lo) < abs(hi) ? abs(lo) : abs(hi)) : Rational(0);
        Rational bound = magnitude > 1 ? Rational(1) : magnitude;
        mpq_div_2exp(bound.get_mpq_t(), bound.get_mpq_t(), static_cast<mp_bitcnt_t>(prec));
        // and the ends rounded outward to prec + 16 bits: 2^-(prec+15) |x| more at most
        Rational rounding = magnitude * 2;
        mpq_div_2exp(rounding.get_mpq_t(), rounding.get_mpq_t(), static_cast<mp_bitcnt_t>(prec + 15));
        EXPECT_LE(hi - lo, bound + rounding) << prec;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 100u);
}

// FLINT's square-free parts, resultants and Descartes counts against
// CGAL's generic polynomials (an independent implementation) on random
// integer polynomials, products with repeated factors included.
TEST(Algebraic, FlintAgreesWithCgalPolynomials) {
  using internal::Polynomial_1;
  using internal::Polynomial_2;
  std::mt19937_64 g(171217);
  std::uniform_int_distribution<int> coeff(-40, 40), deg(1, 6);
  auto random_poly = [&](int d) {
    std::vector<CGAL::Gmpz> c;
    for (int i = 0; i <= d; ++i) c.emplace_back(coeff(g));
    if (c.back() == 0) c.back() = 1;
    return Polynomial_1(c.begin(), c.end());
  };
  for (int trial = 0; trial < 60; ++trial) {
    const Polynomial_1 a = random_poly(deg(g)), b = random_poly(deg(g));
    const Polynomial_1 P = trial % 3 == 0 ? a * a * b : a * b;
    SCOPED_TRACE(trial);
    const Polynomial_1 flint_sf = internal::eliminate(P, Polynomial_2(Polynomial_1(CGAL::Gmpz(0), CGAL::Gmpz(1)),
                                                                      Polynomial_1(CGAL::Gmpz(-1))));
    // Res_s(P(s), x − s) = ±P(x): the elimination's square-free part is P's.
    const Polynomial_1 cgal_sf = CGAL::Polynomial_traits_d<Polynomial_1>::Make_square_free()(P);
    EXPECT_EQ(flint_sf, CGAL::canonicalize(cgal_sf));
    // A bivariate Q(x, s) = b(s) x² + a(s) x + s: the resultant against CGAL's.
    const Polynomial_2 Q(Polynomial_1(CGAL::Gmpz(0), a[0], b[0]),
                         Polynomial_1(CGAL::Gmpz(1), a.degree() >= 1 ? a[1] : CGAL::Gmpz(0),
                                      b.degree() >= 1 ? b[1] : CGAL::Gmpz(0)));
    std::vector<Polynomial_1> pc;
    for (int i = 0; i <= P.degree(); ++i) pc.emplace_back(P[i]);
    const Polynomial_1 R = CGAL::Polynomial_traits_d<Polynomial_2>::Resultant()(
        Polynomial_2(pc.begin(), pc.end()), Q);
    const Polynomial_1 E = internal::eliminate(P, Q);
    if (R.is_zero()) {
      EXPECT_TRUE(E.is_zero());
    } else {
      EXPECT_EQ(E, CGAL::canonicalize(CGAL::Polynomial_traits_d<Polynomial_1>::Make_square_free()(R)));
    }
    // Descartes on (lo, hi) against CGAL's exact real roots of P.
    const Rational lo(coeff(g), 7), hi = lo + Rational(1 + trial % 5, 3);
    std::size_t inside = 0;
    for (const auto& root : internal::real_roots(P))
      if (root > internal::to_bound(lo) && root < internal::to_bound(hi)) ++inside;
    const int v = internal::descartes_variations(cgal_sf, lo, hi);
    EXPECT_GE(v, static_cast<int>(inside));
    EXPECT_EQ(v % 2, static_cast<int>(inside % 2));
  }
}

}  // namespace
}  // namespace ponyx

#include <ponyx/lab/validate.hpp>
#include <ponyx/solve.hpp>

namespace ponyx {
namespace {

// With descriptions, the tangent case's filtered path takes s's polynomial
// from the critical polynomial's square-free factors, the exact kernel from
// its own root isolation: both must be the same polynomial. The outputs'
// polynomials are norms of resultants over Q(a) (multi-modular); each must
// divide the resultant over Q against s's polynomial (FLINT's evaluation and
// interpolation, itself checked against CGAL above), and the enclosures of
// both paths meet, the filtered ones 2^-bits tight.
TEST(FastPath, DescriptionsMatchTheExactKernel) {
  std::size_t compared = 0, identical = 0, divisors = 0, by_filter = 0;
  long degree_new = 0, degree_over_q = 0;
  auto poly = [](const Certified_number& c) {
    std::vector<CGAL::Gmpz> z;
    for (const Integer& k : c.algebraic->coefficients) z.emplace_back(k.get_mpz_t());
    return internal::Polynomial_1(z.begin(), z.end());
  };
  auto compare = [&](const Certified_number& a, const Certified_number& b, const Certified_number& q,
                     const char* what) {
    SCOPED_TRACE(what);
    EXPECT_FALSE(a.upper < b.lower || b.upper < a.lower);
    EXPECT_TRUE(a.exact || a.relative_width_at_most(64));
    if (!b.algebraic) {
      EXPECT_FALSE(a.algebraic && !b.exact);
      return;
    }
    ASSERT_TRUE(a.algebraic.has_value() || a.exact);
    if (a.exact) return;
    ++compared;
    if (a.algebraic->coefficients == b.algebraic->coefficients) ++identical;
    if (!q.algebraic) return;
    const internal::Polynomial_1 pa = poly(a), pq = poly(q);
    EXPECT_LE(pa.degree(), pq.degree());
    EXPECT_TRUE(CGAL::divides(pa, pq));
    ++divisors;
    degree_new += pa.degree();
    degree_over_q += pq.degree();
  };
  std::vector<std::string> families = validation_families();
  for (const std::string& family : families) {
    std::size_t i = 0;
    for (const Instance& in : make_family(family, 8, 4242)) {
      SCOPED_TRACE(family + " " + std::to_string(i));
      Solve_options o = describing(i++ % 4 == 0 ? Algebraic_output::all : Algebraic_output::parameter);
      o.statistics = true;
      const Result a = solve(in, Method::two_robot, o);
      if (a.case_label != "tangent") continue;
      std::size_t fallbacks = 1;
      for (const auto& [name, count] : a.statistics)
        if (name == "exact_fallbacks") fallbacks = count;
      if (fallbacks != 0) continue;
      ++by_filter;
      Result b, q;
      {
        internal::Tangent_filter_off exact_kernel;
        b = solve(in, Method::two_robot, o);
      }
      {
        internal::Norm_resultants_off over_q;
        q = solve(in, Method::two_robot, o);
      }
      ASSERT_EQ(a.handovers.size(), 1u);
      ASSERT_EQ(b.handovers.size(), 1u);
      ASSERT_EQ(q.handovers.size(), 1u);
      compare(*a.parameter, *b.parameter, *q.parameter, "s");
      compare(a.delivery_time, b.delivery_time, q.delivery_time, "T");
      compare(a.handovers[0].x, b.handovers[0].x, q.handovers[0].x, "x");
      compare(a.handovers[0].y, b.handovers[0].y, q.handovers[0].y, "y");
      compare(a.handovers[0].time, b.handovers[0].time, q.handovers[0].time, "t");
    }
  }
  std::cout << "  tangent instances by the filtered path: " << by_filter << ", descriptions compared: "
            << compared << ", identical on both paths: " << identical << ", divisors of the resultant over Q: "
            << divisors << " (degrees " << degree_new << " against " << degree_over_q << " in all)\n";
  EXPECT_GE(by_filter, 30u);
  EXPECT_GE(compared, 50u);
  EXPECT_EQ(identical, compared);
}

}  // namespace
}  // namespace ponyx
