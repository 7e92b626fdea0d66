// SPDX-License-Identifier: LGPL-3.0-or-later
// Certified decimal enclosures of double-double balls in machine integers.
#ifndef PONYX_INTERNAL_BALL_DECIMAL_HPP
#define PONYX_INTERNAL_BALL_DECIMAL_HPP

#include <ponyx/export.hpp>

#include "core/double_double.hpp"

#include <ponyx/certified.hpp>


PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The ball's ends rounded outward to decimal_digits_for_bits(bits)
/// significant digits, as Certified_number::from_bounds rounds (value = the
/// centre rounded to nearest), provided the result is relatively tight to
/// 2^-bits. Computed with 128-bit integers from the ball scaled by 10^sh
/// (itself a ball, so every bound stays proved); when the scaled end lies
/// within 2^-32 of an integer the rounding direction is not certain and
/// the GMP conversion (decimal_bound) takes over, as it does out of range
/// (more than 27 digits, |sh| > 44) — so the result is that of the exact
/// rounding of a value between the ball's end and its scaled enclosure.
/// Written into `out` (its numbers' limbs reused); false, with `out`
/// unspecified: not tight, a poisoned ball, or one not bounded away from 0.
bool certified_ball(const dd::Ball& b, int bits, Certified_number& out);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
