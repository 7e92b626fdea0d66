// SPDX-License-Identifier: LGPL-3.0-or-later
// Sums of square roots, exactly: implemented with CORE::Expr in two_robot.cpp,
// so that the other solvers (online.cpp) need not include CORE.
#ifndef PONYX_SOLVERS_ROOT_SUMS_HPP
#define PONYX_SOLVERS_ROOT_SUMS_HPP

#include <ponyx/export.hpp>

#include <ponyx/certified.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// (√p + √q)/c certified, with the polynomial (c²x² − p − q)² − 4pq when `describe`.
Certified_number certify_root_sum(const Rational& p, const Rational& q, const Rational& c,
                                  int bits, bool describe);

/// Exact sign of (√p1 + √q1)/c1 − (√p2 + √q2)/c2 (all p, q >= 0, c > 0).
int compare_root_sums(const Rational& p1, const Rational& q1, const Rational& c1,
                      const Rational& p2, const Rational& q2, const Rational& c2);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
