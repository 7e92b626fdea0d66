// SPDX-License-Identifier: LGPL-3.0-or-later
#include "core/algebraic.hpp"

#include "core/flint_poly.hpp"

#include <flint/fmpz_poly_factor.h>

#include <cstring>

#include <algorithm>
#include <cmath>

namespace ponyx::internal {

Polynomial_1 to_integer_polynomial(const Rational_polynomial& P) {
  Integer l = 1;
  for (const Rational& c : P) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den().get_mpz_t());
  std::vector<Integer> z;
  Integer g = 0;
  for (const Rational& c : P) {
    Integer n = c.get_num() * (l / c.get_den());
    z.push_back(n);
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), n.get_mpz_t());
  }
  while (!z.empty() && z.back() == 0) z.pop_back();
  std::vector<CGAL::Gmpz> coeffs;
  for (Integer& n : z) {
    if (g > 1) n /= g;
    coeffs.emplace_back(n.get_mpz_t());
  }
  if (coeffs.empty()) coeffs.emplace_back(0);
  return Polynomial_1(coeffs.begin(), coeffs.end());
}

namespace {
Polynomial_1 to_cgal(const Zpoly& z);
}

Polynomial_1 to_integer_polynomial(const Zpoly& P) {
  Zpoly z = P;
  if (!z.is_zero()) {  // the content is positive: the signs stay
    Fmpz g;
    fmpz_poly_content(g.get(), z.get());
    fmpz_poly_scalar_divexact_fmpz(z.get(), z.get(), g.get());
  }
  return to_cgal(z);
}

Polynomial_1 to_integer_polynomial(const Qpoly& P) {
  Zpoly z;
  fmpq_poly_get_numerator(z.get(), P.get());
  return to_integer_polynomial(z);
}

Polynomial_2 to_integer_bivariate(const std::vector<Qpoly>& by_x) {
  Fmpz lf, cf;
  fmpz* l = lf.get();
  fmpz* c = cf.get();
  fmpz_one(l);
  slong ns = 0;
  for (const Qpoly& p : by_x) {
    fmpz_lcm(l, l, fmpq_poly_denref(p.get()));
    ns = std::max(ns, fmpq_poly_length(p.get()));
  }
  std::vector<Zpoly> scaled;  // l · P_k, integer
  for (const Qpoly& p : by_x) {
    Zpoly z;
    fmpq_poly_get_numerator(z.get(), p.get());
    fmpz_divexact(c, l, fmpq_poly_denref(p.get()));
    fmpz_poly_scalar_mul_fmpz(z.get(), z.get(), c);
    scaled.push_back(std::move(z));
  }
  std::vector<Polynomial_1> outer;  // by power of s
  mpz_t t;
  mpz_init(t);
  for (slong j = 0; j < ns; ++j) {
    std::vector<CGAL::Gmpz> inner;  // by power of x
    for (const Zpoly& z : scaled) {
      fmpz_poly_get_coeff_fmpz(c, z.get(), j);
      fmpz_get_mpz(t, c);
      inner.emplace_back(t);
    }
    outer.emplace_back(inner.begin(), inner.end());
  }
  mpz_clear(t);
  if (outer.empty()) outer.emplace_back(0);
  return Polynomial_2(outer.begin(), outer.end());
}

Rational_polynomial compose_linear(const Rational_polynomial& P, const Rational& alpha,
                                   const Rational& beta) {
  // Horner: R = (...((c_n) y + c_{n-1}) y + ...) with y = alpha x + beta.
  Rational_polynomial R;
  for (auto it = P.rbegin(); it != P.rend(); ++it) {
    Rational_polynomial next(R.size() + 1, Rational(0));
    for (std::size_t i = 0; i < R.size(); ++i) {
      next[i] += R[i] * beta;
      next[i + 1] += R[i] * alpha;
    }
    next[0] += *it;
    R = std::move(next);
  }
  return R;
}

std::vector<Integer> coefficients(const Polynomial_1& P) {
  std::vector<Integer> out;
  for (int i = 0; i <= P.degree(); ++i) out.emplace_back(P[i].mpz());
  return out;
}

namespace {
// CGAL's modular gcd (inside its root isolation) works with a table of
// 2000 primes of about 26 bits: a gcd whose coefficients need more never
// ends (it prints "primes in the array exhausted" and loops). That happens
// for polynomials with a repeated factor and coefficients of tens of
// thousands of bits (inputs whose numbers span hundreds of orders of
// magnitude). Such polynomials are made square-free here first (by FLINT,
// which takes as many primes as it needs); CGAL then meets only square-free
// polynomials, whose gcd with the derivative is 1, found at the first
// prime. The size test: the gcd's coefficients have at most about
// deg + log2 ||P|| bits (Mignotte); 45 000 bits leave a margin.
bool beyond_modular_gcd(const Polynomial_1& P) {
  std::size_t bits = 0;
  for (int i = 0; i <= P.degree(); ++i) bits = std::max(bits, mpz_sizeinbase(P[i].mpz(), 2));
  return 2 * (bits + static_cast<std::size_t>(P.degree()) + 32) + bits > 45000;
}

Zpoly to_zpoly(const Polynomial_1& P) {
  Zpoly z;
  if (P.is_zero()) return z;
  fmpz_poly_fit_length(z.get(), P.degree() + 1);
  for (int i = 0; i <= P.degree(); ++i) fmpz_set_mpz(z.get()->coeffs + i, P[i].mpz());
  _fmpz_poly_set_length(z.get(), P.degree() + 1);
  _fmpz_poly_normalise(z.get());
  return z;
}

Polynomial_1 to_cgal(const Zpoly& z) {
  std::vector<CGAL::Gmpz> coeffs;
  const slong n = fmpz_poly_length(z.get());
  coeffs.reserve(static_cast<std::size_t>(n > 0 ? n : 1));
  mpz_t t;
  mpz_init(t);
  for (slong i = 0; i < n; ++i) {
    fmpz_get_mpz(t, z.get()->coeffs + i);
    coeffs.emplace_back(t);
  }
  mpz_clear(t);
  if (coeffs.empty()) coeffs.emplace_back(0);
  return Polynomial_1(coeffs.begin(), coeffs.end());
}

// The square-free part by FLINT (multi-modular gcd with as many primes as
// it needs, so also the large polynomials CGAL's fixed prime table cannot
// handle), in CGAL's canonical form.
Polynomial_1 square_free_part(const Polynomial_1& P) {
  return to_cgal(flint_square_free_part(to_zpoly(P)));
}
}  // namespace

std::vector<Algebraic_real_1> real_roots(const Polynomial_1& P) {
  if (P.is_zero()) throw Internal_error("root isolation of the zero polynomial");
  std::vector<std::pair<Algebraic_real_1, AK::Multiplicity_type>> roots;
  AK().solve_1_object()(beyond_modular_gcd(P) ? square_free_part(P) : P, std::back_inserter(roots));
  std::vector<Algebraic_real_1> out;
  for (auto& r : roots) out.push_back(r.first);
  return out;
}

namespace {
// CGAL's refinement: one bisection a bit, in rationals.
Interval enclosure_by_bisection(const Algebraic_real_1& x, mpfr_prec_t prec) {
  AK ak;
  auto bounds = ak.approximate_relative_1_object()(x, static_cast<int>(prec));
  const auto magnitude = (CGAL::min)(CGAL::abs(bounds.first), CGAL::abs(bounds.second));
  if (magnitude >= 1) bounds = ak.approximate_absolute_1_object()(x, static_cast<int>(prec));
  return Interval(to_rational(bounds.first), to_rational(bounds.second), prec + 16);
}

// P, or P' (coefficients i c_i) when `derivative`, over X by Horner in
// MPFI: an enclosure of the range.
void horner(mpfi_ptr out, const Polynomial_1& P, bool derivative, mpfi_srcptr X) {
  const int n = P.degree();
  mpz_t c;
  mpz_init(c);
  mpfi_set_ui(out, 0);
  for (int i = n; i >= (derivative ? 1 : 0); --i) {
    mpfi_mul(out, out, X);
    if (derivative)
      mpz_mul_si(c, P[i].mpz(), i);
    else
      mpz_set(c, P[i].mpz());
    mpfi_add_z(out, out, c);
  }
  mpz_clear(c);
}

// The exact sign of P at the rational m (FLINT's evaluation).
int sign_at(const Zpoly& P, const Rational& m) {
  fmpq_t a, v;
  fmpq_init(a);
  fmpq_init(v);
  fmpq_set_mpq(a, m.get_mpq_t());
  fmpz_poly_evaluate_fmpq(v, P.get(), a);
  const int s = fmpq_sgn(v);
  fmpq_clear(a);
  fmpq_clear(v);
  return s;
}
}  // namespace

Interval enclosure(const Algebraic_real_1& x, mpfr_prec_t prec) {
  // Width at most 2^-prec |x| and at most 2^-prec: relative for |x| < 1 (an
  // absolute width alone says nothing of a root near 1e-1000, whatever the
  // precision), absolute beyond; then the ends are rounded outward to
  // prec + 16 bits (2^-(prec+15) |x| more at most). Rationals are exact.
  if (x.is_rational()) {
    const Rational q = to_rational(x.rational());
    return Interval(q, q, prec + 16);
  }
  // Interval Newton from the isolating interval X = (lo, hi) of a simple root
  // of the square-free P: X ∩ (m − P(m)/P'(X)) keeps the root (mean value
  // theorem) and shrinks quadratically once P' stays away from 0 on X;
  // while P'(X) holds 0, X is bisected by the exact sign of P at its midpoint.
  const Polynomial_1& P = x.polynomial();
  const int sign_low = x.sign_at_low();
  if (sign_low == 0) return enclosure_by_bisection(x, prec);
  std::optional<Zpoly> Pz;  // for exact signs, made on the first bisection
  mpfr_prec_t wp = prec + 64;
  Interval X(to_rational(x.low()), to_rational(x.high()), wp);
  mpfr_t m, w, mag, before;
  mpfr_inits2(wp, m, w, mag, before, static_cast<mpfr_ptr>(nullptr));
  mpfi_t D, Pm, N;
  mpfi_init2(D, wp);
  mpfi_init2(Pm, wp);
  mpfi_init2(N, wp);
  bool done = false;
  for (int step = 0; step < 100000 && !done; ++step) {
    // target: width <= 2^-prec · min(1, |x|), 0 outside X
    mpfi_diam_abs(w, X.get());
    if (!mpfi_has_zero(X.get())) {
      mpfi_mig(mag, X.get());  // the least |x| over X
      if (mpfr_cmp_ui(mag, 1) > 0) mpfr_set_ui(mag, 1, MPFR_RNDN);
      mpfr_mul_2si(mag, mag, -static_cast<long>(prec), MPFR_RNDZ);
      if (mpfr_cmp(w, mag) <= 0) {
        done = true;
        break;
      }
    }
    horner(D, P, true, X.get());
    mpfi_mid(m, X.get());
    const bool inside = mpfr_cmp(m, &X.get()->left) > 0 && mpfr_cmp(m, &X.get()->right) < 0;
    if (mpfi_has_zero(D) && inside) {  // bisect: X ∩ [lo, m] or [m, hi] by the sign of P(m)
      Interval point(wp);
      mpfi_set_fr(point.get(), m);  // exact: the same precision
      const Rational mq = point.lower();
      if (!Pz) Pz = to_zpoly(P);
      const int s = sign_at(*Pz, mq);
      if (s == 0) {  // x = m, a rational root found exactly
        mpfi_interv_fr(X.get(), m, m);
        done = true;
        break;
      }
      if (s == sign_low)
        mpfi_interv_fr(X.get(), m, &X.get()->right);
      else
        mpfi_interv_fr(X.get(), &X.get()->left, m);
      continue;
    }
    mpfi_set_fr(N, m);
    horner(Pm, P, false, N);
    mpfi_div(Pm, Pm, D);  // D holding 0 (ends neighbours): N unbounded, X kept
    mpfi_fr_sub(N, m, Pm);
    mpfr_mul_2si(before, w, -1, MPFR_RNDN);  // half the width before the step
    mpfi_intersect(X.get(), X.get(), N);
    if (mpfi_is_empty(X.get())) break;  // cannot happen: the root lies in both
    mpfi_diam_abs(w, X.get());
    // less than halved (rounding dominates), or the ends are neighbours
    if (mpfr_cmp(w, before) > 0 || !inside) {
      if (wp > 64 * (prec + 64) + 100000) break;
      wp *= 2;  // more working precision, the same (exact) ends
      Interval wider(wp);
      mpfi_set(wider.get(), X.get());
      X = wider;
      mpfr_set_prec(m, wp);
      mpfr_set_prec(w, wp);
      mpfr_set_prec(mag, wp);
      mpfr_set_prec(before, wp);
      mpfi_set_prec(D, wp);
      mpfi_set_prec(Pm, wp);
      mpfi_set_prec(N, wp);
    }
  }
  mpfr_clears(m, w, mag, before, static_cast<mpfr_ptr>(nullptr));
  mpfi_clear(D);
  mpfi_clear(Pm);
  mpfi_clear(N);
  if (!done) return enclosure_by_bisection(x, prec);
  Interval out(prec + 16);
  mpfi_set(out.get(), X.get());  // outward to prec + 16 bits
  return out;
}

namespace {
Certified_number from_interval(const Interval& I, int bits) {
  mpfi_srcptr v = I.get();
  if (!mpfr_number_p(&v->left) || !mpfr_number_p(&v->right))
    throw Internal_error("interval end is not a finite number");
  if (mpfr_equal_p(&v->left, &v->right)) return Certified_number::from_rational(I.lower());
  const int digits = decimal_digits_for_bits(bits);  // as Certified_number::from_bounds
  Certified_number c;
  c.lower = decimal_bound(&v->left, digits, true);
  c.upper = decimal_bound(&v->right, digits, false);
  c.value = I.mid_double();
  return c;
}

// The rational of least denominator in [lo, hi] (continued fractions).
Rational simplest_between(Rational lo, Rational hi) {
  if (lo <= 0 && hi >= 0) return 0;
  if (hi < 0) return -simplest_between(-hi, -lo);
  // 0 < lo <= hi. Expand x = a0 + 1/(a1 + ...) while both ends share terms.
  std::vector<Integer> terms;
  Rational last;
  for (int guard = 0; guard < 20000; ++guard) {
    Integer fl;
    mpz_fdiv_q(fl.get_mpz_t(), lo.get_num().get_mpz_t(), lo.get_den().get_mpz_t());
    if (Rational(fl) == lo) { last = fl; break; }
    if (Rational(fl + 1) <= hi) { last = fl + 1; break; }
    terms.push_back(fl);
    Rational nlo = 1 / (hi - fl), nhi = 1 / (lo - fl);
    lo = nlo;
    hi = nhi;
  }
  Rational x = last;
  for (auto it = terms.rbegin(); it != terms.rend(); ++it) x = Rational(*it) + 1 / x;
  return x;
}

Rational to_rational_coefficient(const CGAL::Gmpz& c) { return Rational(Integer(c.mpz())); }

bool vanishes_at(const Polynomial_1& P, const Rational& x) {
  // A root p/q in lowest terms of an integer polynomial has q | lc(P).
  if (P.degree() >= 1 && !mpz_divisible_p(P[P.degree()].mpz(), x.get_den().get_mpz_t())) return false;
  Rational acc = 0;
  for (int i = P.degree(); i >= 0; --i) acc = acc * x + Rational(Integer(P[i].mpz()));
  return acc == 0;
}

// Evaluates P at a rational exactly.
Rational evaluate(const Polynomial_1& P, const Rational& x) {
  Rational acc = 0;
  for (int i = P.degree(); i >= 0; --i) acc = acc * x + Rational(Integer(P[i].mpz()));
  return acc;
}

// The root of P (square-free) isolated in [lo, hi] when it is shown
// rational: −c0/c1 for a linear P, else the simplest rational of the
// interval when P vanishes there (a proof: P(r) = 0, r isolated; this also
// settles values that are exactly 0). Not tried beyond 4096 bits.
std::optional<Rational> rational_root(const Polynomial_1& P, const Rational& lo, const Rational& hi,
                                      int bits) {
  if (P.degree() == 1) return -to_rational_coefficient(P[0]) / to_rational_coefficient(P[1]);
  if (bits > 4096) return std::nullopt;
  Rational r = simplest_between(lo, hi);
  if (vanishes_at(P, r)) return r;
  return std::nullopt;
}

}  // namespace

int descartes_variations(const Polynomial_1& P, const Rational& lo, const Rational& hi) {
  return flint_descartes(to_zpoly(P), lo, hi).variations;
}

Isolation isolates_one_root(const Polynomial_1& P, const Rational& lo, const Rational& hi) {
  if (lo == hi) return evaluate(P, lo) == 0 ? Isolation::one : Isolation::none;
  const Descartes_test d = flint_descartes(to_zpoly(P), lo, hi);
  if (d.zero_at_lo || d.zero_at_hi) return Isolation::unknown;
  return d.variations == 0 ? Isolation::none : d.variations == 1 ? Isolation::one : Isolation::unknown;
}

Polynomial_1 eliminate(const Polynomial_1& P, const Polynomial_2& Q) {
  std::vector<Zpoly> by_s;
  for (int j = 0; j <= Q.degree(); ++j) by_s.push_back(to_zpoly(Q[j]));
  Zpoly R = flint_resultant_in_s(to_zpoly(P), by_s);
  if (R.is_zero()) return to_cgal(R);
  return to_cgal(flint_square_free_part(R));
}

Polynomial_1 eliminate_norm(const Zt_poly& P, const std::vector<Zt_poly>& Q_by_x, const fmpz* t2) {
  Zpoly R = flint_norm_resultant(P, Q_by_x, t2);
  if (R.is_zero()) return to_cgal(R);
  return to_cgal(flint_square_free_part(R));
}

Certified_number certify(const Enclosure_fn& enclose, int bits, const Polynomial_1* P) {
  if (P && P->is_zero()) P = nullptr;  // no usable relation: enclosure only
  Polynomial_1 square_free;
  if (P) {  // Descartes counts multiple roots with multiplicity
    square_free = square_free_part(*P);
    P = &square_free;
  }
  const mpfr_prec_t cap = static_cast<mpfr_prec_t>(16 * (bits + 64));
  Certified_number best;
  bool have = false;
  for (mpfr_prec_t prec = bits + 32;; prec *= 2) {
    Interval I = enclose(prec);
    if (I.is_bounded()) {
      best = from_interval(I, bits);
      have = true;
      bool tight = best.relative_width_at_most(bits);
      if (!P) {
        if (tight) return best;
      } else {
        Isolation n = isolates_one_root(*P, best.lower, best.upper);
        if (n == Isolation::none)
          throw Internal_error("enclosure holds no root of the defining polynomial");
        if (n == Isolation::one) {
          if (const auto r = rational_root(*P, best.lower, best.upper, bits))
            return Certified_number::from_rational(*r);
          if (tight) {
            best.algebraic = Algebraic_description{coefficients(*P), best.lower, best.upper};
            return best;
          }
        }
      }
    }
    if (prec > cap) break;
  }
  if (!have) throw Internal_error("no bounded enclosure reached at the precision cap");
  return best;  // straddles zero (or is not isolating) at the cap: absolute width only
}

void describe_isolated(Certified_number& c, const Polynomial_1& P, int bits) {
  if (c.lower == c.upper) return;  // exact already: no description
  if (const auto r = rational_root(P, c.lower, c.upper, bits)) {
    c = Certified_number::from_rational(*r);
    return;
  }
  c.algebraic = Algebraic_description{coefficients(P), c.lower, c.upper};
}

bool describe_enclosure(Certified_number& c, const Polynomial_1& P, int bits) {
  if (P.is_zero()) return false;
  if (c.lower == c.upper) return evaluate(P, c.lower) == 0;  // exact: no description
  if (isolates_one_root(P, c.lower, c.upper) != Isolation::one) return false;
  describe_isolated(c, P, bits);
  return true;
}

std::optional<Polynomial_1> factor_isolating(const Polynomial_1& P, const Rational& lo,
                                             const Rational& hi) {
  if (P.is_zero()) return std::nullopt;
  const Zpoly Z = to_zpoly(P);
  if (Z.degree() >= 1 && flint_proved_square_free(Z)) {  // one factor: P itself
    Zpoly g;
    fmpz_poly_primitive_part(g.get(), Z.get());
    Polynomial_1 G = to_cgal(g);
    if (isolates_one_root(G, lo, hi) == Isolation::one) return G;
    return std::nullopt;
  }
  fmpz_poly_factor_t fac;
  fmpz_poly_factor_init(fac);
  fmpz_poly_factor_squarefree(fac, Z.get());
  std::optional<Polynomial_1> found;
  bool ambiguous = false;
  for (slong i = 0; i < fac->num && !ambiguous; ++i) {
    Zpoly g;
    fmpz_poly_primitive_part(g.get(), fac->p + i);
    if (g.degree() <= 0) continue;
    Polynomial_1 G = to_cgal(g);
    switch (isolates_one_root(G, lo, hi)) {
      case Isolation::none: break;
      case Isolation::one:
        if (found) ambiguous = true;
        found = std::move(G);
        break;
      case Isolation::unknown: ambiguous = true; break;
    }
  }
  fmpz_poly_factor_clear(fac);
  if (ambiguous) return std::nullopt;
  return found;
}

Algebraic_real_1 identify_root(const Polynomial_1& P, const Enclosure_fn& enclose) {
  std::vector<Algebraic_real_1> roots = real_roots(P);
  auto cmp = AK().compare_1_object();
  for (mpfr_prec_t prec = 64; prec < (1 << 20); prec *= 2) {
    Interval I = enclose(prec);
    if (!I.is_bounded()) continue;
    Rational lo = I.lower(), hi = I.upper();
    const Algebraic_real_1* found = nullptr;
    std::size_t n = 0;
    for (const auto& r : roots)
      if (cmp(r, to_bound(lo)) != CGAL::SMALLER && cmp(r, to_bound(hi)) != CGAL::LARGER) {
        ++n;
        found = &r;
      }
    if (n == 0) throw Internal_error("enclosure holds no root of the defining polynomial");
    if (n == 1) return *found;
  }
  throw Internal_error("could not isolate a root");
}

}  // namespace ponyx::internal
