// SPDX-License-Identifier: LGPL-3.0-or-later
// Multiple-precision interval arithmetic (MPFI) with value semantics.
// Every operation rounds outward, so an Interval always contains the exact
// value of the expression it was computed from: this is what makes the
// enclosures of ponyx proofs rather than estimates.
#ifndef PONYX_INTERNAL_INTERVAL_HPP
#define PONYX_INTERNAL_INTERVAL_HPP

#include <ponyx/export.hpp>

#include <ponyx/error.hpp>
#include <ponyx/number.hpp>

#include <mpfi.h>
#include <mpfr.h>

#include <utility>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

class Interval {
 public:
  explicit Interval(mpfr_prec_t prec) { init(prec); }
  Interval(const Rational& q, mpfr_prec_t prec) {
    init(prec);
    set(q);
  }
  /// The hull of [lo, hi] (rounded outward).
  Interval(const Rational& lo, const Rational& hi, mpfr_prec_t prec) {
    init(prec);
    mpfi_interv_q(v_, lo.get_mpq_t(), hi.get_mpq_t());
  }
  /// Encloses q (rounded outward). A numerator and denominator of one word
  /// each (decimal inputs and most of their frame quantities) take one
  /// outward-rounded division instead of mpfi_set_q's two rational roundings.
  void set(const Rational& q) {
    const mpz_srcptr n = mpq_numref(q.get_mpq_t()), d = mpq_denref(q.get_mpq_t());
    if (mpz_fits_slong_p(n) && mpz_fits_ulong_p(d)) {
      mpfi_set_si(v_, mpz_get_si(n));
      if (mpz_cmp_ui(d, 1) != 0) mpfi_div_ui(v_, v_, mpz_get_ui(d));
    } else {
      mpfi_set_q(v_, q.get_mpq_t());
    }
  }
  Interval(const Interval& o) {
    init(o.precision());
    mpfi_set(v_, o.v_);
  }
  Interval& operator=(const Interval& o) {
    if (this != &o) {
      if (precision() != o.precision()) {
        release();
        init(o.precision());
      }
      mpfi_set(v_, o.v_);
    }
    return *this;
  }
  ~Interval() { release(); }

  mpfr_prec_t precision() const { return mpfi_get_prec(v_); }
  mpfi_srcptr get() const { return v_; }
  mpfi_ptr get() { return v_; }

  friend Interval operator+(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfi_add(r.v_, a.v_, b.v_);
    return r;
  }
  friend Interval operator-(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfi_sub(r.v_, a.v_, b.v_);
    return r;
  }
  friend Interval operator*(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfi_mul(r.v_, a.v_, b.v_);
    return r;
  }
  friend Interval operator/(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfi_div(r.v_, a.v_, b.v_);
    return r;
  }
  friend Interval operator-(const Interval& a) {
    Interval r(a.precision());
    mpfi_neg(r.v_, a.v_);
    return r;
  }
  /// Square root of a quantity known (proved elsewhere) to be >= 0: the
  /// enclosure is first intersected with [0, +inf).
  friend Interval sqrt_nonneg(const Interval& a) {
    Interval r(a.precision());
    mpfi_set(r.v_, a.v_);
    if (mpfr_sgn(&r.v_->left) < 0) mpfr_set_zero(&r.v_->left, +1);
    if (mpfr_sgn(&r.v_->right) < 0) mpfr_set_zero(&r.v_->right, +1);
    mpfi_sqrt(r.v_, r.v_);
    return r;
  }
  /// Interval minimum: contains min(x, y) for all x in a, y in b.
  friend Interval min(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfr_min(&r.v_->left, &a.v_->left, &b.v_->left, MPFR_RNDD);
    mpfr_min(&r.v_->right, &a.v_->right, &b.v_->right, MPFR_RNDU);
    return r;
  }

  /// Interval maximum: contains max(x, y) for all x in a, y in b.
  friend Interval max(const Interval& a, const Interval& b) {
    Interval r(a.precision());
    mpfr_max(&r.v_->left, &a.v_->left, &b.v_->left, MPFR_RNDD);
    mpfr_max(&r.v_->right, &a.v_->right, &b.v_->right, MPFR_RNDU);
    return r;
  }

  bool has_nan() const { return mpfi_nan_p(v_) != 0; }
  /// Both ends are finite numbers (division by an interval around 0, or
  /// overflow, gives infinite ends).
  bool is_bounded() const {
    return mpfr_number_p(&v_->left) && mpfr_number_p(&v_->right);
  }
  /// Certainly a < b for all values in the enclosures.
  friend bool certainly_less(const Interval& a, const Interval& b) {
    return mpfr_less_p(&a.v_->right, &b.v_->left) != 0;
  }
  Rational lower() const { return to_rational(&v_->left); }
  Rational upper() const { return to_rational(&v_->right); }
  double mid_double() const {
    mpfr_t m;
    mpfr_init2(m, precision() + 1);
    mpfi_mid(m, v_);
    double d = mpfr_get_d(m, MPFR_RNDN);
    mpfr_clear(m);
    return d;
  }

 private:
  static Rational to_rational(mpfr_srcptr f) {
    if (!mpfr_number_p(f))
      throw Internal_error("interval end is not a finite number");
    Rational q;
    if (mpfr_zero_p(f)) return q;
    mpz_class m;
    mpfr_exp_t e = mpfr_get_z_2exp(m.get_mpz_t(), f);
    q = m;
    if (e >= 0)
      mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    else
      mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
    return q;
  }
  // Small-buffer storage: up to inline_bits of precision the two ends'
  // significands live in the object (MPFR's custom interface), so the
  // temporaries of an expression cost no heap allocation; beyond, MPFI's own.
  static constexpr std::size_t inline_limbs = 4;
  static constexpr mpfr_prec_t inline_bits = inline_limbs * GMP_NUMB_BITS;
  void init(mpfr_prec_t prec) {
    inline_ = prec <= inline_bits;
    if (!inline_) {
      mpfi_init2(v_, prec);
      return;
    }
    mpfr_custom_init(limbs_[0], prec);
    mpfr_custom_init_set(&v_->left, MPFR_NAN_KIND, 0, prec, limbs_[0]);
    mpfr_custom_init(limbs_[1], prec);
    mpfr_custom_init_set(&v_->right, MPFR_NAN_KIND, 0, prec, limbs_[1]);
  }
  void release() {
    if (!inline_) mpfi_clear(v_);
  }
  mpfi_t v_;
  mp_limb_t limbs_[2][inline_limbs];
  bool inline_ = false;
};

/// A finite MPFR number rounded down (or up) to `digits` significant
/// decimals, as a rational (= round_to_decimal of its exact value;
/// number.hpp), in integer arithmetic. Defined in algebraic.cpp.
Rational decimal_bound(mpfr_srcptr x, int digits, bool down);
/// The same for the dyadic number mantissa · 2^e.
Rational decimal_bound(const Integer& mantissa, long e, int digits, bool down);

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
