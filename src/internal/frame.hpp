// Exact data of a two-robot configuration in the frame of MATH.md §2.2:
// e = K - S, w = D - S, h = D - K, k^2 = |e|^2, A = a^2 = |LS|^2, W = |SD|^2,
// p = e.w, q = e_perp.w with e_perp = (-e_y, e_x), all exact rationals.
#ifndef PONYX_INTERNAL_FRAME_HPP
#define PONYX_INTERNAL_FRAME_HPP

#include <ponyx/two_robot.hpp>

namespace ponyx::internal {

struct Frame {
  // The configuration's points and speeds, by reference: a Frame lives
  // within the configuration's scope (no temporaries: see below).
  const Point_2 &S, &D, &L, &K;
  const Rational &us, &uf;    // slow and fast speeds
  Rational v, v2;             // v = uf / us
  Rational ex, ey, wx, wy, hx, hy;
  Rational k2, A, W, d2;      // |SK|^2, |LS|^2, |SD|^2, |KD|^2
  Rational p, q, eh;          // e.w, e_perp.w, e.h

  explicit Frame(Two_robot_configuration&&) = delete;  // would dangle
  explicit Frame(const Two_robot_configuration& c)
      : S(c.S), D(c.D), L(c.L), K(c.K), us(c.slow_speed), uf(c.fast_speed) {
    v = uf / us;
    v2 = v * v;
    // The eight coordinates over one denominator n (their lcm; decimal input
    // shares it): integer arithmetic, and one canonicalisation per field
    // instead of one per rational operation.
    const Rational* xs[8] = {&S.x, &S.y, &D.x, &D.y, &L.x, &L.y, &K.x, &K.y};
    Integer n = 1;
    for (const Rational* x : xs)
      if (mpz_cmp(n.get_mpz_t(), x->get_den_mpz_t()) != 0)
        mpz_lcm(n.get_mpz_t(), n.get_mpz_t(), x->get_den_mpz_t());
    Integer X[8];
    for (int i = 0; i < 8; ++i) {
      mpz_divexact(X[i].get_mpz_t(), n.get_mpz_t(), xs[i]->get_den_mpz_t());
      X[i] *= xs[i]->get_num();
    }
    const Integer Ex = X[6] - X[0], Ey = X[7] - X[1], Wx = X[2] - X[0], Wy = X[3] - X[1];
    const Integer Hx = X[2] - X[6], Hy = X[3] - X[7], Ax = X[4] - X[0], Ay = X[5] - X[1];
    const Integer n2 = n * n;
    auto over = [](Rational& out, Integer num, const Integer& den) {
      mpz_swap(out.get_num_mpz_t(), num.get_mpz_t());
      out.get_den() = den;
      out.canonicalize();
    };
    over(ex, Ex, n); over(ey, Ey, n);
    over(wx, Wx, n); over(wy, Wy, n);
    over(hx, Hx, n); over(hy, Hy, n);
    over(k2, Ex * Ex + Ey * Ey, n2);
    over(A, Ax * Ax + Ay * Ay, n2);
    over(W, Wx * Wx + Wy * Wy, n2);
    over(d2, Hx * Hx + Hy * Hy, n2);
    over(p, Ex * Wx + Ey * Wy, n2);
    over(q, Ex * Wy - Ey * Wx, n2);
    over(eh, Ex * Hx + Ey * Hy, n2);
  }
};

}  // namespace ponyx::internal

#endif
