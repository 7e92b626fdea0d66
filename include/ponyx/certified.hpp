// SPDX-License-Identifier: LGPL-3.0-or-later
// Certified real numbers: a proved rational enclosure, and, for algebraic
// values, the defining integer polynomial with an isolating interval
// (docs/math.md §3).
//
// A Certified_number is a value: copy it, share it read-only across threads.
#ifndef PONYX_CERTIFIED_HPP
#define PONYX_CERTIFIED_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <optional>
#include <string>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx {

/// A real algebraic number: the unique root of `polynomial` in [lower, upper].
struct Algebraic_description {
  std::vector<Integer> coefficients;  ///< ascending: c0 + c1 x + ... ; square-free
  Rational lower, upper;              ///< isolating interval (closed)
};

/// A real number known through a proved enclosure lower <= x <= upper.
struct Certified_number {
  Rational lower, upper;
  double value = 0;      ///< a double near x (the nearest when the enclosure allows)
  bool exact = false;    ///< lower == upper == x
  std::optional<Algebraic_description> algebraic;

  static Certified_number from_rational(const Rational& q);
  /// The enclosure [lo, hi] rounded outward to decimals of enough digits
  /// for `bits` relative bits (exact when lo == hi); value = nearest double
  /// of the midpoint.
  static Certified_number from_bounds(const Rational& lo, const Rational& hi, int bits);
  bool contains(const Rational& q) const { return lower <= q && q <= upper; }
  /// (upper - lower) / min(|lower|, |upper|) <= 2^-bits, or exact; an enclosure
  /// of a value that may be zero is never relatively tight.
  bool relative_width_at_most(int bits) const;
};

}  // namespace ponyx

PONYX_END_EXPORTS
#endif
