// SPDX-License-Identifier: LGPL-3.0-or-later
// Exact real algebraic numbers (CGAL's Algebraic_kernel_d_1 over GMP
// integers, Descartes isolation) and small polynomial helpers.
// Heavy header: include only from the few .cpp files that need it.
#ifndef PONYX_INTERNAL_ALGEBRAIC_HPP
#define PONYX_INTERNAL_ALGEBRAIC_HPP

#include <ponyx/export.hpp>

#include <ponyx/certified.hpp>
#include <ponyx/error.hpp>

#include "core/flint_poly.hpp"
#include "core/interval.hpp"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>

#include <functional>
#include <optional>
#include <vector>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

using AK = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using Polynomial_1 = AK::Polynomial_1;
using Algebraic_real_1 = AK::Algebraic_real_1;
using Bound = AK::Bound;
/// Bivariate integer polynomial: outer variable s (the parameter), inner x.
using Polynomial_2 = CGAL::Polynomial<Polynomial_1>;

/// Polynomial with rational coefficients, ascending powers.
using Rational_polynomial = std::vector<Rational>;

inline Rational to_rational(const Bound& b) { return Rational(b.mpq()); }
inline Bound to_bound(const Rational& q) { return Bound(q.get_mpq_t()); }

/// Primitive integer polynomial proportional to P (denominators cleared).
Polynomial_1 to_integer_polynomial(const Rational_polynomial& P);
/// The same for a FLINT rational or integer polynomial.
Polynomial_1 to_integer_polynomial(const Qpoly& P);
Polynomial_1 to_integer_polynomial(const Zpoly& P);
/// The bivariate integer polynomial (outer s, inner x) l · sum_k x^k P_k(s),
/// with l the least common multiple of all denominators; P_k by power of x.
Polynomial_2 to_integer_bivariate(const std::vector<Qpoly>& by_x);
/// P(alpha x + beta).
Rational_polynomial compose_linear(const Rational_polynomial& P, const Rational& alpha,
                                   const Rational& beta);
std::vector<Integer> coefficients(const Polynomial_1& P);

/// All real roots of P (P != 0), increasing.
std::vector<Algebraic_real_1> real_roots(const Polynomial_1& P);

/// Sign variations of P on (lo, hi) after the Moebius map onto (0, inf): an
/// upper bound on the number of roots there with the same parity; 0 or 1 is exact.
int descartes_variations(const Polynomial_1& P, const Rational& lo, const Rational& hi);
enum class Isolation { none, one, unknown };
/// Whether [lo, hi] holds no root of P, exactly one (proved), or is undecided.
Isolation isolates_one_root(const Polynomial_1& P, const Rational& lo, const Rational& hi);

/// Square-free part of Res_s(P(s), Q(x, s)): it vanishes at x whenever
/// P(s) = 0 and Q(x, s) = 0. Zero when P and Q share a factor.
Polynomial_1 eliminate(const Polynomial_1& P, const Polynomial_2& Q);

/// Square-free part of N(Res_s(P(s), Q(x, s))), the norm from Q(√t2) to Q
/// (flint_norm_resultant): it vanishes at x whenever P(s) = 0 and
/// Q(x, s) = 0 under either sign of √t2. Zero when that norm vanishes.
Polynomial_1 eliminate_norm(const Zt_poly& P, const std::vector<Zt_poly>& Q_by_x, const fmpz* t2);

/// Enclosure of a value at working precision `prec` (bits).
using Enclosure_fn = std::function<Interval(mpfr_prec_t prec)>;

/// Turns a provable enclosure function into a Certified_number of relative
/// width <= 2^-bits, with decimal ends. When `P` is given (a non-zero
/// polynomial that vanishes at the value), the enclosure is refined until it
/// isolates one root of P, and P with that interval is the algebraic
/// description. Values whose enclosure keeps straddling 0 are returned with
/// the tightest absolute width reached at the precision cap.
Certified_number certify(const Enclosure_fn& enclose, int bits,
                         const Polynomial_1* P = nullptr);

/// Attaches the description (P, [c.lower, c.upper]) to `c`, an enclosure
/// certified by another route (2^-bits tight) whose interval is known to
/// isolate one root of P (square-free); c becomes that root exactly
/// instead when it is rational (as certify() decides).
void describe_isolated(Certified_number& c, const Polynomial_1& P, int bits);
/// The same when [c.lower, c.upper] is proved here to isolate one root of
/// P (square-free): true then; false, `c` unchanged, when it isolates no
/// single root (the caller then refines with certify()).
bool describe_enclosure(Certified_number& c, const Polynomial_1& P, int bits);

/// The square-free factor of P (by multiplicity, primitive) that has a root
/// in [lo, hi], when exactly one has and that root is isolated; nullopt
/// otherwise. It is the polynomial CGAL's root isolation gives the root
/// (unless CGAL found other roots of that factor exactly and divided them out).
std::optional<Polynomial_1> factor_isolating(const Polynomial_1& P, const Rational& lo,
                                             const Rational& hi);

/// The root of P that `enclose` encloses (refined until unique).
Algebraic_real_1 identify_root(const Polynomial_1& P, const Enclosure_fn& enclose);

/// Interval hull of an algebraic real, of width at most 2^-prec min(1, |x|)
/// before its ends are rounded outward to prec + 16 bits; by interval Newton
/// from x's isolating interval (bisection while P' holds 0 there), CGAL's
/// bisection where that stalls.
Interval enclosure(const Algebraic_real_1& x, mpfr_prec_t prec);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
