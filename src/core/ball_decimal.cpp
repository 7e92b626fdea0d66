// SPDX-License-Identifier: LGPL-3.0-or-later
// Double-double balls to certified decimals (ball_decimal.hpp): the ends of
// b · 10^sh rounded outward in 128-bit integers, GMP's exact rounding where
// an end lies too near an integer.
#include "core/ball_decimal.hpp"
#include "core/interval.hpp"
#include "core/words.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ponyx {
namespace internal {
namespace {
using words::i128;
using words::set_decimal;

constexpr int scale_bits = 32;  // the ends are summed in units of 2^-32

// floor and ceil of x · 2^32 for a finite double x with |x| < 2^94,
// exactly, from x's bits: |x| = m 2^e with an integer m < 2^53.
void scaled(double x, i128& down, i128& up) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0 && m == 0) {
    down = up = 0;
    return;
  }
  int e = -1074;  // subnormal
  if (biased != 0) {
    m |= std::uint64_t{1} << 52;
    e = biased - 1075;
  }
  const int shift = e + scale_bits;  // |x| 2^32 = m 2^shift
  i128 q;
  bool rest = false;
  if (shift >= 0) {
    q = static_cast<i128>(m) << shift;
  } else if (shift > -64) {
    q = static_cast<i128>(m >> -shift);
    rest = (m & ((std::uint64_t{1} << -shift) - 1)) != 0;
  } else {
    q = 0;
    rest = true;
  }
  // x >= 0: floor = q, ceil = q + rest; x < 0: floor = −(q + rest), ceil = −q
  if (bits >> 63 == 0) {
    down = q;
    up = rest ? q + 1 : q;
  } else {
    down = rest ? -(q + 1) : -q;
    up = -q;
  }
}

i128 ten_to(int k) {  // 0 <= k <= 38
  static const auto table = [] {
    std::array<i128, 39> t{};
    t[0] = 1;
    for (std::size_t i = 1; i < t.size(); ++i) t[i] = t[i - 1] * 10;
    return t;
  }();
  return table[static_cast<std::size_t>(k)];
}

// The lower and the upper end of b, each rounded outward to `digits`
// significant decimals: N · 10^-sh. The rounding of decimal_bound (toward
// zero, or away from zero unless exact, with 10^(digits−1) <= |N| < 10^digits
// before rounding away), applied to the ends of the ball b · 10^sh. False
// when out of range or when an end is within 2^-32 of an integer.
bool decimal_ends(const dd::Ball& b, int digits, i128 (&N)[2], long (&sh)[2]) {
  static constexpr double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};  // exact
  // The ends' sign is hi's when |hi + lo| > r.
  const double mag = std::abs(b.hi);
  if (!(mag * (1 - 0x1p-50) > b.r * (1 + 0x1p-50))) return false;
  const bool negative = b.hi < 0;
  const double sign = negative ? -1 : 1;
  std::uint64_t bits;
  std::memcpy(&bits, &mag, sizeof bits);
  const long ex = static_cast<long>((bits >> 52) & 0x7ff) - 1022;  // 2^(ex−1) <= |hi| < 2^ex
  if (ex < -1000) return false;  // subnormal (a ball poisons those anyway)
  long E = static_cast<long>(std::floor(static_cast<double>(ex - 1) * 0.30102999566398120)) + 1;
  // Y = b · 10^s and its centre's terms, scaled (kept for the other end:
  // both ends nearly always share s).
  long ys = 0;
  bool have = false;
  i128 centre_down = 0, centre_up = 0, r_down = 0, r_up = 0;
  constexpr i128 unit = static_cast<i128>(1) << scale_bits;
  for (int k = 0; k < 2; ++k) {
    const bool down = k == 0;
    bool done = false;
    for (int guard = 0; guard < 4 && !done; ++guard) {
      const long s = digits - E;
      if (!have || s != ys) {
        dd::Ball Y;
        if (s >= 0 && s <= 22) Y = b * dd::Ball(p10[s]);
        else if (s > 22 && s <= 44) Y = b * dd::Ball(1e22) * dd::Ball(p10[s - 22]);
        else if (s < 0 && s >= -22) Y = b / dd::Ball(p10[-s]);
        else return false;
        if (!Y.ok() || !(std::abs(Y.hi) < 0x1p93)) return false;
        i128 d, u;
        scaled(sign * Y.hi, centre_down, centre_up);
        scaled(sign * Y.lo, d, u);
        centre_down += d;
        centre_up += u;
        scaled(Y.r, r_down, r_up);
        ys = s;
        have = true;
      }
      // |end| = |centre| − r (lower end of a positive b, upper of a negative
      // one) or |centre| + r, in units of 2^-32 rounded down (lo) and up (hi).
      const bool inner = down != negative;
      const i128 lo = inner ? centre_down - r_up : centre_down + r_down;
      const i128 hi = inner ? centre_up - r_down : centre_up + r_up;
      if (lo < 0) return false;
      const i128 Z = lo >> scale_bits;  // floor(|end|) unless it is ambiguous
      bool exact;
      if (lo == hi && lo % unit == 0) exact = true;
      else if (lo % unit != 0 && hi < (Z + 1) * unit) exact = false;
      else return false;
      if (Z < ten_to(digits - 1)) { --E; continue; }
      if (Z >= ten_to(digits)) { ++E; continue; }
      N[k] = !exact && down == negative ? Z + 1 : Z;
      if (negative) N[k] = -N[k];
      sh[k] = s;
      done = true;
    }
    if (!done) return false;
  }
  return true;
}

// The exact value of a + b + c (doubles) as m · 2^e.
void exact_sum(double a, double b, double c, Integer& m, long& e) {
  int exps[3];
  long mants[3];
  long emin = 0;
  bool any = false;
  const double terms[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    mants[i] = 0;
    if (terms[i] == 0) continue;
    const double frac = std::frexp(terms[i], &exps[i]);  // terms[i] = frac 2^exp
    mants[i] = static_cast<long>(std::ldexp(frac, 53));  // exact: 53 bits
    exps[i] -= 53;
    emin = any ? std::min<long>(emin, exps[i]) : exps[i];
    any = true;
  }
  m = 0;
  e = emin;
  Integer term;
  for (int i = 0; i < 3; ++i) {
    if (mants[i] == 0) continue;
    mpz_set_si(term.get_mpz_t(), mants[i]);
    mpz_mul_2exp(term.get_mpz_t(), term.get_mpz_t(), static_cast<mp_bitcnt_t>(exps[i] - emin));
    m += term;
  }
}
}  // namespace

PONYX_DD_CLONES bool certified_ball(const dd::Ball& b, int bits, Certified_number& c) {
  if (!b.ok()) return false;
  c.algebraic.reset();
  c.value = b.hi + b.lo;  // the centre, rounded to nearest
  if (b.r == 0) {
    c.lower = exact_rational(b.hi) + exact_rational(b.lo);
    c.upper = c.lower;
    c.exact = true;
    return true;
  }
  c.exact = false;
  const int digits = decimal_digits_for_bits(bits);
  i128 N[2];
  long sh[2];
  if (digits <= 27 && decimal_ends(b, digits, N, sh)) {
    const i128 lo = N[0], hi = N[1];
    const long sl = sh[0], su = sh[1];
    if (sl == su) {
      // (hi − lo) / min(|lo|, |hi|) <= 2^-bits: lo, hi of one sign, and the
      // integer hi − lo at most floor(min / 2^bits).
      if ((lo > 0) != (hi > 0) || lo == 0 || hi == 0) return false;
      const i128 m = lo > 0 ? lo : -hi;
      if (!(hi - lo <= (bits < 127 ? m >> bits : 0))) return false;
      set_decimal(c.lower, lo, sl);
      set_decimal(c.upper, hi, su);
      return true;
    }
    set_decimal(c.lower, lo, sl);
    set_decimal(c.upper, hi, su);
  } else {  // the exact conversion of the ball's ends
    Integer m;
    long e = 0;
    exact_sum(b.hi, b.lo, -b.r, m, e);
    c.lower = decimal_bound(m, e, digits, true);
    exact_sum(b.hi, b.lo, b.r, m, e);
    c.upper = decimal_bound(m, e, digits, false);
  }
  return c.relative_width_at_most(bits);
}

}  // namespace internal
}  // namespace ponyx
