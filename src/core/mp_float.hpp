// SPDX-License-Identifier: LGPL-3.0-or-later
// A floating-point number of any precision (MPFR, rounding to nearest) for
// the iterative refinements of float solutions: never a proof by itself.
// Every number made while a Mp_precision scope is alive takes its
// precision, per thread.
#ifndef PONYX_INTERNAL_MP_FLOAT_HPP
#define PONYX_INTERNAL_MP_FLOAT_HPP

#include <ponyx/number.hpp>

#include <mpfr.h>

namespace ponyx::internal {

class Mp {
 public:
  /// The precision of new numbers on this thread.
  static mpfr_prec_t& precision() {
    thread_local mpfr_prec_t p = 128;
    return p;
  }
  Mp() {
    mpfr_init2(v_, precision());
    mpfr_set_zero(v_, 1);
  }
  explicit Mp(const Rational& q) {
    mpfr_init2(v_, precision());
    mpfr_set_q(v_, q.get_mpq_t(), MPFR_RNDN);
  }
  explicit Mp(long double x) {
    mpfr_init2(v_, precision());
    mpfr_set_ld(v_, x, MPFR_RNDN);
  }
  Mp(const Mp& o) {
    mpfr_init2(v_, mpfr_get_prec(o.v_));
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Mp(Mp&& o) noexcept {
    mpfr_init2(v_, MPFR_PREC_MIN);
    mpfr_swap(v_, o.v_);
  }
  Mp& operator=(const Mp& o) {
    if (this != &o) mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  Mp& operator=(Mp&& o) noexcept {
    mpfr_swap(v_, o.v_);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }

  Mp& operator+=(const Mp& b) { return mpfr_add(v_, v_, b.v_, MPFR_RNDN), *this; }
  Mp& operator-=(const Mp& b) { return mpfr_sub(v_, v_, b.v_, MPFR_RNDN), *this; }
  friend Mp operator+(const Mp& a, const Mp& b) { return op(mpfr_add, a, b); }
  friend Mp operator-(const Mp& a, const Mp& b) { return op(mpfr_sub, a, b); }
  friend Mp operator*(const Mp& a, const Mp& b) { return op(mpfr_mul, a, b); }
  friend Mp operator/(const Mp& a, const Mp& b) { return op(mpfr_div, a, b); }
  friend Mp hypot(const Mp& a, const Mp& b) { return op(mpfr_hypot, a, b); }
  friend Mp sqrt(const Mp& a) {
    Mp r;
    mpfr_sqrt(r.v_, a.v_, MPFR_RNDN);
    return r;
  }

  long double ld() const { return mpfr_get_ld(v_, MPFR_RNDN); }
  bool finite() const { return mpfr_number_p(v_) != 0; }
  int sign() const { return mpfr_sgn(v_); }
  /// The number exactly, as a rational (dyadic).
  Rational exact() const {
    Rational q;
    mpfr_get_q(q.get_mpq_t(), v_);
    return q;
  }

 private:
  template <class F>
  static Mp op(F f, const Mp& a, const Mp& b) {
    Mp r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  mpfr_t v_;
};

/// Sets the precision of new Mp numbers on this thread for its lifetime.
class Mp_precision {
 public:
  explicit Mp_precision(mpfr_prec_t p) : saved_(Mp::precision()) { Mp::precision() = p; }
  ~Mp_precision() { Mp::precision() = saved_; }
  Mp_precision(const Mp_precision&) = delete;
  Mp_precision& operator=(const Mp_precision&) = delete;

 private:
  mpfr_prec_t saved_;
};

}  // namespace ponyx::internal

#endif
