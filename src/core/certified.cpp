// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/certified.hpp>

#include <cmath>

namespace ponyx {

Certified_number Certified_number::from_rational(const Rational& q) {
  Certified_number c;
  c.lower = c.upper = q;
  c.value = to_nearest_double(q);
  c.exact = true;
  return c;
}

Certified_number Certified_number::from_bounds(const Rational& lo, const Rational& hi, int bits) {
  if (lo == hi) return from_rational(lo);
  const int digits = decimal_digits_for_bits(bits);
  Certified_number c;
  c.lower = round_to_decimal(lo, digits, true);
  c.upper = round_to_decimal(hi, digits, false);
  c.value = to_nearest_double((lo + hi) / 2);
  return c;
}

bool Certified_number::relative_width_at_most(int bits) const {
  if (lower == upper) return true;
  if (lower <= 0 && upper >= 0) return false;
  // With lower = ln/ld, upper = un/ud (ld, ud > 0) and m = min(|lower|, |upper|):
  // (un ld − ln ud) 2^bits <= ln ud (m = lower > 0) or −un ld (m = −upper > 0),
  // both sides multiplied by ld ud: integers only, no gcd.
  const mpz_srcptr ln = lower.get_num().get_mpz_t(), ld = lower.get_den().get_mpz_t();
  const mpz_srcptr un = upper.get_num().get_mpz_t(), ud = upper.get_den().get_mpz_t();
  Integer width, t, bound;
  mpz_mul(width.get_mpz_t(), un, ld);
  mpz_mul(t.get_mpz_t(), ln, ud);
  width -= t;
  mpz_mul_2exp(width.get_mpz_t(), width.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
  if (lower > 0) {
    bound = t;
  } else {
    mpz_mul(bound.get_mpz_t(), un, ld);
    mpz_neg(bound.get_mpz_t(), bound.get_mpz_t());
  }
  return width <= bound;
}

}  // namespace ponyx
