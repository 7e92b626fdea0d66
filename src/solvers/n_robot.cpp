// SPDX-License-Identifier: LGPL-3.0-or-later
// Exact n-robot optimum (docs/math.md §4): fixed-chain convex programs solved by
// a barrier method, certified in rational arithmetic, and a best-first
// branch and bound over relay chains.
//
// Fixed chain c_1..c_k (speeds w_1 < ... < w_k), handover points M_1..M_{k-1},
// M_0 = S, M_k = D. Unrolling the recursion of docs/math.md §4
//   h_0 = |p_1 S|/w_1,  h_j = max(h_{j-1} + |M_{j-1} M_j|/w_j, |p_{j+1} M_j|/w_{j+1}),
//   T = h_{k-1} + |M_{k-1} D|/e_k
// (e_j = w_j, except that a prefix bound lets the last leg run at e_k >= w_k)
// gives T = max_{i=0..k-1} f_i with
//   f_i(M) = |p_{i+1} M_i|/w_{i+1} + sum_{j>i} |M_{j-1} M_j|/e_j,      (*)
// a maximum of sums of norms: convex. Lagrangian certificate: for weights
// lambda_i >= 0 and vectors y_j (chain legs), u_i (pendant legs) with
//   u_i = y_{i+1} - y_i,  |u_i| <= lambda_i/w_{i+1},  |y_j| <= Lambda_j/e_j,
//   Lambda_j = sum_{i<j} lambda_i,
// Cauchy–Schwarz gives for every M:
//   (sum lambda) T(M) >= sum lambda_i f_i(M) >= lambda_0 |p_1 S|/w_1 + <y_k, D - S>
//                        - sum_{i>=1} <u_i, p_{i+1} - S>,
// so the right side divided by sum lambda is a lower bound. The barrier
// method's dual supplies (lambda, y); u is then computed exactly and lambda
// repaired upwards until every inequality holds exactly.
#include <ponyx/error.hpp>
#include <ponyx/n_robot.hpp>

#include "core/choices.hpp"
#include "core/double_interval.hpp"
#include "core/interval.hpp"
#include "core/mp_float.hpp"
#include "core/polygon.hpp"
#include "core/stop.hpp"
#include "core/workers.hpp"
#include "solvers/chain_filter.hpp"

#include <Eigen/Dense>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <queue>
#include <thread>
#include <tuple>

namespace ponyx {
namespace {

using internal::Interval;
using LD = long double;
constexpr mpfr_prec_t kPrec = 128;

// ---- exact helpers --------------------------------------------------------

Rational exact_of(LD x) {
  mpfr_t f;
  mpfr_init2(f, std::numeric_limits<LD>::digits);
  mpfr_set_ld(f, x, MPFR_RNDN);  // exact: same precision
  Rational q;
  mpfr_get_q(q.get_mpq_t(), f);
  mpfr_clear(f);
  return q;
}

LD to_ld(const Rational& q) {
  mpfr_t f;
  mpfr_init2(f, std::numeric_limits<LD>::digits);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  LD x = mpfr_get_ld(f, MPFR_RNDN);
  mpfr_clear(f);
  return x;
}

// A rational bound of sqrt(q), q >= 0: above when `up`, else below.
Rational sqrt_bound(const Rational& q, bool up, mpfr_prec_t prec = kPrec) {
  Interval r = sqrt_nonneg(Interval(q, prec));
  return up ? r.upper() : r.lower();
}

Interval norm(const Point_2& a, const Point_2& b, mpfr_prec_t prec) {
  return sqrt_nonneg(Interval(squared_distance(a, b), prec));
}

// A chain in a frame: positions q (robot j at q[j]), speeds w, leg speeds
// e (e[j-1] for leg j = 1..k), source S and destination D.
struct Chain_data {
  Point_2 S, D;
  internal::Region Sreg, Dreg;  ///< convex, counterclockwise; empty: the point S (D)
  std::vector<Point_2> q;
  std::vector<Rational> w, e;
  std::size_t k() const { return q.size(); }
};

// The handover times h_0..h_{k-1} and T of the schedule through M (k-1 points),
// enclosed (the recursion of docs/math.md §4; waiting allowed).
std::vector<Interval> schedule_intervals(const Chain_data& c, const std::vector<Point_2>& M,
                                         mpfr_prec_t prec) {
  const std::size_t k = c.k();
  std::vector<Interval> h;
  h.push_back(norm(c.q[0], c.S, prec) / Interval(c.w[0], prec));
  for (std::size_t j = 1; j < k; ++j) {
    const Point_2& from = j == 1 ? c.S : M[j - 2];
    Interval carried = h.back() + norm(from, M[j - 1], prec) / Interval(c.e[j - 1], prec);
    Interval arrives = norm(c.q[j], M[j - 1], prec) / Interval(c.w[j], prec);
    h.push_back(max(carried, arrives));
  }
  const Point_2& last = k == 1 ? c.S : M[k - 2];
  h.push_back(h.back() + norm(last, c.D, prec) / Interval(c.e[k - 1], prec));
  return h;
}

// ---- the barrier method for (*) in long double ----------------------------
//
// Variables x = (M_1..M_{k-1}, dp_1..dp_{k-1}, dc_1..dc_k, t): the pendant
// and chain leg lengths as second-order-cone variables dp_i >= |M_i - q_i|,
// dc_j >= |M_j - M_{j-1}|, and the epigraph t >= f_i, f_i linear in d.
// Barrier  s t - sum log(t - f_i) - sum log(d^2 - |z|^2),  parameter
// nu = k + 2 (2k - 1); the central point for s is within nu/s of optimal.

// The float solver's thresholds. None of them decides a certified result:
// the certificate checks (and repairs) whatever the float solver produced,
// so they only decide how good the proved bounds are and how fast.
struct Barrier_tolerances {
  /// The barrier stops at nu/s <= central_gap · t: the central point is then
  /// within this relative gap of optimal (the KKT polish sharpens it further).
  static constexpr LD central_gap = 1e-11L;
  /// Damped Newton to a central point stops below this Newton decrement (at
  /// once when the step is tiny: numerically converged) ...
  static constexpr LD newton_decrement_tiny = 1e-24L;
  /// ... or after a full step whose decrement was below this.
  static constexpr LD newton_decrement_done = 1e-20L;
  /// The backtracking line search gives up below this step length.
  static constexpr LD line_search_min_step = 1e-30L;
  /// The polish takes legs shorter than this (in the frame where |SD| ~ 1)
  /// as collapsed: coinciding points, a point at S, D or a robot's start.
  static constexpr LD collapsed_leg = 1e-7L;
  /// ... and pieces whose weight is below this fraction of the largest as
  /// inactive.
  static constexpr LD inactive_weight = 1e-7L;
  /// KKT Newton: stop below this residual norm; use the polished point only
  /// if the residual is below `polish_accepted`.
  static constexpr LD kkt_converged = 1e-18L;
  static constexpr LD polish_accepted = 1e-14L;
  /// Relative step of the central differences of the KKT Jacobian.
  static constexpr LD difference_step = 1e-8L;
};

/// Where a handover point sits: free, or pinned (a collapsed leg) to S, to D
/// or to the start q_m of the chain's robot m that takes over there.
struct Anchor {
  enum Kind { free, source, destination, robot_start };
  Kind kind = free;
  int robot = 0;  ///< m, for robot_start
};

struct Barrier_solution {
  std::vector<LD> mx, my;      ///< handover points (frame)
  std::vector<LD> lambda;      ///< k weights (sum ~ 1)
  std::vector<LD> yx, yy;      ///< k chain-leg duals
  std::vector<Anchor> anchor;  ///< per point: free, or pinned by the polish
  LD sx = 0, sy = 0;           ///< S' (frame), with a source region
  LD dx = 0, dy = 0;           ///< D' (frame), with a destination region
  LD u0x = 0, u0y = 0;         ///< the pendant leg p_1 -> S' dual, with a source region
  LD value = 0;                ///< t at the end
};

/// The KKT system of a chain's program on the structure its long-double
/// polish found (Chain_barrier::polish): the runs of coinciding points and
/// their anchors, the active pieces, the unknowns u = (free points, active
/// weights, t) at the polished solution and the Jacobian there. Enough to
/// refine the solution in any precision (polish_mp).
struct Kkt_system {
  std::vector<int> run;        ///< per point 0..k: its run of coinciding points
  std::vector<Anchor> pin;     ///< per run: free, or where it is fixed
  std::vector<int> var;        ///< per free run: its unknown's index, else -1
  std::vector<int> A, slot;    ///< active pieces; per piece its slot in A or -1
  std::vector<char> leg_zero, pend_zero;
  int free_points = 0, nA = 0, n = 0;
  Eigen::Matrix<LD, Eigen::Dynamic, 1> u;
  Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic> J;
};

class Chain_barrier {
 public:
  /// `s_use`, `d_use`: which edges of the regions become constraints (all
  /// when null): a subset relaxes the region to a convex superset.
  explicit Chain_barrier(const Chain_data& c, const std::vector<char>* s_use = nullptr,
                         const std::vector<char>* d_use = nullptr)
      : k_(static_cast<int>(c.k())), s_free_(!c.Sreg.empty()), d_free_(!c.Dreg.empty()) {
    for (std::size_t j = 0; j < c.k(); ++j) {
      qx_.push_back(to_ld(c.q[j].x - c.S.x));
      qy_.push_back(to_ld(c.q[j].y - c.S.y));
      w_.push_back(to_ld(c.w[j]));
      e_.push_back(to_ld(c.e[j]));
    }
    Dx_ = to_ld(c.D.x - c.S.x);
    Dy_ = to_ld(c.D.y - c.S.y);
    c0_ = std::sqrt(qx_[0] * qx_[0] + qy_[0] * qy_[0]) / w_[0];
    // Variables: the points M_j (j = 0 and k only when their region makes
    // them free), the pendant lengths dp_i (i = 0 only with a source
    // region), the chain leg lengths dc_j, and t.
    int idx = 0;
    pos_.assign(k_ + 1, -1);
    for (int j = 0; j <= k_; ++j)
      if ((j > 0 && j < k_) || (j == 0 && s_free_) || (j == k_ && d_free_)) pos_[j] = idx, idx += 2;
    dp_.assign(k_, -1);
    for (int i = 0; i < k_; ++i)
      if (i > 0 || s_free_) dp_[i] = idx++;
    dc_.assign(k_ + 1, -1);
    for (int j = 1; j <= k_; ++j) dc_[j] = idx++;
    N_ = idx + 1;
    // Slacks g = B x - g0: the k pieces t - f_i, then one row per region edge.
    std::vector<std::array<LD, 4>> edges;  // (row's point, nx, ny, n.a)
    auto add_region = [&](const internal::Region& r, int j, const std::vector<char>* use) {
      for (std::size_t a = 0; a < r.size(); ++a) {
        if (use && !(*use)[a]) continue;
        const Point_2& p = r[a];
        const Point_2& q = r[(a + 1) % r.size()];
        LD ax = to_ld(p.x - c.S.x), ay = to_ld(p.y - c.S.y);
        LD nx = -to_ld(q.y - p.y), ny = to_ld(q.x - p.x), len = std::hypot(nx, ny);
        nx /= len, ny /= len;  // inward unit normal of a counterclockwise edge
        edges.push_back({LD(j), nx, ny, nx * ax + ny * ay});
      }
    };
    if (s_free_) add_region(c.Sreg, 0, s_use);
    if (d_free_) add_region(c.Dreg, k_, d_use);
    rows_ = k_ + static_cast<int>(edges.size());
    B_ = Mat::Zero(rows_, N_);
    g0_ = Vec::Zero(rows_);
    for (int i = 0; i < k_; ++i) {
      B_(i, N_ - 1) = 1;
      if (dp_[i] >= 0) B_(i, dp_[i]) = -1 / w_[i];
      else g0_(i) = c0_;
      for (int j = i + 1; j <= k_; ++j) B_(i, dc_[j]) = -1 / e_[j - 1];
    }
    for (std::size_t r = 0; r < edges.size(); ++r) {
      const int p = pos_[static_cast<int>(edges[r][0])], row = k_ + static_cast<int>(r);
      B_(row, p) = edges[r][1];
      B_(row, p + 1) = edges[r][2];
      g0_(row) = edges[r][3];
    }
    for (int i = 0; i < k_; ++i)
      if (dp_[i] >= 0) cones_.push_back({dp_[i], pos_[i], -1, -qx_[i], -qy_[i]});
    for (int j = 1; j <= k_; ++j) {
      LD cx = 0, cy = 0;
      if (pos_[j] < 0) cx += fixed_x(j), cy += fixed_y(j);
      if (pos_[j - 1] < 0) cx -= fixed_x(j - 1), cy -= fixed_y(j - 1);
      cones_.push_back({dc_[j], pos_[j], pos_[j - 1], cx, cy});
    }
    first_leg_cone_ = static_cast<int>(cones_.size()) - k_;
    // Strictly feasible start: a region's point at its vertex mean.
    if (s_free_) start_S_ = mean_ld(c.Sreg, c.S);
    if (d_free_) start_D_ = mean_ld(c.Dreg, c.S);
    else start_D_ = {Dx_, Dy_};
  }

  Barrier_solution solve() {
    Vec x = Vec::Zero(N_);
    for (int j = 0; j <= k_; ++j)
      if (pos_[j] >= 0) {
        const LD f = static_cast<LD>(j) / k_;
        x(pos_[j]) = (1 - f) * start_S_[0] + f * start_D_[0];
        x(pos_[j] + 1) = (1 - f) * start_S_[1] + f * start_D_[1];
      }
    for (const Cone& c : cones_) {
      LD zx, zy;
      z(c, x, zx, zy);
      x(c.d) = std::sqrt(zx * zx + zy * zy) + 1;
    }
    LD fmax = -std::numeric_limits<LD>::infinity();
    for (int i = 0; i < k_; ++i) fmax = std::max(fmax, -(slack_row(i, x) - x(N_ - 1)));
    x(N_ - 1) = fmax + 1;
    const LD nu = rows_ + 2 * static_cast<LD>(cones_.size());
    LD s = 1;
    for (int outer = 0; outer < 60; ++outer) {
      center(x, s);
      if (nu / s <= Barrier_tolerances::central_gap * std::max<LD>(x(N_ - 1), 1e-300L)) break;
      s *= 8;
    }
    Barrier_solution r;
    r.anchor.assign(k_ - 1, Anchor{});
    for (int i = 1; i < k_; ++i) {
      r.mx.push_back(x(pos_[i]));
      r.my.push_back(x(pos_[i] + 1));
    }
    if (s_free_) r.sx = x(pos_[0]), r.sy = x(pos_[0] + 1);
    if (d_free_) r.dx = x(pos_[k_]), r.dy = x(pos_[k_] + 1);
    for (int i = 0; i < k_; ++i) r.lambda.push_back(1 / (s * slack_row(i, x)));
    for (std::size_t c = 0; c < cones_.size(); ++c) {
      LD zx, zy;
      z(cones_[c], x, zx, zy);
      LD psi = x(cones_[c].d) * x(cones_[c].d) - zx * zx - zy * zy;
      if (static_cast<int>(c) >= first_leg_cone_) {
        r.yx.push_back(2 * zx / (s * psi));
        r.yy.push_back(2 * zy / (s * psi));
      } else if (s_free_ && c == 0) {  // the pendant leg p_1 -> S'
        r.u0x = 2 * zx / (s * psi);
        r.u0y = 2 * zy / (s * psi);
      }
    }
    r.value = x(N_ - 1);
    return r;
  }

  /// Whether a point is free because of a region: the KKT polish below
  /// handles fixed endpoints only.
  bool has_regions() const { return s_free_ || d_free_; }

  /// The duals of `r` aligned with its legs: weights scaled to sum 1, y_j =
  /// Lambda_j/e_j n_j and u_0 = lambda_0/w_1 n'_0 (unit vectors of the legs;
  /// where a leg has length ~0, the barrier's own y_j, and u_0 = y_1). Where a region's
  /// corner is optimal the barrier's Hessian is too ill-conditioned in long
  /// double for its duals to be centred, while its points are accurate: the
  /// aligned duals are then the better certificate (both are checked).
  Barrier_solution aligned(const Barrier_solution& r) const {
    Barrier_solution a = r;
    LD sum = 0;
    for (LD l : a.lambda) sum += l;
    if (!(sum > 0)) return a;
    for (LD& l : a.lambda) l /= sum;
    auto px = [&](int j) { return j == 0 ? a.sx : j == k_ ? (d_free_ ? a.dx : Dx_) : a.mx[j - 1]; };
    auto py = [&](int j) { return j == 0 ? a.sy : j == k_ ? (d_free_ ? a.dy : Dy_) : a.my[j - 1]; };
    refit_weights(a, px, py);
    LD Lambda = 0;
    for (int j = 1; j <= k_; ++j) {
      Lambda += a.lambda[j - 1];
      const LD zx = px(j) - px(j - 1), zy = py(j) - py(j - 1), len = std::hypot(zx, zy);
      if (len > Barrier_tolerances::collapsed_leg)
        a.yx[j - 1] = Lambda / e_[j - 1] * zx / len, a.yy[j - 1] = Lambda / e_[j - 1] * zy / len;
    }
    if (s_free_) {
      const LD zx = a.sx - qx_[0], zy = a.sy - qy_[0], len = std::hypot(zx, zy);
      if (len > Barrier_tolerances::collapsed_leg)
        a.u0x = a.lambda[0] / w_[0] * zx / len, a.u0y = a.lambda[0] / w_[0] * zy / len;
      else  // robot 1 starts at S': u_0 = y_1 (|y_1| = lambda_0/e_1 <= lambda_0/w_1)
        a.u0x = a.yx[0], a.u0y = a.yy[0];
    }
    return a;
  }

  /// Newton's method on the KKT system of (*), on the structure the barrier
  /// found: legs of length ~0 are collapsed (a run of coinciding points is
  /// one point; a point at S, at D or at the start of the robot taking over
  /// there is fixed), pieces with weight ~0 dropped. Unknowns: the free
  /// points, the active weights lambda_A and t; equations: f_i(M) = t
  /// (i in A), sum lambda = 1, and per free run a..b the stationarity
  ///   sum_{m=a..b} lambda_m/w_m n'_m + Lambda_a/e_a n_a - Lambda_{b+1}/e_{b+1} n_{b+1} = 0
  /// (n_j: unit vector of leg j; n'_m: of the pendant leg q_m -> M_m).
  /// It sharpens the central point (duals accurate to ~sqrt(eps)) to ~eps.
  /// Duals: y_j = Lambda_j/e_j n_j on legs of positive length; on collapsed
  /// legs they follow from u_m = y_{m+1} - y_m = lambda_m/w_m n'_m where the
  /// pendant leg has positive length, else 0 (the certificate checks and
  /// repairs whatever it is given). Returns false, leaving `r` alone, when
  /// Newton does not converge or a weight turns negative.
  bool polish(Barrier_solution& r, Kkt_system* sys = nullptr) const {
    if (has_regions()) return false;
    const int k = k_;
    const LD tau = Barrier_tolerances::collapsed_leg;
    auto bx = [&](int j) { return j == 0 ? LD(0) : j == k ? Dx_ : r.mx[j - 1]; };
    auto by = [&](int j) { return j == 0 ? LD(0) : j == k ? Dy_ : r.my[j - 1]; };
    std::vector<char> leg_zero(k + 1, 0), pend_zero(k, 0);
    for (int j = 1; j <= k; ++j) leg_zero[j] = std::hypot(bx(j) - bx(j - 1), by(j) - by(j - 1)) < tau;
    for (int m = 1; m < k; ++m) pend_zero[m] = std::hypot(bx(m) - qx_[m], by(m) - qy_[m]) < tau;
    // Runs of coinciding points; each is fixed (at S, D or a robot) or free.
    std::vector<int> run(k + 1, 0);
    for (int j = 1; j <= k; ++j) run[j] = run[j - 1] + (leg_zero[j] ? 0 : 1);
    const int runs = run[k] + 1;
    std::vector<Anchor> pin(runs);  // per run
    std::vector<int> var(runs, -1);  // per free run: its unknown's index
    for (int j = 0; j <= k; ++j) {
      const int c = run[j];
      if (j == 0) pin[c] = {Anchor::source};
      else if (j == k && pin[c].kind == Anchor::free) pin[c] = {Anchor::destination};
      else if (j < k && pend_zero[j] && pin[c].kind == Anchor::free) pin[c] = {Anchor::robot_start, j};
    }
    int free_points = 0;
    for (int c = 0; c < runs; ++c)
      if (pin[c].kind == Anchor::free) var[c] = free_points++;
    LD lmax = *std::max_element(r.lambda.begin(), r.lambda.end());
    std::vector<int> A, slot(k, -1);
    for (int i = 0; i < k; ++i)
      if (r.lambda[i] > Barrier_tolerances::inactive_weight * lmax) slot[i] = static_cast<int>(A.size()), A.push_back(i);
    const int nA = static_cast<int>(A.size()), n = 2 * free_points + nA + 1;
    Vec u(n);
    for (int j = 1; j < k; ++j)
      if (var[run[j]] >= 0) u(2 * var[run[j]]) = bx(j), u(2 * var[run[j]] + 1) = by(j);
    for (int a = 0; a < nA; ++a) u(2 * free_points + a) = r.lambda[A[a]];
    u(n - 1) = r.value;

    auto px = [&](const Vec& v, int j) {
      const int c = run[j];
      if (var[c] >= 0) return v(2 * var[c]);
      return pinned_x(pin[c]);
    };
    auto py = [&](const Vec& v, int j) {
      const int c = run[j];
      if (var[c] >= 0) return v(2 * var[c] + 1);
      return pinned_y(pin[c]);
    };
    struct Leg { LD nx = 0, ny = 0, len = 0; };
    std::vector<Leg> ch(k + 1), pe(k);
    auto weight = [&](const Vec& v, int i) { return slot[i] < 0 ? LD(0) : v(2 * free_points + slot[i]); };
    auto Lambda = [&](const Vec& v, int j) {  // sum of lambda_i, i < j
      LD s = 0;
      for (int i = 0; i < j && i < k; ++i) s += weight(v, i);
      return s;
    };
    auto geometry = [&](const Vec& v) {
      for (int j = 1; j <= k; ++j) {
        LD zx = px(v, j) - px(v, j - 1), zy = py(v, j) - py(v, j - 1), l = std::hypot(zx, zy);
        ch[j] = {l > 0 ? zx / l : 0, l > 0 ? zy / l : 0, l};
      }
      for (int m = 1; m < k; ++m) {
        LD zx = px(v, m) - qx_[m], zy = py(v, m) - qy_[m], l = std::hypot(zx, zy);
        pe[m] = {l > 0 ? zx / l : 0, l > 0 ? zy / l : 0, l};
      }
    };
    auto residual = [&](const Vec& v, Vec& F) {
      geometry(v);
      F.setZero(n);
      for (int j = 1; j < k; ++j) {  // free runs: a = first point, b = last
        int c = run[j];
        if (var[c] < 0 || run[j - 1] == c) continue;
        int a = j, b = j;
        while (b + 1 < k && run[b + 1] == c) ++b;
        LD gx = 0, gy = 0;
        for (int m = a; m <= b; ++m) {
          if (pe[m].len < tau && slot[m] >= 0) return false;
          gx += weight(v, m) / w_[m] * pe[m].nx;
          gy += weight(v, m) / w_[m] * pe[m].ny;
        }
        if (ch[a].len < tau || ch[b + 1].len < tau) return false;
        LD in = Lambda(v, a) / e_[a - 1], out = Lambda(v, b + 1) / e_[b];
        F(2 * var[c]) = gx + in * ch[a].nx - out * ch[b + 1].nx;
        F(2 * var[c] + 1) = gy + in * ch[a].ny - out * ch[b + 1].ny;
      }
      for (int a = 0; a < nA; ++a) {
        int i = A[a];
        LD f = i == 0 ? c0_ : pe[i].len / w_[i];
        for (int j = i + 1; j <= k; ++j) f += ch[j].len / e_[j - 1];
        F(2 * free_points + a) = f - v(n - 1);
      }
      LD sum = -1;
      for (int a = 0; a < nA; ++a) sum += v(2 * free_points + a);
      F(n - 1) = sum;
      return true;
    };
    Vec F(n), Fp(n), Fm(n);
    Mat J(n, n);
    auto jacobian = [&] {  // central differences: F is smooth where no leg is ~0
      for (int c = 0; c < n; ++c) {
        LD h = Barrier_tolerances::difference_step * std::max<LD>(1, std::abs(u(c)));
        Vec up = u, um = u;
        up(c) += h;
        um(c) -= h;
        if (!residual(up, Fp) || !residual(um, Fm)) return false;
        J.col(c) = (Fp - Fm) / (2 * h);
      }
      return true;
    };
    if (!residual(u, F)) return false;
    for (int it = 0; it < 30 && F.norm() > Barrier_tolerances::kkt_converged; ++it) {
      if (!jacobian()) return false;
      // Minimum-norm steps: weights of pieces that coincide on a collapsed
      // structure are not unique (any split is a valid dual).
      Vec next = u - Eigen::CompleteOrthogonalDecomposition<Mat>(J).solve(F);
      Vec Fn(n);
      if (!residual(next, Fn) || !(Fn.norm() < F.norm())) break;
      u = next;
      F = Fn;
    }
    residual(u, F);
    if (!(F.norm() <= Barrier_tolerances::polish_accepted)) return false;
    for (int q = 0; q < nA; ++q)
      if (!(u(2 * free_points + q) > 0)) return false;
    if (sys) {
      if (!jacobian()) return false;
      *sys = Kkt_system{run, pin, var, A, slot, leg_zero, pend_zero, free_points, nA, n, u, J};
    }
    geometry(u);
    for (int j = 1; j < k; ++j) {
      r.mx[j - 1] = px(u, j);
      r.my[j - 1] = py(u, j);
      r.anchor[j - 1] = var[run[j]] >= 0 ? Anchor{} : pin[run[j]];
    }
    for (int i = 0; i < k; ++i) r.lambda[i] = weight(u, i);
    std::vector<char> known(k + 1, 0);
    for (int j = 1; j <= k; ++j) {
      LD s = Lambda(u, j) / e_[j - 1];
      known[j] = !leg_zero[j];
      r.yx[j - 1] = known[j] ? s * ch[j].nx : 0;
      r.yy[j - 1] = known[j] ? s * ch[j].ny : 0;
    }
    for (int m = 1; m < k; ++m)  // forward: y_{m+1} = y_m + u_m
      if (!known[m + 1] && known[m] && !pend_zero[m]) {
        r.yx[m] = r.yx[m - 1] + r.lambda[m] / w_[m] * pe[m].nx;
        r.yy[m] = r.yy[m - 1] + r.lambda[m] / w_[m] * pe[m].ny;
        known[m + 1] = 1;
      }
    for (int m = k - 1; m >= 1; --m)  // backward: y_m = y_{m+1} - u_m
      if (!known[m] && known[m + 1] && !pend_zero[m]) {
        r.yx[m - 1] = r.yx[m] - r.lambda[m] / w_[m] * pe[m].nx;
        r.yy[m - 1] = r.yy[m] - r.lambda[m] / w_[m] * pe[m].ny;
        known[m] = 1;
      }
    // Duals still open (collapsed legs between collapsed pendants): find
    // values in the intersection of their balls by alternating projections
    //   |y_j| <= Lambda_j/e_j,  |y_{m+1} - y_m - c_m| <= rho_m,
    // c_m = lambda_m/w_m n'_m, rho_m = 0 on pendant legs of positive length,
    // c_m = 0, rho_m = lambda_m/w_m on collapsed ones.
    std::vector<char> open(k + 1, 0);
    bool any = false;
    for (int j = 1; j <= k; ++j) any = any || (open[j] = !known[j]);
    for (int sweep = 0; any && sweep < 400; ++sweep) {
      for (int j = 1; j <= k; ++j)
        if (open[j]) {
          LD rad = Lambda(u, j) / e_[j - 1], len = std::hypot(r.yx[j - 1], r.yy[j - 1]);
          if (len > rad) r.yx[j - 1] *= rad / len, r.yy[j - 1] *= rad / len;
        }
      for (int m = 1; m < k; ++m) {
        if (!open[m] && !open[m + 1]) continue;
        LD rho = pend_zero[m] ? r.lambda[m] / w_[m] : 0;
        LD cx = pend_zero[m] ? 0 : r.lambda[m] / w_[m] * pe[m].nx;
        LD cy = pend_zero[m] ? 0 : r.lambda[m] / w_[m] * pe[m].ny;
        LD dx = r.yx[m] - r.yx[m - 1] - cx, dy = r.yy[m] - r.yy[m - 1] - cy;
        LD len = std::hypot(dx, dy);
        if (len <= rho) continue;
        LD ex = (len - rho) / len * dx, ey = (len - rho) / len * dy;
        LD share = open[m] && open[m + 1] ? LD(0.5) : LD(1);
        if (open[m + 1]) r.yx[m] -= share * ex, r.yy[m] -= share * ey;
        if (open[m]) r.yx[m - 1] += share * ex, r.yy[m - 1] += share * ey;
      }
    }
    r.value = u(n - 1);
    return true;
  }

 private:
  using Vec = Eigen::Matrix<LD, Eigen::Dynamic, 1>;
  using Mat = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
  struct Cone {
    int d, plus, minus;  // z = x[plus..] - x[minus..] + (cx, cy)
    LD cx, cy;
  };
  // The weights that make the points of `a` stationary: least squares over
  // the pieces active there (f_i within collapsed_leg of the largest) of
  //   lambda_j/w_j n'_j + Lambda_j/e_j n_j - Lambda_{j+1}/e_{j+1} n_{j+1} = 0
  // at every handover point whose legs have positive length, and sum = 1.
  // Kept only when every weight comes out positive.
  template <class Px, class Py>
  void refit_weights(Barrier_solution& a, const Px& px, const Py& py) const {
    const LD tau = Barrier_tolerances::collapsed_leg;
    struct Leg { LD nx, ny, len; };
    auto leg = [](LD zx, LD zy) {
      const LD l = std::hypot(zx, zy);
      return Leg{l > 0 ? zx / l : 0, l > 0 ? zy / l : 0, l};
    };
    std::vector<Leg> ch(k_ + 1), pe(k_);
    for (int j = 1; j <= k_; ++j) ch[j] = leg(px(j) - px(j - 1), py(j) - py(j - 1));
    for (int i = 0; i < k_; ++i) pe[i] = leg(px(i) - qx_[i], py(i) - qy_[i]);
    std::vector<LD> f(k_);
    LD fmax = -std::numeric_limits<LD>::infinity();
    for (int i = 0; i < k_; ++i) {
      f[i] = (i == 0 && !s_free_ ? c0_ : pe[i].len / w_[i]);
      for (int j = i + 1; j <= k_; ++j) f[i] += ch[j].len / e_[j - 1];
      fmax = std::max(fmax, f[i]);
    }
    std::vector<int> col(k_, -1);
    int nA = 0;
    for (int i = 0; i < k_; ++i)
      if (f[i] >= fmax - tau * std::max<LD>(1, fmax)) col[i] = nA++;
    Mat A = Mat::Zero(2 * (k_ - 1) + 1, nA);
    int row = 0;
    for (int j = 1; j < k_; ++j) {
      if (ch[j].len < tau || ch[j + 1].len < tau || pe[j].len < tau) continue;
      for (int i = 0; i < k_; ++i) {
        if (col[i] < 0) continue;
        LD cx = 0, cy = 0;
        if (i == j) cx += pe[j].nx / w_[j], cy += pe[j].ny / w_[j];
        if (i < j) cx += ch[j].nx / e_[j - 1], cy += ch[j].ny / e_[j - 1];
        if (i <= j) cx -= ch[j + 1].nx / e_[j], cy -= ch[j + 1].ny / e_[j];
        A(row, col[i]) = cx;
        A(row + 1, col[i]) = cy;
      }
      row += 2;
    }
    for (int i = 0; i < k_; ++i)
      if (col[i] >= 0) A(row, col[i]) = 1;
    Vec b = Vec::Zero(row + 1);
    b(row) = 1;
    const Vec lam = Eigen::CompleteOrthogonalDecomposition<Mat>(A.topRows(row + 1)).solve(b);
    for (int c = 0; c < nA; ++c)
      if (!(lam(c) > 0)) return;
    for (int i = 0; i < k_; ++i) a.lambda[i] = col[i] < 0 ? LD(0) : lam(col[i]);
  }

  // A fixed endpoint in the frame: S is the origin, D is (Dx, Dy).
  LD fixed_x(int j) const { return j == 0 ? LD(0) : Dx_; }
  LD fixed_y(int j) const { return j == 0 ? LD(0) : Dy_; }
  static std::array<LD, 2> mean_ld(const internal::Region& r, const Point_2& origin) {
    const Point_2 m = internal::vertex_mean(r);
    return {to_ld(m.x - origin.x), to_ld(m.y - origin.y)};
  }

  LD slack_row(int i, const Vec& x) const { return B_.row(i).dot(x) - g0_(i); }
  void z(const Cone& c, const Vec& x, LD& zx, LD& zy) const {
    zx = c.cx;
    zy = c.cy;
    if (c.plus >= 0) zx += x(c.plus), zy += x(c.plus + 1);
    if (c.minus >= 0) zx -= x(c.minus), zy -= x(c.minus + 1);
  }
  // The barrier value, +inf outside the domain.
  LD phi(const Vec& x, LD s) const {
    LD v = s * x(N_ - 1);
    for (int i = 0; i < rows_; ++i) {
      LD g = slack_row(i, x);
      if (!(g > 0)) return std::numeric_limits<LD>::infinity();
      v -= std::log(g);
    }
    for (const Cone& c : cones_) {
      LD zx, zy;
      z(c, x, zx, zy);
      LD d = x(c.d), psi = d * d - zx * zx - zy * zy;
      if (!(d > 0) || !(psi > 0)) return std::numeric_limits<LD>::infinity();
      v -= std::log(psi);
    }
    return v;
  }
  // Damped Newton to the central point of parameter s.
  void center(Vec& x, LD s) const {
    for (int it = 0; it < 80; ++it) {
      Vec g = Vec::Zero(N_);
      Mat H = Mat::Zero(N_, N_);
      g(N_ - 1) = s;
      Vec inv(rows_);
      for (int i = 0; i < rows_; ++i) inv(i) = 1 / slack_row(i, x);
      g -= B_.transpose() * inv;
      H += B_.transpose() * inv.array().square().matrix().asDiagonal() * B_;
      for (const Cone& c : cones_) {
        LD zx, zy;
        z(c, x, zx, zy);
        LD d = x(c.d), psi = d * d - zx * zx - zy * zy;
        // grad psi: d -> 2d, plus -> -2z, minus -> +2z; hess psi: 2 on d, -2 I (plus, minus)
        Vec gp = Vec::Zero(N_);
        gp(c.d) = 2 * d;
        if (c.plus >= 0) gp(c.plus) = -2 * zx, gp(c.plus + 1) = -2 * zy;
        if (c.minus >= 0) gp(c.minus) = 2 * zx, gp(c.minus + 1) = 2 * zy;
        g -= gp / psi;
        H += gp * gp.transpose() / (psi * psi);
        H(c.d, c.d) -= 2 / psi;
        for (int a : {c.plus, c.minus})
          if (a >= 0) H(a, a) += 2 / psi, H(a + 1, a + 1) += 2 / psi;
        if (c.plus >= 0 && c.minus >= 0) {
          H(c.plus, c.minus) -= 2 / psi, H(c.minus, c.plus) -= 2 / psi;
          H(c.plus + 1, c.minus + 1) -= 2 / psi, H(c.minus + 1, c.plus + 1) -= 2 / psi;
        }
      }
      Vec step = H.ldlt().solve(-g);
      LD decrement = -g.dot(step);
      if (!std::isfinite(static_cast<double>(decrement)) || decrement < Barrier_tolerances::newton_decrement_tiny)
        return;
      LD f0 = phi(x, s), a = 1;
      while (a > Barrier_tolerances::line_search_min_step) {
        LD f1 = phi(x + a * step, s);
        if (f1 <= f0 - 0.25L * a * decrement) break;
        a /= 2;
      }
      if (a <= Barrier_tolerances::line_search_min_step) return;
      x += a * step;
      if (decrement < Barrier_tolerances::newton_decrement_done) return;
    }
  }

  // The frame coordinates of a pinned point (S is the origin).
  LD pinned_x(const Anchor& a) const {
    return a.kind == Anchor::source ? LD(0) : a.kind == Anchor::destination ? Dx_ : qx_[a.robot];
  }
  LD pinned_y(const Anchor& a) const {
    return a.kind == Anchor::source ? LD(0) : a.kind == Anchor::destination ? Dy_ : qy_[a.robot];
  }

  int k_, N_ = 0, rows_ = 0;
  bool s_free_, d_free_;
  std::vector<int> pos_, dp_, dc_;  // variable indices (-1: fixed or absent)
  int first_leg_cone_ = 0;           // cones_: pendants first, then legs 1..k
  std::vector<LD> qx_, qy_, w_, e_;
  LD Dx_, Dy_, c0_;
  std::array<LD, 2> start_S_{0, 0}, start_D_{0, 0};
  Mat B_;
  Vec g0_;
  std::vector<Cone> cones_;
};

// ---- the certificate ---------------------------------------------------------

// The least value of <g, V> over the vertices V of a region: the least over
// the closed polygon, since a linear function is least at a vertex.
Rational least_over(const internal::Region& r, const Rational& gx, const Rational& gy) {
  Rational best = gx * r[0].x + gy * r[0].y;
  for (const Point_2& p : r) best = std::min(best, Rational(gx * p.x + gy * p.y));
  return best;
}

// The exact lower bound of the header comment from the barrier's dual. With
// a source region the pendant leg p_1 -> S' is bounded by Cauchy–Schwarz too
// (|u_0| <= lambda_0/w_1) and the terms in S' and D', linear, by their least
// over the region (docs/math.md §4.4).
// The bound from any weights lambda >= 0 and chain-leg duals y (u_0 with a
// source region), square roots enclosed at `prec` bits.
Rational dual_bound(const Chain_data& c, std::vector<Rational> lambda, const std::vector<Rational>& yx,
                    const std::vector<Rational>& yy, const Rational& u0x, const Rational& u0y, mpfr_prec_t prec) {
  const std::size_t k = c.k();
  if (std::all_of(lambda.begin(), lambda.end(), [](const Rational& l) { return l == 0; }))
    lambda[0] = 1;  // keeps sum lambda > 0
  // L: every term but lambda_0 |p_1 S| / w_1 (fixed S), in the frame of S.
  Rational L = c.Dreg.empty() ? Rational(yx[k - 1] * (c.D.x - c.S.x) + yy[k - 1] * (c.D.y - c.S.y))
                              : least_over(c.Dreg, yx[k - 1], yy[k - 1]) - (yx[k - 1] * c.S.x + yy[k - 1] * c.S.y);
  for (std::size_t i = 1; i < k; ++i) {
    Rational ux = yx[i] - yx[i - 1], uy = yy[i] - yy[i - 1];  // u_i = y_{i+1} - y_i
    L -= ux * (c.q[i].x - c.S.x) + uy * (c.q[i].y - c.S.y);
    Rational need = c.w[i] * sqrt_bound(ux * ux + uy * uy, true, prec);
    if (lambda[i] < need) lambda[i] = need;
  }
  if (!c.Sreg.empty()) {  // <u_0 - y_1, S'> - <u_0, p_1>, least over the region
    const Rational &ux = u0x, &uy = u0y;
    const Rational gx = ux - yx[0], gy = uy - yy[0];
    L += least_over(c.Sreg, gx, gy) - (gx * c.S.x + gy * c.S.y) - (ux * (c.q[0].x - c.S.x) + uy * (c.q[0].y - c.S.y));
    Rational need = c.w[0] * sqrt_bound(ux * ux + uy * uy, true, prec);
    if (lambda[0] < need) lambda[0] = need;
  }
  Rational Lambda = 0;
  for (std::size_t j = 1; j <= k; ++j) {  // leg j: Lambda_j = lambda_0 + ... + lambda_{j-1}
    Lambda += lambda[j - 1];
    Rational need = c.e[j - 1] * sqrt_bound(yx[j - 1] * yx[j - 1] + yy[j - 1] * yy[j - 1], true, prec);
    if (Lambda < need) {
      lambda[j - 1] += need - Lambda;
      Lambda = need;
    }
  }
  if (!c.Sreg.empty()) return L / Lambda;
  Rational c0 = sqrt_bound(squared_distance(c.q[0], c.S), false, prec) / c.w[0];
  return (lambda[0] * c0 + L) / Lambda;
}

Rational certified_lower_bound(const Chain_data& c, const Barrier_solution& b) {
  const std::size_t k = c.k();
  auto finite = [](LD v) { return std::isfinite(static_cast<double>(v)); };
  auto rational = [&](LD v, bool ok) { return ok ? exact_of(v) : Rational(0); };
  std::vector<Rational> lambda(k), yx(k), yy(k);
  for (std::size_t i = 0; i < k; ++i) {
    lambda[i] = finite(b.lambda[i]) && b.lambda[i] > 0 ? exact_of(b.lambda[i]) : Rational(0);
    bool ok = finite(b.yx[i]) && finite(b.yy[i]);
    yx[i] = rational(b.yx[i], ok);
    yy[i] = rational(b.yy[i], ok);
  }
  const bool ok = finite(b.u0x) && finite(b.u0y);
  return dual_bound(c, std::move(lambda), yx, yy, rational(b.u0x, ok), rational(b.u0y, ok), kPrec);
}

// ---- the refinement in higher precision --------------------------------------

// A chain's solution refined in MPFR: the points (frame) and duals, exactly.
struct Mp_solution {
  std::vector<Point_2> M;
  std::vector<Rational> lambda, yx, yy;
};

// Newton's method on the KKT system `sys` of the chain `c` (the frame of
// the barrier: S at the origin, no regions), from its long-double solution,
// with every residual in `prec`-bit MPFR and the long-double Jacobian: each
// step gains what that Jacobian's accuracy allows (about ten digits), until
// the residual reaches the precision. `ld`: the long-double polish's
// solution, whose duals stand in where the refined points do not determine
// them (collapsed legs). No proof: the certificate checks what it gets.
std::optional<Mp_solution> polish_mp(const Chain_data& c, const Kkt_system& sys, const Barrier_solution& ld,
                                     mpfr_prec_t prec) {
  using internal::Mp;
  const internal::Mp_precision scope(prec);
  const int k = static_cast<int>(c.k()), n = sys.n, fp = sys.free_points;
  const Mp zero;
  std::vector<Mp> qx, qy, w, e;
  for (int j = 0; j < k; ++j) {
    qx.emplace_back(c.q[j].x), qy.emplace_back(c.q[j].y);
    w.emplace_back(c.w[j]), e.emplace_back(c.e[j]);
  }
  const Mp Dx(c.D.x), Dy(c.D.y), c0 = hypot(qx[0], qy[0]) / w[0];
  auto pinned = [&](const Anchor& a, bool y) -> const Mp& {
    if (a.kind == Anchor::source) return zero;
    if (a.kind == Anchor::destination) return y ? Dy : Dx;
    return y ? qy[a.robot] : qx[a.robot];
  };
  auto coord = [&](const std::vector<Mp>& u, int j, bool y) -> const Mp& {
    const int r = sys.run[j];
    return sys.var[r] >= 0 ? u[2 * sys.var[r] + y] : pinned(sys.pin[r], y);
  };
  auto weight = [&](const std::vector<Mp>& u, int i) { return sys.slot[i] < 0 ? zero : u[2 * fp + sys.slot[i]]; };
  struct Leg { Mp nx, ny, len; };
  std::vector<Leg> ch(k + 1), pe(k);
  auto geometry = [&](const std::vector<Mp>& u) {
    auto leg = [](Mp zx, Mp zy, Leg& l) {
      l.len = hypot(zx, zy);
      if (l.len.sign() <= 0) return false;
      l.nx = zx / l.len, l.ny = zy / l.len;
      return true;
    };
    bool ok = true;
    for (int j = 1; j <= k; ++j)
      if (!leg(coord(u, j, false) - coord(u, j - 1, false), coord(u, j, true) - coord(u, j - 1, true), ch[j]))
        ok = ok && sys.leg_zero[j];
    for (int m = 1; m < k; ++m)
      if (!leg(coord(u, m, false) - qx[m], coord(u, m, true) - qy[m], pe[m])) ok = ok && sys.pend_zero[m];
    return ok;
  };
  // The residual of Chain_barrier::polish, in MPFR; false where a leg it
  // divides by has length 0.
  auto residual = [&](const std::vector<Mp>& u, std::vector<Mp>& F) {
    if (!geometry(u)) return false;
    F.assign(n, Mp());
    for (int j = 1; j < k; ++j) {
      const int r = sys.run[j];
      if (sys.var[r] < 0 || sys.run[j - 1] == r) continue;
      int b = j;
      while (b + 1 < k && sys.run[b + 1] == r) ++b;
      Mp gx, gy, in, out;
      for (int m = j; m <= b; ++m) {
        if (sys.slot[m] < 0) continue;
        if (sys.pend_zero[m] || ch[j].len.sign() <= 0 || ch[b + 1].len.sign() <= 0) return false;
        gx += weight(u, m) / w[m] * pe[m].nx;
        gy += weight(u, m) / w[m] * pe[m].ny;
      }
      for (int i = 0; i < j; ++i) in += weight(u, i);
      for (int i = 0; i <= b; ++i) out += weight(u, i);
      in = in / e[j - 1], out = out / e[b];
      F[2 * sys.var[r]] = gx + in * ch[j].nx - out * ch[b + 1].nx;
      F[2 * sys.var[r] + 1] = gy + in * ch[j].ny - out * ch[b + 1].ny;
    }
    for (int a = 0; a < sys.nA; ++a) {
      const int i = sys.A[a];
      Mp f = i == 0 ? c0 : pe[i].len / w[i];
      for (int j = i + 1; j <= k; ++j) f += ch[j].len / e[j - 1];
      F[2 * fp + a] = f - u[n - 1];
    }
    Mp sum(-1.0L);
    for (int a = 0; a < sys.nA; ++a) sum += u[2 * fp + a];
    F[n - 1] = sum;
    return true;
  };
  auto norm = [](const std::vector<Mp>& F) {
    LD s = 0;
    for (const Mp& f : F) s += f.ld() * f.ld();
    return std::sqrt(s);
  };
  using Vec = Eigen::Matrix<LD, Eigen::Dynamic, 1>;
  using Mat = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::CompleteOrthogonalDecomposition<Mat> J(sys.J);
  std::vector<Mp> u, F, next, Fn;
  for (int i = 0; i < n; ++i) u.emplace_back(sys.u(i));
  if (!residual(u, F)) return std::nullopt;
  LD r = norm(F);
  const LD target = std::ldexp(LD(1), -static_cast<int>(prec) + 4);
  for (int it = 0; it < 8 + static_cast<int>(prec) / 8 && r > target; ++it) {
    Vec f(n);
    for (int i = 0; i < n; ++i) f(i) = F[i].ld();
    const Vec d = J.solve(f);
    if (!d.allFinite()) break;
    next = u;
    for (int i = 0; i < n; ++i) next[i] -= Mp(d(i));
    if (!residual(next, Fn)) break;
    const LD rn = norm(Fn);
    if (!(rn < r)) break;
    std::swap(u, next), std::swap(F, Fn), r = rn;
  }
  if (!(r <= target * 1024) || !geometry(u)) return std::nullopt;
  Mp_solution s;
  for (int a = 0; a < sys.nA; ++a)
    if (u[2 * fp + a].sign() <= 0) return std::nullopt;
  for (int j = 1; j < k; ++j) {
    const int rj = sys.run[j];
    if (sys.var[rj] >= 0) {
      s.M.push_back({u[2 * sys.var[rj]].exact(), u[2 * sys.var[rj] + 1].exact()});
    } else {
      const Anchor& a = sys.pin[rj];
      s.M.push_back(a.kind == Anchor::source ? c.S : a.kind == Anchor::destination ? c.D : c.q[a.robot]);
    }
  }
  for (int i = 0; i < k; ++i) s.lambda.push_back(weight(u, i).exact());
  // The duals as Chain_barrier::polish makes them: y_j = Lambda_j/e_j n_j on
  // legs of positive length, then through u_m = y_{m+1} - y_m = lambda_m/w_m
  // n'_m forwards and backwards where the pendant leg has positive length;
  // the long-double polish's duals where still open (the certificate
  // repairs what they miss).
  std::vector<Mp> yx(k + 1), yy(k + 1);
  std::vector<char> known(k + 1, 0);
  Mp Lambda;
  for (int j = 1; j <= k; ++j) {
    Lambda += weight(u, j - 1);
    known[j] = !sys.leg_zero[j];
    if (known[j]) {
      const Mp sj = Lambda / e[j - 1];
      yx[j] = sj * ch[j].nx, yy[j] = sj * ch[j].ny;
    }
  }
  for (int m = 1; m < k; ++m)
    if (!known[m + 1] && known[m] && !sys.pend_zero[m]) {
      const Mp c = weight(u, m) / w[m];
      yx[m + 1] = yx[m] + c * pe[m].nx, yy[m + 1] = yy[m] + c * pe[m].ny;
      known[m + 1] = 1;
    }
  for (int m = k - 1; m >= 1; --m)
    if (!known[m] && known[m + 1] && !sys.pend_zero[m]) {
      const Mp c = weight(u, m) / w[m];
      yx[m] = yx[m + 1] - c * pe[m].nx, yy[m] = yy[m + 1] - c * pe[m].ny;
      known[m] = 1;
    }
  for (int j = 1; j <= k; ++j) {
    if (known[j]) {
      s.yx.push_back(yx[j].exact()), s.yy.push_back(yy[j].exact());
      continue;
    }
    const bool ok = std::isfinite(static_cast<double>(ld.yx[j - 1])) && std::isfinite(static_cast<double>(ld.yy[j - 1]));
    s.yx.push_back(ok ? exact_of(ld.yx[j - 1]) : Rational(0)), s.yy.push_back(ok ? exact_of(ld.yy[j - 1]) : Rational(0));
  }
  return s;
}

Chain_data make_chain_data(const Instance& in, const std::vector<std::size_t>& chain,
                           const Rational& last_leg_speed) {
  if (chain.empty()) throw Input_error("chain: at least one robot");
  if (!in.obstacles.empty()) throw Unsupported_error("chain: takes no obstacles (solve_with_obstacles() does)");
  Chain_data c;
  c.S = in.source;
  c.D = in.destination;
  for (const auto& [from, to, name] : {std::tuple{&in.source_region, &c.Sreg, "source"},
                                       std::tuple{&in.destination_region, &c.Dreg, "destination"}}) {
    if (from->empty()) continue;
    *to = internal::counterclockwise(*from);
    if (!internal::is_convex(*to))
      throw Unsupported_error(std::string("chain: the ") + name +
                              " region is not convex (solve_exact and solve take it in convex pieces)");
  }
  for (std::size_t j = 0; j < chain.size(); ++j) {
    if (chain[j] >= in.robots.size())
      throw Input_error("chain[" + std::to_string(j) + "]: no robot " + std::to_string(chain[j]));
    const Robot& r = in.robots[chain[j]];
    if (j > 0 && !(c.w.back() < r.speed))
      throw Input_error("chain: speeds must increase strictly (docs/math.md §1)");
    c.q.push_back(r.position);
    c.w.push_back(r.speed);
  }
  c.e = c.w;
  if (last_leg_speed != 0) {
    if (last_leg_speed < c.w.back())
      throw Input_error("chain: last_leg_speed below the last robot's speed");
    c.e.back() = last_leg_speed;
  }
  return c;
}

// Frame: translate S to the origin and scale lengths by l and speeds by vs
// (exact rationals), so the floating-point solve sees O(1) data at any
// magnitude; times scale by l/vs.
struct Frame {
  Point_2 S;
  Rational l = 1, vs = 1;
  Point_2 to_local(const Point_2& p) const { return {(p.x - S.x) / l, (p.y - S.y) / l}; }
  Point_2 to_global(const Point_2& p) const { return {S.x + l * p.x, S.y + l * p.y}; }
};

// The floating-point point (x, y) as an exact point of the closed convex
// region: itself when it is inside (the barrier keeps it strictly inside, up
// to rounding), else pulled towards the vertex mean (strictly inside) until
// it is.
Point_2 inside(const internal::Region& r, LD x, LD y) {
  const Point_2 c = internal::vertex_mean(r);
  if (!std::isfinite(static_cast<double>(x)) || !std::isfinite(static_cast<double>(y))) return c;
  const Point_2 p{exact_of(x), exact_of(y)};
  for (int e = 60; e >= 1; e -= 10) {
    const Rational t = 1 - Rational(1) / (Rational(mpz_class(1) << e));
    const Point_2 q{c.x + t * (p.x - c.x), c.y + t * (p.y - c.y)};
    if (e == 60 && internal::contains(r, p)) return p;
    if (internal::contains(r, q)) return q;
  }
  return c;
}

// The edges a region's barrier starts with: all of a region of at most 16
// vertices, else those at its extreme vertices in eight directions.
std::vector<char> initial_edges(const internal::Region& r) {
  const std::size_t n = r.size();
  std::vector<char> use(n, n <= 16);
  if (n <= 16) return use;
  for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (dx * r[i].x + dy * r[i].y > dx * r[best].x + dy * r[best].y) best = i;
    use[best] = use[(best + n - 1) % n] = 1;
  }
  return use;
}

// Adds to `use` the (up to four) edges of the region that the point (x, y)
// violates most, in long double; whether it added any.
bool add_violated(const internal::Region& r, std::vector<char>& use, LD x, LD y) {
  std::vector<std::pair<LD, std::size_t>> bad;
  for (std::size_t a = 0; a < r.size(); ++a) {
    if (use[a]) continue;
    const Point_2 &p = r[a], &q = r[(a + 1) % r.size()];
    LD nx = -to_ld(q.y - p.y), ny = to_ld(q.x - p.x), len = std::hypot(nx, ny);
    const LD slack = (nx * (x - to_ld(p.x)) + ny * (y - to_ld(p.y))) / len;
    if (!(slack > 0)) bad.push_back({slack, a});
  }
  std::sort(bad.begin(), bad.end());
  for (std::size_t i = 0; i < bad.size() && i < 4; ++i) use[bad[i].second] = 1;
  return !bad.empty();
}

// The boundary point of a convex region that a barrier point near it stands
// for: a vertex within `tol`, else the foot on an edge within `tol` (exact:
// on the closed region), else the point itself. The barrier keeps its points
// strictly inside, while optima of a region often lie on its boundary; the
// snapped schedule is kept only when its certified time is smaller.
Point_2 snapped(const internal::Region& r, const Point_2& p, const Rational& tol) {
  const Rational tol2 = tol * tol;
  for (const Point_2& v : r)
    if (squared_distance(p, v) <= tol2) return v;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point_2 &a = r[i], &b = r[(i + 1) % r.size()];
    const Rational dx = b.x - a.x, dy = b.y - a.y;
    const Rational t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
    if (t <= 0 || t >= 1) continue;
    const Point_2 foot{a.x + t * dx, a.y + t * dy};
    if (squared_distance(p, foot) <= tol2) return foot;
  }
  return p;
}

// The frame chain (S at the origin) in doubles, for the banded barrier.
internal::Chain_frame chain_frame(const Chain_data& c) {
  internal::Chain_frame f;
  for (std::size_t j = 0; j < c.k(); ++j) {
    f.qx.push_back(internal::to_double(c.q[j].x));
    f.qy.push_back(internal::to_double(c.q[j].y));
    f.w.push_back(internal::to_double(c.w[j]));
    f.e.push_back(internal::to_double(c.e[j]));
  }
  f.Dx = internal::to_double(c.D.x);
  f.Dy = internal::to_double(c.D.y);
  return f;
}

// The banded barrier's central point as the dense barrier's solution (the
// polish and the certificate take either).
Barrier_solution solution_of(const internal::Chain_central_point& cp) {
  Barrier_solution b;
  b.mx.assign(cp.mx.begin(), cp.mx.end());
  b.my.assign(cp.my.begin(), cp.my.end());
  b.lambda.assign(cp.lambda.begin(), cp.lambda.end());
  b.yx.assign(cp.yx.begin(), cp.yx.end());
  b.yy.assign(cp.yy.begin(), cp.yy.end());
  b.anchor.assign(cp.mx.size(), Anchor{});
  b.value = cp.value;
  return b;
}

// `prec` > 0: also refine the polished solution in `prec`-bit MPFR and
// certify it at that precision (relative gap about 2^-prec where the polish
// applies: no regions, a nondegenerate KKT system).
Chain_bound solve_chain_data(const Chain_data& g, const std::vector<std::size_t>& chain, mpfr_prec_t prec = 0) {
  const std::size_t k = g.k();
  const bool regions = !g.Sreg.empty() || !g.Dreg.empty();
  Chain_bound r;
  r.chain = chain;
  r.source = g.S;
  r.destination = g.D;
  if (k == 1 && !regions) {  // no variable: T = (|p S| + |S D|) / e_1
    const mpfr_prec_t p = std::max(kPrec, prec + 64);
    r.lower = (sqrt_bound(squared_distance(g.q[0], g.S), false, p) +
               sqrt_bound(squared_distance(g.S, g.D), false, p)) / g.e[0];
    r.upper = (sqrt_bound(squared_distance(g.q[0], g.S), true, p) +
               sqrt_bound(squared_distance(g.S, g.D), true, p)) / g.e[0];
    r.value = to_nearest_double(r.upper);
    return r;
  }
  Frame f;
  f.S = g.S;
  Rational l = 0;
  auto widen = [&](const Point_2& p) {
    for (Rational d : {p.x - g.S.x, p.y - g.S.y}) l = std::max(l, Rational(abs(d)));
  };
  widen(g.D);
  for (const Point_2& p : g.q) widen(p);
  for (const internal::Region* reg : {&g.Sreg, &g.Dreg})
    for (const Point_2& p : *reg) widen(p);
  if (l == 0) {  // everyone at S = D
    r.points.assign(k - 1, g.S);
    return r;
  }
  f.l = l;
  f.vs = *std::max_element(g.e.begin(), g.e.end());
  Chain_data local;
  local.S = {0, 0};
  local.D = f.to_local(g.D);
  for (const Point_2& p : g.q) local.q.push_back(f.to_local(p));
  for (const Rational& v : g.w) local.w.push_back(v / f.vs);
  for (const Rational& v : g.e) local.e.push_back(v / f.vs);
  for (const Point_2& p : g.Sreg) local.Sreg.push_back(f.to_local(p));
  for (const Point_2& p : g.Dreg) local.Dreg.push_back(f.to_local(p));

  // Regions of many vertices: cutting planes. The barrier starts with the
  // edges at the extreme vertices in eight directions (a convex superset of
  // the region) and adds the edges its point violates until it violates
  // none; the certificate and the schedule use the whole region either way.
  std::vector<char> s_use = initial_edges(local.Sreg), d_use = initial_edges(local.Dreg);
  std::optional<Chain_barrier> relaxed;
  Barrier_solution b;
  bool banded = false;
  // The banded barrier in double, the dense one if it breaks down. Not the
  // filter's Newton finish (chain_optimum): from the barrier's own point
  // the polish finds collapsed structures, and exact optima, more often.
  if (!regions) {
    relaxed.emplace(local, &s_use, &d_use);
    const internal::Chain_central_point cp = internal::chain_central_point(chain_frame(local), 1e-11);
    if (cp.ok) {
      b = solution_of(cp);
      banded = true;
    }
  }
  for (int round = 0; !banded; ++round) {
    relaxed.emplace(local, &s_use, &d_use);
    b = relaxed->solve();
    const bool more = add_violated(local.Sreg, s_use, b.sx, b.sy) | add_violated(local.Dreg, d_use, b.dx, b.dy);
    if (!more || round == 40) break;
  }
  const Chain_barrier& barrier = *relaxed;
  // Both the central point and its KKT polish are certified; the better
  // bound of each side is kept (each one is proved on its own).
  std::vector<Barrier_solution> candidates{b};
  if (barrier.has_regions()) candidates.push_back(barrier.aligned(b));
  std::optional<Kkt_system> system;  // of the last successful polish
  std::optional<Barrier_solution> polished;
  auto polish = [&](Barrier_solution& x) {
    Kkt_system sys;
    if (!barrier.polish(x, prec > 0 ? &sys : nullptr)) return false;
    if (prec > 0) system = std::move(sys), polished = x;
    return true;
  };
  if (polish(b)) candidates.push_back(b);
  bool first = true;
  std::vector<Point_2> best_points;
  Point_2 best_S = local.S, best_D = local.D;
  Rational lower, upper;
  for (std::size_t next = 0; next < candidates.size(); ++next) {
    const Barrier_solution& c = candidates[next];
    // The schedule's own endpoints: in their regions, exactly.
    Chain_data at = local;
    if (!local.Sreg.empty()) at.S = inside(local.Sreg, c.sx, c.sy);
    if (!local.Dreg.empty()) at.D = inside(local.Dreg, c.dx, c.dy);
    std::vector<Point_2> M;
    for (std::size_t j = 0; j + 1 < k; ++j) {
      const Anchor& at = c.anchor[j];
      const bool ok = std::isfinite(static_cast<double>(c.mx[j])) && std::isfinite(static_cast<double>(c.my[j]));
      M.push_back(at.kind == Anchor::source        ? local.S
                  : at.kind == Anchor::destination ? local.D
                  : at.kind == Anchor::robot_start ? local.q[static_cast<std::size_t>(at.robot)]
                  : ok ? Point_2{exact_of(c.mx[j]), exact_of(c.my[j])}
                       : Point_2{0, 0});
    }
    Rational lo = certified_lower_bound(local, c);
    Rational hi = schedule_intervals(at, M, kPrec).back().upper();
    if (first || lo > lower) lower = lo;
    if (first || hi < upper) upper = hi, best_points = M, best_S = at.S, best_D = at.D;
    first = false;
    if (regions) {  // the endpoints on the regions' boundaries, when near them
      const Rational tol(1, 1 << 20);  // frame lengths: |SD| ~ 1
      Chain_data on = at;
      if (!local.Sreg.empty()) on.S = snapped(local.Sreg, at.S, tol);
      if (!local.Dreg.empty()) on.D = snapped(local.Dreg, at.D, tol);
      if (on.S != at.S || on.D != at.D) {
        const Rational hs = schedule_intervals(on, M, kPrec).back().upper();
        if (hs < upper) upper = hs, best_points = M, best_S = on.S, best_D = on.D;
      }
    }
    // Where the polish declined and the double barrier stopped short of its
    // gap (a Hessian no longer positive definite in doubles near a
    // degenerate optimum), the long-double barrier is certified too.
    if (banded && next + 1 == candidates.size() && (upper - lower) > upper * Rational(1, 1000000000000000000)) {
      banded = false;
      Barrier_solution dense = relaxed->solve();
      candidates.push_back(dense);
      if (polish(dense)) candidates.push_back(dense);
    }
  }
  if (system)
    if (const std::optional<Mp_solution> mp = polish_mp(local, *system, *polished, prec + 32)) {
      const mpfr_prec_t p = prec + 64;
      const Rational lo = dual_bound(local, mp->lambda, mp->yx, mp->yy, 0, 0, p);
      const Rational hi = schedule_intervals(local, mp->M, p).back().upper();
      if (lo > lower) lower = lo;
      if (hi < upper) upper = hi, best_points = mp->M, best_S = local.S, best_D = local.D;
    }
  const Rational time_scale = f.l / f.vs;
  r.lower = lower * time_scale;
  r.upper = upper * time_scale;
  if (r.lower > r.upper) throw Internal_error("chain: certified lower bound above a schedule");
  for (const Point_2& p : best_points) r.points.push_back(f.to_global(p));
  r.source = f.to_global(best_S);
  r.destination = f.to_global(best_D);
  r.value = to_nearest_double(r.upper);
  return r;
}

}  // namespace

Chain_bound solve_chain(const Instance& in, const std::vector<std::size_t>& chain,
                        const Chain_options& options) {
  if (options.precision > 100000) throw Input_error("chain: precision above 100000 bits");
  return solve_chain_data(make_chain_data(in, chain, options.last_leg_speed), chain,
                          static_cast<mpfr_prec_t>(options.precision));
}

Certified_number schedule_time(const Instance& in, const std::vector<std::size_t>& chain,
                               const std::vector<Point_2>& points, int bits) {
  Chain_data c = make_chain_data(in, chain, 0);
  if (points.size() + 1 != chain.size())
    throw Input_error("schedule: need one handover point fewer than robots");
  Interval T = schedule_intervals(c, points, bits + 64).back();
  return Certified_number::from_bounds(T.lower(), T.upper(), bits);
}

namespace {

// The counters of docs/cli.md "statistics" for method exact.
std::vector<std::pair<std::string, std::size_t>> statistics_of(const Exact_stats& s) {
  return {{"nodes", s.nodes},
          {"chains_solved", s.chains_solved},
          {"pruned", s.pruned},
          {"pruned_cheaply", s.pruned_cheaply},
          {"longest_prefix", s.max_chain},
          {"chains_filtered", s.chains_filtered},
          {"chains_recertified", s.chains_recertified}};
}

// solve_exact on an instance whose regions (if any) are convex and
// counterclockwise, after the checks of solve_exact.
Result solve_exact_convex(const Instance& in, const Solve_options& so, Exact_stats* stats_out) {
  const Exact_options& o = so.exact;
  const std::size_t n = in.robots.size();
  // The source and destination as regions (one vertex: a point); every
  // closed-form bound below holds for every choice of S' and D' in them,
  // through the least distances (docs/math.md §4.4).
  const internal::Region Sr = in.source_region.empty() ? internal::Region{in.source} : in.source_region;
  const internal::Region Dr = in.destination_region.empty() ? internal::Region{in.destination} : in.destination_region;
  auto to_S = [&](const Point_2& p, mpfr_prec_t prec) {
    return sqrt_nonneg(Interval(internal::squared_distance(p, Sr), prec));
  };
  auto to_D = [&](const Point_2& p, mpfr_prec_t prec) {
    return sqrt_nonneg(Interval(internal::squared_distance(p, Dr), prec));
  };
  const Rational SD2 = internal::squared_distance(Sr, Dr);  // a lower bound; > 0: disjoint
  if (const std::optional<Point_2> m = SD2 > 0 ? std::nullopt : internal::common_point(Sr, Dr)) {
    // the message is at D' at time 0: no robot moves
    Result r;
    r.method = "exact";
    r.case_label = "source-is-destination";
    r.delivery_time = Certified_number::from_rational(0);
    r.relative_gap = 0.0;
    if (o.anytime) r.status = "optimal";
    if (!in.source_region.empty()) r.source_point = *m;
    if (!in.destination_region.empty()) r.destination_point = *m;
    return r;
  }
  // A prefix ending at robot i is extended only by faster robots, so the
  // message then moves at most at v_max (the fastest speed of all, which is
  // v_i itself when i is a fastest robot).
  Rational v_max = in.robots[0].speed;
  for (const Robot& r : in.robots) v_max = std::max(v_max, r.speed);
  struct Node {
    Chain_bound bound;  // prefix bound (last leg at `beyond`): covers every extension
    bool is_chain;      // no faster robot: the bound is the chain's own
    bool cheap = false; // a one-robot prefix bounded without a chain solve (bound.lower only)
    bool filtered = false;  // bounds from the double-interval filter (certified, less tight)
  };
  auto later = [](const Node& a, const Node& b) { return a.bound.value > b.bound.value; };
  std::priority_queue<Node, std::vector<Node>, decltype(later)> open(later);
  Exact_stats stats;
  std::optional<Chain_bound> best;  // the best schedule so far
  bool best_filtered = false;
  // A prefix's node: its program with the last leg at v_max. Pure, so the
  // children of a node may be solved on several threads; a child that the
  // incumbent prunes keeps its double-interval bounds.
  const bool filter = !in.has_regions();
  // A chain's bounds (the last leg at `last_leg_speed` when it is not 0):
  // the filter's where it decides, else the full solve; whether filtered.
  auto bound_of = [&](const std::vector<std::size_t>& chain, const Rational& last_leg_speed) {
    if (filter && chain.size() >= 2)
      if (std::optional<Chain_bound> f = internal::filtered_chain(in, chain, last_leg_speed)) return std::pair{std::move(*f), true};
    return std::pair{solve_chain_data(make_chain_data(in, chain, last_leg_speed), chain), false};
  };
  // The queue's order: bounds rounded to double in a unit near the floor
  // bound below (a power of two), so that times beyond the double range
  // keep their order (monotone, as the end's tie groups need).
  long unit_exponent = 0;  // the unit 2^unit_exponent, set from the floor bound
  auto queue_value = [&](const Rational& b) {
    Rational q;
    if (unit_exponent >= 0) mpq_div_2exp(q.get_mpq_t(), b.get_mpq_t(), static_cast<mp_bitcnt_t>(unit_exponent));
    else mpq_mul_2exp(q.get_mpq_t(), b.get_mpq_t(), static_cast<mp_bitcnt_t>(-unit_exponent));
    return to_nearest_double(q);
  };
  auto node_of = [&](const std::vector<std::size_t>& prefix) {
    const std::size_t last = prefix.back();
    auto [bound, filtered] = bound_of(prefix, v_max);
    Node node{std::move(bound), v_max == in.robots[last].speed};
    node.filtered = filtered;
    node.bound.value = queue_value(node.bound.lower);
    return node;
  };
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  // The nodes of `prefixes`, in their order, on up to `threads` threads; the
  // first failure (in that order) is rethrown after every thread has ended.
  // The workers start at the first batch of more than one node (a chain's
  // filter takes microseconds, a thread's start about as long), fewer where
  // the system gives no thread (--max-memory).
  internal::Workers workers(threads);
  auto nodes_of = [&](const std::vector<std::vector<std::size_t>>& prefixes) {
    std::vector<std::optional<Node>> out(prefixes.size());
    std::vector<std::exception_ptr> failed(prefixes.size());
    if (prefixes.size() > 1) workers.start();
    workers.run(prefixes.size(), [&](std::size_t i) {
      try {
        out[i] = node_of(prefixes[i]);
      } catch (...) {
        failed[i] = std::current_exception();
      }
    });
    for (const std::exception_ptr& e : failed)
      if (e) std::rethrow_exception(e);
    stats.chains_solved += prefixes.size();
    for (const std::optional<Node>& c : out) stats.chains_filtered += c->filtered;
    for (const auto& p : prefixes) stats.max_chain = std::max(stats.max_chain, p.size());
    return out;
  };
  std::optional<Rational> lower;  // min of the bounds of every set of chains closed so far
  // Every delivery takes >= min_i |p_i S|/v_i + |SD|/v_max (the message leaves
  // S when its first carrier arrives, then moves at most at v_max): a floor
  // under every closed bound, which a chain's own certificate may not reach
  // (legs of length 0, robots at S).
  // A gap below what long double proves (about 2^-63): the bounds that
  // decide the result are certified again at the precision it needs, also
  // those of full solves (docs/math.md §4.1, "Precision").
  const mpfr_prec_t precise =
      o.gap < 0x1p-58 ? static_cast<mpfr_prec_t>(std::ceil(-std::log2(o.gap))) + 16 : 0;
  const Rational floor_bound = [&] {  // at the precision the gap needs
    const mpfr_prec_t p = 64 + precise;
    Interval first = to_S(in.robots[0].position, p) / Interval(in.robots[0].speed, p);
    Rational t_S = first.lower();
    for (const Robot& r : in.robots) t_S = std::min(t_S, (to_S(r.position, p) / Interval(r.speed, p)).lower());
    return std::max(Rational(0), Rational(t_S + (sqrt_nonneg(Interval(SD2, p)) / Interval(v_max, p)).lower()));
  }();
  if (floor_bound > 0)
    unit_exponent = static_cast<long>(mpz_sizeinbase(floor_bound.get_num_mpz_t(), 2)) -
                    static_cast<long>(mpz_sizeinbase(floor_bound.get_den_mpz_t(), 2));
  // Closed filter bounds below the incumbent's time when closed: the ones
  // that can decide the result's lower end, certified again in full at the
  // end (each with its chain and last leg's speed). Every other closed
  // bound is at least the final upper end's filter value.
  struct Near { std::vector<std::size_t> chain; Rational last_leg_speed; Rational bound; };
  std::vector<Near> near;
  std::optional<Rational> lower_far;  // min of the closed bounds not in `near`
  // `from`: the node whose bound b is, when b is a chain's bound (with the
  // last leg at `last_leg_speed`), and whether the filter gave it.
  auto close = [&](const Rational& b, const std::vector<std::size_t>* from = nullptr, bool filtered = false,
                   const Rational& last_leg_speed = 0) {
    const Rational& c = b < floor_bound ? floor_bound : b;
    if (!lower || c < *lower) lower = c;
    if (from && (filtered || precise) && best && c < best->upper) near.push_back({*from, last_leg_speed, c});
    else if (!lower_far || c < *lower_far) lower_far = c;
  };
  const Rational gap = exact_rational(o.gap);
  // (floored: every delivery takes at least floor_bound, so a bound that
  // the floor lifts to the gap settles too, as many equal chains of robots
  // at S would otherwise be expanded one by one at a small gap)
  auto settled = [&](const Rational& b) {
    return best && (b < floor_bound ? floor_bound : b) >= best->upper * (1 - gap);
  };

  // Every chain starting with robot i takes >= |p_i S|/v_i + |SD|/v_max (i
  // reaches S, then the message moves at most at v_max): the roots enter the
  // queue with this bound and get a chain solve only when they reach its top,
  // so the robots that cannot start an optimal chain cost O(1) each.
  {
    const mpfr_prec_t p = 64;
    const Interval sd_vmax = sqrt_nonneg(Interval(SD2, p)) / Interval(v_max, p);
    for (std::size_t i = 0; i < n; ++i) {
      Node root{Chain_bound{}, false, true};
      root.bound.chain = {i};
      root.bound.lower =
          (to_S(in.robots[i].position, p) / Interval(in.robots[i].speed, p) + sd_vmax).lower();
      root.bound.value = queue_value(root.bound.lower);
      open.push(std::move(root));
    }
  }
  // Anytime (Exact_options::anytime): a budget or the deadline ends the
  // search; the bound of the node being expanded then covers the chains it
  // had not finished, the queue's bounds the rest.
  std::optional<Rational> expanding;
  std::vector<std::size_t> expanding_chain;  // its node's prefix
  bool expanding_filtered = false;
  bool stopped = false;
  std::optional<std::pair<Rational, Rational>> reported;
  auto progress = [&](const Rational& lo, const Rational& hi) {
    if (reported && reported->first == lo && reported->second == hi) return;
    reported = {lo, hi};
    o.progress(lo, hi, stats.nodes);
  };
  auto report = [&] {
    if (!o.progress || !best) return;
    Rational lo = lower ? *lower : best->upper;
    if (!open.empty()) lo = std::min(lo, open.top().bound.lower);
    if (expanding) lo = std::min(lo, *expanding);
    progress(std::max(std::min(lo, best->upper), Rational(0)), best->upper);
  };
  // One-robot prefixes still bounded only cheaply, in the queue.
  std::size_t cheap_open = n;
  // Solved nodes, in their order: closed when their bound settles them,
  // queued otherwise.
  auto file = [&](std::vector<std::optional<Node>> nodes) {
    for (std::optional<Node>& c : nodes) {
      if (settled(c->bound.lower)) {
        ++stats.pruned;
        close(c->bound.lower, &c->bound.chain, c->filtered, v_max);
      } else {
        open.push(std::move(*c));
      }
    }
  };
  try {
    while (!open.empty()) {
      Node node = open.top();
      if (settled(node.bound.lower)) break;
      open.pop();
      expanding = node.bound.lower;
      expanding_chain = node.bound.chain;
      expanding_filtered = node.filtered;
      cheap_open -= node.cheap;
      if (node.cheap) {  // its turn: the real bound of the one-robot prefix
        internal::check_stop(so);
        file(nodes_of({node.bound.chain}));
        expanding.reset();
        continue;
      }
      if (stats.nodes + 1 > o.max_nodes || (stats.nodes + 1) * n / 100 > o.max_nodes) {
        if (o.anytime && best) {
          stopped = true;
          break;
        }
        if (stats.nodes + 1 > o.max_nodes)
          throw Budget_error("exact: more than " + std::to_string(o.max_nodes) +
                             " branch-and-bound nodes (raise --max-nodes)");
        throw Budget_error("exact: more than " + std::to_string(100 * o.max_nodes) +  // each node checks every robot
                           " robot checks (" + std::to_string(stats.nodes + 1) + " branch-and-bound nodes of " +
                           std::to_string(n) + " robots; raise --max-nodes)");
      }
      ++stats.nodes;
      internal::check_stop(so);
      const std::vector<std::size_t>& prefix = node.bound.chain;
      // A lower bound for every chain extending `prefix` by robot j, from two
      // facts only: the message leaves S at t_S (the first carrier's arrival)
      // and moves at most at v_P (the prefix's fastest) until j takes it at
      // some M, at a time >= |p_j M|/v_j; then at most at v_max. With
      // sigma = |SM|, |p_j M| >= |p_j S| - sigma and |MD| >= |SD| - sigma:
      //   T >= min_sigma max(a - sigma/v_j, t_S + sigma/v_P) + (|SD| - sigma)/v_max,
      // a = |p_j S|/v_j, attained where the two branches cross. Also
      // T >= |p_j D|/v_max (j itself, or what it hands on, must reach D).
      // Interval arithmetic keeps it a proof.
      auto cheap_bound = [&](std::size_t j) {
        const mpfr_prec_t p = 64;
        const Robot& first = in.robots[prefix.front()];
        Interval vj(in.robots[j].speed, p), vP(in.robots[prefix.back()].speed, p), vm(v_max, p);
        // Each of tS, a and |S'D'| by a lower bound: the bound is
        // nondecreasing in each (docs/math.md §4.4).
        Interval tS = to_S(first.position, p) / Interval(first.speed, p);
        Interval a = to_S(in.robots[j].position, p) / vj;
        Interval SD = sqrt_nonneg(Interval(SD2, p));
        Interval one(Rational(1), p);
        Rational b2 = (to_D(in.robots[j].position, p) / vm).lower();
        Interval gap_ab = a - tS;
        if (!certainly_less(Interval(Rational(0), p), gap_ab)) return b2;
        Interval sigma = gap_ab / (one / vj + one / vP);
        Interval b1 = tS + sigma * (one / vP - one / vm) + SD / vm;
        return std::max(b1.lower(), b2);
      };
      Node own = node;  // the prefix as a chain of its own
      if (!node.is_chain) {
        auto [bound, filtered] = bound_of(prefix, 0);
        own.bound = std::move(bound), own.filtered = filtered;
        ++stats.chains_solved;
        stats.chains_filtered += filtered;
      }
      const bool improved = !best || own.bound.upper < best->upper;
      if (improved) best = own.bound, best_filtered = own.filtered;
      close(own.bound.lower, &prefix, own.filtered, node.is_chain ? v_max : Rational(0));
      std::vector<std::vector<std::size_t>> children;
      // each child's bound is also at least its cheap bound (which holds
      // for every extension too), where the chain program's is weaker
      std::vector<Rational> children_cheap;
      auto raised = [&](std::vector<std::optional<Node>> nodes) {
        for (std::size_t c = 0; c < nodes.size(); ++c)
          if (children_cheap[c] > nodes[c]->bound.lower) {
            nodes[c]->bound.lower = children_cheap[c];
            nodes[c]->bound.value = queue_value(children_cheap[c]);
          }
        return nodes;
      };
      for (std::size_t j = 0; j < n; ++j) {
        if (!(in.robots[prefix.back()].speed < in.robots[j].speed)) continue;
        // a node may solve a chain per robot: the clock is read per child too
        internal::check_stop(so);
        Rational cheap = 0;
        if (best) {  // a cheap certified bound first: most children end here
          cheap = cheap_bound(j);
          if (settled(cheap)) {
            ++stats.pruned;
            ++stats.pruned_cheaply;
            close(std::max(cheap, node.bound.lower));
            continue;
          }
        }
        children.push_back(prefix);
        children.back().push_back(j);
        children_cheap.push_back(std::move(cheap));
        // the children's programs a few per thread at a time, the clock read
        // between (one thread: each child as it comes)
        if (children.size() < 4 * threads - 3) continue;
        file(raised(nodes_of(children)));
        children.clear();
        children_cheap.clear();
      }
      if (!children.empty()) file(raised(nodes_of(children)));
      children_cheap.clear();
      expanding.reset();
      if (improved || stats.nodes % 4096 == 0) report();
    }
  } catch (const Deadline_error& e) {
    if (!o.anytime || dynamic_cast<const Cancelled_error*>(&e)) throw;
    if (!best) throw Deadline_error(std::string(e.what()) + " before a first schedule was found (--anytime)");
    stopped = true;
  }
  if (stopped && expanding) close(*expanding, &expanding_chain, expanding_filtered, v_max);
  // What is left in the queue is closed by its least bound. The queue is
  // ordered by the bounds rounded to double, which is monotone: only the
  // nodes that tie with the top's rounded bound can hold a smaller one. The
  // top's group may be certified again below (raised); the next group is
  // closed as it is, and every node after it has a larger bound than all of
  // that group, so the rest of the queue stays covered whatever is raised.
  if (!open.empty()) {
    if (!stopped) {
      stats.pruned += open.size();
      stats.pruned_cheaply += cheap_open;
    }
    for (const double top = open.top().bound.value; !open.empty() && open.top().bound.value == top; open.pop())
      close(open.top().bound.lower, &open.top().bound.chain, open.top().filtered, v_max);
    if (!open.empty())
      for (const double next = open.top().bound.value; !open.empty() && open.top().bound.value == next; open.pop())
        close(open.top().bound.lower);
  }
  if (!best || !lower) throw Internal_error("exact: no chain solved");
  // The bounds that decide the result, certified in full (the polish and
  // rationals): the best chain's, then every filter bound closed below its
  // time. The larger of a chain's two lower bounds holds; either is a proof,
  // so this only tightens the interval. A full solve's schedule replaces a
  // filter's only when it is no slower. With --anytime a deadline during
  // these solves leaves the remaining bounds as the filter proved them.
  std::optional<Chain_bound> best_full;
  auto full_solve = [&](const std::vector<std::size_t>& chain, const Rational& last_leg_speed) {
    if (last_leg_speed == 0 && best_full && best_full->chain == chain) return *best_full;
    ++stats.chains_recertified;
    return solve_chain_data(make_chain_data(in, chain, last_leg_speed), chain, precise);
  };
  bool refine = true;
  auto may_refine = [&] {
    if (!refine) return false;
    try {
      internal::check_stop(so);
    } catch (const Deadline_error& e) {
      if (!o.anytime || dynamic_cast<const Cancelled_error*>(&e)) throw;
      refine = false;
    }
    return refine;
  };
  if ((best_filtered || precise) && may_refine()) {
    best_full = full_solve(best->chain, 0);
    if (best_full->upper <= best->upper) best = *best_full;
  }
  lower = lower_far;
  for (const Near& c : near) {
    Rational bound = c.bound;
    if (bound < best->upper && may_refine()) {
      const Chain_bound full = full_solve(c.chain, c.last_leg_speed);
      // the chain's own program (also a last leg at its own robot's speed):
      // its schedule is real
      const bool own = c.last_leg_speed == 0 || c.last_leg_speed == in.robots[c.chain.back()].speed;
      if (own && full.upper < best->upper) best = full;
      bound = std::max(bound, full.lower);
    }
    if (!lower || bound < *lower) lower = bound;
  }
  if (!lower) lower = best->upper;
  if (stats_out) *stats_out = stats;

  // A carrier whose leg has length exactly 0 (it takes the message and hands
  // it on at once, at S or at D) is dropped: the robot after it (or none,
  // at D) takes over at the same place and time, so T does not grow.
  Chain_bound b = *best;
  for (bool again = true; again && b.chain.size() > 1;) {
    again = false;
    const std::size_t k = b.chain.size();
    for (std::size_t j = 1; j <= k && !again; ++j) {
      const Point_2& from = j == 1 ? b.source : b.points[j - 2];
      const Point_2& to = j == k ? b.destination : b.points[j - 1];
      if (from != to) continue;
      Chain_bound shorter = b;
      shorter.chain.erase(shorter.chain.begin() + static_cast<long>(j - 1));
      shorter.points.erase(shorter.points.begin() + static_cast<long>(j == 1 ? 0 : j - 2));
      Chain_data d = make_chain_data(in, shorter.chain, 0);
      d.S = b.source, d.D = b.destination;
      shorter.upper = schedule_intervals(d, shorter.points, kPrec).back().upper();
      if (shorter.upper <= b.upper) b = shorter, again = true;
    }
  }
  Result r;
  r.method = "exact";
  r.certified = true;
  r.case_label = b.chain.size() == 1 ? "solo" : "relay-chain";
  Rational lo = std::min(*lower, b.upper);
  r.delivery_time = Certified_number::from_bounds(lo, b.upper, so.bits);
  Chain_data d = make_chain_data(in, b.chain, 0);
  d.S = b.source, d.D = b.destination;
  std::vector<Interval> h = schedule_intervals(d, b.points, so.bits + 64);
  if (!in.source_region.empty()) r.source_point = b.source;
  if (!in.destination_region.empty()) r.destination_point = b.destination;
  for (std::size_t j = 0; j < b.chain.size(); ++j) r.chain.push_back(in.robots[b.chain[j]].id);
  for (std::size_t j = 0; j + 1 < b.chain.size(); ++j) {
    Handover ho;
    ho.from = in.robots[b.chain[j]].id;
    ho.to = in.robots[b.chain[j + 1]].id;
    ho.time = Certified_number::from_bounds(h[j + 1].lower(), h[j + 1].upper(), so.bits);
    ho.x = Certified_number::from_rational(b.points[j].x);
    ho.y = Certified_number::from_rational(b.points[j].y);
    r.handovers.push_back(ho);
  }
  r.relative_gap = b.upper == 0 ? 0.0 : to_nearest_double((b.upper - lo) / b.upper);
  // budget: stopped before the interval closed to the gap; a search that
  // ran to its end is optimal however small the gap asked.
  if (o.anytime) r.status = stopped && b.upper - lo > b.upper * gap ? "budget" : "optimal";
  r.statistics = statistics_of(stats);
  if (o.progress) progress(lo, b.upper);
  return r;
}

}  // namespace

Result solve_exact(const Instance& in, const Solve_options& so, Exact_stats* stats_out) {
  if (in.has_point_sets())
    throw Unsupported_error("exact: takes a single source and destination (solve() takes point sets)");
  if (!in.obstacles.empty())
    throw Unsupported_error("exact: solve_exact takes no obstacles (solve() and solve_with_obstacles() do)");
  validate_instance(in);
  const Exact_options& o = so.exact;
  if (!(o.gap > 0 && o.gap < 1)) throw Input_error("--gap: must be in (0, 1)");
  if (o.max_nodes == 0) throw Input_error("--max-nodes: must be positive");
  const std::size_t n = in.robots.size();
  if (n > o.max_robots)
    throw Unsupported_error("exact: " + std::to_string(n) + " robots, more than the limit of " +
                            std::to_string(o.max_robots) + " (method exact; use --method online or grid)");
  if (!in.has_regions()) return solve_exact_convex(in, so, stats_out);
  // Regions: the minimum over pairs of convex pieces (docs/math.md §4.4).
  auto pieces = [](const std::vector<Point_2>& region) {
    return region.empty() ? std::vector<internal::Region>{{}} : internal::convex_pieces(region);
  };
  const std::vector<internal::Region> ps = pieces(in.source_region), pd = pieces(in.destination_region);
  if (ps.size() * pd.size() > internal::max_region_piece_pairs)
    throw Unsupported_error("regions: " + std::to_string(ps.size()) + " x " + std::to_string(pd.size()) +
                            " convex pieces, more than the limit of " + std::to_string(internal::max_region_piece_pairs) +
                            " pairs (fewer reflex vertices, or one side convex)");
  auto piece = [&](std::size_t c) {
    Instance one = in;
    one.source_region = ps[c / pd.size()];
    one.destination_region = pd[c % pd.size()];
    if (!one.source_region.empty()) one.source = one.source_region.front();
    if (!one.destination_region.empty()) one.destination = one.destination_region.front();
    return one;
  };
  Solve_options each = so;  // a piece stopped by the budget stops the whole (Exact_options::anytime)
  if (ps.size() * pd.size() > 1) each.exact.anytime = false, each.exact.progress = nullptr;
  Exact_stats total;
  std::size_t solved = 0;
  Result r = internal::minimum_over_choices(
      ps.size() * pd.size(), [&](std::size_t c) { return internal::delivery_lower_bound(piece(c)); },
      [&](std::size_t c) {
        Exact_stats st;
        Result one = ps.size() * pd.size() > 1
                         ? internal::without_anytime(so, [&] { return solve_exact_convex(piece(c), each, &st); },
                                                     "non-convex regions")
                         : solve_exact_convex(piece(c), each, &st);
        total.nodes += st.nodes;
        total.chains_solved += st.chains_solved;
        total.pruned += st.pruned;
        total.pruned_cheaply += st.pruned_cheaply;
        total.max_chain = std::max(total.max_chain, st.max_chain);
        total.chains_filtered += st.chains_filtered;
        total.chains_recertified += st.chains_recertified;
        return one;
      },
      so.bits, solved);
  if (stats_out) *stats_out = total;
  r.statistics = statistics_of(total);
  r.statistics.push_back({"region_pieces", ps.size() * pd.size()});
  r.statistics.push_back({"region_pieces_solved", solved});
  return r;
}

}  // namespace ponyx
