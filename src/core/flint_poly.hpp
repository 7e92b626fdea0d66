// SPDX-License-Identifier: LGPL-3.0-or-later
// Integer polynomial arithmetic by FLINT (fmpz_poly, fmpz_mpoly): square-free
// parts, resultants and Descartes tests, exact like CGAL's generic
// polynomials and much faster on the sizes the solvers meet. Private header
// of the core layer (the library links FLINT privately).
#ifndef PONYX_INTERNAL_FLINT_POLY_HPP
#define PONYX_INTERNAL_FLINT_POLY_HPP

#include <flint/fmpq_poly.h>
#include <flint/fmpz_poly.h>

#include <gmpxx.h>

#include <utility>
#include <vector>

namespace ponyx::internal {

/// Makes FLINT's per-thread caches (of GMP integers) freed when the calling
/// thread ends: worker threads would leak them otherwise. Every Zpoly and
/// Qpoly calls it; it costs a thread-local check after the first call.
void flint_release_at_thread_exit();

/// An owned fmpz_t (integer).
class Fmpz {
 public:
  Fmpz() {
    flint_release_at_thread_exit();
    fmpz_init(v_);
  }
  Fmpz(const Fmpz& o) {
    flint_release_at_thread_exit();
    fmpz_init_set(v_, o.v_);
  }
  Fmpz& operator=(const Fmpz& o) {
    fmpz_set(v_, o.v_);
    return *this;
  }
  ~Fmpz() { fmpz_clear(v_); }
  fmpz* get() { return v_; }
  const fmpz* get() const { return v_; }

 private:
  fmpz_t v_;
};

/// An owned fmpz_poly_t (integer polynomial, ascending powers).
class Zpoly {
 public:
  Zpoly() {
    flint_release_at_thread_exit();
    fmpz_poly_init(p_);
  }
  Zpoly(const Zpoly& o) {
    flint_release_at_thread_exit();
    fmpz_poly_init(p_);
    fmpz_poly_set(p_, o.p_);
  }
  Zpoly(Zpoly&& o) noexcept {
    flint_release_at_thread_exit();
    fmpz_poly_init(p_);
    fmpz_poly_swap(p_, o.p_);
  }
  Zpoly& operator=(Zpoly o) noexcept {
    fmpz_poly_swap(p_, o.p_);
    return *this;
  }
  ~Zpoly() { fmpz_poly_clear(p_); }
  fmpz_poly_struct* get() { return p_; }
  const fmpz_poly_struct* get() const { return p_; }
  long degree() const { return fmpz_poly_degree(p_); }
  bool is_zero() const { return fmpz_poly_is_zero(p_) != 0; }

 private:
  fmpz_poly_t p_;
};

/// An owned fmpq_poly_t (rational polynomial: integer coefficients over one
/// common denominator).
class Qpoly {
 public:
  Qpoly() {
    flint_release_at_thread_exit();
    fmpq_poly_init(p_);
  }
  Qpoly(const Qpoly& o) {
    flint_release_at_thread_exit();
    fmpq_poly_init(p_);
    fmpq_poly_set(p_, o.p_);
  }
  Qpoly(Qpoly&& o) noexcept {
    flint_release_at_thread_exit();
    fmpq_poly_init(p_);
    fmpq_poly_swap(p_, o.p_);
  }
  Qpoly& operator=(Qpoly o) noexcept {
    fmpq_poly_swap(p_, o.p_);
    return *this;
  }
  ~Qpoly() { fmpq_poly_clear(p_); }
  fmpq_poly_struct* get() { return p_; }
  const fmpq_poly_struct* get() const { return p_; }

 private:
  fmpq_poly_t p_;
};

/// True when P (degree >= 1) is proved square-free: for a word prime p not
/// dividing deg P · lc(P), P mod p and P' mod p are coprime, so Res(P, P')
/// is not 0 mod p, hence not 0. Two fixed primes; false leaves it open.
bool flint_proved_square_free(const Zpoly& P);

/// Square-free part P / gcd(P, P'), primitive, with positive leading
/// coefficient (CGAL's canonical form). The zero polynomial stays zero.
Zpoly flint_square_free_part(const Zpoly& P);

/// Res_s(P(s), Q(x, s)) as a polynomial in x; Q is given by powers of s,
/// each entry a polynomial in x.
Zpoly flint_resultant_in_s(const Zpoly& P, const std::vector<Zpoly>& Q_by_s);

/// A polynomial over Z[t], t² = t2 (an integer that is not a square): u + t·w.
struct Zt_poly {
  Zpoly u, w;
};

/// N(x) = Res_s(P₊, Q₊) · Res_s(P₋, Q₋) in Z[x], where ₊ and ₋ send t to
/// +√t2 and −√t2: the norm from Q(√t2) to Q of Res_s(P(s), Q(x, s)), for
/// P in Z[t][s] and Q = Σ_j x^j Q_j(s), Q_j in Z[t][s] (by power of x).
/// Multi-modular: at word primes where t2 is a non-zero square r² (t ↦ ±r),
/// values at points x_i where neither leading coefficient in s vanishes,
/// interpolation (deg N <= 2 deg_s P · deg_x Q), and Chinese remaindering
/// until the modulus exceeds twice a proved bound on N's coefficients:
/// ||Res_s(P±, Q±)||₁ <= ||P±||₁^deg_s Q · ||Q±||₁^deg_s P (the Sylvester
/// matrix's row norms, over the reals with √t2 bounded above). The zero
/// polynomial when P has degree < 1 in s or N vanishes identically.
Zpoly flint_norm_resultant(const Zt_poly& P, const std::vector<Zt_poly>& Q_by_x, const fmpz* t2);

/// Descartes' rule of signs on (lo, hi), lo < hi: the sign variations of
/// H(w) = (1 + w)^n P((lo + hi w)/(1 + w)), n = deg P, bound the number of
/// roots of P in (lo, hi) with the same parity (0 or 1 is exact); H(0) and
/// H's w^n coefficient are P(lo) and P(hi) times a positive factor.
struct Descartes_test {
  int variations = 0;
  bool zero_at_lo = false, zero_at_hi = false;
};
Descartes_test flint_descartes(const Zpoly& P, const mpq_class& lo, const mpq_class& hi);

}  // namespace ponyx::internal

#endif
