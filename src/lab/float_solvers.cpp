// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/lab/float_solvers.hpp>

#include "solvers/oval.hpp"
#include "solvers/two_robot_fast.hpp"

#include <nlopt.hpp>

#include <cmath>

namespace ponyx {

namespace {

struct V2 {
  double x, y;
};
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator*(double s, V2 a) { return {s * a.x, s * a.y}; }
double norm(V2 a) { return std::hypot(a.x, a.y); }

// The instance in doubles, slow robot first (ties: the robot nearer S is "fast").
struct Float_two {
  V2 S, D, L, K;
  double us, uf;
  explicit Float_two(const Instance& in) {
    if (in.robots.size() != 2) throw Unsupported_error("float solvers need exactly 2 robots");
    require_single_endpoints(in, "float solvers");  // no point sets, regions or obstacles
    const Robot* a = &in.robots[0];
    const Robot* b = &in.robots[1];
    auto d = [](const Rational& q) { return q.get_d(); };
    auto p = [&](const Point_2& q) { return V2{d(q.x), d(q.y)}; };
    S = p(in.source);
    D = p(in.destination);
    if (d(a->speed) > d(b->speed) ||
        (d(a->speed) == d(b->speed) && norm(p(a->position) - S) < norm(p(b->position) - S)))
      std::swap(a, b);
    L = p(a->position);
    K = p(b->position);
    us = d(a->speed);
    uf = d(b->speed);
  }
};

// The solo cases, decided in double (docs/math.md §2 items 1, 2). True if decided.
bool solo(const Float_two& f, Float_result& r) {
  const double a = norm(f.L - f.S), v = f.uf / f.us, sd = norm(f.D - f.S);
  if (sd == 0) {
    r = {true, "", "source-is-destination", 0};
    return true;
  }
  if (norm(f.K - f.S) / v <= a) {
    r = {true, "", "fast-solo", (norm(f.K - f.S) + sd) / f.uf};
    return true;
  }
  if (norm(f.D - f.K) / v >= a + sd) {
    r = {true, "", "slow-solo", (a + sd) / f.us};
    return true;
  }
  return false;
}

template <class F>
double golden(F f, double lo, double hi, int iterations) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 <= f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2); }
  }
  return (lo + hi) / 2;
}

void set_handover(Float_result& r, const Float_two& f, V2 M) {
  r.has_handover = true;
  r.x = M.x;
  r.y = M.y;
  r.t = norm(M - f.K) / f.uf;
  r.T = (norm(M - f.K) + norm(f.D - M)) / f.uf;
}

}  // namespace

Float_result float_closed_form(const Instance& in) {
  Float_two f(in);
  Float_result r;
  if (norm(f.L - f.S) != 0) {
    r.applicable = false;
    r.failure = "not applicable: Algorithm 1 needs the slow robot at the source";
    return r;
  }
  if (solo(f, r)) return r;
  // Frame: S at the origin, K on the positive x-axis, D with y >= 0.
  const double v = f.uf / f.us, k = norm(f.K - f.S);
  const V2 ex = (1 / k) * (f.K - f.S), ey{-ex.y, ex.x};
  V2 d{(f.D - f.S).x * ex.x + (f.D - f.S).y * ex.y, (f.D - f.S).x * ey.x + (f.D - f.S).y * ey.y};
  const double side = d.y < 0 ? -1 : 1;
  d.y *= side;
  const V2 K{k, 0};
  auto to_world = [&](V2 m) { return f.S + m.x * ex + (side * m.y) * ey; };
  const double R = v * k / (v * v - 1);
  const V2 C{-k / (v * v - 1), 0};
  // beta = angle SKD
  const V2 ks = V2{0, 0} - K, kd = d - K;
  const double beta = std::acos(std::max(-1.0, std::min(1.0, (ks.x * kd.x + ks.y * kd.y) / (norm(ks) * norm(kd)))));
  bool bisector = true;
  if (std::sin(beta) <= 1 / v) {
    const double alpha = M_PI - beta - std::asin(v * std::sin(beta));
    const V2 M = (k / (v * v - 1)) * V2{v * std::cos(alpha) - 1, v * std::sin(alpha)};
    if (!(norm(d - K) < norm(M - K))) {  // Algorithm 1: |KD| >= |KM|: meet on the way
      r = {true, "", "straight", 0};
      set_handover(r, f, to_world(M));
      r.T = norm(d - K) / f.uf;
      bisector = false;
    }
  }
  if (bisector) {  // CM bisects angle DMK: least |KM| + |MD| on the circle, y >= 0
    auto cost = [&](double th) {
      V2 M = C + R * V2{std::cos(th), std::sin(th)};
      return norm(M - K) + norm(d - M);
    };
    int best = 0;
    double bc = cost(0);
    for (int i = 1; i <= 64; ++i)
      if (double c = cost(M_PI * i / 64); c < bc) { bc = c; best = i; }
    double th = golden(cost, M_PI * std::max(0, best - 1) / 64, M_PI * std::min(64, best + 1) / 64, 80);
    r = {true, "", "tangent", 0};
    set_handover(r, f, to_world(C + R * V2{std::cos(th), std::sin(th)}));
  }
  return r;
}

Float_result float_sampling(const Instance& in, int samples) {
  Float_two f(in);
  Float_result r;
  if (solo(f, r)) return r;
  const double v = f.uf / f.us, a = norm(f.L - f.S);
  const V2 e = f.K - f.S;
  const double k2 = e.x * e.x + e.y * e.y;
  auto meet = [&](double th) {  // the boundary of F at angle th around S
    V2 u{std::cos(th), std::sin(th)};
    const double rr = internal::oval::polar_radius(e.x * u.x + e.y * u.y, k2, v, a,
                                                   [](double x) { return std::sqrt(x); });
    return f.S + rr * u;
  };
  auto cost = [&](double th) {
    V2 M = meet(th);
    return norm(M - f.K) + norm(f.D - M);
  };
  int best = 0;
  double bc = cost(0);
  for (int i = 1; i < samples; ++i)
    if (double c = cost(2 * M_PI * i / samples); c < bc) { bc = c; best = i; }
  double th = golden(cost, 2 * M_PI * (best - 1) / samples, 2 * M_PI * (best + 1) / samples, 80);
  r = {true, "", "", 0};
  set_handover(r, f, meet(th));
  const double kd = norm(f.D - f.K);
  r.case_label = std::fabs(r.T * f.uf - kd) <= 1e-12 * kd ? "straight" : "tangent";
  if (r.case_label == "straight") r.T = kd / f.uf;
  return r;
}

Float_result float_nlopt(const Instance& in) {
  Float_two f(in);
  Float_result r;
  if (solo(f, r)) return r;
  const double a = norm(f.L - f.S);
  auto T = [&](const std::vector<double>& m) {
    V2 M{m[0], m[1]};
    return std::max((a + norm(M - f.S)) / f.us, norm(M - f.K) / f.uf) + norm(f.D - M) / f.uf;
  };
  nlopt::opt opt(nlopt::LN_NELDERMEAD, 2);
  const double scale = std::max({norm(f.D - f.S), norm(f.K - f.S), a, 1e-300});
  opt.set_initial_step(0.1 * scale);
  opt.set_xtol_abs(1e-15 * scale);
  opt.set_maxeval(4000);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* d) {
        return (*static_cast<decltype(T)*>(d))(x);
      },
      &T);
  std::vector<double> m{f.S.x, f.S.y};
  double value = 0;
  try {
    opt.optimize(m, value);
  } catch (const std::exception& e) {
    r.failure = std::string("NLopt: ") + e.what();
    return r;
  }
  r = {true, "", "", value};
  r.has_handover = true;
  r.x = m[0];
  r.y = m[1];
  r.t = std::max((a + norm(V2{m[0], m[1]} - f.S)) / f.us, norm(V2{m[0], m[1]} - f.K) / f.uf);
  const double kd = norm(f.D - f.K) / f.uf;
  r.case_label = std::fabs(value - kd) <= 1e-12 * kd ? "straight" : "tangent";
  return r;
}

Float_result float_newton(const Instance& in) {
  Float_two f(in);
  Float_result r;
  if (solo(f, r)) return r;
  const double v = f.uf / f.us, a = norm(f.L - f.S);
  const V2 e = f.K - f.S, w = f.D - f.S, h = f.D - f.K;
  const double k2 = e.x * e.x + e.y * e.y, d = norm(h);
  // docs/math.md §2 item 3a: the least λ in [0, 1] with λ d >= v a solving
  // d²(1 − v²) λ² − 2 (v a d + v² e·h) λ + v² (a² − k²) = 0.
  const double c2 = d * d * (1 - v * v), c1 = -2 * (v * a * d + v * v * (e.x * h.x + e.y * h.y)),
               c0 = v * v * (a * a - k2), disc = c1 * c1 - 4 * c2 * c0;
  if (disc >= 0 && c2 != 0) {
    for (double sign : {1.0, -1.0}) {
      const double lam = (-c1 + sign * std::sqrt(disc)) / (2 * c2);
      if (lam >= 0 && lam <= 1 && lam * d >= v * a) {
        r = {true, "", "straight", d / f.uf};
        r.has_handover = true;
        const V2 M = f.K + lam * h;
        r.x = M.x;
        r.y = M.y;
        r.t = lam * d / f.uf;
        return r;
      }
    }
  }
  // §2 item 3b: the fast path's minimiser estimate (internal/two_robot_fast.hpp).
  const double p = e.x * w.x + e.y * w.y, q = e.x * w.y - e.y * w.x;
  const auto m = internal::double_tangent_minimiser(a, v, k2, p, std::fabs(q));
  if (!m) {
    r.failure = "no minimiser found on the boundary of F";
    return r;
  }
  const double side = q < 0 ? -1 : 1;
  const V2 M = f.S + m->alpha * e + (side * m->beta) * V2{-e.y, e.x};
  r = {true, "", "tangent", m->f / f.uf};
  r.has_handover = true;
  r.x = M.x;
  r.y = M.y;
  r.t = (a + m->s) / f.us;
  return r;
}

std::vector<std::string> float_solver_names() {
  return {"float-closed-form", "float-sampling", "float-nlopt", "float-newton"};
}

Float_result solve_float(const std::string& name, const Instance& in) {
  if (name == "float-closed-form") return float_closed_form(in);
  if (name == "float-sampling") return float_sampling(in);
  if (name == "float-nlopt") return float_nlopt(in);
  if (name == "float-newton") return float_newton(in);
  throw Input_error("unknown float solver '" + name +
                    "' (expected float-closed-form, float-sampling, float-nlopt or float-newton)");
}

}  // namespace ponyx
