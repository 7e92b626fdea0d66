// SPDX-License-Identifier: LGPL-3.0-or-later
// Exact data of a two-robot configuration in the frame of docs/math.md §2.2:
// e = K - S, w = D - S, h = D - K, k^2 = |e|^2, A = a^2 = |LS|^2, W = |SD|^2,
// p = e.w, q = e_perp.w with e_perp = (-e_y, e_x), all exact rationals.
#ifndef PONYX_INTERNAL_FRAME_HPP
#define PONYX_INTERNAL_FRAME_HPP

#include <ponyx/export.hpp>

#include <ponyx/two_robot.hpp>

#include <memory>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// The frame's rationals. A thread keeps those of finished frames and
/// hands them to the next (their limbs stay allocated: a solve would
/// otherwise spend a fifth of its time in malloc and free).
struct Frame_numbers {
  Rational v, v2, ex, ey, wx, wy, hx, hy, k2, A, W, d2, p, q, eh, gap, v_minus, v_plus;
};

class Frame {
  struct Release {
    void operator()(Frame_numbers* n) const;  // back to the thread's pool
  };
  std::unique_ptr<Frame_numbers, Release> numbers_;

 public:
  // The configuration's points and speeds, by reference: a Frame lives
  // within the configuration's scope (no temporaries: see below).
  const Point_2 &S, &D, &L, &K;
  const Rational &us, &uf;     // slow and fast speeds
  Rational &v, &v2;            // v = uf / us
  Rational &ex, &ey, &wx, &wy, &hx, &hy;
  Rational &k2, &A, &W, &d2;   // |SK|^2, |LS|^2, |SD|^2, |KD|^2
  Rational &p, &q, &eh;        // e.w, e_perp.w, e.h
  // The differences in α(s) = c0 + c1 s + c2 s² (docs/math.md §2.2) that would
  // cancel digits in floating point, exact: c0 = gap/(2k²),
  // c2 = −(v − 1)(v + 1)/(2k²); gap <= 0 is the fast-solo case.
  Rational &gap, &v_minus, &v_plus;  // k² − v²a², v − 1, v + 1

  explicit Frame(Two_robot_configuration&&) = delete;  // would dangle
  explicit Frame(const Two_robot_configuration& c)
      : Frame(c.S, c.D, c.L, c.K, c.slow_speed, c.fast_speed) {}
  /// Over one common denominator of the eight coordinates (src/frame.cpp).
  Frame(const Point_2& S, const Point_2& D, const Point_2& L, const Point_2& K,
        const Rational& slow_speed, const Rational& fast_speed);
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

 private:
  void coordinates();  // e, w, h and their products
};

}  // namespace ponyx::internal

PONYX_END_EXPORTS
#endif
