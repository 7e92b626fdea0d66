// SPDX-License-Identifier: LGPL-3.0-or-later
// The certified two-robot solver: docs/math.md §2 (paper Section 2, errata fixed).
//
// Decisions (which case, which root, which side) are exact: CORE::Expr for
// expressions with square roots, CGAL's algebraic kernel for polynomial
// roots. Constructions are enclosed with MPFI intervals evaluated from the
// same formulas, so every reported bound is proved.
#include <ponyx/error.hpp>
#include <ponyx/two_robot.hpp>

#include "core/algebraic.hpp"
#include "solvers/root_sums.hpp"
#include "solvers/frame.hpp"
#include "solvers/oval.hpp"
#include "core/interval.hpp"
#include "solvers/two_robot_fast.hpp"
#include "solvers/two_robot_formulas.hpp"

#include <CGAL/CORE_Expr.h>

#include <algorithm>
#include <list>
#include <optional>

namespace ponyx {

using internal::Frame;
using internal::Interval;
using Expr = CORE::Expr;

const char* to_string(Two_robot_case c) {
  switch (c) {
    case Two_robot_case::source_is_destination: return "source-is-destination";
    case Two_robot_case::fast_solo: return "fast-solo";
    case Two_robot_case::slow_solo: return "slow-solo";
    case Two_robot_case::straight: return "straight";
    case Two_robot_case::tangent: return "tangent";
    case Two_robot_case::single_robot: return "single-robot";
  }
  return "?";
}

namespace {

// Exact (CORE or algebraic-kernel) decisions taken because a double-interval
// filter could not decide, and the filter's interval evaluations, in this
// thread: read by solve_two_robot for its statistics.
thread_local std::size_t exact_fallbacks = 0;
thread_local std::size_t filter_evaluations = 0;
thread_local bool tangent_filter_off = false;  // internal::Tangent_filter_off
thread_local bool norm_resultants_off = false;  // internal::Norm_resultants_off

// ---- number-type adaptors: one formula, three evaluations ----------------
// Expr_ops decides exactly; Interval_ops encloses at a given precision.
struct Expr_ops {
  Expr operator()(const Rational& q) const { return Expr(CORE::BigRat(q.get_mpq_t())); }
  Expr integer(long k) const { return Expr(k); }
  Expr sqrt(const Expr& x) const { return CORE::sqrt(x); }
};
struct Interval_ops {
  mpfr_prec_t prec;
  Interval operator()(const Rational& q) const { return Interval(q, prec); }
  Interval integer(long k) const {
    Interval r(prec);
    mpfi_set_si(r.get(), k);
    return r;
  }
  Interval sqrt(const Interval& x) const { return sqrt_nonneg(x); }  // x >= 0 proved
  bool less(const Interval& x, const Interval& y) const { return certainly_less(x, y); }
};

int expr_sign(const Expr& x) { return x.sign(); }

// The smallest valid λ (root_sign of that root), if segment KD meets F.
// The discriminant's sign is exact (CORE::Expr over square roots of
// rationals). The roots themselves are never handed to CORE::sqrt: near a
// tangency its floating-point filter would see a "possible negative sqrt"
// and CORE then writes a diagnostics file into the working directory (and
// exits if it cannot). Instead each root is tested by interval arithmetic at
// rising precision; in case 3 none of the tests can be a tie (λ = 0 would put
// K in F, λ = 1 D in F, λ|KD| = va would mean |KS| = va, i.e. case 1), so the
// refinement ends.
std::optional<int> straight_root(const Frame& f) {
  if (f.d2 == 0) return std::nullopt;  // K = D: the segment is K, not in F
  if (f.v2 <= 1) return std::nullopt;  // no case 3 without a faster robot
  auto root = [](int sign) { return sign ? std::optional<int>(sign) : std::nullopt; };
  if (auto decided = internal::filtered_straight_root(f)) return root(*decided);
  ++exact_fallbacks;
  Expr_ops eo;
  if (expr_sign(internal::straight_discriminant(f, eo)) < 0) return std::nullopt;
  for (mpfr_prec_t prec = 64; prec <= (1 << 16); prec *= 2)
    if (auto decided = internal::decide_straight_root(f, Interval_ops{prec})) return root(*decided);
  throw Internal_error("segment KD versus F: undecided at 65536 bits");
}

// ---- §2.2: the boundary of F, parametrised by s = |SM| ---------------------
// α(s) = (k² + s² − v²(a + s)²)/(2k²), β(s)² = s²/k² − α², M = S + α e + β e⊥.
struct Oval_point {
  Interval s, alpha, beta, x, y, f, T, t;  // f = |KM| + |MD|, T, t real times
};

Oval_point oval_point(const Frame& f, const Interval& s, bool on_axis, int side,
                      mpfr_prec_t prec) {
  Interval_ops o{prec};
  auto root = [&o](const Interval& x) { return o.sqrt(x); };
  const Interval a = o.sqrt(o(f.A));
  const Interval as = a + s;
  const Interval alpha =
      internal::oval::alpha_from_definition(o(f.k2), s * s, o(f.v2) * as * as, o(2 * f.k2));
  Interval beta = on_axis ? o(Rational(0))
                          : internal::oval::abs_beta(s * s / o(f.k2), alpha, root);  // β² ≥ 0 on [s+, s−]
  if (side < 0) beta = -beta;
  const internal::oval::Point<Interval> M =
      internal::oval::point(o(f.S.x), o(f.S.y), o(f.ex), o(f.ey), alpha, beta);
  const Interval g = internal::oval::distance_to_D_by_cosines(s * s, alpha, beta, o(f.p), o(f.q),
                                                              o(f.W), o(Rational(2)), root);
  const Interval fv = o(f.v) * as + g;
  return {s, alpha, beta, M.x, M.y, fv, fv / o(f.uf), as / o(f.us)};
}

std::optional<Rational> exact_sqrt(const Rational& x) {
  if (mpz_perfect_square_p(x.get_num().get_mpz_t()) == 0 ||
      mpz_perfect_square_p(x.get_den().get_mpz_t()) == 0)
    return std::nullopt;
  Integer n, d;
  mpz_sqrt(n.get_mpz_t(), x.get_num().get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), x.get_den().get_mpz_t());
  return Rational(n, d);
}

// Polynomials in s over Q(a), a² = A, written (r(s) + ã·i(s))/d with
// integer polynomials r, i (FLINT), a positive integer d and ã = A_den·a, so
// that ã² = A_num·A_den is an integer: no operation takes a gcd (FLINT's
// rational polynomials canonicalise after every step, the main cost here);
// the content is removed once, at the end.
struct Qa {
  Rational r, i;
};
using internal::Fmpz;
struct Poly_qa {
  internal::Zpoly r, i;
  Fmpz d;  // positive
  Poly_qa() { fmpz_one(d.get()); }
  slong size() const { return std::max(fmpz_poly_length(r.get()), fmpz_poly_length(i.get())); }
  bool empty() const { return size() == 0; }
  /// (r + ã·c)/d as a FLINT rational polynomial, for a rational ã (c = i),
  /// or r/d (c null).
  internal::Qpoly rational(const Rational* a_tilde) const {
    internal::Qpoly out, t;
    fmpq_poly_set_fmpz_poly(out.get(), r.get());
    if (a_tilde) {
      fmpq_poly_set_fmpz_poly(t.get(), i.get());
      fmpq_poly_scalar_mul_mpq(t.get(), t.get(), a_tilde->get_mpq_t());
      fmpq_poly_add(out.get(), out.get(), t.get());
    }
    fmpq_poly_scalar_div_fmpz(out.get(), out.get(), d.get());
    return out;
  }
};

struct Qa_algebra {
  Rational A;
  /// a itself when it is rational (A a perfect square): then Q(a) = Q and
  /// no norm is needed (it would square every polynomial's degree).
  std::optional<Rational> a = exact_sqrt(A);
  Fmpz A_tilde, A_den;  // ã² = A_num·A_den, ã = A_den·a
  std::optional<Rational> a_tilde;  // ã when a is rational
  explicit Qa_algebra(const Rational& A_) : A(A_) {
    fmpz_set_mpz(A_den.get(), A.get_den_mpz_t());
    fmpz_set_mpz(A_tilde.get(), A.get_num_mpz_t());
    fmpz_mul(A_tilde.get(), A_tilde.get(), A_den.get());
    if (a) a_tilde = *a * Rational(A.get_den());
  }
  /// Σ_k (r_k + a i_k) s^k = Σ_k (r_k + ã i_k/A_den) s^k, over one denominator.
  Poly_qa make(std::initializer_list<Qa> coefficients) const {
    Poly_qa z;
    mpz_class l = 1;
    for (const Qa& c : coefficients) {
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.r.get_den_mpz_t());
      const Rational ci = c.i / Rational(A.get_den());
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), ci.get_den_mpz_t());
    }
    fmpz_set_mpz(z.d.get(), l.get_mpz_t());
    slong k = 0;
    Fmpz t;
    for (const Qa& c : coefficients) {
      const Rational rk = c.r * l, ik = c.i / Rational(A.get_den()) * l;  // integers
      fmpz_set_mpz(t.get(), rk.get_num_mpz_t());
      fmpz_poly_set_coeff_fmpz(z.r.get(), k, t.get());
      fmpz_set_mpz(t.get(), ik.get_num_mpz_t());
      fmpz_poly_set_coeff_fmpz(z.i.get(), k, t.get());
      ++k;
    }
    return z;
  }
  Poly_qa add(const Poly_qa& x, const Poly_qa& y, int sy = 1) const {
    Poly_qa z;
    auto combine = [&](fmpz_poly_struct* out, const fmpz_poly_struct* xp, const fmpz_poly_struct* yp,
                       const fmpz* cx, const fmpz* cy) {
      internal::Zpoly t;
      fmpz_poly_scalar_mul_fmpz(out, xp, cx);
      fmpz_poly_scalar_mul_fmpz(t.get(), yp, cy);
      if (sy > 0)
        fmpz_poly_add(out, out, t.get());
      else
        fmpz_poly_sub(out, out, t.get());
    };
    Fmpz cx, cy;  // the lcm over each denominator (1 and 1 for equal ones)
    fmpz_lcm(z.d.get(), x.d.get(), y.d.get());
    fmpz_divexact(cx.get(), z.d.get(), x.d.get());
    fmpz_divexact(cy.get(), z.d.get(), y.d.get());
    combine(z.r.get(), x.r.get(), y.r.get(), cx.get(), cy.get());
    combine(z.i.get(), x.i.get(), y.i.get(), cx.get(), cy.get());
    return z;
  }
  Poly_qa sub(const Poly_qa& x, const Poly_qa& y) const { return add(x, y, -1); }
  Poly_qa mul(const Poly_qa& x, const Poly_qa& y) const {
    // (xr + ã xi)(yr + ã yi) = xr yr + ã² xi yi + ã (xr yi + xi yr)
    Poly_qa z;
    internal::Zpoly t;
    fmpz_poly_mul(z.r.get(), x.r.get(), y.r.get());
    fmpz_poly_mul(t.get(), x.i.get(), y.i.get());
    fmpz_poly_scalar_addmul_fmpz(z.r.get(), t.get(), A_tilde.get());
    fmpz_poly_mul(z.i.get(), x.r.get(), y.i.get());
    fmpz_poly_mul(t.get(), x.i.get(), y.r.get());
    fmpz_poly_add(z.i.get(), z.i.get(), t.get());
    fmpz_mul(z.d.get(), x.d.get(), y.d.get());
    return z;
  }
  Poly_qa scale(const Poly_qa& x, const Rational& c) const {
    Poly_qa z;
    Fmpz n;
    fmpz_set_mpz(n.get(), c.get_num_mpz_t());
    fmpz_poly_scalar_mul_fmpz(z.r.get(), x.r.get(), n.get());
    fmpz_poly_scalar_mul_fmpz(z.i.get(), x.i.get(), n.get());
    fmpz_set_mpz(n.get(), c.get_den_mpz_t());
    fmpz_mul(z.d.get(), x.d.get(), n.get());
    return z;
  }
  Poly_qa conj(const Poly_qa& x) const {
    Poly_qa z = x;
    fmpz_poly_neg(z.i.get(), z.i.get());
    return z;
  }
  /// d·x = r + ã i in Z[ã][s] (a positive multiple of x).
  internal::Zt_poly integral(const Poly_qa& x) const { return {x.r, x.i}; }
  /// The numerator of the norm from Q(a) to Q (a irrational):
  /// x · conj(x) = (r² − ã² i²)/d².
  internal::Zpoly norm_numerator(const Poly_qa& x) const {
    internal::Zpoly n, t;
    fmpz_poly_mul(n.get(), x.r.get(), x.r.get());
    fmpz_poly_mul(t.get(), x.i.get(), x.i.get());
    fmpz_poly_scalar_submul_fmpz(n.get(), t.get(), A_tilde.get());
    return n;
  }
  /// The norm from Q(a) to Q, or x itself with a rational a folded in.
  internal::Qpoly norm(const Poly_qa& x) const {
    if (a_tilde) return x.rational(&*a_tilde);
    Poly_qa n;
    n.r = norm_numerator(x);
    fmpz_mul(n.d.get(), x.d.get(), x.d.get());
    return n.rational(nullptr);
  }
};

// The oval's polynomials in s over Q(a) (docs/math.md §2.2): α, α', β² = B and
// G = s² − 2αp + W (so that |MD|² = G − 2βq).
struct Oval_polynomials {
  Poly_qa alpha, dalpha, B, G;
  explicit Oval_polynomials(const Qa_algebra& Q, const Frame& f) {
    auto c = [](const Rational& r, const Rational& i = 0) { return Qa{r, i}; };
    alpha = Q.make({c((f.k2 - f.v2 * f.A) / (2 * f.k2)), c(0, -f.v2 / f.k2), c((1 - f.v2) / (2 * f.k2))});
    dalpha = Q.make({c(0, -f.v2 / f.k2), c((1 - f.v2) / f.k2)});
    B = Q.sub(Q.make({c(0), c(0), c(1 / f.k2)}), Q.mul(alpha, alpha));
    G = Q.sub(Q.make({c(f.W), c(0), c(1)}), Q.scale(alpha, 2 * f.p));
  }
};

// docs/math.md §2.2: f'(s) = 0 for f = v(a + s) + |MD(s)|. With U = s − α'p,
// V = q(s/k² − αα') the condition Uβ − V = −v|MD|β squares to X + βY = 0,
// X = BU² + V² − v²BG, Y = 2v²qB − 2UV; hence X² − BY² = 0 (degree 12 over
// Q(a)), and times its conjugate a → −a, degree 24 over Q. Its roots contain
// every critical point of f on the boundary of F (and spurious ones,
// harmless: each root in (s+, s−) is a feasible meeting point).
Poly_qa critical_polynomial_qa(const Qa_algebra& Q, const Frame& f) {
  const Oval_polynomials o(Q, f);
  auto c = [](const Rational& r) { return Qa{r, 0}; };
  Poly_qa U = Q.sub(Q.make({c(0), c(1)}), Q.scale(o.dalpha, f.p));
  Poly_qa V = Q.scale(Q.sub(Q.make({c(0), c(1 / f.k2)}), Q.mul(o.alpha, o.dalpha)), f.q);
  Poly_qa X = Q.sub(Q.add(Q.mul(o.B, Q.mul(U, U)), Q.mul(V, V)), Q.scale(Q.mul(o.B, o.G), f.v2));
  Poly_qa Y = Q.sub(Q.scale(o.B, 2 * f.v2 * f.q), Q.scale(Q.mul(U, V), 2));
  return Q.sub(Q.mul(X, X), Q.mul(o.B, Q.mul(Y, Y)));
}

// Bivariate polynomials over Q(a) in (X, s): entry j is the coefficient of
// X^j, a polynomial in s. Used to write the relation between an output value
// X and the parameter s, then to eliminate s (internal::eliminate).
using Bi_qa = std::vector<Poly_qa>;

struct Bi_algebra {
  Qa_algebra Q;
  Bi_qa add(const Bi_qa& x, const Bi_qa& y, int sy = 1) const {
    Bi_qa z(std::max(x.size(), y.size()));
    for (std::size_t j = 0; j < z.size(); ++j) {
      Poly_qa xj = j < x.size() ? x[j] : Poly_qa{}, yj = j < y.size() ? y[j] : Poly_qa{};
      z[j] = Q.add(xj, yj, sy);
    }
    return z;
  }
  Bi_qa sub(const Bi_qa& x, const Bi_qa& y) const { return add(x, y, -1); }
  Bi_qa mul(const Bi_qa& x, const Bi_qa& y) const {
    Bi_qa z(x.size() + y.size() - 1);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = 0; j < y.size(); ++j) z[i + j] = Q.add(z[i + j], Q.mul(x[i], y[j]));
    return z;
  }
  Bi_qa constant(const Poly_qa& p) const { return {p}; }
  Bi_qa linear_X(const Rational& c, const Poly_qa& p) const {  // c X + p(s)
    return {p, Q.make({Qa{c, 0}})};
  }
  /// L·x in Z[ã][X, s] by power of X, L the least common multiple of the
  /// entries' denominators.
  std::vector<internal::Zt_poly> integral(const Bi_qa& x) const {
    Fmpz L, c;
    fmpz_one(L.get());
    for (const Poly_qa& p : x) fmpz_lcm(L.get(), L.get(), p.d.get());
    std::vector<internal::Zt_poly> out;
    for (const Poly_qa& p : x) {
      fmpz_divexact(c.get(), L.get(), p.d.get());
      internal::Zt_poly z;
      fmpz_poly_scalar_mul_fmpz(z.u.get(), p.r.get(), c.get());
      fmpz_poly_scalar_mul_fmpz(z.w.get(), p.i.get(), c.get());
      out.push_back(std::move(z));
    }
    return out;
  }
  // Norm over Q(a) (times the conjugate), then the integer bivariate
  // polynomial: every coefficient over one common denominator.
  internal::Polynomial_2 to_integer(Bi_qa x) const {
    if (!Q.a) {
      Bi_qa cx = x;
      for (Poly_qa& p : cx) p = Q.conj(p);
      x = mul(x, cx);
    }
    std::vector<internal::Qpoly> rational;  // by power of X
    for (const Poly_qa& p : x) {
      if (Q.a) {
        rational.push_back(Q.norm(p));  // r + a i
      } else {
        if (!fmpz_poly_is_zero(p.i.get())) throw Internal_error("norm is not rational");
        rational.push_back(p.rational(nullptr));
      }
    }
    return internal::to_integer_bivariate(rational);
  }
};

/// The critical polynomial (below) as a primitive integer polynomial: the
/// norm's numerator r² − ã² i² (or r + ã i for a rational ã), the content
/// divided out, signs kept.
internal::Polynomial_1 critical_polynomial(const Frame& f) {
  const Qa_algebra Q{f.A};
  const Poly_qa C = critical_polynomial_qa(Q, f);
  if (Q.a_tilde) return internal::to_integer_polynomial(Q.norm(C));
  return internal::to_integer_polynomial(Q.norm_numerator(C));
}

// The oval's points on line SK: s± = (k − v a)/(v ± 1) (s+ towards K, s−
// behind S). Defining polynomial of s = (k − v a)/m: (m²s² − k² + v²a²)² − 4m²v²a²s².
internal::Rational_polynomial axis_polynomial(const Frame& f, const Rational& m) {
  Rational m2 = m * m, c = f.k2 - f.v2 * f.A;
  // (m² s² − c)² − 4 m² v² A s² = m⁴ s⁴ − (2 m² c + 4 m² v² A) s² + c²
  return {c * c, 0, -(2 * m2 * c + 4 * m2 * f.v2 * f.A), 0, m2 * m2};
}
Interval axis_s(const Frame& f, const Rational& m, mpfr_prec_t prec) {
  Interval_ops o{prec};
  return (o.sqrt(o(f.k2)) - o(f.v) * o.sqrt(o(f.A))) / o(m);
}

// ---- helpers for results -------------------------------------------------
// The value at precision p, computed by make(p) on first use (certify()
// asks every output at the same few precisions: a list, stable addresses,
// searched linearly).
template <class T>
using Memo = std::list<std::pair<mpfr_prec_t, T>>;
template <class T, class Make>
const T& at_precision(Memo<T>& memo, mpfr_prec_t p, Make make) {
  for (const auto& [q, value] : memo)
    if (q == p) return value;
  memo.emplace_back(p, make(p));
  return memo.back().second;
}

// A configuration's roles by reference: the solver reads them from an
// instance or a configuration without copying a number.
struct Roles {
  const Point_2 &S, &D, &L, &K;
  const Rational &slow_speed, &fast_speed;
  const std::string &slow_id, &fast_id;
};
Roles roles(const Two_robot_configuration& c) {
  return {c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed, c.slow_id, c.fast_id};
}
Result base_result(const Roles& c, Two_robot_case k) {
  Result r;
  r.method = "two-robot";
  r.certified = true;
  r.case_label = to_string(k);
  if (c.slow_speed == c.fast_speed) r.notes.push_back("equal_speeds");
  return r;
}

}  // namespace

// ===========================================================================

namespace internal {

Tangent_filter_off::Tangent_filter_off() : Scoped_thread_flag(tangent_filter_off) {}
Norm_resultants_off::Norm_resultants_off() : Scoped_thread_flag(norm_resultants_off) {}

// (√p + √q)/c, with its defining polynomial (c²x² − p − q)² − 4pq.

Certified_number certify_root_sum(const Rational& p, const Rational& q, const Rational& c,
                                  int bits, bool describe) {
  auto rp = exact_sqrt(p), rq = exact_sqrt(q);
  if (rp && rq) return Certified_number::from_rational((*rp + *rq) / c);
  if (Certified_number fast; !describe && internal::root_sum_dd(p, q, c, bits, fast))
    return fast;  // from double-double balls
  internal::Polynomial_1 I;
  if (describe) {
    Rational c2 = c * c;
    internal::Rational_polynomial P{(p + q) * (p + q) - 4 * p * q, 0, -2 * c2 * (p + q), 0,
                                    c2 * c2};
    I = to_integer_polynomial(P);
  }
  return certify(
      [&](mpfr_prec_t prec) {
        Interval_ops o{prec};
        return (o.sqrt(o(p)) + o.sqrt(o(q))) / o(c);
      },
      bits, describe ? &I : nullptr);
}

int compare_root_sums(const Rational& p1, const Rational& q1, const Rational& c1,
                      const Rational& p2, const Rational& q2, const Rational& c2) {
  Expr_ops o;
  Expr d = (o.sqrt(o(p1)) + o.sqrt(o(q1))) / o(c1) - (o.sqrt(o(p2)) + o.sqrt(o(q2))) / o(c2);
  return expr_sign(d);
}

}  // namespace internal

using internal::certify_root_sum;

namespace {
// The solver's convention: slow_speed <= fast_speed, and with equal speeds
// the "fast" robot is the one nearer to S (so docs/math.md §2 item 1 applies).
bool in_order(const Point_2& S, const Point_2& L, const Point_2& K, const Rational& us,
              const Rational& uf) {
  return us < uf || (us == uf && squared_distance(L, S) >= squared_distance(K, S));
}
bool is_normalized(const Two_robot_configuration& c) {
  return in_order(c.S, c.L, c.K, c.slow_speed, c.fast_speed);
}

void check_two_robots(const Instance& in) {
  if (in.robots.size() != 2)
    throw Unsupported_error("method two-robot needs exactly 2 robots, the instance has " +
                            std::to_string(in.robots.size()));
}
Two_robot_configuration normalized(Two_robot_configuration c) {
  if (!is_normalized(c)) {
    std::swap(c.L, c.K);
    std::swap(c.slow_speed, c.fast_speed);
    std::swap(c.slow_id, c.fast_id);
  }
  return c;
}
}  // namespace

Two_robot_configuration make_two_robot_configuration(const Instance& in) {
  require_single_endpoints(in, "two-robot");
  check_two_robots(in);
  const Robot& r0 = in.robots[0];
  const Robot& r1 = in.robots[1];
  return normalized({in.source, in.destination, r0.position, r1.position, r0.speed, r1.speed,
                     r0.id, r1.id});
}

Apollonius_circle_2 apollonius_circle(const Point_2& S, const Point_2& K, const Rational& v) {
  if (v <= 1) throw Input_error("apollonius_circle: v must exceed 1");
  Rational m = v * v - 1;
  Point_2 C{S.x + (S.x - K.x) / m, S.y + (S.y - K.y) / m};
  return {C, v * v * squared_distance(S, K) / (m * m)};
}

const char* to_string(Guarantee g) {
  switch (g) {
    case Guarantee::optimal: return "optimal";
    case Guarantee::algorithm_value: return "algorithm-value";
    case Guarantee::approximation: return "approximation";
  }
  return "?";
}

Sign compare_arrival(const Two_robot_configuration& c, const Point_2& M) {
  Expr_ops o;
  Expr slow = o.sqrt(o(squared_distance(c.L, c.S))) + o.sqrt(o(squared_distance(c.S, M)));
  Expr fast = o.sqrt(o(squared_distance(c.K, M))) / o(c.v());
  return static_cast<Sign>(expr_sign(slow - fast));
}

bool has_on_region_F(const Two_robot_configuration& c, const Point_2& M) {
  return compare_arrival(c, M) != Sign::positive;
}

namespace {
bool fast_solo(const Frame& f) { return sgn(f.gap) <= 0; }  // |KS|² <= v² |LS|²

bool slow_solo(const Frame& f) {
  if (auto decided = internal::filtered_slow_solo(f)) return *decided;
  ++exact_fallbacks;
  Expr_ops o;
  return o.sqrt(o(f.d2)) >= o(f.v) * (o.sqrt(o(f.A)) + o.sqrt(o(f.W)));
}

// The case, and in case 3a the sign of the valid root λ (decided once).
struct Classification {
  Two_robot_case k;
  int root_sign = 0;
};
Classification classify_normalized(const Roles& c, const Frame& f) {
  if (c.S == c.D) return {Two_robot_case::source_is_destination};
  if (fast_solo(f)) return {Two_robot_case::fast_solo};
  if (slow_solo(f)) return {Two_robot_case::slow_solo};
  if (const std::optional<int> root = straight_root(f)) return {Two_robot_case::straight, *root};
  return {Two_robot_case::tangent};
}
}  // namespace

bool fast_solo_is_optimal(const Two_robot_configuration& c) { return fast_solo(Frame(c)); }

bool slow_solo_is_optimal(const Two_robot_configuration& c) { return slow_solo(Frame(c)); }

bool segment_KD_meets_region_F(const Two_robot_configuration& c) {
  return straight_root(Frame(c)).has_value();
}

Two_robot_case classify(const Two_robot_configuration& given) {
  const Two_robot_configuration c = normalized(given);
  return classify_normalized(roles(c), Frame(c)).k;
}

namespace {
Result solve_normalized(const Roles& c, const Solve_options& options);

Result solve_roles(const Roles& c, const Solve_options& options) {
  if (c.slow_speed <= 0 || c.fast_speed <= 0)
    throw Input_error("two-robot: speeds must be positive");
  const std::size_t fallbacks = exact_fallbacks, evaluations = filter_evaluations;
  Result r = solve_normalized(c, options);
  if (options.statistics) {
    r.statistics.emplace_back("exact_fallbacks", exact_fallbacks - fallbacks);
    r.statistics.emplace_back("filter_evaluations", filter_evaluations - evaluations);
  }
  return r;
}
}  // namespace

Result solve_two_robot(const Instance& instance, const Solve_options& options) {
  check_two_robots(instance);
  // make_two_robot_configuration's roles, by reference
  const Robot &r0 = instance.robots[0], &r1 = instance.robots[1];
  const bool kept = in_order(instance.source, r0.position, r1.position, r0.speed, r1.speed);
  const Robot &slow = kept ? r0 : r1, &fast = kept ? r1 : r0;
  return solve_roles({instance.source, instance.destination, slow.position, fast.position,
                      slow.speed, fast.speed, slow.id, fast.id},
                     options);
}

Result solve_two_robot(const Two_robot_configuration& given, const Solve_options& options) {
  if (is_normalized(given)) return solve_roles(roles(given), options);
  const Two_robot_configuration c = normalized(given);
  return solve_roles(roles(c), options);
}

namespace {
// §2 item 3a: T = |KD|/u_f, the handover where segment KD enters F: λ from
// balls up to 64 bits (enclosures only), else by MPFI with λ's quartic.
void solve_straight(const Roles& c, const Frame& f, const Classification& cl,
                    const Solve_options& options, Result& r) {
  const int bits = options.bits;
  const bool describe_all = options.algebraic == Algebraic_output::all;
  // T = |KD| / u_f; handover at M = K + λ (D − K), time λ|KD|/u_f.
  r.delivery_time = certify_root_sum(f.d2, 0, f.uf, bits, describe_all);
  if (options.algebraic == Algebraic_output::none) {  // from balls, up to 64 bits
    r.parameter_name = "lambda";
    r.parameter.emplace();
    Handover& h = r.handovers.emplace_back();
    h.from = c.slow_id;
    h.to = c.fast_id;
    // λ is rational when a, |KD| and the discriminant's root are (e.g. a
    // tangency, disc = 0): then λ, M and the handover time are printed
    // exactly, as the algebraic path (a rational root of λ's polynomial) does.
    const std::optional<Rational> a = exact_sqrt(f.A), kd = exact_sqrt(f.d2);
    const Rational c2 = f.d2 * (1 - f.v2);
    if (a && kd && c2 != 0) {
      const Rational c1 = -2 * (f.v * *a * *kd + f.v2 * f.eh);
      const Rational disc = c1 * c1 - 4 * c2 * (f.v2 * (f.A - f.k2));
      if (const std::optional<Rational> root = disc >= 0 ? exact_sqrt(disc) : std::nullopt) {
        const Rational lambda = (-c1 + (cl.root_sign > 0 ? *root : -*root)) / (2 * c2);
        *r.parameter = Certified_number::from_rational(lambda);
        h.x = Certified_number::from_rational(f.K.x + lambda * f.hx);
        h.y = Certified_number::from_rational(f.K.y + lambda * f.hy);
        h.time = Certified_number::from_rational(lambda * *kd / f.uf);
        return;
      }
    }
    if (internal::straight_outputs_dd(f, cl.root_sign, bits,
                                      {&*r.parameter, &h.x, &h.y, &h.time}))
      return;
    r.handovers.clear();
  }
  Memo<Interval> lambda_memo;  // λ, x, y, t ask the same precisions
  auto lambda_at = [&](mpfr_prec_t prec) -> const Interval& {
    return at_precision(lambda_memo, prec, [&](mpfr_prec_t p) {
      return internal::straight_lambda(f, Interval_ops{p}, cl.root_sign);
    });
  };
  // λ is a root of (c2 λ² − 2v² e·h λ + c0)² − 4 d² v² a² λ².
  Rational c2 = f.d2 * (1 - f.v2), c1 = -2 * f.v2 * f.eh, c0 = f.v2 * (f.A - f.k2);
  internal::Rational_polynomial Pl{c0 * c0, 2 * c0 * c1,
                                   c1 * c1 + 2 * c0 * c2 - 4 * f.d2 * f.v2 * f.A,
                                   2 * c1 * c2, c2 * c2};
  internal::Polynomial_1 Il;
  if (options.algebraic != Algebraic_output::none) Il = internal::to_integer_polynomial(Pl);
  r.parameter_name = "lambda";
  r.parameter = internal::certify([&](mpfr_prec_t prec) { return lambda_at(prec); }, bits,
                                  options.algebraic != Algebraic_output::none ? &Il : nullptr);
  Handover h;
  h.from = c.slow_id;
  h.to = c.fast_id;
  auto coord = [&](const Rational& K0, const Rational& dh) {
    if (dh == 0) return Certified_number::from_rational(K0);
    // x = K0 + λ dh, so λ = (x − K0)/dh: P_λ((x − K0)/dh).
    internal::Polynomial_1 Px;
    if (describe_all)
      Px = internal::to_integer_polynomial(internal::compose_linear(Pl, 1 / dh, -K0 / dh));
    return internal::certify(
        [&](mpfr_prec_t prec) {
          Interval_ops o{prec};
          return o(K0) + lambda_at(prec) * o(dh);
        },
        bits, describe_all ? &Px : nullptr);
  };
  h.x = coord(f.K.x, f.hx);
  h.y = coord(f.K.y, f.hy);
  // t = λ |KD| / u_f: (u_f t)² − |KD|² λ² = 0, λ eliminated.
  internal::Polynomial_1 Pt;
  if (describe_all) {
    Bi_algebra BA{Qa_algebra{0}};
    Bi_qa rel{BA.Q.make({Qa{0, 0}, Qa{0, 0}, Qa{-f.d2, 0}}), Poly_qa{}, BA.Q.make({Qa{f.uf * f.uf, 0}})};
    Pt = internal::eliminate(Il, BA.to_integer(rel));
  }
  h.time = internal::certify(
      [&](mpfr_prec_t prec) {
        Interval_ops o{prec};
        return lambda_at(prec) * o.sqrt(o(f.d2)) / o(f.uf);
      },
      bits, describe_all ? &Pt : nullptr);
  r.handovers.push_back(h);
}

struct Tangent_descriptions {
  internal::Polynomial_1 x, y, T, t;
};
Tangent_descriptions describe_tangent(const Frame& f, const internal::Polynomial_1& s_poly,
                                      bool on_axis, bool separated);
// Resultant cost grows with the size of s's polynomial: past a budget
// (about 12000 decimal digits in all) the descriptions are skipped, noted.
bool descriptions_within_budget(const internal::Polynomial_1& s_poly) {
  std::size_t poly_bits = 0;
  for (int i = 0; i <= s_poly.degree(); ++i) poly_bits += mpz_sizeinbase(s_poly[i].mpz(), 2);
  return poly_bits <= 40000;
}

// §2 item 3b by the filtered path: s* proved in double intervals, the
// outputs from balls up to 64 bits, by MPFI beyond. With descriptions, s's
// polynomial is the square-free factor of the critical polynomial
// (docs/math.md §2.2) with a root in s's enclosure, and each output's
// polynomial must have one root in its enclosure (refined by MPFI until it
// has). False, `r` unchanged, when the proof declines or s's factor is not
// isolated (the exact path then answers).
bool solve_tangent_filtered(const Roles& c, const Frame& f, int side, const Solve_options& options,
                            Result& r) {
  const int bits = options.bits;
  if (f.q == 0 || tangent_filter_off) return false;
  std::size_t evaluations = 0;
  const auto iso = internal::isolate_tangent_minimiser(f, side, &evaluations);
  filter_evaluations += evaluations;
  if (!iso) return false;
  // The outputs are written in place (moving a Certified_number in allocates).
  r.parameter_name = "s";
  r.parameter.emplace();
  Handover& h = r.handovers.emplace_back();
  h.from = c.slow_id;
  h.to = c.fast_id;
  Memo<internal::Tangent_point> memo;  // shared by the five outputs
  auto at = [&](mpfr_prec_t p) -> const internal::Tangent_point& {
    return at_precision(memo, p, [&](mpfr_prec_t q) {
      return internal::tangent_point(f, side, *iso, q);  // MPFI
    });
  };
  // s* is the unique global minimiser of f on the arc, so T = f(s*)/u_f.
  if (!internal::tangent_outputs_dd(f, side, *iso, bits,
                                    {&*r.parameter, &h.x, &h.y, &r.delivery_time, &h.time})) {
    r.parameter = internal::certify([&](mpfr_prec_t p) { return at(p).s; }, bits, nullptr);
    r.delivery_time = internal::certify([&](mpfr_prec_t p) { return at(p).T; }, bits, nullptr);
    h.x = internal::certify([&](mpfr_prec_t p) { return at(p).x; }, bits, nullptr);
    h.y = internal::certify([&](mpfr_prec_t p) { return at(p).y; }, bits, nullptr);
    h.time = internal::certify([&](mpfr_prec_t p) { return at(p).t; }, bits, nullptr);
  }
  if (options.algebraic == Algebraic_output::none) return true;

  const internal::Polynomial_1 P = critical_polynomial(f);
  const std::optional<internal::Polynomial_1> s_poly =
      internal::factor_isolating(P, r.parameter->lower, r.parameter->upper);
  if (!s_poly) {  // s's factor not told apart at this width: the exact path decides
    r.parameter.reset();
    r.handovers.pop_back();
    r.delivery_time = Certified_number{};
    return false;
  }
  // Each output keeps its enclosure when that isolates a root of its
  // polynomial; otherwise certify() refines it in MPFI until it does.
  using Pick = internal::Interval (*)(const internal::Tangent_point&);
  auto describe = [&](Certified_number& out, const internal::Polynomial_1& Q, Pick pick) {
    if (!internal::describe_enclosure(out, Q, bits))
      out = internal::certify([&](mpfr_prec_t p) { return pick(at(p)); }, bits, &Q);
  };
  internal::describe_isolated(*r.parameter, *s_poly, bits);  // isolated by factor_isolating
  if (options.algebraic != Algebraic_output::all) return true;
  if (!descriptions_within_budget(*s_poly)) {
    r.notes.push_back("algebraic_descriptions_skipped_too_large");
    return true;
  }
  const Tangent_descriptions d = describe_tangent(f, *s_poly, false, true);
  describe(r.delivery_time, d.T, [](const internal::Tangent_point& t) { return t.T; });
  describe(h.x, d.x, [](const internal::Tangent_point& t) { return t.x; });
  describe(h.y, d.y, [](const internal::Tangent_point& t) { return t.y; });
  describe(h.time, d.t, [](const internal::Tangent_point& t) { return t.t; });
  return true;
}

// §2 item 3b exactly: the candidates are the oval's two axis points and the
// real roots of the critical polynomial between them (CGAL's algebraic
// kernel); the least f among them, separated by refinement, is the optimum,
// and T's enclosure is the interval minimum over all candidates.
// The candidates of §2 item 3b exactly: the oval's two axis points s+ < s−
// and the real roots of the critical polynomial strictly between them.
struct Tangent_candidate {
  internal::Algebraic_real_1 s;
  internal::Polynomial_1 poly;
  bool on_axis;
  int side;
};
std::vector<Tangent_candidate> tangent_candidates(const Frame& f, int side) {
  using internal::Algebraic_real_1;
  auto cmp = internal::AK().compare_1_object();
  const Rational m_plus = f.v + 1, m_minus = f.v - 1;
  auto E_plus = internal::to_integer_polynomial(axis_polynomial(f, m_plus));
  auto E_minus = internal::to_integer_polynomial(axis_polynomial(f, m_minus));
  Algebraic_real_1 s_plus = internal::identify_root(
      E_plus, [&](mpfr_prec_t prec) { return axis_s(f, m_plus, prec); });
  Algebraic_real_1 s_minus = internal::identify_root(
      E_minus, [&](mpfr_prec_t prec) { return axis_s(f, m_minus, prec); });
  auto poly_of = internal::AK().compute_polynomial_1_object();
  std::vector<Tangent_candidate> cands{{s_plus, poly_of(s_plus), true, side},
                                       {s_minus, poly_of(s_minus), true, side}};
  internal::Polynomial_1 P = critical_polynomial(f);
  if (!P.is_zero()) {
    for (const Algebraic_real_1& root : internal::real_roots(P))
      if (cmp(root, s_plus) == CGAL::LARGER && cmp(root, s_minus) == CGAL::SMALLER)
        cands.push_back({root, poly_of(root), false, side});
  }
  return cands;
}

// The algebraic descriptions of the tangent case's outputs: each output X
// is tied to s by a relation Q(X, s) = 0 over Q(a) (from M = S + αe + βe⊥,
// β² = B, |MD|² = G − 2βq), normed over Q(a); eliminating s against s's
// polynomial gives X's.
Tangent_descriptions describe_tangent(const Frame& f, const internal::Polynomial_1& s_poly,
                                      bool on_axis, bool separated) {
  internal::Polynomial_1 Px, Py, PT, Pt;
  Qa_algebra Q{f.A};
  Bi_algebra BA{Q};
  const Oval_polynomials op(Q, f);
  auto cq = [&](const Rational& x) { return Q.make({Qa{x, 0}}); };
  // Off the axis with a irrational, s* is a root of the critical polynomial
  // over Q(a) itself (degree 12, a = +√A): each output's polynomial is the
  // norm of the resultant over Q(a) against it, degree <= 2 · 12 · deg_X
  // (the resultant over Q against s's polynomial of degree 24 would hold
  // the conjugate branch's values too: twice that degree). On the axis, or
  // with a rational, the resultant over Q against s's polynomial.
  const bool over_qa = !on_axis && !Q.a && !norm_resultants_off;
  const Poly_qa critical = over_qa ? critical_polynomial_qa(Q, f) : Poly_qa{};
  auto eliminate = [&](const Bi_qa& rel) {
    if (over_qa) {
      internal::Polynomial_1 P = internal::eliminate_norm(Q.integral(critical), BA.integral(rel),
                                                          Q.A_tilde.get());
      if (!P.is_zero()) return P;
    }
    return internal::eliminate(s_poly, BA.to_integer(rel));
  };
  const Poly_qa a_plus_s = Q.make({Qa{0, 1}, Qa{1, 0}});
  auto coordinate = [&](const Rational& S0, const Rational& e_along, const Rational& e_across) {
    // X − S0 − α e_along = ∓β e_across, squared unless β = 0.
    Bi_qa base = BA.linear_X(1, Q.add(cq(-S0), Q.scale(op.alpha, -e_along)));
    Bi_qa rel = on_axis ? base
                            : BA.sub(BA.mul(base, base),
                                     BA.constant(Q.scale(op.B, e_across * e_across)));
    return eliminate(rel);
  };
  Px = coordinate(f.S.x, f.ex, f.ey);
  Py = coordinate(f.S.y, f.ey, f.ex);
  // T = (v(a + s) + |MD|)/u_f. On the axis |MD|² = G. At a critical point
  // (the winner, when separated) Uβ − V = −v|MD|β gives |MD| = V/(vβ) − U/v,
  // so (u_f T − v(a + s) + U/v)² v² B = V²: degree 2 in T, not 4.
  Bi_qa relT;
  if (on_axis) {
    Bi_qa u = BA.linear_X(f.uf, Q.scale(a_plus_s, -f.v));
    relT = BA.sub(BA.mul(u, u), BA.constant(op.G));
  } else if (separated) {
    Poly_qa U = Q.sub(Q.make({Qa{0, 0}, Qa{1, 0}}), Q.scale(op.dalpha, f.p));
    Poly_qa V = Q.scale(Q.sub(Q.make({Qa{0, 0}, Qa{1 / f.k2, 0}}), Q.mul(op.alpha, op.dalpha)), f.q);
    Bi_qa u = BA.linear_X(f.uf, Q.add(Q.scale(a_plus_s, -f.v), Q.scale(U, 1 / f.v)));
    relT = BA.sub(BA.mul(BA.mul(u, u), BA.constant(Q.scale(op.B, f.v2))),
                  BA.constant(Q.mul(V, V)));
  }
  if (!relT.empty()) PT = eliminate(relT);
  // t: u_s t − (a + s) = 0.
  Pt = eliminate(BA.linear_X(f.us, Q.scale(a_plus_s, -1)));
  return {Px, Py, PT, Pt};
}

void solve_tangent_exact(const Roles& c, const Frame& f, int side, const Solve_options& options,
                         Result& r) {
  const int bits = options.bits;
  bool describe_all = options.algebraic == Algebraic_output::all;
  ++exact_fallbacks;
  const std::vector<Tangent_candidate> cands = tangent_candidates(f, side);

  // Enclose every candidate's f; the optimum's enclosure is the interval
  // minimum (sound without knowing which candidate wins). Refine until the
  // winner is separated from the others and every output is tight.
  const mpfr_prec_t cap = static_cast<mpfr_prec_t>(16 * (bits + 64));
  std::size_t best = 0;
  bool separated = false;
  std::vector<Oval_point> pts;
  mpfr_prec_t prec = bits + 32;
  for (;; prec *= 2) {
    pts.clear();
    for (const Tangent_candidate& cd : cands)
      pts.push_back(oval_point(f, internal::enclosure(cd.s, prec), cd.on_axis, cd.side, prec));
    best = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (mpfr_less_p(&pts[i].f.get()->right, &pts[best].f.get()->right)) best = i;
    separated = true;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (i != best && !certainly_less(pts[best].f, pts[i].f)) separated = false;
    if (separated || prec > cap) break;
  }
  if (!separated) r.notes.push_back("handover_not_separated_from_another_candidate");
  const Tangent_candidate& win = cands[best];
  if (f.q == 0 && !win.on_axis) r.notes.push_back("mirror_optimum");

  auto at = [&](mpfr_prec_t p) {
    return oval_point(f, internal::enclosure(win.s, p), win.on_axis, win.side, p);
  };
  r.parameter_name = "s";
  r.parameter = internal::certify([&](mpfr_prec_t p) { return internal::enclosure(win.s, p); },
                                  bits, options.algebraic != Algebraic_output::none ? &win.poly : nullptr);
  Handover h;
  h.from = c.slow_id;
  h.to = c.fast_id;
  if (describe_all && !descriptions_within_budget(win.poly)) {
    describe_all = false;
    r.notes.push_back("algebraic_descriptions_skipped_too_large");
  }
  const Tangent_descriptions d = describe_all ? describe_tangent(f, win.poly, win.on_axis, separated) : Tangent_descriptions{};
  const internal::Polynomial_1 &Px = d.x, &Py = d.y, &PT = d.T, &Pt = d.t;
  auto described = [&](const internal::Polynomial_1& P) { return describe_all ? &P : nullptr; };
  r.delivery_time = internal::certify(
      [&](mpfr_prec_t p) {
        // interval minimum over all candidates: contains the optimum for sure
        Interval m = at(p).T;
        for (std::size_t i = 0; i < cands.size(); ++i)
          if (i != best)
            m = min(m, oval_point(f, internal::enclosure(cands[i].s, p), cands[i].on_axis,
                                  cands[i].side, p).T);
        return m;
      },
      bits, described(PT));
  h.x = internal::certify([&](mpfr_prec_t p) { return at(p).x; }, bits, described(Px));
  h.y = internal::certify([&](mpfr_prec_t p) { return at(p).y; }, bits, described(Py));
  h.time = internal::certify([&](mpfr_prec_t p) { return at(p).t; }, bits, described(Pt));
  r.handovers.push_back(h);
}

Result solve_normalized(const Roles& c, const Solve_options& options) {
  const int bits = options.bits;
  const bool describe_all = options.algebraic == Algebraic_output::all;
  const Frame f(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed);
  const Classification cl = classify_normalized(c, f);
  const Two_robot_case k = cl.k;
  Result r = base_result(c, k);

  switch (k) {
    case Two_robot_case::source_is_destination:
    case Two_robot_case::single_robot:
      r.delivery_time = Certified_number::from_rational(0);
      return r;
    case Two_robot_case::fast_solo:  // T = (|KS| + |SD|) / u_f
      r.chain = {c.fast_id};
      r.delivery_time = certify_root_sum(f.k2, f.W, f.uf, bits, describe_all);
      return r;
    case Two_robot_case::slow_solo:  // T = (|LS| + |SD|) / u_s
      r.chain = {c.slow_id};
      r.delivery_time = certify_root_sum(f.A, f.W, f.us, bits, describe_all);
      return r;
    case Two_robot_case::straight:
      r.chain = {c.slow_id, c.fast_id};
      solve_straight(c, f, cl, options, r);
      return r;
    case Two_robot_case::tangent:
      break;
  }
  // §2 item 3b: minimise f = |KM| + |MD| over the boundary of F.
  r.chain = {c.slow_id, c.fast_id};
  const int side = f.q >= 0 ? +1 : -1;  // D's side of line SK (reflection argument)
  if (!solve_tangent_filtered(c, f, side, options, r)) solve_tangent_exact(c, f, side, options, r);
  return r;
}

}  // namespace

}  // namespace ponyx
