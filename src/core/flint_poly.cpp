// SPDX-License-Identifier: LGPL-3.0-or-later
#include "core/flint_poly.hpp"

#include <ponyx/error.hpp>

#include <flint/nmod_poly.h>
#include <flint/ulong_extras.h>

#include <algorithm>

namespace ponyx::internal {

namespace {
// Res(A, B) mod p by the Euclidean algorithm on the stack (the solvers'
// resultants are of degree <= 24; FLINT's general routine spends most of
// its time allocating and inverting): Res(A, B) = (−1)^(nm) Res(B, A),
// Res(B, A) = lc(B)^(n − deg R) Res(B, R) for R = A mod B, Res(A, b0) = b0^n.
// R is taken as a pseudo-remainder lc(B)^e R (no inverse per step), and
// Res(B, lc^e R) = lc^(e m) Res(B, R) is divided out once at the end.
// Lengths without leading zeros; FLINT's routine beyond 64 coefficients.
ulong resultant_mod(const nmod_poly_t a, const nmod_poly_t b, const nmod_t& mod) {
  slong la = a->length, lb = b->length;
  if (la == 0 || lb == 0) return 0;
  if (la > 64 || lb > 64) return nmod_poly_resultant(a, b);
  mp_limb_t A[64], B[64];
  std::copy(a->coeffs, a->coeffs + la, A);
  std::copy(b->coeffs, b->coeffs + lb, B);
  mp_limb_t* x = A;
  mp_limb_t* y = B;
  ulong num = 1, den = 1;
  auto negate_if = [&](bool odd) {
    if (odd && num != 0) num = mod.n - num;
  };
  if (la < lb) {  // Res(A, B) = (−1)^(nm) Res(B, A)
    std::swap(x, y);
    std::swap(la, lb);
    negate_if(((la - 1) * (lb - 1)) % 2 == 1);
  }
  for (;;) {
    const slong n = la - 1, m = lb - 1;
    if (m == 0) {
      num = nmod_mul(num, nmod_pow_ui(y[0], static_cast<ulong>(n), mod), mod);
      return nmod_mul(num, n_invmod(den, mod.n), mod);
    }
    const mp_limb_t lc = y[m];
    ulong e = 0;
    for (slong i = n; i >= m; --i) {  // x <- lc^e (x mod y)
      const mp_limb_t c = x[i];
      if (c == 0) continue;
      ++e;
      for (slong k = 0; k < i; ++k) x[k] = nmod_mul(x[k], lc, mod);
      for (slong k = 0; k < m; ++k) x[i - m + k] = nmod_sub(x[i - m + k], nmod_mul(c, y[k], mod), mod);
      x[i] = 0;
    }
    slong lr = m;
    while (lr > 0 && x[lr - 1] == 0) --lr;
    if (lr == 0) return 0;
    // Res(x, y) = (−1)^(nm) lc^(n − r) Res(y, R), Res(y, lc^e R) = lc^(e m) Res(y, R)
    negate_if((n * m) % 2 == 1);
    num = nmod_mul(num, nmod_pow_ui(lc, static_cast<ulong>(n - (lr - 1)), mod), mod);
    den = nmod_mul(den, nmod_pow_ui(lc, e * static_cast<ulong>(m), mod), mod);
    std::swap(x, y);
    la = lb;
    lb = lr;
  }
}


struct Release_flint_caches {
  ~Release_flint_caches() { flint_cleanup(); }
};
}  // namespace

void flint_release_at_thread_exit() {
  static thread_local Release_flint_caches release;
  (void)release;
}

bool flint_proved_square_free(const Zpoly& P) {
  static const ulong primes[2] = {n_nextprime(UWORD(1) << 62, 1), n_nextprime(UWORD(3) << 61, 1)};
  const slong n = P.degree();
  for (ulong p : primes) {
    if (static_cast<ulong>(n) >= p) continue;  // p must not divide deg P · lc
    if (fmpz_fdiv_ui(P.get()->coeffs + n, p) == 0) continue;
    nmod_poly_t a, d;
    nmod_poly_init(a, p);
    nmod_poly_init(d, p);
    fmpz_poly_get_nmod_poly(a, P.get());
    nmod_poly_derivative(d, a);
    const bool coprime = resultant_mod(a, d, a->mod) != 0;  // deg a, deg d kept
    nmod_poly_clear(a);
    nmod_poly_clear(d);
    if (coprime) return true;
  }
  return false;
}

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
  if (flint_proved_square_free(out)) return out;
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
  Fmpz xf, cf;
  fmpz* x = xf.get();
  fmpz* c = cf.get();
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
  for (fmpz& z : xs) fmpz_clear(&z);
  for (fmpz& z : ys) fmpz_clear(&z);
  return out;
}

namespace {
slong s_degree(const Zt_poly& p) {
  return std::max(fmpz_poly_length(p.u.get()), fmpz_poly_length(p.w.get())) - 1;
}
// Σ |u_k| + t_up Σ |w_k| over the coefficients of p.
void add_norm1(fmpz* acc, const Zt_poly& p, const fmpz* t_up) {
  Fmpz a;
  for (slong k = 0; k < fmpz_poly_length(p.u.get()); ++k) {
    fmpz_abs(a.get(), p.u.get()->coeffs + k);
    fmpz_add(acc, acc, a.get());
  }
  for (slong k = 0; k < fmpz_poly_length(p.w.get()); ++k) {
    fmpz_abs(a.get(), p.w.get()->coeffs + k);
    fmpz_addmul(acc, a.get(), t_up);
  }
}
// u + rho·w mod p.
void image(nmod_poly_t out, const Zt_poly& q, ulong rho) {
  nmod_poly_t w;
  nmod_poly_init_mod(w, out->mod);
  fmpz_poly_get_nmod_poly(out, q.u.get());
  fmpz_poly_get_nmod_poly(w, q.w.get());
  nmod_poly_scalar_mul_nmod(w, w, rho);
  nmod_poly_add(out, out, w);
  nmod_poly_clear(w);
}
}  // namespace

Zpoly flint_norm_resultant(const Zt_poly& P, const std::vector<Zt_poly>& Q_by_x, const fmpz* t2) {
  Zpoly out;
  std::size_t nx = Q_by_x.size();
  while (nx > 0 && s_degree(Q_by_x[nx - 1]) < 0) --nx;
  const slong n = s_degree(P);
  slong m = -1;
  for (std::size_t j = 0; j < nx; ++j) m = std::max(m, s_degree(Q_by_x[j]));
  if (n < 1 || m < 0) return out;
  const slong dx = static_cast<slong>(nx) - 1;
  const slong npts = 2 * n * dx + 1;

  // The coefficient bound: (||P||₁^m ||Q||₁^n)², with √t2 < t_up.
  Fmpz t_up_f, LP_f, LQ_f, bound_f, modulus_f, pm_f;
  fmpz *t_up = t_up_f.get(), *LP = LP_f.get(), *LQ = LQ_f.get(), *bound = bound_f.get(),
       *modulus = modulus_f.get(), *pm = pm_f.get();
  fmpz_sqrt(t_up, t2);
  fmpz_add_ui(t_up, t_up, 1);
  add_norm1(LP, P, t_up);
  for (std::size_t j = 0; j < nx; ++j) add_norm1(LQ, Q_by_x[j], t_up);
  fmpz_pow_ui(bound, LP, static_cast<ulong>(m));
  fmpz_pow_ui(pm, LQ, static_cast<ulong>(n));
  fmpz_mul(bound, bound, pm);
  fmpz_mul(bound, bound, bound);
  const flint_bitcnt_t needed = fmpz_bits(bound) + 2;  // modulus > 2 · bound

  fmpz_one(modulus);
  std::vector<mp_limb_t> xs, ys;
  ulong p = UWORD(1) << 62;
  // Primes are unusable only where t2 is no square or a leading coefficient
  // vanishes (finitely many of the latter): the guard is never reached
  // unless something is wrong.
  for (std::size_t tried = 0; fmpz_bits(modulus) <= needed; ++tried) {
    if (tried > 100000) throw Internal_error("norm resultant: no usable primes");
    p = n_nextprime(p, 1);
    const ulong c = fmpz_fdiv_ui(t2, p);
    if (c == 0) continue;
    const ulong r = n_sqrtmod(c, p);
    if (r == 0) continue;  // t2 is no square mod p
    nmod_t mod;
    nmod_init(&mod, p);
    nmod_poly_t Pp, Pm, acc_p, acc_m, Np;
    nmod_poly_init(Pp, p);
    nmod_poly_init(Pm, p);
    nmod_poly_init(acc_p, p);
    nmod_poly_init(acc_m, p);
    nmod_poly_init(Np, p);
    std::vector<nmod_poly_struct> Qp(nx), Qm(nx);
    for (std::size_t j = 0; j < nx; ++j) {
      nmod_poly_init(&Qp[j], p);
      nmod_poly_init(&Qm[j], p);
      image(&Qp[j], Q_by_x[j], r);
      image(&Qm[j], Q_by_x[j], p - r);
    }
    image(Pp, P, r);
    image(Pm, P, p - r);
    bool usable = nmod_poly_degree(Pp) == n && nmod_poly_degree(Pm) == n;
    xs.clear();
    ys.clear();
    // Q's leading coefficient in s is a polynomial of degree <= dx in x: it
    // vanishes at dx points at most, unless its image vanishes identically.
    const ulong last_x = static_cast<ulong>(npts + dx);
    for (ulong x = 0; usable && static_cast<slong>(xs.size()) < npts && x <= last_x; ++x) {
      // Horner in x: Q(x, s) = (...(Q_dx x + Q_{dx−1}) x + ...) + Q_0.
      nmod_poly_set(acc_p, &Qp[nx - 1]);
      nmod_poly_set(acc_m, &Qm[nx - 1]);
      for (slong j = dx - 1; j >= 0; --j) {
        nmod_poly_scalar_mul_nmod(acc_p, acc_p, x);
        nmod_poly_add(acc_p, acc_p, &Qp[static_cast<std::size_t>(j)]);
        nmod_poly_scalar_mul_nmod(acc_m, acc_m, x);
        nmod_poly_add(acc_m, acc_m, &Qm[static_cast<std::size_t>(j)]);
      }
      if (nmod_poly_degree(acc_p) != m || nmod_poly_degree(acc_m) != m) continue;
      xs.push_back(x);
      ys.push_back(nmod_mul(resultant_mod(Pp, acc_p, mod), resultant_mod(Pm, acc_m, mod), mod));
    }
    usable = usable && static_cast<slong>(xs.size()) == npts;
    if (usable) {
      nmod_poly_interpolate_nmod_vec(Np, xs.data(), ys.data(), npts);
      fmpz_poly_CRT_ui(out.get(), out.get(), modulus, Np, 1);
      fmpz_mul_ui(modulus, modulus, p);
    }
    for (std::size_t j = 0; j < nx; ++j) {
      nmod_poly_clear(&Qp[j]);
      nmod_poly_clear(&Qm[j]);
    }
    for (nmod_poly_struct* z : {Pp, Pm, acc_p, acc_m, Np}) nmod_poly_clear(z);
  }
  return out;
}

Descartes_test flint_descartes(const Zpoly& P, const mpq_class& lo, const mpq_class& hi) {
  // With d = lcm(q1, q2), lo = a/d, hi = b/d (lo = p1/q1, hi = p2/q2):
  // R(y) = d^n P(y/d), S(t) = R(a + (b − a) t); the variations of the
  // reversal of S shifted by 1, T, are those of H(w) = (1 + w)^n P((lo + hi w)/(1 + w)).
  const slong len = fmpz_poly_length(P.get());
  Descartes_test out;
  if (len == 0) throw Internal_error("Descartes test of the zero polynomial");
  if (len == 1) return out;
  const slong n = len - 1;
  Fmpz d_f, a_f, b_f, ba_f, pw_f, p1_f, q1_f, p2_f, q2_f, one_f;
  fmpz *d = d_f.get(), *a = a_f.get(), *b = b_f.get(), *ba = ba_f.get(), *pw = pw_f.get(), *p1 = p1_f.get(),
       *q1 = q1_f.get(), *p2 = p2_f.get(), *q2 = q2_f.get(), *one = one_f.get();
  fmpz_set_mpz(p1, lo.get_num_mpz_t());
  fmpz_set_mpz(q1, lo.get_den_mpz_t());
  fmpz_set_mpz(p2, hi.get_num_mpz_t());
  fmpz_set_mpz(q2, hi.get_den_mpz_t());
  fmpz_lcm(d, q1, q2);  // lo = a/d, hi = b/d
  fmpz_divexact(a, d, q1);
  fmpz_mul(a, a, p1);
  fmpz_divexact(b, d, q2);
  fmpz_mul(b, b, p2);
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
  fmpz_one(one);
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
  return out;
}

}  // namespace ponyx::internal
