// SPDX-License-Identifier: LGPL-3.0-or-later
// The filtered fast path of the two-robot solver.
//
// The exact path (src/two_robot.cpp) decides with CORE::Expr and isolates the
// roots of the degree-12/24 critical polynomial with CGAL's algebraic kernel.
// Here the same decisions are first tried in double-precision interval
// arithmetic (CGAL::Interval_nt), and the tangent case's minimiser is proved
// by interval Newton on f' (second-order forward derivatives) plus a sweep
// away from it that excludes the rest of the arc box by box (f monotone away
// from s* on the box, or above the minimum; undecided boxes are halved);
// whenever a filter cannot decide, the caller falls back to the exact path.
// The outputs (s*, M, T, t) are then refined and enclosed in double-double
// balls up to 64 bits (internal/double_double.hpp), in MPFI beyond. Nothing
// here rounds to nearest in a decision: every accepted answer is a proof.
#ifndef PONYX_INTERNAL_TWO_ROBOT_FAST_HPP
#define PONYX_INTERNAL_TWO_ROBOT_FAST_HPP

#include <ponyx/export.hpp>

#include "solvers/frame.hpp"
#include "core/interval.hpp"

#include <cstddef>
#include <optional>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The fast path's first phase alone, in plain double (no proof; the
/// float-newton baseline): with a = |LS|, v = u_f/u_s > 1, k² = |SK|²,
/// p = e·w, q = |e⊥·w| (D's side), the estimated minimiser s of
/// f(s) = v(a + s) + |MD(s)|, M = S + α e + β e⊥ (β >= 0 on D's side) and f.
struct Double_oval_point {
  double s, alpha, beta, f;
};
std::optional<Double_oval_point> double_tangent_minimiser(double a, double v, double k2, double p,
                                                          double q);

/// docs/math.md §2 item 2 in double intervals: true/false when decided, nullopt
/// when the interval filter cannot tell (the caller asks CORE).
std::optional<bool> filtered_slow_solo(const Frame& f);

/// The straight case's root test (which root of the quadratic is the valid
/// λ, if any) in double intervals: nullopt when undecided, otherwise the
/// valid root's sign (+1, −1), or 0 when segment KD misses F.
std::optional<int> filtered_straight_root(const Frame& f);

/// A proof, in double intervals, that f(s) = v(a + s) + |MD(s)| (docs/math.md
/// §2.2, on D's side `side` of line SK) has a unique global minimiser s* on
/// the arc [s+, s−], that s* lies in [lo, hi], strictly inside the arc, and
/// that f'' > 0 on [lo, hi] (f' has exactly one zero there, s*).
struct Tangent_isolation {
  double lo = 0, hi = 0;
  double f2_lo = 0, f2_hi = 0;  ///< encloses f'' on [lo, hi] (and is > 0)
};

/// docs/math.md §2 item 3b by the filtered path; nullopt when it cannot prove the
/// minimiser (the caller then uses the exact kernel). Needs v > 1, q != 0.
/// `start` replaces the plain-double guess (tests: a start in the basin of
/// a local, not global, minimum must be declined).
std::optional<Tangent_isolation> isolate_tangent_minimiser(const Frame& f, int side,
                                                           std::size_t* boxes_spent = nullptr,
                                                           std::optional<double> start = {});

/// The handover of the tangent case at precision prec: s* (refined by
/// interval Newton on f' from the proved enclosure: each step keeps every
/// zero of f', and there is one), M(s*) = (x, y), T = f(s*)/u_f and the
/// meeting time t = (a + s*)/u_s.
template <class N>
struct Tangent_values {
  N s, x, y, T, t;
};
using Tangent_point = Tangent_values<Interval>;
/// In MPFI at precision prec.
Tangent_point tangent_point(const Frame& f, int side, const Tangent_isolation& iso,
                            mpfr_prec_t prec);
/// The same up to 96 bits in double-double balls (internal/double_double.hpp:
/// mean-value Newton steps with the proof's f'' enclosure), rounded outward
/// to MPFI intervals; nullopt where a ball is poisoned (near underflow, a
/// square root of a ball around 0, inputs that are no quotients of 53-bit
/// integers). Tests compare it with tangent_point; the solver takes the
/// outputs from the balls directly (tangent_outputs_dd).
std::optional<Tangent_point> tangent_point_dd(const Frame& f, int side,
                                              const Tangent_isolation& iso, mpfr_prec_t prec);

/// (√p + √q)/c (p, q >= 0, c > 0: the solo cases' T) certified from
/// double-double balls for bits <= 64, into `out`; false (`out`
/// unspecified) where they decline.
bool root_sum_dd(const Rational& p, const Rational& q, const Rational& c, int bits,
                 Certified_number& out);

/// Where straight_outputs_dd writes (the caller's result fields).
struct Straight_outputs {
  Certified_number *lambda, *x, *y, *t;
};
/// §2 item 3a's outputs from double-double balls, for bits <= 64: λ (the
/// valid root, root_sign as decided), M = K + λ (D − K) and t = λ|KD|/u_f;
/// false (the outputs unspecified) where a ball declines (then MPFI).
bool straight_outputs_dd(const Frame& f, int root_sign, int bits, const Straight_outputs& out);

/// Where tangent_outputs_dd writes: the caller's result fields, filled in
/// place (a Certified_number moved into place would allocate afresh).
struct Tangent_outputs {
  Certified_number *s, *x, *y, *T, *t;
};
/// The five outputs certified straight from the double-double balls (their
/// ends rounded outward to decimals, as Certified_number::from_bounds), for
/// bits <= 64; false (the outputs unspecified) where a ball is poisoned or
/// an output is not 2^-bits tight (then certify() with tangent_point
/// decides, at higher precisions).
bool tangent_outputs_dd(const Frame& f, int side, const Tangent_isolation& iso, int bits,
                        const Tangent_outputs& out);

/// Sets a thread's flag while alive, and restores it after.
class Scoped_thread_flag {
 public:
  explicit Scoped_thread_flag(bool& flag) : flag_(flag), previous_(flag) { flag_ = true; }
  ~Scoped_thread_flag() { flag_ = previous_; }
  Scoped_thread_flag(const Scoped_thread_flag&) = delete;
  Scoped_thread_flag& operator=(const Scoped_thread_flag&) = delete;

 private:
  bool& flag_;
  bool previous_;
};

/// While one is alive, this thread's two-robot solves leave the tangent
/// case's filtered path out (the exact kernel answers, with its own
/// polynomials): the tests compare both paths with it.
struct Tangent_filter_off : Scoped_thread_flag {
  Tangent_filter_off();
};

/// While one is alive, this thread's tangent-case descriptions come from
/// resultants over Q against s's polynomial (twice the degree where a is
/// irrational) instead of norms of resultants over Q(a): the tests check
/// that the latter divide the former.
struct Norm_resultants_off : Scoped_thread_flag {
  Norm_resultants_off();
};

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
