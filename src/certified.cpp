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
  Rational width = upper - lower;
  Rational m = lower > 0 ? lower : -upper;  // min(|lower|, |upper|)
  Rational scale = m;
  mpq_div_2exp(scale.get_mpq_t(), scale.get_mpq_t(), static_cast<mp_bitcnt_t>(bits));
  return width <= scale;
}

}  // namespace ponyx
