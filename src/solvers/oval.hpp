// SPDX-License-Identifier: LGPL-3.0-or-later
// The boundary of F, the inner loop of the Cartesian oval |KM| = v(a + |SM|)
// (docs/math.md §2.2), written once over the number type N of the caller:
// double, CGAL::Interval_nt, the MPFI Interval, the double-double Ball.
// N needs + − * /; square roots (of quantities known to be >= 0) are taken
// by the caller's `sqrt`, which decides how (directed rounding, clamping).
//
// Parametrisation by s = |SM|, with e = K − S, e⊥ = (−e_y, e_x), k² = |e|²,
// w = D − S, p = e·w, q = ±e⊥·w (D's side):
//   α(s) = c0 + c1 s + c2 s²,  c0 = (k² − v²a²)/(2k²), c1 = −v²a/k², c2 = (1 − v²)/(2k²),
//   |β(s)| = √(s²/k² − α²),    M = S + α e + β e⊥,
//   |MD|² = ((αk² − p)² + (βk² − q)²)/k²   (a sum of squares: tight near D),
//   f(s) = |KM| + |MD| = v(a + s) + |MD|.
// The polar form around S (a picture's sampling, the float-sampling
// baseline): in direction u, |SM| = r with r = c/(b + √(b² + (v² − 1)c)),
// b = e·u + v²a, c = k² − v²a² (the positive root of |KM|² = v²(a + r)²).
#ifndef PONYX_SOLVERS_OVAL_HPP
#define PONYX_SOLVERS_OVAL_HPP

#include <ponyx/export.hpp>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal::oval {

/// α(s) from s and s².
template <class N>
N alpha(const N& c0, const N& c1, const N& c2, const N& s, const N& s2) {
  return c0 + c1 * s + c2 * s2;
}
/// α(s) from its definition (k² + s² − v²(a + s)²)/(2k²), given k², s² and
/// v²(a + s)² (the exact path's enclosures evaluate this form).
template <class N>
N alpha_from_definition(const N& k2, const N& s2, const N& v2_as2, const N& two_k2) {
  return (k2 + s2 - v2_as2) / two_k2;
}
/// α'(s).
template <class N>
N alpha_slope(const N& c1, const N& c2, const N& s) {
  return c1 + (c2 + c2) * s;
}
/// |β(s)| = √(s²/k² − α²), from s²/k² as the caller encloses it.
template <class N, class Sqrt>
N abs_beta(const N& s2_over_k2, const N& alpha, Sqrt sqrt) {
  return sqrt(s2_over_k2 - alpha * alpha);
}
/// |MD| = √((αk² − p)² + (βk² − q)²)/k, with β >= 0 on D's side (q >= 0 there).
template <class N, class Sqrt>
N distance_to_D(const N& alpha, const N& beta, const N& k2, const N& inv_k2, const N& p,
                const N& q, Sqrt sqrt) {
  const N x = alpha * k2 - p, y = beta * k2 - q;
  return sqrt((x * x + y * y) * inv_k2);
}
/// |MD| = √(s² − 2(αp + βq) + |SD|²), the law of cosines (p, q unscaled:
/// here M − S = αe + βe⊥ with |e| = k, so e·w = p and e⊥·w = q enter as is).
template <class N, class Sqrt>
N distance_to_D_by_cosines(const N& s2, const N& alpha, const N& beta, const N& p, const N& q,
                           const N& W, const N& two, Sqrt sqrt) {
  return sqrt(s2 - two * (alpha * p + beta * q) + W);
}
/// M = S + α e + β e⊥ (β signed: its sign is D's side of line SK).
template <class N>
struct Point {
  N x, y;
};
template <class N>
Point<N> point(const N& Sx, const N& Sy, const N& ex, const N& ey, const N& alpha, const N& beta) {
  return {Sx + alpha * ex - beta * ey, Sy + alpha * ey + beta * ex};
}
/// The polar radius r(u) of the boundary around S in direction u, from
/// e·u, k², v and a (needs v > 1 and k > va).
template <class N, class Sqrt>
N polar_radius(const N& e_dot_u, const N& k2, const N& v, const N& a, Sqrt sqrt) {
  const N b = e_dot_u + v * v * a, c = k2 - v * v * a * a;
  return c / (b + sqrt(b * b + (v * v - 1) * c));
}

}  // namespace ponyx::internal::oval

PONYX_END_EXPORTS
#endif
