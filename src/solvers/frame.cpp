// SPDX-License-Identifier: LGPL-3.0-or-later
// The exact frame of docs/math.md §2.2 (internal/frame.hpp).
#include "solvers/frame.hpp"
#include "core/words.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

namespace ponyx::internal {

namespace {
using words::i128;
using words::set_integer;
using words::u128;

// out = num / den (den > 0, below 2^126), canonical: the gcd taken in
// machine words (den's first reduction leaves words when den fits one).
void set_quotient(Rational& out, i128 num, u128 den) {
  const bool negative = num < 0;
  u128 u = words::magnitude(num);
  u128 g;
  if (u == 0) {
    g = den;
  } else if (den >> 64 == 0) {
    const auto d = static_cast<std::uint64_t>(den);
    g = std::gcd(d, static_cast<std::uint64_t>(u % d));
  } else {
    u128 a = den, b = u;  // Euclid in 128 bits (rare: denominators above 2^64)
    while (b != 0) {
      const u128 t = a % b;
      a = b;
      b = t;
    }
    g = a;
  }
  if (g != 1) {
    u /= g;
    den /= g;
  }
  set_integer(mpq_numref(out.get_mpq_t()), u, negative);
  set_integer(mpq_denref(out.get_mpq_t()), den, false);
}

// The coordinates over their common denominator n in machine words:
// |X[i]| < 2^61 and n < 2^61, so that every product of two and the sum of
// two such products fit in 127 bits. False otherwise.
bool word_coordinates(const Rational* const (&xs)[8], std::int64_t (&X)[8], std::uint64_t& n) {
  constexpr std::uint64_t limit = std::uint64_t{1} << 61;
  n = 1;
  for (const Rational* x : xs) {
    const mpz_srcptr d = x->get_den_mpz_t();
    if (mpz_size(d) != 1) return false;
    const std::uint64_t dv = mpz_getlimbn(d, 0);
    if (n % dv == 0) continue;
    const std::uint64_t l = n / std::gcd(n, dv);
    if (__builtin_mul_overflow(l, dv, &n) || n >= limit) return false;
  }
  for (int i = 0; i < 8; ++i) {
    const mpz_srcptr num = xs[i]->get_num_mpz_t();
    if (mpz_size(num) > 1) return false;
    const std::uint64_t a = mpz_getlimbn(num, 0);  // 0 when num = 0
    std::uint64_t m;
    if (__builtin_mul_overflow(a, n / mpz_getlimbn(xs[i]->get_den_mpz_t(), 0), &m) || m >= limit)
      return false;
    X[i] = mpz_sgn(num) < 0 ? -static_cast<std::int64_t>(m) : static_cast<std::int64_t>(m);
  }
  return true;
}

// The frame's fields from the eight coordinates over one denominator n
// (X = S.x, S.y, D.x, D.y, L.x, L.y, K.x, K.y times n, in Z arithmetic):
// set(field, numerator, d) stores numerator / n^d.
template <class Z, class Coordinate, class Set>
void set_fields(Frame& f, const Coordinate (&X)[8], Set set) {
  const Z Ex = X[6] - X[0], Ey = X[7] - X[1], Wx = X[2] - X[0], Wy = X[3] - X[1];
  const Z Hx = X[2] - X[6], Hy = X[3] - X[7], Ax = X[4] - X[0], Ay = X[5] - X[1];
  set(f.ex, Ex, 1); set(f.ey, Ey, 1);
  set(f.wx, Wx, 1); set(f.wy, Wy, 1);
  set(f.hx, Hx, 1); set(f.hy, Hy, 1);
  set(f.k2, Ex * Ex + Ey * Ey, 2);
  set(f.A, Ax * Ax + Ay * Ay, 2);
  set(f.W, Wx * Wx + Wy * Wy, 2);
  set(f.d2, Hx * Hx + Hy * Hy, 2);
  set(f.p, Ex * Wx + Ey * Wy, 2);
  set(f.q, Ex * Wy - Ey * Wx, 2);
  set(f.eh, Ex * Hx + Ey * Hy, 2);
}

// The pool of finished frames' numbers (a few: frames nest only shallowly).
thread_local std::vector<std::unique_ptr<Frame_numbers>> pool;

Frame_numbers* acquire() {
  if (pool.empty()) return new Frame_numbers;
  Frame_numbers* n = pool.back().release();
  pool.pop_back();
  return n;
}
}  // namespace

void Frame::Release::operator()(Frame_numbers* n) const {
  if (pool.size() < 8) pool.emplace_back(n);
  else delete n;
}

Frame::Frame(const Point_2& S_, const Point_2& D_, const Point_2& L_, const Point_2& K_,
             const Rational& slow_speed, const Rational& fast_speed)
    : numbers_(acquire()), S(S_), D(D_), L(L_), K(K_), us(slow_speed), uf(fast_speed),
      v(numbers_->v), v2(numbers_->v2), ex(numbers_->ex), ey(numbers_->ey), wx(numbers_->wx),
      wy(numbers_->wy), hx(numbers_->hx), hy(numbers_->hy), k2(numbers_->k2), A(numbers_->A),
      W(numbers_->W), d2(numbers_->d2), p(numbers_->p), q(numbers_->q), eh(numbers_->eh),
      gap(numbers_->gap), v_minus(numbers_->v_minus), v_plus(numbers_->v_plus) {
  mpq_div(v.get_mpq_t(), uf.get_mpq_t(), us.get_mpq_t());
  mpq_mul(v2.get_mpq_t(), v.get_mpq_t(), v.get_mpq_t());
  mpz_sub(mpq_numref(v_minus.get_mpq_t()), mpq_numref(v.get_mpq_t()), mpq_denref(v.get_mpq_t()));
  mpz_set(mpq_denref(v_minus.get_mpq_t()), mpq_denref(v.get_mpq_t()));
  mpz_add(mpq_numref(v_plus.get_mpq_t()), mpq_numref(v.get_mpq_t()), mpq_denref(v.get_mpq_t()));
  mpz_set(mpq_denref(v_plus.get_mpq_t()), mpq_denref(v.get_mpq_t()));
  coordinates();
  mpq_mul(gap.get_mpq_t(), v2.get_mpq_t(), A.get_mpq_t());
  mpq_sub(gap.get_mpq_t(), k2.get_mpq_t(), gap.get_mpq_t());
}

void Frame::coordinates() {
  // The eight coordinates over one denominator n (their lcm; decimal input
  // shares it): integer arithmetic, and one canonicalisation per field
  // instead of one per rational operation; in machine words when they fit.
  const Rational* const xs[8] = {&S.x, &S.y, &D.x, &D.y, &L.x, &L.y, &K.x, &K.y};
  std::int64_t X[8];
  std::uint64_t n = 0;
  if (word_coordinates(xs, X, n)) {
    // n = 2^twos 5^fives (decimal input) or not. (|X| < 2^61: the
    // differences fit 64 bits, the products are taken in 128.)
    unsigned long twos = static_cast<unsigned long>(__builtin_ctzll(n)), fives = 0;
    std::uint64_t rest = n >> twos;
    while (rest % 5 == 0) {
      rest /= 5;
      ++fives;
    }
    const u128 n2 = static_cast<u128>(n) * n;
    set_fields<i128>(*this, X, [&](Rational& out, i128 num, unsigned long d) {
      if (rest == 1) words::set_quotient_2_5(out, num, d * twos, d * fives);
      else set_quotient(out, num, d == 1 ? n : n2);
    });
    return;
  }
  Integer N = 1;
  for (const Rational* x : xs)
    if (mpz_cmp(N.get_mpz_t(), x->get_den_mpz_t()) != 0)
      mpz_lcm(N.get_mpz_t(), N.get_mpz_t(), x->get_den_mpz_t());
  Integer Y[8];
  for (int i = 0; i < 8; ++i) {
    mpz_divexact(Y[i].get_mpz_t(), N.get_mpz_t(), xs[i]->get_den_mpz_t());
    Y[i] *= xs[i]->get_num();
  }
  const Integer N2 = N * N;
  set_fields<Integer>(*this, Y, [&](Rational& out, Integer num, unsigned long d) {
    mpz_swap(out.get_num_mpz_t(), num.get_mpz_t());
    out.get_den() = d == 1 ? N : N2;
    out.canonicalize();
  });
}

}  // namespace ponyx::internal
