// SPDX-License-Identifier: LGPL-3.0-or-later
#include "core/algebraic.hpp"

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
// CGAL's modular gcd (square-free parts, root isolation) works with a table
// of 2000 primes of about 26 bits: a gcd whose coefficients need more never
// ends (it prints "primes in the array exhausted" and loops). That happens
// for polynomials with a repeated factor and coefficients of tens of
// thousands of bits (inputs whose numbers span hundreds of orders of
// magnitude). For large polynomials the square-free part is computed here
// with the subresultant gcd (exact, no primes); CGAL then meets only
// square-free polynomials, whose gcd with the derivative is 1, found at the
// first prime. Small ones keep CGAL's faster modular path. The size test:
// the gcd's coefficients have at most about deg + log2 ||P|| bits
// (Mignotte); 45 000 bits leave a margin.
bool beyond_modular_gcd(const Polynomial_1& P) {
  std::size_t bits = 0;
  for (int i = 0; i <= P.degree(); ++i) bits = std::max(bits, mpz_sizeinbase(P[i].mpz(), 2));
  return 2 * (bits + static_cast<std::size_t>(P.degree()) + 32) + bits > 45000;
}

Polynomial_1 square_free_part(const Polynomial_1& P) {
  if (!beyond_modular_gcd(P)) return CGAL::Polynomial_traits_d<Polynomial_1>::Make_square_free()(P);
  const Polynomial_1 g = CGAL::internal::gcd_utcf_UFD(P, CGAL::differentiate(P));
  if (g.degree() <= 0) return CGAL::canonicalize(P);
  return CGAL::canonicalize(CGAL::integral_division(CGAL::canonicalize(P), CGAL::canonicalize(g)));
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

Interval enclosure(const Algebraic_real_1& x, mpfr_prec_t prec) {
  // Width at most 2^-prec |x| and at most 2^-prec: relative for |x| < 1 (an
  // absolute width alone says nothing of a root near 1e-1000, whatever the
  // precision), absolute beyond. x = 0 is returned exactly.
  AK ak;
  auto bounds = ak.approximate_relative_1_object()(x, static_cast<int>(prec));
  const auto magnitude = (CGAL::min)(CGAL::abs(bounds.first), CGAL::abs(bounds.second));
  if (magnitude >= 1) bounds = ak.approximate_absolute_1_object()(x, static_cast<int>(prec));
  return Interval(to_rational(bounds.first), to_rational(bounds.second), prec + 16);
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

bool vanishes_at(const Polynomial_1& P, const Rational& x) {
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

}  // namespace

int descartes_variations(const Polynomial_1& P, const Rational& lo, const Rational& hi) {
  // x = (lo + hi w) / (1 + w) maps w in (0, inf) onto (lo, hi). With
  // lo = p1/q1, hi = p2/q2, L(w) = p1 q2 + p2 q1 w, M(w) = q1 q2 (1 + w):
  // H(w) = sum_j c_j L^j M^(n-j) (Horner: H <- H L + c_i M^(n-i)), whose
  // sign variations bound the roots in (lo, hi) (Descartes' rule of signs).
  const int n = P.degree();
  const Integer p1 = lo.get_num(), q1 = lo.get_den(), p2 = hi.get_num(), q2 = hi.get_den();
  const Integer L0 = p1 * q2, L1 = p2 * q1, M0 = q1 * q2;
  std::vector<Integer> H{Integer(P[n].mpz())};
  std::vector<Integer> Mp{1};  // M^(n-i)
  for (int i = n - 1; i >= 0; --i) {
    std::vector<Integer> next(H.size() + 1, Integer(0));
    for (std::size_t k = 0; k < H.size(); ++k) {
      next[k] += H[k] * L0;
      next[k + 1] += H[k] * L1;
    }
    std::vector<Integer> nm(Mp.size() + 1, Integer(0));
    for (std::size_t k = 0; k < Mp.size(); ++k) {
      nm[k] += Mp[k] * M0;
      nm[k + 1] += Mp[k] * M0;
    }
    Mp = std::move(nm);
    const Integer ci(P[i].mpz());
    for (std::size_t k = 0; k < Mp.size(); ++k) next[k] += ci * Mp[k];
    H = std::move(next);
  }
  int variations = 0, last = 0;
  for (const Integer& h : H) {
    int sg = sgn(h);
    if (sg == 0) continue;
    if (last != 0 && sg != last) ++variations;
    last = sg;
  }
  return variations;
}

Isolation isolates_one_root(const Polynomial_1& P, const Rational& lo, const Rational& hi) {
  if (lo == hi) return evaluate(P, lo) == 0 ? Isolation::one : Isolation::none;
  if (evaluate(P, lo) == 0 || evaluate(P, hi) == 0) return Isolation::unknown;
  int v = descartes_variations(P, lo, hi);
  return v == 0 ? Isolation::none : v == 1 ? Isolation::one : Isolation::unknown;
}

Polynomial_1 eliminate(const Polynomial_1& P, const Polynomial_2& Q) {
  std::vector<Polynomial_1> pc;
  for (int i = 0; i <= P.degree(); ++i) pc.emplace_back(P[i]);
  Polynomial_2 P2(pc.begin(), pc.end());
  Polynomial_1 R = CGAL::Polynomial_traits_d<Polynomial_2>::Resultant()(P2, Q);
  if (R.is_zero()) return R;
  R = square_free_part(R);
  return R;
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
          // A rational root is reported exactly when the simplest rational of
          // the isolating interval is a root (a proof: P(r) = 0, r isolated).
          // This also settles values that are exactly 0.
          if (bits <= 4096) {
            Rational r = simplest_between(best.lower, best.upper);
            if (vanishes_at(*P, r)) return Certified_number::from_rational(r);
          }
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
