// SPDX-License-Identifier: LGPL-3.0-or-later
// Exact numbers of ponyx: every input coordinate and speed is a rational.
#ifndef PONYX_NUMBER_HPP
#define PONYX_NUMBER_HPP

#include <ponyx/export.hpp>

#include <gmpxx.h>
#include <string>
#include <string_view>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// The sign of an exact predicate (CGAL's Sign, without CGAL).
enum class Sign { negative = -1, zero = 0, positive = 1 };

/// Exact rational number (GMP). Inputs are never rounded. Values must be
/// canonical, as GMP's arithmetic assumes: a Rational built from a numerator
/// and a denominator by hand (`Rational(106, 100)`) needs `canonicalize()`
/// before it is handed to ponyx (parse_rational, the JSON readers and every
/// ponyx function return canonical values; validate() does not check this).
using Rational = mpq_class;
/// Exact integer (GMP).
using Integer = mpz_class;

/// Limits that keep a single number of reasonable size (absurd sizes are
/// input errors, not hours of arithmetic).
struct Number_limits {
  std::size_t max_chars = 1000;  ///< length of the literal text
  long max_exponent = 1000;      ///< |decimal exponent|
};

/// Parses the exact value of a decimal literal (`-12.5e-3`, the JSON number
/// grammar, leading `+` allowed in strings) or a fraction `p/q`.
/// Returns false and sets `why` when the text is not such a number (NaN,
/// Infinity, hex, empty, trailing garbage, zero denominator) or exceeds the limits.
bool parse_rational(std::string_view text, Rational& out, std::string& why,
                    const Number_limits& limits = {});

/// n · 10^exp10 (canonical; the factors 2 and 5 are cancelled directly,
/// without a gcd).
Rational decimal_rational(Integer n, long exp10);

/// Exact textual form: a terminating decimal when the value has one of at
/// most `max_digits` fractional digits (plain, or `d.ddde-X` when long),
/// otherwise `p/q`. parse_rational reads it back exactly.
std::string to_exact_string(const Rational& q, std::size_t max_digits = 100000);

/// Decimal string with `digits` significant digits, rounded toward -inf
/// (`down` = true) or +inf; the result is an exact rational bound of q.
std::string to_directed_decimal(const Rational& q, int digits, bool down);
/// Significant decimal digits with which certified enclosures of relative
/// width 2^-bits are printed (rounded outward): ceil((bits + 6) log10 2) + 2.
int decimal_digits_for_bits(int bits);
/// The value of to_directed_decimal(q, digits, down) as a rational (no text:
/// any number of digits).
Rational round_to_decimal(const Rational& q, int digits, bool down);

/// Nearest double to q (round to nearest, ties to even), exactly.
double to_nearest_double(const Rational& q);

/// The rational a finite double is, exactly (every finite double is a dyadic
/// rational). NaN and infinities are the caller's to exclude.
Rational exact_rational(double x);

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
