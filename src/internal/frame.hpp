// Exact data of a two-robot configuration in the frame of MATH.md §2.2:
// e = K - S, w = D - S, h = D - K, k^2 = |e|^2, A = a^2 = |LS|^2, W = |SD|^2,
// p = e.w, q = e_perp.w with e_perp = (-e_y, e_x), all exact rationals.
#ifndef PONYX_INTERNAL_FRAME_HPP
#define PONYX_INTERNAL_FRAME_HPP

#include <ponyx/two_robot.hpp>

namespace ponyx::internal {

struct Frame {
  Point_2 S, D, L, K;
  Rational us, uf;            // slow and fast speeds
  Rational v, v2;             // v = uf / us
  Rational ex, ey, wx, wy, hx, hy;
  Rational k2, A, W, d2;      // |SK|^2, |LS|^2, |SD|^2, |KD|^2
  Rational p, q, eh;          // e.w, e_perp.w, e.h

  explicit Frame(const Two_robot_configuration& c)
      : S(c.S), D(c.D), L(c.L), K(c.K), us(c.slow_speed), uf(c.fast_speed) {
    v = uf / us;
    v2 = v * v;
    ex = K.x - S.x; ey = K.y - S.y;
    wx = D.x - S.x; wy = D.y - S.y;
    hx = D.x - K.x; hy = D.y - K.y;
    k2 = ex * ex + ey * ey;
    A = squared_distance(L, S);
    W = wx * wx + wy * wy;
    d2 = hx * hx + hy * hy;
    p = ex * wx + ey * wy;
    q = ex * wy - ey * wx;
    eh = ex * hx + ey * hy;
  }
};

}  // namespace ponyx::internal

#endif
