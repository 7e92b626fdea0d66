// SPDX-License-Identifier: LGPL-3.0-or-later
#include "core/flint_poly.hpp"

#include <ponyx/error.hpp>

#include <flint/nmod_poly.h>
#include <flint/ulong_extras.h>

#include <algorithm>

namespace ponyx::internal {

namespace {
// P is square-free when, for a word prime p not dividing its leading
// coefficient, P mod p and P' mod p are coprime: then Res(P, P') is not 0
// mod p, so not 0. Two fixed primes; false when both leave it open.
bool proved_square_free(const Zpoly& P) {
  const slong n = P.degree();
  for (ulong p : {n_nextprime(UWORD(1) << 62, 1), n_nextprime(UWORD(3) << 61, 1)}) {
    if (static_cast<ulong>(n) >= p) continue;  // p must not divide deg P · lc
    if (fmpz_fdiv_ui(P.get()->coeffs + n, p) == 0) continue;
    nmod_poly_t a, d, g;
    nmod_poly_init(a, p);
    nmod_poly_init(d, p);
    nmod_poly_init(g, p);
    fmpz_poly_get_nmod_poly(a, P.get());
    nmod_poly_derivative(d, a);
    nmod_poly_gcd(g, a, d);
    const bool coprime = nmod_poly_degree(g) == 0;
    nmod_poly_clear(a);
    nmod_poly_clear(d);
    nmod_poly_clear(g);
    if (coprime) return true;
  }
  return false;
}
}  // namespace

Zpoly flint_square_free_part(const Zpoly& P) {
  Zpoly out;
  if (P.is_zero()) return out;
  if (P.degree() <= 0) {
    fmpz_poly_set_ui(out.get(), 1);
    return out;
  }
  fmpz_poly_primitive_part(out.get(), P.get());  // positive leading coefficient
  // Resultants of normed relations are often exact squares: the
  // square-free part of F² is F's.
  Zpoly root;
  if (fmpz_poly_sqrt(root.get(), out.get())) return flint_square_free_part(root);
  if (proved_square_free(out)) return out;
  Zpoly d, g;
  fmpz_poly_derivative(d.get(), out.get());
  fmpz_poly_gcd(g.get(), out.get(), d.get());
  if (g.degree() > 0) {
    fmpz_poly_div(out.get(), out.get(), g.get());  // exact: g divides P
    fmpz_poly_primitive_part(out.get(), out.get());
  }
  return out;
}

Zpoly flint_resultant_in_s(const Zpoly& P, const std::vector<Zpoly>& Q_by_s) {
  // Evaluation and interpolation in x: R(x_i) = Res_s(P, Q(x_i, s)) at
  // integer points where Q's leading coefficient in s does not vanish (so
  // the specialised Sylvester matrix is the Sylvester matrix of the
  // specialisations); deg R <= deg P · deg_x Q (Sylvester's n rows of Q).
  Zpoly out;
  std::size_t m = Q_by_s.size();
  while (m > 0 && Q_by_s[m - 1].is_zero()) --m;
  if (P.is_zero() || m == 0) return out;
  long dx = 0;
  for (std::size_t j = 0; j < m; ++j) dx = std::max(dx, Q_by_s[j].degree());
  const slong npts = P.degree() * dx + 1;
  const fmpz_poly_struct* lead = Q_by_s[m - 1].get();
  std::vector<fmpz> xs(static_cast<std::size_t>(npts)), ys(static_cast<std::size_t>(npts));
  for (fmpz& z : xs) fmpz_init(&z);
  for (fmpz& z : ys) fmpz_init(&z);
  Zpoly q;
  fmpz_t x, c;
  fmpz_init(x);
  fmpz_init(c);
  slong got = 0;
  for (slong k = 0; got < npts; ++k) {
    fmpz_set_si(x, (k % 2 == 0) ? k / 2 : -(k + 1) / 2);  // 0, −1, 1, −2, 2, ...
    fmpz_poly_evaluate_fmpz(c, lead, x);
    if (fmpz_is_zero(c)) continue;
    fmpz_poly_zero(q.get());
    for (std::size_t j = 0; j < m; ++j) {
      fmpz_poly_evaluate_fmpz(c, Q_by_s[j].get(), x);
      fmpz_poly_set_coeff_fmpz(q.get(), static_cast<slong>(j), c);
    }
    fmpz_set(&xs[static_cast<std::size_t>(got)], x);
    fmpz_poly_resultant(&ys[static_cast<std::size_t>(got)], P.get(), q.get());
    ++got;
  }
  fmpz_poly_interpolate_fmpz_vec(out.get(), xs.data(), ys.data(), npts);
  fmpz_clear(x);
  fmpz_clear(c);
  for (fmpz& z : xs) fmpz_clear(&z);
  for (fmpz& z : ys) fmpz_clear(&z);
  return out;
}

Descartes_test flint_descartes(const Zpoly& P, const mpq_class& lo, const mpq_class& hi) {
  // With d = q1 q2, a = p1 q2, b = p2 q1 (lo = p1/q1, hi = p2/q2):
  // R(y) = d^n P(y/d), S(t) = R(a + (b − a) t); the variations of the
  // reversal of S shifted by 1, T, are those of H(w) = (1 + w)^n P((lo + hi w)/(1 + w)).
  const slong len = fmpz_poly_length(P.get());
  Descartes_test out;
  if (len == 0) throw Internal_error("Descartes test of the zero polynomial");
  if (len == 1) return out;
  const slong n = len - 1;
  fmpz_t d, a, b, ba, pw;
  fmpz_init(d);
  fmpz_init(a);
  fmpz_init(b);
  fmpz_init(ba);
  fmpz_init(pw);
  fmpz_t p1, q1, p2, q2;
  fmpz_init(p1);
  fmpz_init(q1);
  fmpz_init(p2);
  fmpz_init(q2);
  fmpz_set_mpz(p1, lo.get_num_mpz_t());
  fmpz_set_mpz(q1, lo.get_den_mpz_t());
  fmpz_set_mpz(p2, hi.get_num_mpz_t());
  fmpz_set_mpz(q2, hi.get_den_mpz_t());
  fmpz_mul(d, q1, q2);
  fmpz_mul(a, p1, q2);
  fmpz_mul(b, p2, q1);
  fmpz_sub(ba, b, a);
  Zpoly S;
  fmpz_poly_fit_length(S.get(), len);
  // R: c_i d^(n − i), from the top down.
  fmpz_one(pw);
  for (slong i = n; i >= 0; --i) {
    fmpz_mul(S.get()->coeffs + i, P.get()->coeffs + i, pw);
    fmpz_mul(pw, pw, d);
  }
  _fmpz_poly_set_length(S.get(), len);
  _fmpz_poly_normalise(S.get());
  fmpz_poly_taylor_shift(S.get(), S.get(), a);
  fmpz_one(pw);
  for (slong i = 0; i < fmpz_poly_length(S.get()); ++i) {
    fmpz_mul(S.get()->coeffs + i, S.get()->coeffs + i, pw);
    fmpz_mul(pw, pw, ba);
  }
  Zpoly T;
  fmpz_poly_reverse(T.get(), S.get(), len);
  fmpz_t one;
  fmpz_init_set_ui(one, 1);
  fmpz_poly_taylor_shift(T.get(), T.get(), one);
  int last = 0;
  for (slong i = 0; i < fmpz_poly_length(T.get()); ++i) {
    const int sg = fmpz_sgn(T.get()->coeffs + i);
    if (sg == 0) continue;
    if (last != 0 && sg != last) ++out.variations;
    last = sg;
  }
  // T(w) = w^n H(1/w): T(0) is P(hi)'s multiple, T's w^n coefficient P(lo)'s.
  out.zero_at_hi = fmpz_poly_length(T.get()) == 0 || fmpz_is_zero(T.get()->coeffs);
  out.zero_at_lo = fmpz_poly_length(T.get()) <= n;
  for (fmpz* z : {d, a, b, ba, pw, p1, q1, p2, q2, one}) fmpz_clear(z);
  return out;
}

}  // namespace ponyx::internal
