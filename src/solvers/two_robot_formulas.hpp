// SPDX-License-Identifier: LGPL-3.0-or-later
// Formulas of docs/math.md §2 written once over a number-type adaptor `Ops`, so
// that the exact predicates (CORE::Expr), the MPFI enclosures and the
// double-interval filters evaluate the same expression. An adaptor maps a
// Rational to its type (o(q)), takes square roots (o.sqrt) and, for
// interval types, decides "certainly less" (o.less); o.integer(k) is a small
// integer constant.
#ifndef PONYX_INTERNAL_TWO_ROBOT_FORMULAS_HPP
#define PONYX_INTERNAL_TWO_ROBOT_FORMULAS_HPP

#include <ponyx/export.hpp>

#include "solvers/frame.hpp"

#include <optional>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

// ---- §2 item 3a: where segment KD enters F ---------------------------------
// M(λ) = K + λ (D − K). |KM| = v (a + |SM|) with λ d ≥ v a, squared:
//   d²(1 − v²) λ² − 2 (v a d + v² e·h) λ + v² (a² − k²) = 0.
// Only the frame's rationals are converted; the arithmetic is the number
// type's (exact for CORE::Expr, outward-rounded for intervals).
template <class Ops>
auto straight_c1(const Frame& f, const Ops& o) {
  return o.integer(-2) * (o(f.v) * o.sqrt(o(f.A)) * o.sqrt(o(f.d2)) + o(f.v2) * o(f.eh));
}
template <class Ops>
auto straight_c2(const Frame& f, const Ops& o) {
  return o(f.d2) * (o.integer(1) - o(f.v2));
}
template <class Ops, class N>
auto straight_discriminant(const Frame& f, const Ops& o, const N& c1, const N& c2) {
  return c1 * c1 - o.integer(4) * c2 * (o(f.v2) * (o(f.A) - o(f.k2)));
}
template <class Ops>
auto straight_discriminant(const Frame& f, const Ops& o) {
  return straight_discriminant(f, o, straight_c1(f, o), straight_c2(f, o));
}
// The root (−c1 ± √disc)/(2 c2) from the coefficients and √disc.
template <class N>
N straight_root_of(const N& c1, const N& c2, const N& root, const N& two, int root_sign) {
  return (-c1 + (root_sign > 0 ? root : -root)) / (two * c2);
}
template <class Ops>
auto straight_lambda(const Frame& f, const Ops& o, int root_sign) {
  auto c2 = straight_c2(f, o);
  auto c1 = straight_c1(f, o);
  auto r = o.sqrt(straight_discriminant(f, o, c1, c2));
  return straight_root_of(c1, c2, r, o.integer(2), root_sign);
}

/// Which root λ of §2 item 3a's quadratic is valid (0 <= λ <= 1 and
/// λ|KD| >= va), decided with the enclosures of an interval adaptor; the
/// discriminant must be known to be >= 0. nullopt: undecided at this
/// precision; otherwise the valid root's sign (+1 or −1), or 0: none valid.
/// (With the coefficients c1, c2 and the discriminant already enclosed.)
template <class Ops, class N>
std::optional<int> decide_straight_root(const Frame& f, const Ops& o, const N& c1, const N& c2,
                                        const N& disc) {
  const auto zero = o.integer(0), one = o.integer(1), two = o.integer(2);
  const auto va = o(f.v) * o.sqrt(o(f.A)), d = o.sqrt(o(f.d2));
  const auto r = o.sqrt(disc);
  // c2 < 0, so the root with +sqrt is the smaller one: test it first.
  for (int s : {+1, -1}) {
    auto lam = straight_root_of(c1, c2, r, two, s);
    auto lam_d = lam * d;
    if (o.less(lam, zero) || o.less(one, lam) || o.less(lam_d, va)) continue;  // invalid for sure
    if (o.less(zero, lam) && o.less(lam, one) && o.less(va, lam_d))
      return s;           // valid for sure
    return std::nullopt;  // undecided
  }
  return 0;  // neither root is valid
}
template <class Ops>
std::optional<int> decide_straight_root(const Frame& f, const Ops& o) {
  const auto c1 = straight_c1(f, o), c2 = straight_c2(f, o);
  return decide_straight_root(f, o, c1, c2, straight_discriminant(f, o, c1, c2));
}

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
