// SPDX-License-Identifier: LGPL-3.0-or-later
// The filter of the exact n-robot method: see solvers/chain_filter.hpp.
//
// Stage j = 1..k-1 holds the variables (dc_j, M_j.x, M_j.y, dp_j, h_j) at
// offset 5(j-1); dc_k comes last. Every constraint involves two neighbouring
// stages, so the barrier's Hessian is banded with half bandwidth 6 (leg j's
// cone ties M_j to M_{j-1}). Newton steps are taken with an exact line
// search on the barrier's directional derivative, which needs no logarithm:
// along a line each slack is affine and each cone's psi a quadratic.
#include "solvers/chain_filter.hpp"

#include "core/double_interval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ponyx::internal {
namespace {

constexpr int kBand = 6;  // half bandwidth of the Hessian
// |exponents| of the frame's scales (and of their quotient, the time
// scale) beyond which the filter leaves a chain to the full solve: far
// from the subnormal and overflow ranges of the frame's times.
constexpr int kScaleExponent = 900;
// The point is kept in long double: an active row's slack at the last
// central points is ~1e-12 of the terms it is the difference of, and the
// duals are 1/(s slack). The linear algebra runs in double.
using LD = long double;

// The float solver's thresholds (none decides a certified result).
struct Tolerances {
  /// Intermediate central points: Newton decrement^2 below this.
  static constexpr double rough_center = 1e-2;
  /// The last central point: decrement^2 below this, or no progress.
  static constexpr double final_center = 1e-18;
  /// Barrier parameter growth between central points.
  static constexpr double growth = 100;
  /// The line search stops when |phi'| has dropped to this fraction.
  static constexpr double line_search = 0.2;
  /// A decrement^2 shrinking by less than this factor in one step, once
  /// below rounding_floor: converged as far as doubles go.
  static constexpr double stalled = 0.25;
  static constexpr double rounding_floor = 1e-8;
  /// A breakdown after a step from below this decrement^2 ends the
  /// centring where it is.
  static constexpr double nearly_central = 1e-6;
  static constexpr int max_newton = 400;
  /// The last centring's steps: where rounding keeps the decrement from
  /// its tolerance, the point is as central as it gets.
  static constexpr int max_final_newton = 40;
  /// Legs shorter than this (frame lengths: |SD| <= 1) have no direction.
  static constexpr double collapsed = 1e-9;
};

// A linear slack  sum_a coef[a] x[idx[a]] + cst  (up to three terms).
struct Row {
  std::array<int, 3> idx{-1, -1, -1};
  std::array<double, 3> coef{0, 0, 0};
  double cst = 0;
};

// A second-order cone  x[d] >= |z|,  z = x[plus..plus+1] - x[minus..minus+1]
// + (cx, cy); plus/minus -1 when that point is fixed.
struct Cone {
  int d, plus, minus;
  double cx, cy;
};

class Banded_barrier {
 public:
  explicit Banded_barrier(const Chain_frame& c) : k_(static_cast<int>(c.k())), N_(5 * (k_ - 1) + 1) {
    const double c0 = std::hypot(c.qx[0], c.qy[0]) / c.w[0];
    for (int j = 1; j < k_; ++j) {
      Row a;  // h_j - h_{j-1} - dc_j/e_j >= 0 (h_0 = c0)
      a.idx[0] = h(j), a.coef[0] = 1;
      a.idx[1] = dc(j), a.coef[1] = -1 / c.e[j - 1];
      if (j > 1) a.idx[2] = h(j - 1), a.coef[2] = -1;
      else a.cst = -c0;
      rows_.push_back(a);
      Row p;  // h_j - dp_j/w_j >= 0
      p.idx[0] = h(j), p.coef[0] = 1;
      p.idx[1] = dp(j), p.coef[1] = -1 / c.w[j];
      rows_.push_back(p);
    }
    for (int j = 1; j < k_; ++j) cones_.push_back({dp(j), mx(j), -1, -c.qx[j], -c.qy[j]});
    for (int j = 1; j <= k_; ++j)
      cones_.push_back({dc(j), j < k_ ? mx(j) : -1, j > 1 ? mx(j - 1) : -1, j == k_ ? c.Dx : 0, j == k_ ? c.Dy : 0});
    qx_ = c.qx, qy_ = c.qy, w_ = c.w, e_ = c.e, Dx_ = c.Dx, Dy_ = c.Dy;
    obj_h_ = h(k_ - 1);
    obj_dc_ = dc(k_);
    obj_dc_coef_ = 1 / c.e[k_ - 1];
    nu_ = static_cast<double>(rows_.size()) + 2 * static_cast<double>(cones_.size());
    // A strictly feasible start: the points evenly on SD, every length one
    // more than its leg, every h one more than it must be.
    x_.assign(N_, 0);
    for (int j = 1; j < k_; ++j) {
      const double f = static_cast<double>(j) / k_;
      x_[mx(j)] = f * c.Dx, x_[mx(j) + 1] = f * c.Dy;
    }
    for (const Cone& q : cones_) {
      const auto [zx, zy] = z(q, x_.data());
      x_[q.d] = std::hypot(zx, zy) + 1;
    }
    double prev = c0;
    for (int j = 1; j < k_; ++j) {
      x_[h(j)] = std::max(prev + x_[dc(j)] / c.e[j - 1], x_[dp(j)] / c.w[j]) + 1;
      prev = x_[h(j)];
    }
    H_.assign(static_cast<std::size_t>(N_) * (kBand + 1), 0);
    g_.assign(N_, 0);
    step_.assign(N_, 0);
    inv_diag_.assign(N_, 0);
    trial_.assign(N_, 0);
  }

  // To the central point within `central_gap` of optimal, the last one
  // centred to `final_tolerance`; a second call continues the path from the
  // first one's end.
  Chain_central_point solve(double central_gap, double final_tolerance = Tolerances::final_center) {
    Chain_central_point r;
    r.newton_steps = steps_;
    double s = s_ > 0 ? s_ * Tolerances::growth : nu_ / std::max(objective(x_.data()), 1e-300);
    // Where rounding breaks a later centring down (a Hessian no longer
    // positive definite in doubles), the last central point is the answer:
    // its gap is larger, and the certificate proves what it proves.
    std::vector<LD> centred;
    double centred_s = 0;
    for (int outer = 0; outer < 80; ++outer) {
      const double T = objective(x_.data());
      const bool last = nu_ / s <= central_gap * T;
      if (!center(s, last ? final_tolerance : Tolerances::rough_center, r.newton_steps)) {
        if (centred.empty()) return r;
        x_ = centred;  // the last central point, centred as far as it goes
        s = centred_s;
        if (!center(s, Tolerances::final_center, r.newton_steps)) x_ = centred;
        break;
      }
      if (last) break;
      centred = x_;
      centred_s = s;
      if (outer + 1 < 80) s *= Tolerances::growth;  // the duals below are those of the last centring's s
    }
    s_ = s;
    steps_ = r.newton_steps;
    for (int j = 1; j < k_; ++j)
      r.mx.push_back(static_cast<double>(x_[mx(j)])), r.my.push_back(static_cast<double>(x_[mx(j) + 1]));
    duals(s, r);
    r.value = objective(x_.data());
    r.ok = std::isfinite(r.value);
    for (double v : r.lambda) r.ok = r.ok && std::isfinite(v);
    for (std::size_t j = 0; j < r.yx.size(); ++j) r.ok = r.ok && std::isfinite(r.yx[j]) && std::isfinite(r.yy[j]);
    return r;
  }

 private:
  // The duals of the certificate at the central point of s (docs/math.md
  // §4.1, "The filter"). A row's multiplier is 1/(s slack), but an active
  // row's slack is far below the terms it is the difference of: of each
  // stage's two rows the less active one's multiplier is taken as computed
  // and the other's from stationarity in h_j (mu_{j+1} = mu_j + pi_j, the
  // objective's mu_k = 1). A leg's dual is Lambda_j/e_j along the leg
  // (stationarity in d_j, the cone tight); a leg of length ~0 takes its dual
  // from a neighbour through the pendant between them (u_j = y_{j+1} - y_j
  // = lambda_j/w_j along M_j - q_j), else the barrier's 2z/(s psi).
  void duals(double s, Chain_central_point& r) const {
    const LD* x = x_.data();
    std::vector<double> Lambda(k_ + 1, 1.0);
    r.lambda.assign(k_, 0.0);
    double flow = 1;
    for (int j = k_ - 1; j >= 1; --j) {
      const double mu = static_cast<double>(1 / (s * slack(rows_[2 * (j - 1)], x)));
      const double pi = static_cast<double>(1 / (s * slack(rows_[2 * (j - 1) + 1], x)));
      const double p = std::clamp(pi < mu ? pi : flow - mu, 0.0, flow);
      r.lambda[j] = p;
      flow -= p;
      Lambda[j] = flow;
    }
    r.lambda[0] = flow;
    auto point = [&](int j) {
      return j == 0    ? std::pair{0.0, 0.0}
             : j == k_ ? std::pair{Dx_, Dy_}
                       : std::pair{static_cast<double>(x[mx(j)]), static_cast<double>(x[mx(j) + 1])};
    };
    refit(point, r.lambda, Lambda);
    r.yx.assign(k_, 0.0);
    r.yy.assign(k_, 0.0);
    std::vector<char> known(k_ + 1, 0);
    for (int j = 1; j <= k_; ++j) {
      const auto [ax, ay] = point(j - 1);
      const auto [bx, by] = point(j);
      double ux, uy;
      if ((known[j] = unit(bx - ax, by - ay, ux, uy)))
        r.yx[j - 1] = Lambda[j] / e_[j - 1] * ux, r.yy[j - 1] = Lambda[j] / e_[j - 1] * uy;
    }
    for (bool more = true; more;) {
      more = false;
      for (int j = 1; j <= k_; ++j) {
        if (known[j]) continue;
        for (const int m : {j, j - 1}) {  // the pendant at M_m, between legs m and m + 1
          if (m < 1 || m >= k_ || !known[m == j ? j + 1 : j - 1]) continue;
          const auto [px, py] = point(m);
          double ux, uy;
          if (!unit(px - qx_[m], py - qy_[m], ux, uy)) continue;
          const double sign = m == j ? -1 : 1, u = r.lambda[m] / w_[m];
          r.yx[j - 1] = r.yx[m == j ? j : j - 2] + sign * u * ux;
          r.yy[j - 1] = r.yy[m == j ? j : j - 2] + sign * u * uy;
          known[j] = more = true;
          break;
        }
      }
    }
    for (int j = 1; j <= k_; ++j) {
      if (known[j]) continue;
      const Cone& q = cones_[cones_.size() - static_cast<std::size_t>(k_) + static_cast<std::size_t>(j - 1)];
      const auto [zx, zy] = z(q, x);
      const LD psi = cone_psi(x[q.d], zx, zy);
      r.yx[j - 1] = static_cast<double>(2 * zx / (s * psi)), r.yy[j - 1] = static_cast<double>(2 * zy / (s * psi));
    }
  }

  // Where every handover point has three legs of positive length, the
  // weights that make the points stationary (docs/math.md §4.1, "The
  // filter"): at M_j,  Lambda_j (n_{j+1}/e_{j+1} - n_j/e_j) + lambda_j
  // (n_{j+1}/e_{j+1} - n'_j/w_j) = 0  fixes lambda_j/Lambda_j (least
  // squares), and Lambda_{j+1} = Lambda_j + lambda_j. The central point's
  // own weights are accurate to its gap only where the points are; these
  // agree with the points' directions, which is what the bound needs.
  template <class Point>
  void refit(const Point& point, std::vector<double>& lambda, std::vector<double>& Lambda) const {
    std::vector<double> ratio(k_, 0.0);
    for (int j = 1; j < k_; ++j) {
      const auto [ax, ay] = point(j - 1);
      const auto [mx0, my0] = point(j);
      const auto [bx, by] = point(j + 1);
      double inx, iny, outx, outy, px, py;
      if (!unit(mx0 - ax, my0 - ay, inx, iny) || !unit(bx - mx0, by - my0, outx, outy) ||
          !unit(mx0 - qx_[j], my0 - qy_[j], px, py))
        return;
      const double a0 = outx / e_[j] - inx / e_[j - 1], a1 = outy / e_[j] - iny / e_[j - 1];
      const double b0 = outx / e_[j] - px / w_[j], b1 = outy / e_[j] - py / w_[j];
      const double bb = b0 * b0 + b1 * b1;
      if (!(bb > 0)) return;
      ratio[j] = -(a0 * b0 + a1 * b1) / bb;
      if (!(ratio[j] >= 0) || !std::isfinite(ratio[j])) return;
    }
    std::vector<double> l(k_), L(k_ + 1);
    L[1] = l[0] = 1;
    for (int j = 1; j < k_; ++j) l[j] = ratio[j] * L[j], L[j + 1] = L[j] + l[j];
    const double total = L[k_];
    for (int j = 0; j < k_; ++j) lambda[j] = l[j] / total;
    for (int j = 1; j <= k_; ++j) Lambda[j] = L[j] / total;
  }

  int dc(int j) const { return j < k_ ? 5 * (j - 1) : N_ - 1; }
  // The direction of (zx, zy), unless it is shorter than `collapsed`.
  static bool unit(double zx, double zy, double& ux, double& uy) {
    const double n = std::hypot(zx, zy);
    if (!(n > Tolerances::collapsed)) return false;
    ux = zx / n, uy = zy / n;
    return true;
  }

  static int mx(int j) { return 5 * (j - 1) + 1; }
  static int dp(int j) { return 5 * (j - 1) + 3; }
  static int h(int j) { return 5 * (j - 1) + 4; }

  template <class T>
  static T slack(const Row& a, const T* x) {
    T v = a.cst;
    for (int t = 0; t < 3; ++t)
      if (a.idx[t] >= 0) v += a.coef[t] * x[a.idx[t]];
    return v;
  }
  template <class T>
  static std::pair<T, T> z(const Cone& q, const T* x) {
    T zx = q.cx, zy = q.cy;
    if (q.plus >= 0) zx += x[q.plus], zy += x[q.plus + 1];
    if (q.minus >= 0) zx -= x[q.minus], zy -= x[q.minus + 1];
    return {zx, zy};
  }
  double objective(const LD* x) const { return static_cast<double>(x[obj_h_] + obj_dc_coef_ * x[obj_dc_]); }

  void add(int r, int c, double v) {
    if (r < c) std::swap(r, c);
    H_[static_cast<std::size_t>(r) * (kBand + 1) + static_cast<std::size_t>(r - c)] += v;
  }
  double& L(int r, int c) { return H_[static_cast<std::size_t>(r) * (kBand + 1) + static_cast<std::size_t>(r - c)]; }

  // d^2 - |z|^2 as (d - |z|)(d + |z|): accurate near the cone's boundary.
  template <class T>
  static T cone_psi(T d, T zx, T zy) {
    const T n = std::sqrt(zx * zx + zy * zy);  // frame lengths are O(1)
    return (d - n) * (d + n);
  }

  bool inside(const LD* x) const {
    for (const Row& a : rows_)
      if (!(slack(a, x) > 0)) return false;
    for (const Cone& q : cones_) {
      const auto [zx, zy] = z(q, x);
      const LD d = x[q.d];
      if (!(d > 0) || !(cone_psi(d, zx, zy) > 0)) return false;
    }
    return true;
  }

  // The gradient and Hessian of s T - sum log slack - sum log psi at x_.
  bool assemble(double s) {
    std::fill(g_.begin(), g_.end(), 0.0);
    std::fill(H_.begin(), H_.end(), 0.0);
    g_[obj_h_] += s;
    g_[obj_dc_] += s * obj_dc_coef_;
    for (const Row& a : rows_) {
      const double v = static_cast<double>(slack(a, x_.data()));
      if (!(v > 0)) return false;
      const double inv = 1 / v, inv2 = inv * inv;
      for (int u = 0; u < 3; ++u) {
        if (a.idx[u] < 0) continue;
        g_[a.idx[u]] -= a.coef[u] * inv;
        for (int t = 0; t <= u; ++t)
          if (a.idx[t] >= 0) add(a.idx[u], a.idx[t], a.coef[u] * a.coef[t] * inv2);
      }
    }
    for (const Cone& q : cones_) {
      // -log psi, psi = d^2 - |z|^2: gradient (-2d, 2z)/psi and Hessian
      //   dd: 2(d^2 + |z|^2)/psi^2,  dz: -4 d z/psi^2,  zz: 2 I/psi + 4 z z^T/psi^2,
      // written so that no entry is a difference of large terms
      const auto [zxl, zyl] = z(q, x_.data());
      const double psi = static_cast<double>(cone_psi(x_[q.d], zxl, zyl));
      const double d = static_cast<double>(x_[q.d]), zx = static_cast<double>(zxl), zy = static_cast<double>(zyl);
      if (!(d > 0) || !(psi > 0)) return false;
      const double ip = 1 / psi, ip2 = ip * ip;
      g_[q.d] -= 2 * d * ip;
      add(q.d, q.d, 2 * (d * d + zx * zx + zy * zy) * ip2);
      const std::array<double, 2> zz{zx, zy};
      for (const auto& [v, sign] : {std::pair{q.plus, 1.0}, std::pair{q.minus, -1.0}}) {
        if (v < 0) continue;
        for (int a = 0; a < 2; ++a) {
          g_[v + a] += sign * 2 * zz[a] * ip;
          add(v + a, q.d, -sign * 4 * d * zz[a] * ip2);
          for (int b = 0; b <= a; ++b) add(v + a, v + b, (a == b ? 2 * ip : 0) + 4 * zz[a] * zz[b] * ip2);
        }
      }
      if (q.plus >= 0 && q.minus >= 0)
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) add(q.plus + a, q.minus + b, -((a == b ? 2 * ip : 0) + 4 * zz[a] * zz[b] * ip2));
    }
    return true;
  }

  // Cholesky of the banded Hessian in place, then step_ = -H^{-1} g; the
  // squared Newton decrement g^T H^{-1} g, or -1 when H is not positive
  // definite in floating point.
  double newton_step() {
    for (int i = 0; i < N_; ++i) {
      for (int j = std::max(0, i - kBand); j <= i; ++j) {
        double sum = L(i, j);
        for (int m = std::max(0, i - kBand); m < j; ++m) sum -= L(i, m) * L(j, m);
        if (i == j) {
          if (!(sum > 0)) return -1;
          L(i, i) = std::sqrt(sum);
          inv_diag_[i] = 1 / L(i, i);
        } else {
          L(i, j) = sum * inv_diag_[j];
        }
      }
    }
    double dec = 0;
    for (int i = 0; i < N_; ++i) {  // L y = g
      double sum = g_[i];
      for (int m = std::max(0, i - kBand); m < i; ++m) sum -= L(i, m) * step_[m];
      step_[i] = sum * inv_diag_[i];
      dec += step_[i] * step_[i];
    }
    for (int i = N_ - 1; i >= 0; --i) {  // L^T x = y
      double sum = step_[i];
      for (int m = i + 1; m <= std::min(N_ - 1, i + kBand); ++m) sum -= L(m, i) * step_[m];
      step_[i] = sum * inv_diag_[i];
    }
    for (double& v : step_) v = -v;
    return dec;
  }

  // Along x_ + a step_: each slack is sl + a ds, each cone's psi
  // A a^2 + 2 B a + C and its d is d + a dd.
  struct Line {
    std::vector<std::array<double, 2>> rows;
    std::vector<std::array<double, 5>> cones;  // A, B, C, d, dd
    double c_step = 0;                         // d T along the step
  };
  void line(Line& l) const {
    l.rows.resize(rows_.size());
    l.cones.resize(cones_.size());
    for (std::size_t r = 0; r < rows_.size(); ++r)
      l.rows[r] = {static_cast<double>(slack(rows_[r], x_.data())), slack(rows_[r], step_.data()) - rows_[r].cst};
    for (std::size_t q = 0; q < cones_.size(); ++q) {
      const Cone& c = cones_[q];
      const auto [zx, zy] = z(c, x_.data());
      Cone dcone = c;
      dcone.cx = dcone.cy = 0;
      const auto [wx, wy] = z(dcone, step_.data());
      const LD d = x_[c.d];
      const double dd = step_[c.d];
      l.cones[q] = {dd * dd - wx * wx - wy * wy, static_cast<double>(d * dd - zx * wx - zy * wy),
                    static_cast<double>(cone_psi(d, zx, zy)), static_cast<double>(d), dd};
    }
    l.c_step = step_[obj_h_] + obj_dc_coef_ * step_[obj_dc_];
  }
  // phi'(a) of the barrier along the line, +inf where a leaves the domain.
  static double derivative(const Line& l, double s, double a) {
    double v = s * l.c_step;
    for (const auto& [sl, ds] : l.rows) {
      const double t = sl + a * ds;
      if (!(t > 0)) return std::numeric_limits<double>::infinity();
      v -= ds / t;
    }
    for (const auto& [A, B, C, d, dd] : l.cones) {
      const double psi = (A * a + 2 * B) * a + C;
      if (!(psi > 0) || !(d + a * dd > 0)) return std::numeric_limits<double>::infinity();
      v -= 2 * (A * a + B) / psi;
    }
    return v;
  }

  // Newton's method to the central point of s, stopping below decrement^2
  // `tol` (or when a step no longer moves x); false on a breakdown.
  bool center(double s, double tol, int& steps) {
    Line l;
    double previous = std::numeric_limits<double>::infinity();
    const int budget = tol == Tolerances::final_center ? Tolerances::max_final_newton : Tolerances::max_newton;
    for (int it = 0; it < budget; ++it) {
      // where rounding breaks the system down (the Hessian no longer
      // positive definite in doubles) after steps that had nearly centred x,
      // x is as central as doubles make it
      if (!assemble(s)) return previous < Tolerances::nearly_central;
      const double dec = newton_step();
      ++steps;
      if (!(dec >= 0) || !std::isfinite(dec)) return previous < Tolerances::nearly_central;
      if (dec < tol) return true;
      // Newton converges quadratically below decrement^2 ~ 1e-2; where it
      // stops shrinking well below that, rounding is what is left
      if (dec < Tolerances::rounding_floor && dec > Tolerances::stalled * previous) return true;
      previous = dec;
      line(l);
      const double d0 = -dec;  // phi'(0)
      double lo = 0, hi = 1, a = 1;
      double d1 = derivative(l, s, 1);
      if (!(d1 <= -Tolerances::line_search * d0)) {  // no full step: search [0, 1]
        double dlo = d0;
        for (int t = 0; t < 60; ++t) {
          // false position when both ends are finite, else bisection
          a = std::isfinite(d1) ? lo + (hi - lo) * dlo / (dlo - d1) : 0.5 * (lo + hi);
          if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
          const double da = derivative(l, s, a);
          if (std::abs(da) <= Tolerances::line_search * -d0 && std::isfinite(da)) break;
          if (da < 0) lo = a, dlo = da;
          else hi = a, d1 = da;
          if (t == 59) a = lo;
        }
        if (!(a > 0)) return true;  // no move left: converged as far as doubles go
      }
      // the line's quadratics and the slacks computed afresh round apart:
      // the step is shortened until the new point is inside as computed
      bool moved = false;
      for (int shorter = 0;; ++shorter) {
        moved = false;
        for (int i = 0; i < N_; ++i) {
          trial_[i] = x_[i] + a * step_[i];
          moved = moved || trial_[i] != x_[i];
        }
        if (inside(trial_.data())) break;
        if (shorter == 30) return true;  // no step keeps it inside: as far as doubles go
        a *= 0.5;
      }
      std::swap(x_, trial_);
      if (!moved) return true;
    }
    return true;
  }

  int k_, N_;
  std::vector<Row> rows_;
  std::vector<Cone> cones_;  // pendants 1..k-1, then legs 1..k
  int obj_h_ = 0, obj_dc_ = 0;
  double obj_dc_coef_ = 1, nu_ = 1;
  std::vector<double> qx_, qy_, w_, e_;
  double Dx_ = 0, Dy_ = 0;
  std::vector<LD> x_, trial_;
  double s_ = 0;     // the last centring's barrier parameter (0: none yet)
  int steps_ = 0;    // Newton steps so far
  std::vector<double> H_, g_, step_, inv_diag_;
};

// ---- the certificate in double intervals -------------------------------------

using I = Double_interval;

struct Interval_chain {
  std::vector<I> qx, qy, w, e;
  I Dx, Dy;
  double length_scale = 1, time_scale = 1;  ///< powers of two: global = frame * scale
};

// The chain's data relative to S, scaled by 2^-a (lengths) and 2^-b (speeds)
// so that both are O(1); inside Upward_rounding only. nullopt when an
// enclosure is not finite or everything sits at S.
std::optional<Interval_chain> interval_chain(const Instance& in, const std::vector<std::size_t>& chain,
                                             const Rational& last_leg_speed) {
  Interval_chain c;
  const I Sx = to_I(in.source.x), Sy = to_I(in.source.y);
  double l = 0, v = 0;
  auto widen = [&](const I& x) { l = std::max({l, std::abs(x.inf()), std::abs(x.sup())}); };
  // a - s enclosed: in double intervals, or from the exact difference where
  // they cancel (S far from the origin, say)
  auto minus = [](const Rational& a, const I& ia, const Rational& s, const I& is) {
    const I d = ia - is;
    if (d.sup() - d.inf() <= 0x1p-40 * std::max(std::abs(d.inf()), std::abs(d.sup()))) return d;
    return to_I(Rational(a - s));
  };
  for (std::size_t j = 0; j < chain.size(); ++j) {
    const Robot& r = in.robots[chain[j]];
    c.qx.push_back(minus(r.position.x, to_I(r.position.x), in.source.x, Sx));
    c.qy.push_back(minus(r.position.y, to_I(r.position.y), in.source.y, Sy));
    c.w.push_back(to_I(r.speed));
    widen(c.qx.back()), widen(c.qy.back());
    v = std::max(v, c.w.back().sup());
  }
  c.e = c.w;
  if (last_leg_speed != 0) c.e.back() = to_I(last_leg_speed), v = std::max(v, c.e.back().sup());
  c.Dx = minus(in.destination.x, to_I(in.destination.x), in.source.x, Sx);
  c.Dy = minus(in.destination.y, to_I(in.destination.y), in.source.y, Sy);
  widen(c.Dx), widen(c.Dy);
  if (!(l > 0) || !std::isfinite(l) || !(v > 0) || !std::isfinite(v)) return std::nullopt;
  int el, ev;
  std::frexp(l, &el);
  std::frexp(v, &ev);
  // the scales and their quotient stay normal doubles, so that scaling is
  // exact and the bounds' scaled ends are rounded with relative accuracy
  // (beyond, the full solve's rationals take the chain)
  if (std::abs(el) > kScaleExponent || std::abs(ev) > kScaleExponent || std::abs(el - ev) > kScaleExponent)
    return std::nullopt;
  c.length_scale = std::ldexp(1.0, el);
  c.time_scale = std::ldexp(1.0, el - ev);
  const I il(std::ldexp(1.0, -el)), iv(std::ldexp(1.0, -ev));  // exact: powers of two
  for (I& x : c.qx) x *= il;
  for (I& x : c.qy) x *= il;
  for (I& x : c.w) x *= iv;
  for (I& x : c.e) x *= iv;
  c.Dx *= il, c.Dy *= il;
  return c;
}

// certified_lower_bound and the schedule's time through the barrier's points
// in double intervals, in the frame of `c`; inside Upward_rounding only. The
// weights stay doubles, raised (rounding upward) until each inequality of
// the header comment holds for their exact values; every other quantity is
// enclosed. nullopt where an enclosure is not finite or a repair does not
// settle.
struct Interval_bounds {
  double lower, upper;  ///< in the frame's time unit
};
std::optional<Interval_bounds> interval_bounds(const Interval_chain& c, const Chain_central_point& b) {
  const std::size_t k = c.w.size();
  if (b.lambda.size() != k || b.yx.size() != k || b.yy.size() != k || b.mx.size() + 1 != k) return std::nullopt;
  for (const std::vector<double>* v : {&b.lambda, &b.yx, &b.yy, &b.mx, &b.my})
    for (double x : *v)
      if (!std::isfinite(x)) return std::nullopt;
  std::vector<double> lambda(k);
  for (std::size_t i = 0; i < k; ++i) lambda[i] = std::max(0.0, b.lambda[i]);
  const std::vector<double>&yx = b.yx, &yy = b.yy;
  auto norm = [](const I& x, const I& y) { return sqrt_nn(x * x + y * y); };
  I L = I(yx[k - 1]) * c.Dx + I(yy[k - 1]) * c.Dy;
  for (std::size_t i = 1; i < k; ++i) {
    const I ux = I(yx[i]) - I(yx[i - 1]), uy = I(yy[i]) - I(yy[i - 1]);
    L -= ux * c.qx[i] + uy * c.qy[i];
    lambda[i] = std::max(lambda[i], (c.w[i] * norm(ux, uy)).sup());
  }
  I Lambda(0);
  for (std::size_t j = 1; j <= k; ++j) {
    Lambda += I(lambda[j - 1]);
    const double need = (c.e[j - 1] * norm(I(yx[j - 1]), I(yy[j - 1]))).sup();
    for (int repair = 0; Lambda.inf() < need; ++repair) {
      if (repair == 4) return std::nullopt;
      const double before = lambda[j - 1];
      lambda[j - 1] += need - Lambda.inf();  // Lambda below checks what it gives
      Lambda += I(lambda[j - 1]) - I(before);
    }
  }
  const I c0 = norm(c.qx[0], c.qy[0]) / c.w[0];
  const I lower = (I(lambda[0]) * c0 + L) / Lambda;
  // the schedule: h_0 = |q_0 S|/w_0, h_j = max(h_{j-1} + leg j, robot j's arrival)
  auto hull_max = [](const I& a, const I& b2) {
    return I(std::max(a.inf(), b2.inf()), std::max(a.sup(), b2.sup()));
  };
  I h = c0, px(0), py(0);
  for (std::size_t j = 1; j < k; ++j) {
    const I Mx(b.mx[j - 1]), My(b.my[j - 1]);
    h = hull_max(h + norm(Mx - px, My - py) / c.e[j - 1], norm(c.qx[j] - Mx, c.qy[j] - My) / c.w[j]);
    px = Mx, py = My;
  }
  const I T = h + norm(c.Dx - px, c.Dy - py) / c.e[k - 1];
  if (!std::isfinite(lower.inf()) || !std::isfinite(T.sup())) return std::nullopt;
  return Interval_bounds{lower.inf(), T.sup()};
}

// Newton's method on the optimality conditions of the chain program where
// every piece is active and no leg has length 0 (the common case: every
// robot of the chain carries), from a rough central point: unknowns the
// points M_1..M_{k-1}, the weights lambda_0..lambda_{k-1} and T; equations
// f_i(M) = T, sum lambda = 1 and stationarity at every M_j,
//   lambda_j/w_j u_j + Lambda_j/e_{j-1} n_j - Lambda_{j+1}/e_j n_{j+1} = 0
// (u_j the unit vector from q_j to M_j, n_j leg j's; Lambda_j = lambda_0 +
// ... + lambda_{j-1}), with its exact Jacobian, dense (k <= kkt_max_k),
// damped. Whether it converged with every weight positive; then `cp` holds
// the point, the weights, the legs' duals Lambda_j/e_{j-1} n_j and T, else
// it is unchanged. (Dropping the pieces whose weight comes out negative and
// solving again gained nothing measurable: there the legs have mostly
// collapsed too.) It proves nothing: the certificate checks what it
// gets.
constexpr int kkt_max_k = 12;
bool kkt_refine(const Chain_frame& c, Chain_central_point& cp) {
  const int k = static_cast<int>(c.k()), P = 2 * (k - 1), n = P + k + 1;
  if (k < 2 || k > kkt_max_k) return false;
  std::vector<double> u(n);
  for (int j = 1; j < k; ++j) u[2 * (j - 1)] = cp.mx[j - 1], u[2 * (j - 1) + 1] = cp.my[j - 1];
  double sum = 0;
  for (int i = 0; i < k; ++i) sum += cp.lambda[i];
  if (!(sum > 0)) return false;
  for (int i = 0; i < k; ++i) u[P + i] = cp.lambda[i] / sum;
  u[n - 1] = cp.value;
  const double c0 = std::hypot(c.qx[0], c.qy[0]) / c.w[0];
  struct Unit { double x, y, len; };
  std::vector<Unit> leg(k + 1), pend(k);
  std::vector<double> F(n), J(static_cast<std::size_t>(n) * n), Lambda(k + 1);
  auto px = [&](const std::vector<double>& v, int j) { return j == 0 ? 0.0 : j == k ? c.Dx : v[2 * (j - 1)]; };
  auto py = [&](const std::vector<double>& v, int j) { return j == 0 ? 0.0 : j == k ? c.Dy : v[2 * (j - 1) + 1]; };
  auto weight = [&](const std::vector<double>& v, int i) { return v[P + i]; };
  auto unit = [](double x, double y) {
    const double l = std::hypot(x, y);
    return Unit{x / l, y / l, l};
  };
  // F at v; false where a leg is too short to have a direction
  auto residual = [&](const std::vector<double>& v) {
    for (int j = 1; j <= k; ++j) {
      leg[j] = unit(px(v, j) - px(v, j - 1), py(v, j) - py(v, j - 1));
      if (!(leg[j].len > Tolerances::collapsed)) return false;
    }
    for (int j = 1; j < k; ++j) {
      pend[j] = unit(px(v, j) - c.qx[j], py(v, j) - c.qy[j]);
      if (!(pend[j].len > Tolerances::collapsed)) return false;
    }
    Lambda[0] = 0;
    for (int j = 1; j <= k; ++j) Lambda[j] = Lambda[j - 1] + weight(v, j - 1);
    for (int j = 1; j < k; ++j) {
      const double a = weight(v, j) / c.w[j], b = Lambda[j] / c.e[j - 1], d = Lambda[j + 1] / c.e[j];
      F[2 * (j - 1)] = a * pend[j].x + b * leg[j].x - d * leg[j + 1].x;
      F[2 * (j - 1) + 1] = a * pend[j].y + b * leg[j].y - d * leg[j + 1].y;
    }
    double tail = 0;  // sum of the legs after M_i, by speed
    for (int i = k - 1; i >= 0; --i) {
      tail += leg[i + 1].len / c.e[i];
      F[P + i] = (i == 0 ? c0 : pend[i].len / c.w[i]) + tail - v[n - 1];
    }
    double s = -1;
    for (int q = 0; q < k; ++q) s += v[P + q];
    F[n - 1] = s;
    return true;
  };
  // J at the point of the last residual: rows as F, columns as u
  auto jacobian = [&](const std::vector<double>& v) {
    std::fill(J.begin(), J.end(), 0.0);
    auto at = [&](int r, int col) -> double& { return J[static_cast<std::size_t>(r) * n + col]; };
    // d unit(z)/dz = (I - n n^T)/|z|, added with factor f to the 2x2 block
    auto add_proj = [&](int r, int col, const Unit& e, double g0) {
      const double g = g0 / e.len;
      at(r, col) += g * (1 - e.x * e.x), at(r, col + 1) += g * (-e.x * e.y);
      at(r + 1, col) += g * (-e.x * e.y), at(r + 1, col + 1) += g * (1 - e.y * e.y);
    };
    for (int j = 1; j < k; ++j) {
      const int r = 2 * (j - 1), mj = 2 * (j - 1);
      const double a = weight(v, j) / c.w[j], b = Lambda[j] / c.e[j - 1], d = Lambda[j + 1] / c.e[j];
      add_proj(r, mj, pend[j], a);
      add_proj(r, mj, leg[j], b);
      add_proj(r, mj, leg[j + 1], d);
      if (j > 1) add_proj(r, mj - 2, leg[j], -b);
      if (j + 1 < k) add_proj(r, mj + 2, leg[j + 1], -d);
      for (int i = 0; i <= j; ++i) {  // weights: lambda_j directly, every lambda_i (i < j) through Lambda_j
        double gx = -leg[j + 1].x / c.e[j], gy = -leg[j + 1].y / c.e[j];
        if (i < j) gx += leg[j].x / c.e[j - 1], gy += leg[j].y / c.e[j - 1];
        else gx += pend[j].x / c.w[j], gy += pend[j].y / c.w[j];
        at(r, P + i) += gx, at(r + 1, P + i) += gy;
      }
    }
    for (int i = 0; i < k; ++i) {
      const int r = P + i;
      if (i >= 1) at(r, 2 * (i - 1)) += pend[i].x / c.w[i], at(r, 2 * (i - 1) + 1) += pend[i].y / c.w[i];
      for (int m = std::max(i, 1); m < k; ++m) {  // M_m in legs m (as its end, m > i) and m + 1 (as its start)
        double gx = -leg[m + 1].x / c.e[m], gy = -leg[m + 1].y / c.e[m];
        if (m > i) gx += leg[m].x / c.e[m - 1], gy += leg[m].y / c.e[m - 1];
        at(r, 2 * (m - 1)) += gx, at(r, 2 * (m - 1) + 1) += gy;
      }
      at(r, n - 1) = -1;
    }
    for (int q = 0; q < k; ++q) at(n - 1, P + q) = 1;
  };
  // Gaussian elimination with partial pivoting: step = J^-1 F; false if singular
  std::vector<double> step(n);
  auto solve = [&] {
    std::vector<double> A = J, b = F;
    for (int col = 0; col < n; ++col) {
      int piv = col;
      for (int r = col + 1; r < n; ++r)
        if (std::abs(A[static_cast<std::size_t>(r) * n + col]) > std::abs(A[static_cast<std::size_t>(piv) * n + col])) piv = r;
      const double p = A[static_cast<std::size_t>(piv) * n + col];
      if (!(std::abs(p) > 1e-300)) return false;
      if (piv != col) {
        for (int q = 0; q < n; ++q) std::swap(A[static_cast<std::size_t>(piv) * n + q], A[static_cast<std::size_t>(col) * n + q]);
        std::swap(b[piv], b[col]);
      }
      for (int r = col + 1; r < n; ++r) {
        const double f = A[static_cast<std::size_t>(r) * n + col] / p;
        if (f == 0) continue;
        for (int q = col; q < n; ++q) A[static_cast<std::size_t>(r) * n + q] -= f * A[static_cast<std::size_t>(col) * n + q];
        b[r] -= f * b[col];
      }
    }
    for (int r = n - 1; r >= 0; --r) {
      double x = b[r];
      for (int q = r + 1; q < n; ++q) x -= A[static_cast<std::size_t>(r) * n + q] * step[q];
      step[r] = x / A[static_cast<std::size_t>(r) * n + r];
    }
    return true;
  };
  auto norm = [&] {
    double s2 = 0;
    for (double f : F) s2 += f * f;
    return std::sqrt(s2);
  };
  if (!residual(u)) return false;
  double r = norm();
  std::vector<double> next(n);
  for (int it = 0; it < 16; ++it) {
    jacobian(u);
    if (!solve()) return false;
    // damped: the step halved until the residual's norm decreases
    double a = 1, rn = 0;
    bool moved = false;
    for (int half = 0; half < 12 && !moved; ++half, a /= 2) {
      for (int q = 0; q < n; ++q) next[q] = u[q] - a * step[q];
      moved = residual(next) && (rn = norm()) < r;
    }
    if (!moved) break;  // as far as doubles go
    u.swap(next);
    r = rn;
    if (r < 1e-15 * std::max(1.0, std::abs(u[n - 1]))) break;
  }
  if (!residual(u) || !(norm() < 1e-11 * std::max(1.0, std::abs(u[n - 1])))) return false;
  for (int i = 0; i < k; ++i)
    if (!(u[P + i] > 0)) return false;
  for (int j = 1; j < k; ++j) cp.mx[j - 1] = u[2 * (j - 1)], cp.my[j - 1] = u[2 * (j - 1) + 1];
  for (int i = 0; i < k; ++i) cp.lambda[i] = weight(u, i);
  cp.yx.assign(k, 0.0), cp.yy.assign(k, 0.0);
  for (int j = 1; j <= k; ++j) {
    const double s = Lambda[j] / c.e[j - 1];
    cp.yx[j - 1] = s * leg[j].x, cp.yy[j - 1] = s * leg[j].y;
  }
  cp.value = u[n - 1];
  return true;
}

}  // namespace

Chain_central_point chain_central_point(const Chain_frame& c, double central_gap) {
  if (c.k() < 2) return {};
  return Banded_barrier(c).solve(central_gap);
}

Chain_central_point chain_optimum(const Chain_frame& c) {
  if (c.k() < 2) return {};
  Banded_barrier barrier(c);
  if (c.k() <= static_cast<std::size_t>(kkt_max_k)) {
    Chain_central_point cp = barrier.solve(1e-2, Tolerances::rough_center);
    if (!cp.ok) return cp;  // broke down
    if (kkt_refine(c, cp)) return cp;
  }
  return barrier.solve(1e-11);  // on along the path
}

std::optional<Chain_bound> filtered_chain(const Instance& in, const std::vector<std::size_t>& chain,
                                          const Rational& last_leg_speed) {
  std::optional<Interval_chain> c;
  Chain_frame f;
  {
    const Upward_rounding guard;
    c = interval_chain(in, chain, last_leg_speed);
    if (!c) return std::nullopt;
    auto mid = [](const I& x) { return 0.5 * x.inf() + 0.5 * x.sup(); };
    for (std::size_t j = 0; j < chain.size(); ++j) {
      f.qx.push_back(mid(c->qx[j])), f.qy.push_back(mid(c->qy[j]));
      f.w.push_back(mid(c->w[j])), f.e.push_back(mid(c->e[j]));
    }
    f.Dx = mid(c->Dx), f.Dy = mid(c->Dy);
  }
  const Chain_central_point cp = chain_optimum(f);
  if (!cp.ok) return std::nullopt;  // broke down: the full solve takes it
  double lo, hi;
  {
    const Upward_rounding guard;
    const std::optional<Interval_bounds> b = interval_bounds(*c, cp);
    if (!b) return std::nullopt;
    // interval products: CGAL keeps them inside the upward-rounding scope
    // (GCC moves plain arithmetic across the mode switch)
    const I scale(c->time_scale);
    lo = (I(b->lower) * scale).inf();
    hi = (I(b->upper) * scale).sup();
  }
  // subnormal bounds are sound but coarse: the full solve is tighter there
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi >= 0x1p-960) || !(lo <= hi)) return std::nullopt;
  Chain_bound r;
  r.chain = chain;
  r.source = in.source;
  r.destination = in.destination;
  r.lower = std::max(0.0, lo);
  r.upper = hi;
  for (std::size_t j = 0; j + 1 < chain.size(); ++j)
    r.points.push_back({in.source.x + Rational(cp.mx[j]) * Rational(c->length_scale),
                        in.source.y + Rational(cp.my[j]) * Rational(c->length_scale)});
  r.value = hi;
  return r;
}

}  // namespace ponyx::internal
