// SPDX-License-Identifier: LGPL-3.0-or-later
// Double-precision interval arithmetic for the filtered paths: CGAL's
// Interval_nt<false>, valid only inside an Upward_rounding scope (the FPU
// rounds upward there), and the conversions of exact rationals into it.
// Every enclosure here contains the exact value; a filter that cannot decide
// from them hands the question to MPFI or GMP.
#ifndef PONYX_INTERNAL_DOUBLE_INTERVAL_HPP
#define PONYX_INTERNAL_DOUBLE_INTERVAL_HPP

#include <ponyx/number.hpp>

#include "core/double_double.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace ponyx::internal {

using Double_interval = CGAL::Interval_nt<false>;        ///< only inside Upward_rounding
using Upward_rounding = CGAL::Protect_FPU_rounding<true>;

/// z as a double when it is an integer of at most 53 bits (one limb: the
/// common case, without mpz_sizeinbase and mpz_get_d).
inline bool small_integer(mpz_srcptr z, double& d) {
  const std::size_t size = mpz_size(z);
  if (size == 0) {
    d = 0;
    return true;
  }
  if (size != 1) return false;
  const mp_limb_t limb = mpz_getlimbn(z, 0);
  if (limb >> 53) return false;
  d = mpz_sgn(z) > 0 ? static_cast<double>(limb) : -static_cast<double>(limb);
  return true;
}

/// q near enough (a float phase's guesses decide nothing): the quotient of
/// two exact doubles where possible, which mpq_get_d takes ~10x longer for.
inline double to_double(const Rational& q) {
  double n, d;
  if (small_integer(mpq_numref(q.get_mpq_t()), n) && small_integer(mpq_denref(q.get_mpq_t()), d))
    return n / d;
  return q.get_d();
}

/// Encloses z; inside Upward_rounding only. Longer integers than
/// small_integer's: mpz_get_d truncates toward zero, so z lies between it and
/// its next double away from zero.
inline Double_interval to_I(mpz_srcptr z) {
  if (double d; small_integer(z, d)) return Double_interval(d);
  const double d = mpz_get_d(z);
  return d > 0 ? Double_interval(d, std::nextafter(d, HUGE_VAL))
               : Double_interval(std::nextafter(d, -HUGE_VAL), d);
}

/// Encloses q; inside Upward_rounding only. Numerator and denominator
/// enclosed, then one upward-rounded interval division: exact doubles up to
/// 53 bits (CGAL::to_interval goes through MPFR, ~40x slower).
inline Double_interval to_I(const Rational& q) {
  const mpz_srcptr n = mpq_numref(q.get_mpq_t()), d = mpq_denref(q.get_mpq_t());
  if ((mpz_size(n) <= 1 && mpz_size(d) <= 1) ||
      (mpz_sizeinbase(n, 2) <= 1000 && mpz_sizeinbase(d, 2) <= 1000))
    return mpz_cmp_ui(d, 1) == 0 ? to_I(n) : to_I(n) / to_I(d);
  const std::pair<double, double> p = CGAL::to_interval(q);
  return Double_interval(p.first, p.second);
}

/// Square root of a quantity known to be >= 0, in the upward mode throughout
/// (CGAL::sqrt switches the rounding mode twice): r = √inf rounded up, so
/// inf/r <= √inf, and −((−inf)/r) is inf/r rounded down (-frounding-math keeps
/// the compiler from folding the negations; CGAL::IA_opacify keeps the
/// quotient inside the upward scope, which GCC would move plain arithmetic
/// out of).
inline Double_interval sqrt_nn(const Double_interval& x) {
  if (!(x.sup() > 0)) return Double_interval(0);
  const double hi = hw_sqrt(x.sup());
  const double lo = x.inf();
  if (!(lo > 0)) return Double_interval(0, hi);
  return Double_interval(-CGAL::IA_opacify(-lo / hw_sqrt(lo)), hi);
}
inline double sqrt_nn(double x) { return hw_sqrt(std::max(0.0, x)); }

}  // namespace ponyx::internal

#endif
