// SPDX-License-Identifier: LGPL-3.0-or-later
// The filtered fast path of the two-robot solver: see
// internal/two_robot_fast.hpp. Double-precision intervals are CGAL's
// Interval_nt<false>, valid only inside a Protect_FPU_rounding<true> scope
// (rounding upward); every such scope is local to one function here. The
// double-double balls need round-to-nearest: they run outside those scopes
// and check the mode.
#include "solvers/two_robot_fast.hpp"

#include "core/ball_decimal.hpp"
#include "core/double_double.hpp"
#include "core/double_interval.hpp"
#include "solvers/oval.hpp"
#include "solvers/two_robot_formulas.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <utility>
#include <iterator>

namespace ponyx::internal {

namespace {

using I = Double_interval;  // only inside Upward_rounding
using Protect = Upward_rounding;

using internal::sqrt_nn;  // the double and Double_interval overloads
Interval sqrt_nn(const Interval& x) { return sqrt_nonneg(x); }
// Two enclosures of one quantity: their intersection (or, if they were
// disjoint, which cannot happen with sound enclosures, nothing is claimed).
I intersect(const I& x, const I& y) {
  const double lo = std::max(x.inf(), y.inf()), hi = std::min(x.sup(), y.sup());
  if (!(lo <= hi)) return I::largest();
  return I(lo, hi);
}

// The adaptor of two_robot_formulas.hpp for Interval_nt. The formulas ask
// for the same few frame rationals many times: each is converted once
// (keyed by address; the frame outlives the adaptor).
struct I_ops {
  mutable std::pair<const Rational*, I> cache[16];
  mutable int cached = 0;
  I operator()(const Rational& q) const {
    for (int i = 0; i < cached; ++i)
      if (cache[i].first == &q) return cache[i].second;
    const I x = to_I(q);
    if (cached < 16) cache[cached++] = {&q, x};
    return x;
  }
  I integer(long k) const { return I(static_cast<double>(k)); }
  I sqrt(const I& x) const { return sqrt_nn(x); }
  bool less(const I& x, const I& y) const { return x.sup() < y.inf(); }
};

// ---- second-order forward derivatives ------------------------------------
// (value, first, second derivative) in one variable; T is double, I or the
// MPFI Interval. Over an interval argument every component encloses the
// true function/derivative on the whole interval (natural extension).
template <class T>
struct Jet {
  T v, d, dd;
};
template <class T>
Jet<T> operator+(const Jet<T>& a, const Jet<T>& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
template <class T>
Jet<T> operator-(const Jet<T>& a, const Jet<T>& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
template <class T>
Jet<T> operator*(const Jet<T>& a, const Jet<T>& b) {
  T cross = a.d * b.d;
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + (cross + cross) + a.v * b.dd};
}
template <class T>
Jet<T> operator*(const T& c, const Jet<T>& a) { return {c * a.v, c * a.d, c * a.dd}; }
template <class T>
Jet<T> shift(const Jet<T>& a, const T& c) { return {a.v + c, a.d, a.dd}; }
// (√u)' = u'/(2√u), (√u)'' = (u'' − 2 (√u)'²)/(2√u)
template <class T>
Jet<T> sqrt_jet(const Jet<T>& a) {
  T r = sqrt_nn(a.v);
  T two_r = r + r;
  T d = a.d / two_r;
  return {r, d, (a.dd - (d * d + d * d)) / two_r};
}

// 0 or 1 as a Rational, without constructing one (an allocation) each time.
const Rational& constant(int k) {
  static const Rational values[2] = {Rational(0), Rational(1)};
  return values[k];
}

// ---- f(s) = v(a + s) + |MD(s)| on the arc (docs/math.md §2.2) -----------------
// α = c0 + c1 s + c2 s² with c0 = (k² − v²a²)/(2k²), c1 = −v²a/k²,
// c2 = (1 − v²)/(2k²); β = side·√(s²/k² − α²). In the orthonormal frame
// (e, e⊥)/k, M − S = k(α, β) and D − S = (p, q)/k, so
// |MD|² = ((αk² − p)² + (βk² − q)²)/k²: a sum of squares, whose enclosure
// stays tight (and >= 0) where D is close to the oval.
template <class T>
struct Oval_f {
  T zero, one, a, v, k2, inv_k2, c0, c1, c2, p, q, sd;  // sd = |SD|

  /// From the frame's rationals and the exact differences (no cancellation
  /// in T): c0 = gap/(2k²), c1 = −v²a/k², c2 = −(v − 1)(v + 1)/(2k²).
  template <class Conv, class Sqrt>
  Oval_f(const Frame& f, int side, Conv conv, Sqrt sq)
      : zero(conv(constant(0))), one(conv(constant(1))), a(sq(conv(f.A))), v(conv(f.v)),
        k2(conv(f.k2)), inv_k2(one / k2), c0(conv(f.gap) * inv_k2 / (one + one)),
        c1((zero - conv(f.v2) * a) * inv_k2),
        c2((zero - conv(f.v_minus) * conv(f.v_plus)) * inv_k2 / (one + one)),
        p(conv(f.p)), q(side > 0 ? conv(f.q) : zero - conv(f.q)), sd(sq(conv(f.W))) {}

  /// From values already in T.
  Oval_f(T zero_, T one_, T a_, T v_, T k2_, T inv_k2_, T c0_, T c1_, T c2_, T p_, T q_, T sd_)
      : zero(zero_), one(one_), a(a_), v(v_), k2(k2_), inv_k2(inv_k2_), c0(c0_), c1(c1_), c2(c2_),
        p(p_), q(q_), sd(sd_) {}

  /// In plain double from the frame's lengths (the float-newton baseline).
  Oval_f(double a_, double v_, double k2_, double p_, double q_)
      : zero(0), one(1), a(a_), v(v_), k2(k2_), inv_k2(1 / k2_),
        c0((k2_ - v_ * v_ * a_ * a_) / (2 * k2_)), c1(-v_ * v_ * a_ / k2_),
        c2((1 - v_ * v_) / (2 * k2_)), p(p_), q(q_), sd(std::sqrt((p_ * p_ + q_ * q_) / k2_)) {}

  static T root(const T& x) { return sqrt_nn(x); }
  T alpha(const T& s, const T& s2) const { return oval::alpha(c0, c1, c2, s, s2); }
  T abs_beta(const T& s2, const T& alpha) const { return oval::abs_beta(s2 * inv_k2, alpha, root); }
  T distance_to_D(const T& alpha, const T& beta) const {
    return oval::distance_to_D(alpha, beta, k2, inv_k2, p, q, root);
  }

  T value(const T& s) const {
    T s2 = s * s;
    T al = alpha(s, s2);
    return value(s, al, abs_beta(s2, al));
  }
  /// f at s from α(s) and β(s) >= 0 already computed.
  T value(const T& s, const T& alpha, const T& beta) const {
    return v * (a + s) + distance_to_D(alpha, beta);
  }
  // f(s) − v·a − |SD|, from two forms whose enclosures are intersected:
  // v s + (|MD| − |SD|), tight where D is near the oval (|MD| as a sum of
  // squares), and v s + (|MD|² − |SD|²)/(|MD| + |SD|) with
  // |MD|² − |SD|² = s² − 2αp − 2βq, tight where the whole arc is tiny (near
  // the fast-solo boundary f varies by far less than f itself).
  T excess(const T& s) const {
    T s2 = s * s;
    T al = alpha(s, s2);
    T beta = abs_beta(s2, al);
    T md = distance_to_D(al, beta);
    T vs = v * s, apbq = al * p + beta * q;
    return intersect(vs + (md - sd), vs + (s2 - (apbq + apbq)) / (md + sd));
  }
  Jet<T> jet(const T& s) const {
    Jet<T> S{s, one, zero};
    Jet<T> s2 = S * S;
    Jet<T> alpha = shift(c1 * S + c2 * s2, c0);
    Jet<T> beta = sqrt_jet(inv_k2 * s2 - alpha * alpha);
    Jet<T> x = shift(k2 * alpha, zero - p), y = shift(k2 * beta, zero - q);
    Jet<T> md = sqrt_jet(inv_k2 * (x * x + y * y));
    return shift(v * S, v * a) + md;
  }
  // f'(s) alone: with x = αk² − p, y = βk² − q, f' = v + (xα' + yβ')/|MD|.
  T slope(const T& s) const {
    T s2 = s * s;
    T al = alpha(s, s2), dalpha = oval::alpha_slope(c1, c2, s);
    T beta = abs_beta(s2, al);
    T dbeta = (s * inv_k2 - al * dalpha) / beta;  // B'/(2β)
    T x = al * k2 - p, y = beta * k2 - q;
    return v + (x * dalpha + y * dbeta) / distance_to_D(al, beta);
  }
};

Oval_f<double> double_oval(const Frame& f, int side) {
  return Oval_f<double>(
      f, side, [](const Rational& q) { return to_double(q); }, [](double x) { return sqrt_nn(x); });
}
Oval_f<I> interval_oval(const Frame& f, int side) {  // inside Protect only
  return Oval_f<I>(
      f, side, [](const Rational& q) { return to_I(q); }, [](const I& x) { return sqrt_nn(x); });
}

// The candidate minimiser in plain double (a guess: it decides nothing).
// Samples the arc, refines the best bracket by golden section, polishes by
// Newton on f'.
std::optional<double> guess_minimiser(const Oval_f<double>& F, double sp, double sm) {
  // Samples: 24 uniform, and 12 geometric towards each end (v ≈ 1 makes the
  // arc far longer than the distance from s+ to the minimiser).
  // In increasing order: the geometric ones lie within the first and the
  // last uniform step.
  double xs[24 + 2 * 12 + 1];
  int n = 0;
  const double step = (sm - sp) / 24;
  xs[n++] = sp;
  for (int j = 12; j >= 1; --j) xs[n++] = sp + step * std::ldexp(1.0, -2 * j);
  for (int i = 1; i < 24; ++i) xs[n++] = sp + (sm - sp) * i / 24;
  for (int j = 1; j <= 12; ++j) xs[n++] = sm - step * std::ldexp(1.0, -2 * j);
  xs[n++] = sm;
  int ibest = 0;
  double fbest = F.value(xs[0]);
  for (int i = 1; i < n; ++i)
    if (const double fs = F.value(xs[i]); fs < fbest) { fbest = fs; ibest = i; }
  double lo = xs[std::max(ibest - 1, 0)], hi = xs[std::min(ibest + 1, n - 1)];
  const double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = F.value(x1), f2 = F.value(x2);
  for (int i = 0; i < 60 && hi - lo > 1e-5 * (std::abs(lo) + std::abs(hi)); ++i) {
    if (f1 <= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = F.value(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = F.value(x2); }
  }
  // Newton on f', each step halved until it stays inside the arc (near an
  // axis point f' has a square-root singularity and full steps overshoot).
  double s = (lo + hi) / 2;
  for (int i = 0; i < 40; ++i) {
    const Jet<double> j = F.jet(s);
    if (!(j.dd > 0) || !std::isfinite(j.d)) break;
    double step = j.d / j.dd;
    for (int h = 0; h < 60 && !(s - step > sp && s - step < sm); ++h) step /= 2;
    const double next = s - step;
    if (!(next > sp && next < sm) || next == s) break;
    s = next;
  }
  if (!(s > sp && s < sm) || !std::isfinite(s)) return std::nullopt;
  return s;
}

double width(const I& x) { return x.sup() - x.inf(); }  // rounded up: an upper bound

// Interval Newton on f' over J (Moore): N = m − f'(m)/f''(J). If f''(J) > 0
// and N ⊆ J, J holds exactly one zero of f'; every zero of f' in J is in
// N ∩ J. Returns the final J, or nullopt.
std::optional<std::pair<I, I>> newton_isolate(const Oval_f<I>& F, I J, std::size_t& evals) {
  bool proved = false;
  I f2(0);
  for (int it = 0; it < 16; ++it) {
    f2 = F.jet(J).dd;
    evals += 2;
    if (!(f2.inf() > 0)) return std::nullopt;  // not proved convex on J
    double m = J.inf() + (J.sup() - J.inf()) / 2;  // any point of J will do
    m = std::min(std::max(m, J.inf()), J.sup());
    I N = I(m) - F.slope(I(m)) / f2;
    if (!(N.inf() <= N.sup())) break;  // NaN (an undefined operation): keep the last J
    if (N.inf() >= J.inf() && N.sup() <= J.sup()) proved = true;
    if (N.sup() < J.inf() || N.inf() > J.sup()) return std::nullopt;  // no zero of f' in J
    I next(std::max(N.inf(), J.inf()), std::min(N.sup(), J.sup()));
    const bool progress = width(next) < width(J) / 2;
    J = next;
    if (proved && !progress) break;
  }
  if (!proved) return std::nullopt;
  for (double x : {J.inf(), J.sup(), f2.inf(), f2.sup()})  // handed to exact rationals later
    if (!std::isfinite(x)) return std::nullopt;
  return std::make_pair(J, f2);  // f2 encloses f'' on J (on a superset of it)
}

// The largest t (tried downwards from `reach`, by factors of 4) with
// f'' > 0 on [from, from + dir·t]; 0 if none above `floor`.
double convex_reach(const Oval_f<I>& F, double from, int dir, double reach, double floor,
                    std::size_t& evals) {
  for (double t = reach; t > floor; t /= 4) {
    // the box's far end, rounded away from `from` (upward mode: −(−x − t))
    const double end = dir > 0 ? from + t : -(-from + t);
    ++evals;
    if (F.jet(dir > 0 ? I(from, end) : I(end, from)).dd.inf() > 0) return t;
  }
  return 0;
}

// Proves f(s) > f(s*) on [from, to] (dir = +1: to > from, right of s*;
// dir = −1: to < from, left of it), given that f(from) > f(s*) is known and
// upper >= h(s*) >= lower for h = f − va − |SD| (Oval_f::excess; a constant
// shift of f). Boxes are taken in order away from s*, so the near end of each
// box is a point already proved; a box is proved when f is monotone away from
// s* on it (f' > 0 on the right, f' < 0 on the left: f then exceeds its value
// at the near end), or when h's enclosure (natural and mean-value forms,
// intersected) lies above `upper`. Undecided boxes are halved, up
// to `budget` evaluations in all. False: not proved (a better point, a near
// tie, or the budget spent).
bool sweep_away(const Oval_f<I>& F, double from, double to, int dir, double upper, double lower,
                std::size_t& budget, std::size_t& evals) {
  if (dir > 0 ? !(from < to) : !(to < from)) return true;  // J's convex stretch reached the end
  const double tiny = 1e-13 * std::abs(to - from) + 1e-300;
  // (near, far) ends, nearest on top: depth first, so the stack holds at
  // most the two first boxes plus one per halving level (the halving stops
  // at `tiny`, 2^-43 of the range: ~45 levels); a fuller stack declines.
  std::pair<double, double> pending[128];
  std::size_t size = 0;
  constexpr int parts = 2;
  for (int i = parts; i-- > 0;) {
    const double a = i == 0 ? from : from + (to - from) * i / parts;
    const double b = i + 1 == parts ? to : from + (to - from) * (i + 1) / parts;
    pending[size++] = {a, b};
  }
  while (size > 0) {
    const auto [near, far] = pending[--size];
    if (budget == 0) return false;
    --budget;
    ++evals;
    const I X = dir > 0 ? I(near, far) : I(far, near);
    const I d = F.slope(X);  // f' on X (the first-order part of F.jet, at ~40 % of its cost)
    if (dir > 0 ? d.inf() > 0 : d.sup() < 0) continue;  // monotone away from s*
    // h on X: the natural form (it alone decides a third of these boxes),
    // then intersected with the mean-value form (h' = f').
    const I natural = F.excess(X);
    if (natural.inf() > upper) continue;  // above the minimum
    const double c = std::min(std::max(X.inf() + (X.sup() - X.inf()) / 2, X.inf()), X.sup());
    const I h = intersect(natural, F.excess(I(c)) + d * (X - I(c)));
    if (h.inf() > upper) continue;                   // above the minimum
    if (h.sup() < lower) return false;               // a better point: a wrong guess
    if (std::abs(far - near) <= tiny) return false;  // a near tie: the exact kernel decides
    if (size + 2 > std::size(pending)) return false;
    const double mid = near + (far - near) / 2;
    pending[size++] = {mid, far};
    pending[size++] = {near, mid};
  }
  return true;
}

}  // namespace

std::optional<Double_oval_point> double_tangent_minimiser(double a, double v, double k2, double p,
                                                          double q) {
  if (!(v > 1) || !(k2 > 0)) return std::nullopt;
  const Oval_f<double> F(a, v, k2, p, q);
  const double k = std::sqrt(k2), sp = (k - v * a) / (v + 1), sm = (k - v * a) / (v - 1);
  if (!(sp < sm)) return std::nullopt;
  const std::optional<double> s = guess_minimiser(F, sp, sm);
  if (!s) return std::nullopt;
  const double alpha = F.alpha(*s, *s * *s);
  return Double_oval_point{*s, alpha, F.abs_beta(*s * *s, alpha), F.value(*s)};
}

std::optional<bool> filtered_slow_solo(const Frame& f) {
  Protect guard;
  I diff = sqrt_nn(to_I(f.d2)) - to_I(f.v) * (sqrt_nn(to_I(f.A)) + sqrt_nn(to_I(f.W)));
  if (diff.inf() >= 0) return true;
  if (diff.sup() < 0) return false;
  return std::nullopt;
}

std::optional<int> filtered_straight_root(const Frame& f) {
  Protect guard;
  const I_ops o;
  // the sign of the discriminant of §2 item 3a's quadratic
  const I c1 = straight_c1(f, o), c2 = straight_c2(f, o);
  const I disc = straight_discriminant(f, o, c1, c2);
  if (disc.sup() < 0) return 0;  // the line misses F's boundary
  if (!(disc.inf() > 0)) return std::nullopt;
  return decide_straight_root(f, o, c1, c2, disc);
}

std::optional<Tangent_isolation> isolate_tangent_minimiser(const Frame& f, int side,
                                                           std::size_t* boxes_spent,
                                                           std::optional<double> start) {
  std::size_t evals = 0;
  struct Report {  // the evaluations spent, on every exit
    std::size_t& e;
    std::size_t* out;
    ~Report() { if (out) *out = e; }
  } report{evals, boxes_spent};
  if (!(f.v2 > 1) || f.q == 0) return std::nullopt;

  // Phase 1, plain double: where the minimiser probably is.
  // s± = (k − va)/(v ± 1) = (k² − v²a²)/((k + va)(v ± 1)): numerator and v ± 1
  // exact rationals, so neither k ≈ va (near the fast-solo boundary) nor
  // v ≈ 1 cancels digits (nor do α's coefficients).
  const Rational &gap = f.gap, &v_plus = f.v_plus, &v_minus = f.v_minus;
  const Oval_f<double> Fd = double_oval(f, side);
  const double kd = std::sqrt(Fd.k2), ad = Fd.a, vd = Fd.v, gd = to_double(gap);
  const double spd = gd / ((kd + vd * ad) * to_double(v_plus));
  const double smd = gd / ((kd + vd * ad) * to_double(v_minus));
  if (!(spd < smd) || !std::isfinite(spd) || !std::isfinite(smd)) return std::nullopt;
  const std::optional<double> guess = start ? start : guess_minimiser(Fd, spd, smd);
  if (!guess) return std::nullopt;

  // Phase 2, double intervals: the proof.
  Protect guard;
  const Oval_f<I> F = interval_oval(f, side);
  const I k_plus_va = sqrt_nn(to_I(f.k2)) + to_I(f.v) * F.a;
  const I sp = to_I(gap) / (k_plus_va * to_I(v_plus)), sm = to_I(gap) / (k_plus_va * to_I(v_minus));
  if (!(sp.sup() < sm.inf())) return std::nullopt;
  const double range = sm.inf() - sp.sup();

  std::optional<I> J, f2;
  // Starting widths relative to the smaller of the arc and s* itself (v ≈ 1
  // makes the arc far longer than s*).
  const double scale = std::min(range, std::abs(*guess));
  for (double rel : {1e-10, 1e-7, 1e-4}) {
    const double delta = std::max(rel * scale, 16 * std::abs(*guess) * 2.220446049250313e-16);
    const double lo = -(-*guess + delta), hi = *guess + delta;  // rounded outward
    if (!(lo > sp.sup() && hi < sm.inf())) continue;
    if (auto found = newton_isolate(F, I(lo, hi), evals)) {
      J = found->first;
      f2 = found->second;
      break;
    }
  }
  if (!J) return std::nullopt;
  const I fJ = F.excess(*J);  // f − va − |SD| (Oval_f::excess), the sweep's currency
  const double upper = fJ.sup(), lower = fJ.inf();  // f(s*) − va − |SD| <= upper

  // f increases right of J while f'' > 0 (f'(J.sup) >= f'(s*) = 0), and
  // decreases left of it: those stretches need no value bound.
  const double floor = 4 * width(*J);
  const double right = convex_reach(F, J->sup(), +1, (sm.inf() - J->sup()) / 2, floor, evals);
  const double left = convex_reach(F, J->inf(), -1, (J->inf() - sp.sup()) / 2, floor, evals);
  if (right == 0 || left == 0) return std::nullopt;

  // The rest of the arc, [sp.inf, J.inf − left] and [J.sup + right, sm.sup],
  // swept away from J (see sweep_away).
  std::size_t budget = 3000;  // ~1 ms at most, a fifth of the exact kernel's time
  if (!sweep_away(F, -(-J->inf() + left), sp.inf(), -1, upper, lower, budget, evals) ||
      !sweep_away(F, J->sup() + right, sm.sup(), +1, upper, lower, budget, evals))
    return std::nullopt;
  return Tangent_isolation{J->inf(), J->sup(), f2->inf(), f2->sup()};
}

namespace {
Oval_f<Interval> mpfi_oval(const Frame& f, int side, mpfr_prec_t prec) {
  return Oval_f<Interval>(
      f, side, [prec](const Rational& q) { return Interval(q, prec); },
      [](const Interval& x) { return sqrt_nonneg(x); });
}

// The handover at s (any number type N of the oval): M = S + α e + β e⊥
// with β = side·√(s²/k² − α²) (docs/math.md §2.2), T = f(s)/u_f, t = (a + s)/u_s.
template <class N, class Conv>
Tangent_values<N> handover_at(const Oval_f<N>& F, const Frame& f, int side, const N& s, Conv c) {
  const N s2 = s * s;
  const N alpha = F.alpha(s, s2);
  const N root = F.abs_beta(s2, alpha);  // |β|
  const N beta = side < 0 ? -root : root;
  oval::Point<N> M = oval::point(c(f.S.x), c(f.S.y), c(f.ex), c(f.ey), alpha, beta);
  return {s, std::move(M.x), std::move(M.y), F.value(s, alpha, root) / c(f.uf), (F.a + s) / c(f.us)};
}

Interval refine(const Oval_f<Interval>& F, const Tangent_isolation& iso, mpfr_prec_t prec) {
  Interval J(Rational(iso.lo), Rational(iso.hi), prec);
  // Relative widths as MPFR numbers (their exponents do not underflow).
  mpfr_t w, before, m;
  mpfr_inits2(64, w, before, static_cast<mpfr_ptr>(nullptr));
  mpfr_init2(m, prec);
  auto wide = [&] {  // relative width (rounded up; s* > 0) above 2^(6 − prec)?
    mpfi_diam_rel(w, J.get());
    return mpfr_cmp_ui_2exp(w, 1, 6 - static_cast<mpfr_exp_t>(prec)) > 0;
  };
  // f'' on J: for two steps the double-interval enclosure from the proof
  // (each step then gains its relative width, ~2^-50, for one cheap f'),
  // then f'' over the current J at this precision (quadratic convergence).
  Interval f2(Rational(iso.f2_lo), Rational(iso.f2_hi), prec);
  bool fresh = false;
  for (int it = 0; it < 64 && wide(); ++it) {
    mpfr_set(before, w, MPFR_RNDU);
    mpfi_mid(m, J.get());
    Interval M(prec);
    mpfi_set_fr(M.get(), m);
    Interval N = M - F.slope(M) / f2;
    Interval next(prec);
    mpfi_intersect(next.get(), J.get(), N.get());
    if (mpfi_is_empty(next.get())) {
      mpfr_clears(w, before, m, static_cast<mpfr_ptr>(nullptr));
      throw Internal_error("interval Newton lost the proved minimiser");
    }
    J = next;
    mpfi_diam_rel(w, J.get());
    mpfr_div_2ui(before, before, 1, MPFR_RNDD);
    if (fresh && !(mpfr_cmp(w, before) < 0)) break;  // no longer halving: the precision's limit
    if (it >= 1) {  // from the third step on, quadratic steps
      f2 = F.jet(J).dd;
      fresh = true;
    }
  }
  mpfr_clears(w, before, m, static_cast<mpfr_ptr>(nullptr));
  return J;
}

// ---- double-double balls (round to nearest; see double_double.hpp) --------
using dd::Ball;
// q as a ball: a quotient of exact doubles when numerator and denominator
// have at most 53 bits; otherwise poisoned (the MPFI path takes over).
Ball to_ball(const Rational& q) {
  double n, d;
  if (!small_integer(mpq_numref(q.get_mpq_t()), n) || !small_integer(mpq_denref(q.get_mpq_t()), d))
    return {0, 0, dd::detail::poison};
  return d == 1 ? Ball(n) : dd::integer_quotient(n, d);
}
// Outward bounds of a double computed by one or two rounded operations.
double up(double x) { return x + std::abs(x) * 0x1p-50 + 0x1p-1000; }
double down(double x) { return x - std::abs(x) * 0x1p-50 - 0x1p-1000; }

// The ball's ends, rounded outward to an MPFI interval of precision prec.
Interval to_interval(const Ball& b, mpfr_prec_t prec) {
  Interval I(prec);
  mpfr_ptr lo = &I.get()->left, hi = &I.get()->right;
  mpfr_set_d(lo, b.hi, MPFR_RNDD);
  mpfr_add_d(lo, lo, b.lo, MPFR_RNDD);
  mpfr_sub_d(lo, lo, b.r, MPFR_RNDD);
  mpfr_set_d(hi, b.hi, MPFR_RNDU);
  mpfr_add_d(hi, hi, b.lo, MPFR_RNDU);
  mpfr_add_d(hi, hi, b.r, MPFR_RNDU);
  return I;
}
}  // namespace

namespace {
using Tangent_balls = Tangent_values<Ball>;
// s* and the outputs as balls (see tangent_point_dd), s to 2^(4 − prec).
PONYX_DD_CLONES
std::optional<Tangent_balls> tangent_balls(const Frame& f, int side, const Tangent_isolation& iso,
                                           mpfr_prec_t prec) {
  if (prec > 96 || std::fegetround() != FE_TONEAREST) return std::nullopt;
  // f's coefficients from the frame's lengths (docs/math.md §2.2): α = c0 + c1 s + c2 s²,
  // c0 = (k² − v²a²)/(2k²), c1 = −v²a/k², c2 = (1 − v²)/(2k²); not from the
  // frame's exact differences (gap, v -+ 1), whose rationals outgrow 53-bit quotients
  // (a ball then loses some bits where k ≈ va or v ≈ 1, and the width check
  // of the outputs decides).
  const Ball v = to_ball(f.v), A = to_ball(f.A), k2 = to_ball(f.k2);
  const Ball p = to_ball(f.p), q = side > 0 ? to_ball(f.q) : -to_ball(f.q);
  const Ball a = sqrt_nn(A), v2 = v * v, inv_k2 = Ball(1) / k2;
  const Ball half_inv_k2 = inv_k2 * Ball(0.5);
  // (|SD| only serves Oval_f::excess, which the balls do not evaluate: 0)
  const Oval_f<Ball> F(Ball(0), Ball(1), a, v, k2, inv_k2, (k2 - v2 * A) * half_inv_k2,
                       -(v2 * a) * inv_k2, (Ball(1) - v2) * half_inv_k2, p, q, Ball(0));

  // Mean-value Newton steps from a point c of J = [lo, hi] (where the proof
  // bounds f'' by [L, U], L > 0): 0 = f'(s*) = f'(c) + f''(ξ)(s* − c) with ξ
  // in J, so s* − c = −f'(c)/f''(ξ) lies in −[f'(c)]/[L, U].
  const double L = iso.f2_lo, U = iso.f2_hi;
  if (!(L > 0) || !(U >= L) || !(iso.lo <= iso.hi)) return std::nullopt;
  Ball c(iso.lo + (iso.hi - iso.lo) / 2);
  double rad = up((iso.hi - iso.lo) / 2 + std::abs(c.hi) * 0x1p-52);  // J ⊆ c ± rad
  // Until s is known to 2^(4 − prec) relative (certify() asks 2^-bits of
  // the outputs at prec = bits + 32), at most 4 steps.
  const double target = std::ldexp(std::abs(c.hi), 4 - static_cast<int>(prec));
  for (int it = 0; it < 4 && rad > target; ++it) {
    if (!(iso.lo < c.hi && c.hi < iso.hi)) break;  // c = c.hi + c.lo in J (|c.lo| <= ulp/2)
    const Ball d1 = F.slope(Ball(c.hi, c.lo, 0));
    if (!d1.ok()) return std::nullopt;
    const double e = up(std::abs(d1.hi) * 0x1p-53 + d1.r);  // f'(c) in d1.hi ± e
    const double plo = down(d1.hi - e), phi = up(d1.hi + e);
    double dlo = std::numeric_limits<double>::infinity(), dhi = -dlo;
    for (double num : {plo, phi})
      for (double den : {L, U}) {
        const double x = -num / den;
        dlo = std::min(dlo, down(x));
        dhi = std::max(dhi, up(x));
      }
    const double mid = dlo + (dhi - dlo) / 2;
    const Ball next = Ball(c.hi, c.lo, 0) + Ball(mid);  // its radius: the centre's rounding
    const double next_rad = up(std::max(up(dhi - mid), up(mid - dlo)) + next.r);
    if (!next.ok() || !(next_rad < rad)) break;
    c = Ball(next.hi, next.lo, 0);
    rad = next_rad;
  }
  const Tangent_balls out =
      handover_at(F, f, side, Ball(c.hi, c.lo, rad), [](const Rational& q) { return to_ball(q); });
  for (const Ball* b : {&out.s, &out.x, &out.y, &out.T, &out.t})
    if (!b->ok()) return std::nullopt;
  return out;
}

}  // namespace

std::optional<Tangent_point> tangent_point_dd(const Frame& f, int side,
                                              const Tangent_isolation& iso, mpfr_prec_t prec) {
  const std::optional<Tangent_balls> b = tangent_balls(f, side, iso, prec);
  if (!b) return std::nullopt;
  return Tangent_point{to_interval(b->s, prec), to_interval(b->x, prec), to_interval(b->y, prec),
                       to_interval(b->T, prec), to_interval(b->t, prec)};
}

PONYX_DD_CLONES
bool root_sum_dd(const Rational& p, const Rational& q, const Rational& c, int bits,
                 Certified_number& out) {
  if (bits > 64 || std::fegetround() != FE_TONEAREST) return false;
  return certified_ball((sqrt_nn(to_ball(p)) + sqrt_nn(to_ball(q))) / to_ball(c), bits, out);
}

namespace {
// The adaptor of two_robot_formulas.hpp for double-double balls (round to
// nearest only).
struct Ball_ops {
  Ball operator()(const Rational& q) const { return to_ball(q); }
  Ball integer(long k) const { return Ball(static_cast<double>(k)); }
  Ball sqrt(const Ball& x) const { return sqrt_nn(x); }
};
}  // namespace

PONYX_DD_CLONES
bool straight_outputs_dd(const Frame& f, int root_sign, int bits, const Straight_outputs& out) {
  if (bits > 64 || std::fegetround() != FE_TONEAREST) return false;
  const Ball_ops o;
  const Ball lambda = straight_lambda(f, o, root_sign);
  if (!certified_ball(lambda, bits, *out.lambda)) return false;
  // x = K0 + λ dh (exactly K0 when dh = 0), t = λ |KD| / u_f
  auto coordinate = [&](const Rational& K0, const Rational& dh, Certified_number& c) {
    if (dh != 0) return certified_ball(o(K0) + lambda * o(dh), bits, c);
    c = Certified_number::from_rational(K0);
    return true;
  };
  return coordinate(f.K.x, f.hx, *out.x) && coordinate(f.K.y, f.hy, *out.y) &&
         certified_ball(lambda * sqrt_nn(o(f.d2)) / o(f.uf), bits, *out.t);
}

bool tangent_outputs_dd(const Frame& f, int side, const Tangent_isolation& iso, int bits,
                        const Tangent_outputs& out) {
  if (bits > 64) return false;
  const std::optional<Tangent_balls> b = tangent_balls(f, side, iso, bits + 32);
  return b && certified_ball(b->s, bits, *out.s) && certified_ball(b->x, bits, *out.x) &&
         certified_ball(b->y, bits, *out.y) && certified_ball(b->T, bits, *out.T) &&
         certified_ball(b->t, bits, *out.t);
}

Tangent_point tangent_point(const Frame& f, int side, const Tangent_isolation& iso,
                            mpfr_prec_t prec) {
  const Oval_f<Interval> F = mpfi_oval(f, side, prec);
  return handover_at(F, f, side, refine(F, iso, prec),
                     [prec](const Rational& q) { return Interval(q, prec); });
}

}  // namespace ponyx::internal
