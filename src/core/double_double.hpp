// SPDX-License-Identifier: LGPL-3.0-or-later
// Double-double balls: rigorous enclosures at about 100 bits without MPFR.
//
// A Ball is the set [c − r, c + r] where the centre c = hi + lo is the exact
// sum of two doubles (|lo| <= ulp(hi)/2) and r >= 0 is a double. Arithmetic
// runs in round-to-nearest (never inside a Protect_FPU_rounding scope: the
// callers check fegetround()). Centres are computed by the double-word
// algorithms of Joldes, Muller and Popescu, "Tight and rigorous error bounds
// for basic building blocks of double-word arithmetic", ACM TOMS 44 (2017):
// DWPlusDW (Alg. 6, relative error <= 3u² + 13u³) and DWTimesDW3 (Alg. 12,
// <= 4u²), u = 2^-53. Each radius adds 2^-101 |centre| (= 32u², a margin of
// 8x over those bounds) to the propagated radii. Division and square root
// bound their centre's error a posteriori, from the residual a − c·b
// (a − c²), itself computed as a Ball: no bound on the quotient algorithm is
// assumed. Radii are sums of a few nonnegative rounded terms, inflated by
// (1 + 2^-49) (more than the rounding errors of the up to 9 operations a
// radius formula takes) plus 2^-1000 (any subnormal rounding).
//
// The bounds need every centre away from underflow and overflow: a result
// with 0 < |hi| < 2^-900 or |hi| > 2^900, an undefined square root or
// quotient (0 in the ball), or a non-finite value poisons the ball (r = +inf,
// which propagates); callers accept only finite radii.
#ifndef PONYX_INTERNAL_DOUBLE_DOUBLE_HPP
#define PONYX_INTERNAL_DOUBLE_DOUBLE_HPP

#include <ponyx/export.hpp>

#include <cmath>
#include <limits>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// √x correctly rounded in the current rounding mode (IEEE 754 requires it
/// of sqrt), by the SSE2 instruction where there is one: GCC does not expand
/// std::sqrt inline under -frounding-math, and the library call costs
/// several times the instruction. The instruction is a volatile asm, so the
/// compiler keeps it between the rounding-mode changes around it (GCC moves
/// plain floating-point code across them: CGAL's IA_opacify guards the same).
inline double hw_sqrt(double x) {
#if defined(__SSE2__) && defined(__GNUC__)
  double r;
  __asm__ volatile("sqrtsd %1, %0" : "=x"(r) : "x"(x));
  return r;
#else
  return std::sqrt(x);
#endif
}

}  // namespace ponyx::internal

// The operations are small and run in long chains: inlined always (GCC
// otherwise calls them, passing the balls through memory).
#if defined(__GNUC__)
#define PONYX_DD_INLINE inline __attribute__((always_inline))
#else
#define PONYX_DD_INLINE inline
#endif

// Functions that run long chains of ball operations are compiled twice,
// with and without the FMA instruction set, the version chosen when the
// program loads (GCC's target_clones: std::fma is then one instruction
// instead of a call into libm; both compute the same correctly rounded fma).
// Not under ThreadSanitizer, whose runtime is not up yet when the loader
// runs the clones' resolvers.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(__SANITIZE_THREAD__)
#define PONYX_DD_CLONES __attribute__((target_clones("fma", "default"), flatten))
#else
#define PONYX_DD_CLONES
#endif

namespace ponyx::internal::dd {

struct Ball {
  double hi = 0, lo = 0, r = 0;
  Ball() = default;
  Ball(double x) : hi(x) {}  // NOLINT: an exact double is an exact ball
  Ball(double h, double l, double rad) : hi(h), lo(l), r(rad) {}
  bool ok() const { return std::isfinite(r) && std::isfinite(hi) && std::isfinite(lo); }
};

namespace detail {
constexpr double rel = 0x1p-101;        // >= 8 × the centre's relative error bound
constexpr double grow = 1 + 0x1p-49;    // covers the rounding of a radius formula
constexpr double shrink = 1 - 0x1p-49;  // a rounded positive lower bound, made safe
constexpr double below = 1 - 0x1p-51;   // |hi| below · (rounded) <= |hi + lo|
constexpr double tiny = 0x1p-1000;
constexpr double poison = std::numeric_limits<double>::infinity();

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}
inline void fast_two_sum(double a, double b, double& s, double& e) {  // |a| >= |b| or a = 0
  s = a + b;
  e = b - (s - a);
}
// Centre of a + b (DWPlusDW, Alg. 6).
inline void add(double ah, double al, double bh, double bl, double& h, double& l) {
  double s, e, t, f;
  two_sum(ah, bh, s, e);
  two_sum(al, bl, t, f);
  e += t;
  fast_two_sum(s, e, s, e);
  e += f;
  fast_two_sum(s, e, h, l);
}
// Centre of a · b (DWTimesDW3, Alg. 12).
inline void mul(double ah, double al, double bh, double bl, double& h, double& l) {
  const double ph = ah * bh;
  const double pl = std::fma(ah, bh, -ph);
  const double tl0 = al * bl;
  const double tl1 = std::fma(ah, bl, tl0);
  const double cl2 = std::fma(al, bh, tl1);
  fast_two_sum(ph, pl + cl2, h, l);
}
// The checks of the header: poisons r when a centre is outside the range
// where the error bounds hold, or is not normalised (|lo| <= ulp(hi)/2 <=
// 2^-53 |hi|, which mag() and the lower bounds rely on).
PONYX_DD_INLINE Ball checked(double h, double l, double r) {
  const double m = std::abs(h);
  if (!(m == 0 || (m > 0x1p-900 && m < 0x1p900)) || !(std::abs(l) <= 0x1p-53 * m) ||
      !std::isfinite(r))
    r = poison;
  return {h, l, r};
}
inline double mag(const Ball& x) { return std::abs(x.hi) * (1 + 0x1p-52); }  // >= |centre|
}  // namespace detail

PONYX_DD_INLINE Ball operator+(const Ball& a, const Ball& b) {
  using namespace detail;
  double h, l;
  add(a.hi, a.lo, b.hi, b.lo, h, l);
  return checked(h, l, (a.r + b.r + rel * std::abs(h)) * grow + tiny);
}
inline Ball operator-(const Ball& a) { return {-a.hi, -a.lo, a.r}; }
PONYX_DD_INLINE Ball operator-(const Ball& a, const Ball& b) { return a + (-b); }
PONYX_DD_INLINE Ball operator*(const Ball& a, const Ball& b) {
  using namespace detail;
  double h, l;
  mul(a.hi, a.lo, b.hi, b.lo, h, l);
  // |xy − ab| <= |a| rb + |b| ra + ra rb for x in a, y in b
  return checked(h, l, (mag(a) * b.r + mag(b) * a.r + a.r * b.r + rel * std::abs(h)) * grow + tiny);
}
PONYX_DD_INLINE Ball operator/(const Ball& a, const Ball& b) {
  using namespace detail;
  const double bmin = (std::abs(b.hi) * below - b.r) * shrink;  // <= |y| for y in b
  if (!(bmin > 0) || !a.ok() || !b.ok()) return {a.hi / b.hi, 0, poison};
  // Centre c ≈ a/b: a quotient, its residual a − q1 b, a correction.
  const double q1 = a.hi / b.hi;
  double ph, pl, rh, rl;
  mul(b.hi, b.lo, q1, 0, ph, pl);
  add(a.hi, a.lo, -ph, -pl, rh, rl);
  double h, l;
  fast_two_sum(q1, rh / b.hi, h, l);
  // |a/b − c| = |a − c b| / |b|: the residual as a Ball.
  const Ball res = Ball(a.hi, a.lo, 0) - Ball(h, l, 0) * Ball(b.hi, b.lo, 0);
  const double bc = std::abs(b.hi) * below;  // <= |centre of b|
  const double err = ((mag(res) + res.r) / bc) * grow;
  // |x/y − a/b| <= (ra + |a/b| rb) / (|b| − rb)
  const double q = std::abs(h) * (1 + 0x1p-52) + err;  // >= |a/b|
  return checked(h, l, (err + (a.r + q * b.r) / bmin) * grow + tiny);
}
/// n/d of two integers below 2^53 held exactly in doubles (d != 0): the
/// quotient h, its remainder n − h·d (exact, by one FMA: the remainder of a
/// correctly rounded quotient is representable, and integers do not
/// underflow) and l = fl(rem/d): |n/d − (h + l)| = |rem/d − l| <= u |rem/d|
/// <= u · ulp(h)/2 <= 2^-106 |h|. The radius takes 2^-104 |h|.
PONYX_DD_INLINE Ball integer_quotient(double n, double d) {
  using namespace detail;
  if (n == 0) return Ball(0);
  const double h = n / d;
  const double l = std::fma(-h, d, n) / d;
  double hi, lo;
  fast_two_sum(h, l, hi, lo);
  return checked(hi, lo, std::abs(hi) * 0x1p-104 + tiny);
}

/// Square root of a ball certainly > 0 (otherwise poisoned).
PONYX_DD_INLINE Ball sqrt(const Ball& a) {
  using namespace detail;
  const double amin = (a.hi * below - a.r) * shrink;
  if (!(amin > 0) || !a.ok()) return {hw_sqrt(std::abs(a.hi)), 0, poison};
  const double q1 = hw_sqrt(a.hi);
  const double e = std::fma(-q1, q1, a.hi) + a.lo;
  double h, l;
  fast_two_sum(q1, e / (2 * q1), h, l);
  // |√a − c| = |a − c²| / (√a + c) <= |a − c²| / c
  const Ball res = Ball(a.hi, a.lo, 0) - Ball(h, l, 0) * Ball(h, l, 0);
  const double cmin = h * below;  // <= c
  const double err = ((mag(res) + res.r) / cmin) * grow;
  // |√x − √a| <= ra / (√x + √a) <= ra / √a, √a >= c − err
  const double root_min = (cmin - err) * shrink;
  if (!(root_min > 0)) return {h, l, poison};
  return checked(h, l, (err + a.r / root_min) * grow + tiny);
}

/// √x of a quantity known to be >= 0 (the formulas' adaptor): exact at an
/// exact 0, otherwise sqrt (poisoned unless certainly > 0).
inline Ball sqrt_nn(const Ball& x) {
  if (x.hi == 0 && x.lo == 0 && x.r == 0) return x;
  return sqrt(x);
}

}  // namespace ponyx::internal::dd

PONYX_END_EXPORTS
#endif
