// SPDX-License-Identifier: LGPL-3.0-or-later
// An independent high-precision reference for two robots, sharing no code
// with the solver: brute force over every simultaneous-arrival meeting point,
// by MPFR (boost::multiprecision, 120 digits) sampling of the boundary of F in
// polar angle around S, with golden-section refinement of each local minimum.
// T_opt = min(fast solo, slow solo, min over meeting points M of
// (|KM| + |MD|)/u_f), which holds in every case by Lemma 2.1's argument.
#ifndef PONYX_TESTS_REFERENCE_HPP
#define PONYX_TESTS_REFERENCE_HPP

#include <ponyx/instance.hpp>
#include <ponyx/number.hpp>

#include <stdexcept>
#include <string>

#include <boost/multiprecision/mpfr.hpp>

#include <optional>
#include <random>
#include <vector>

namespace ponyx::test {

using Real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>,
                                         boost::multiprecision::et_off>;

/// The exact rational of a decimal or p/q literal (test helper).
inline Rational q(const char* s) {
  Rational r;
  std::string why;
  if (!parse_rational(s, r, why)) throw std::invalid_argument(why);
  return r;
}

/// n / den with n uniform in [lo, hi] (one draw of g), canonical (test helper).
inline Rational random_rational(std::mt19937_64& g, long lo, long hi, long den) {
  Rational x(lo + static_cast<long>(g() % static_cast<unsigned long>(hi - lo + 1)), den);
  x.canonicalize();
  return x;
}

inline Real R(const Rational& q) {
  Real n(q.get_num().get_str()), d(q.get_den().get_str());
  return n / d;
}

struct Reference {
  Real T;                     // optimal delivery time
  Real T_fast, T_slow;        // the two solos
  std::optional<Real> T_hand; // best handover, if a meeting point exists
  Real Mx, My;                // argmin of the handover
  Real second_best_gap;       // distance in f between the two best local minima
};

inline Reference reference_two_robot(const Point_2& S, const Point_2& D, const Point_2& L,
                                     const Point_2& K, const Rational& us, const Rational& uf,
                                     int samples = 4096) {
  using boost::multiprecision::sqrt;
  using boost::multiprecision::cos;
  using boost::multiprecision::sin;
  const Real sx = R(S.x), sy = R(S.y), dx = R(D.x), dy = R(D.y);
  const Real lx = R(L.x), ly = R(L.y), kx = R(K.x), ky = R(K.y);
  const Real vs = R(us), vf = R(uf), v = vf / vs;
  auto dist = [](const Real& ax, const Real& ay, const Real& bx, const Real& by) -> Real {
    return sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
  };
  const Real a = dist(lx, ly, sx, sy), k = dist(kx, ky, sx, sy), sd = dist(sx, sy, dx, dy);
  Reference ref;
  ref.T_fast = (k + sd) / vf;
  ref.T_slow = (a + sd) / vs;
  ref.T = ref.T_fast < ref.T_slow ? ref.T_fast : ref.T_slow;
  ref.second_best_gap = 1;
  if (!(v > 1) || !(k > v * a)) return ref;
  const Real ex = kx - sx, ey = ky - sy;
  const Real pi = boost::multiprecision::acos(Real(-1));
  // Meeting point at angle th: M = S + r u, (v²−1) r² + 2 r (e·u + v² a) − (k² − v² a²) = 0.
  auto meet = [&](const Real& th, Real& mx, Real& my) -> Real {
    Real ux = cos(th), uy = sin(th);
    Real b = ex * ux + ey * uy + v * v * a;
    Real c = k * k - v * v * a * a;
    Real r = c / (b + sqrt(b * b + (v * v - 1) * c));  // the positive root, stably
    mx = sx + r * ux;
    my = sy + r * uy;
    return v * (a + r) + dist(mx, my, dx, dy);  // |KM| + |MD|
  };
  std::vector<Real> f(samples);
  Real mx, my;
  for (int i = 0; i < samples; ++i) f[i] = meet(2 * pi * i / samples, mx, my);
  std::vector<Real> minima;
  Real best = -1, bx = 0, by = 0;
  for (int i = 0; i < samples; ++i) {
    const Real& l = f[(i + samples - 1) % samples];
    const Real& rr = f[(i + 1) % samples];
    if (!(f[i] <= l && f[i] <= rr)) continue;
    Real lo = 2 * pi * (i - 1) / samples, hi = 2 * pi * (i + 1) / samples;
    const Real g = (sqrt(Real(5)) - 1) / 2;
    Real x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    Real f1 = meet(x1, mx, my), f2 = meet(x2, mx, my);
    for (int it = 0; it < 260; ++it) {
      if (f1 <= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = meet(x1, mx, my); }
      else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = meet(x2, mx, my); }
    }
    Real th = (lo + hi) / 2;
    Real fm = meet(th, mx, my);
    minima.push_back(fm);
    if (best < 0 || fm < best) { best = fm; bx = mx; by = my; }
  }
  std::sort(minima.begin(), minima.end());
  if (minima.size() >= 2) ref.second_best_gap = minima[1] - minima[0];
  ref.T_hand = best / vf;
  ref.Mx = bx;
  ref.My = by;
  if (*ref.T_hand < ref.T) ref.T = *ref.T_hand;
  return ref;
}

}  // namespace ponyx::test

#endif
