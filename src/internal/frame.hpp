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
  /// Over one common denominator of the eight coordinates (src/frame.cpp).
  explicit Frame(const Two_robot_configuration& c);
};

}  // namespace ponyx::internal

#endif
