// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/lab/lower_bounds.hpp>
#include <ponyx/solve.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

namespace ponyx {
namespace {

double dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

Result certified_optimum(const Instance& in) {
  return solve(in, Method::automatic, options_with_bits(32));
}

// min of f: Nelder–Mead from each start, the best kept.
std::pair<double, std::vector<double>> minimise_n(const std::function<double(const double*)>& f,
                                                  const std::vector<std::vector<double>>& starts, double scale) {
  double best = INFINITY;
  std::vector<double> best_x = starts.front();
  for (std::vector<double> x : starts) {
    nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(x.size()));
    auto obj = [](unsigned, const double* p, double*, void* data) {
      return (*static_cast<const std::function<double(const double*)>*>(data))(p);
    };
    opt.set_min_objective(obj, const_cast<std::function<double(const double*)>*>(&f));
    opt.set_xtol_abs(1e-12);
    opt.set_ftol_abs(1e-15);
    opt.set_maxeval(4000);
    opt.set_initial_step(0.05 * scale);
    double v = 0;
    try {
      opt.optimize(x, v);
    } catch (const std::exception&) {
      v = f(x.data());
    }
    if (v < best) best = v, best_x = x;
  }
  return {best, best_x};
}

// min over X of f(X) in the plane.
std::pair<double, std::vector<double>> minimise(const std::function<double(double, double)>& f,
                                                const std::vector<std::pair<double, double>>& starts, double scale) {
  std::vector<std::vector<double>> s;
  for (auto [x, y] : starts) s.push_back({x, y});
  return minimise_n([&f](const double* p) { return f(p[0], p[1]); }, s, scale);
}

// An adversary's parameter search: NLopt's `algorithm` within the bounds
// from each start (a configuration without a game counts 0).
struct Parameter_search {
  nlopt::algorithm algorithm;
  std::vector<double> lower, upper, step;
  int evaluations;
  double xtol_rel;
};

// The largest game value reached from the starts.
Game_value maximise_game(const std::function<Game_value(const double*)>& game,
                         const std::vector<std::vector<double>>& starts, const Parameter_search& s) {
  Game_value best;
  best.value = -1;
  for (std::vector<double> x : starts) {
    nlopt::opt opt(s.algorithm, static_cast<unsigned>(x.size()));
    opt.set_lower_bounds(s.lower);
    opt.set_upper_bounds(s.upper);
    opt.set_initial_step(s.step);
    opt.set_maxeval(s.evaluations);
    opt.set_xtol_rel(s.xtol_rel);
    auto obj = [](const std::vector<double>& p, std::vector<double>&, void* data) {
      try {
        return (*static_cast<const std::function<Game_value(const double*)>*>(data))(p.data()).value;
      } catch (const Input_error&) {
        return 0.0;  // no such configuration
      }
    };
    opt.set_max_objective(obj, const_cast<std::function<Game_value(const double*)>*>(&game));
    double v = 0;
    try {
      opt.optimize(x, v);
    } catch (const std::exception&) {
    }
    try {
      Game_value here = game(x.data());
      if (here.value > best.value) best = here;
    } catch (const Input_error&) {
    }
  }
  return best;
}

// A two-parameter game (v, alpha): BOBYQA from (v0, a0) and random restarts.
Game_value optimise(const std::function<Game_value(double, double)>& game, double v0, double a0, unsigned restarts) {
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> uv(1.05, 4), ua(0.05, 1.52);
  std::vector<std::vector<double>> starts{{v0, a0}};
  for (unsigned r = 1; r <= restarts; ++r) starts.push_back({uv(g), ua(g)});
  return maximise_game([&game](const double* p) { return game(p[0], p[1]); }, starts,
                       {nlopt::LN_BOBYQA, {1.02, 0.02}, {4.0, 1.55}, {0.05, 0.05}, 60, 1e-6});
}

// Theorem 5.2's frame: D = (d, 0), K_{1,2} = (-cos beta, ±sin beta).
struct Position_frame {
  double d, cb, sb;
};
Position_frame position_geometry(double v, double alpha) {
  if (!(v > 1)) throw Input_error("position game: v must exceed 1");
  const double w = v * v - 1, d = std::sqrt(1 + v * v * v * v - 2 * v * v * std::cos(2 * alpha)) / w;
  const double sc = 1 / w, cd = v * v / w;
  const double cb = (d * d + sc * sc - cd * cd) / (2 * d * sc);
  if (!(std::fabs(cb) <= 1)) throw Input_error("position game: no beta for these v, alpha");
  return {d, cb, std::sqrt(1 - cb * cb)};
}

// The message's committed motion: P(t) = a + (t - t0) w on [t0, t1], |w| < v.
struct Piece {
  double t0, t1, ax, ay, wx, wy;
};

// The earliest time a robot of speed v from K can be where the message is,
// and the message's place then. On a piece, |P(t) - K|^2 - v^2 t^2 is a
// concave quadratic (|w| < v) that is >= 0 at t = 0, so the times the
// robot can be there form [t+, oo) with t+ its larger root. The path ends
// at rest, so some piece answers.
std::array<double, 3> interception(const std::vector<Piece>& path, double kx, double ky, double v) {
  for (const Piece& p : path) {
    const double bx = p.ax - kx - p.t0 * p.wx, by = p.ay - ky - p.t0 * p.wy;
    const double a = p.wx * p.wx + p.wy * p.wy - v * v, b = 2 * (bx * p.wx + by * p.wy), c = bx * bx + by * by;
    const double root = (-b - std::sqrt(std::max(b * b - 4 * a * c, 0.0))) / (2 * a);
    const double t = std::max(p.t0, root);
    if (t <= p.t1) return {t, p.ax + (t - p.t0) * p.wx, p.ay + (t - p.t0) * p.wy};
  }
  throw std::logic_error("interception: the path does not end at rest");
}

// A plan of the robots that do not know where r_v is: r_1 (speed 1, from
// S = 0) carries the message S -> C -> H, the helper (speed m, from Q)
// takes it at H and carries it H -> B -> D = (d, 0); with alone, r_1
// carries it S -> C -> E -> D (E stored in H's place).
struct Plan {
  bool alone = false;
  double cx = 0, cy = 0, hx = 0, hy = 0, bx = 0, by = 0;
};

// The message's motion under a plan, and the time it is at D.
std::pair<std::vector<Piece>, double> committed_path(const Plan& plan, double d, double m, double qx, double qy) {
  std::vector<Piece> path;
  auto walk = [&path](double t0, double ax, double ay, double bx, double by, double speed) {
    const double len = std::hypot(bx - ax, by - ay), t1 = t0 + len / speed;
    if (len > 0) path.push_back({t0, t1, ax, ay, (bx - ax) / len * speed, (by - ay) / len * speed});
    return t1;
  };
  double arrive = 0;
  if (plan.alone) {  // S -> C -> E -> D, E = (hx, hy)
    const double c = walk(0, 0, 0, plan.cx, plan.cy, 1);
    arrive = walk(walk(c, plan.cx, plan.cy, plan.hx, plan.hy, 1), plan.hx, plan.hy, d, 0, 1);
  } else {
    const double a1 = walk(walk(0, 0, 0, plan.cx, plan.cy, 1), plan.cx, plan.cy, plan.hx, plan.hy, 1);
    const double handover = std::max(a1, std::hypot(plan.hx - qx, plan.hy - qy) / m);
    if (handover > a1) path.push_back({a1, handover, plan.hx, plan.hy, 0, 0});
    arrive = walk(walk(handover, plan.hx, plan.hy, plan.bx, plan.by, m), plan.bx, plan.by, d, 0, m);
  }
  path.push_back({arrive, INFINITY, d, 0, 0, 0});
  return {path, arrive};
}

}  // namespace

Game_value speed_game(double v, double alpha) {
  if (!(v > 1)) throw Input_error("speed game: v must exceed 1");
  const double w = v * v - 1, Sx = 1 / w, Kx = v * v / w;
  const double Dx = Kx * std::cos(2 * alpha), Dy = Kx * std::sin(2 * alpha);
  Game_value r;
  r.v = v, r.alpha = alpha;
  r.instance_a = {{exact_rational(Sx), 0}, {exact_rational(Dx), exact_rational(Dy)}, {{"r1", {exact_rational(Sx), 0}, 1}, {"rv", {exact_rational(Kx), 0}, exact_rational(v)}}};
  r.instance_b = {r.instance_a.source, r.instance_a.destination, {r.instance_a.robots[1]}};
  const Result best_a = certified_optimum(r.instance_a);
  r.opt_a = best_a.delivery_time.value;
  r.opt_b = certified_optimum(r.instance_b).delivery_time.value;
  const double SD = dist(Sx, 0, Dx, Dy);
  auto branch = [&](double x, double y, bool slow_moves) {
    double meet = std::max(dist(Kx, 0, x, y) / v, dist(Sx, 0, x, y));
    return slow_moves ? (meet + dist(x, y, Dx, Dy) / v) / r.opt_a
                      : (meet + (dist(x, y, Sx, 0) + SD) / v) / r.opt_b;
  };
  std::function<double(double, double)> f = [&](double x, double y) {
    return std::max(branch(x, y, true), branch(x, y, false));
  };
  std::vector<std::pair<double, double>> starts{{Sx, 0}, {(Sx + Kx) / 2, 0}};
  const double R = v / w;
  for (int i = 0; i < 24; ++i) starts.push_back({R * std::cos(i * M_PI / 12), R * std::sin(i * M_PI / 12)});
  for (int i = 1; i < 8; ++i) starts.push_back({Sx + (Dx - Sx) * i / 8, Dy * i / 8});
  if (!best_a.handovers.empty()) starts.push_back({best_a.handovers[0].x.value, best_a.handovers[0].y.value});
  auto [value, X] = minimise(f, starts, std::max(1.0, R));
  r.value = value, r.x = X[0], r.y = X[1];
  r.ratio_a = branch(X[0], X[1], true), r.ratio_b = branch(X[0], X[1], false);
  return r;
}

Game_value position_game(double v, double alpha) {
  const auto [d, cb, sb] = position_geometry(v, alpha);
  const double sc = 1 / (v * v - 1);
  Game_value r;
  r.v = v, r.alpha = alpha;
  Point_2 S{0, 0}, D{exact_rational(d), 0};
  r.instance_a = {S, D, {{"r1", S, 1}, {"rv", {exact_rational(-cb), exact_rational(sb)}, exact_rational(v)}}};
  r.instance_b = {S, D, {{"r1", S, 1}, {"rv", {exact_rational(-cb), exact_rational(-sb)}, exact_rational(v)}}};
  r.opt_a = certified_optimum(r.instance_a).delivery_time.value;
  r.opt_b = certified_optimum(r.instance_b).delivery_time.value;
  auto branch = [&](double x, double y, double ky, double opt) {
    return (std::max(std::hypot(x, y), dist(-cb, ky, x, y) / v) + dist(x, y, d, 0) / v) / opt;
  };
  std::function<double(double, double)> f = [&](double x, double y) {
    return std::max(branch(x, y, sb, r.opt_a), branch(x, y, -sb, r.opt_b));
  };
  std::vector<std::pair<double, double>> starts{{0, 0}, {d, 0}, {sc, 0}};
  for (int i = 1; i < 16; ++i) starts.push_back({d * i / 16, 0});
  for (int i = 1; i < 8; ++i) starts.push_back({d * i / 8, sb * 0.2}), starts.push_back({d * i / 8, -sb * 0.2});
  auto [value, X] = minimise(f, starts, std::max(1.0, d));
  // r_1 may also deliver alone: |SD| whatever the adversary did.
  const double solo = d / std::min(r.opt_a, r.opt_b);
  if (solo < value) value = solo, X = {d, 0};
  r.value = value, r.x = X[0], r.y = X[1];
  r.ratio_a = branch(X[0], X[1], sb, r.opt_a), r.ratio_b = branch(X[0], X[1], -sb, r.opt_b);
  return r;
}

Game_value optimise_speed_game(unsigned restarts) { return optimise(speed_game, 1.65, 0.6597, restarts); }
Game_value optimise_position_game(unsigned restarts) { return optimise(position_game, 2.7169, 0.8953, restarts); }

Game_value helper_position_game(double v, double alpha, double m, double qx, double qy) {
  const auto [d, cb, sb] = position_geometry(v, alpha);
  if (!(m > 0 && m < v)) throw Input_error("helper game: the helper's speed m must lie in (0, v)");
  if (!std::isfinite(qx) || !std::isfinite(qy)) throw Input_error("helper game: the helper's position must be finite");
  Game_value r;
  r.v = v, r.alpha = alpha, r.helper_speed = m, r.helper_x = qx, r.helper_y = qy;
  const Point_2 S{0, 0}, D{exact_rational(d), 0}, Q{exact_rational(qx), exact_rational(qy)};
  const Rational vq = exact_rational(v), mq = exact_rational(m);
  r.instance_a = {S, D, {{"r1", S, 1}, {"rv", {exact_rational(-cb), exact_rational(sb)}, vq}, {"rm", Q, mq}}};
  r.instance_b = {S, D, {{"r1", S, 1}, {"rv", {exact_rational(-cb), exact_rational(-sb)}, vq}, {"rm", Q, mq}}};
  r.opt_a = certified_optimum(r.instance_a).delivery_time.value;
  r.opt_b = certified_optimum(r.instance_b).delivery_time.value;
  // T_online / T_opt when r_v starts at (-cb, ky).
  auto branch = [&](const std::pair<std::vector<Piece>, double>& path, double ky, double opt) {
    const auto [t, px, py] = interception(path.first, -cb, ky, v);
    return std::min(path.second, t + std::hypot(d - px, py) / v) / opt;
  };
  auto worse = [&](const Plan& plan) {
    const auto path = committed_path(plan, d, m, qx, qy);
    return std::max(branch(path, sb, r.opt_a), branch(path, -sb, r.opt_b));
  };
  // Straight legs first (C halfway along S -> H, B halfway along H -> D):
  // H from a coarse grid over the box of S, D and Q and from the points the
  // geometry suggests. Then every leg may bend: Nelder–Mead over (C, H, B)
  // from the best straight plans, with B pushed to either side of HD; and
  // r_1 alone with its bend C.
  auto straight_plan = [d](double hx, double hy) { return Plan{false, hx / 2, hy / 2, hx, hy, (hx + d) / 2, hy / 2}; };
  std::function<double(const double*)> straight = [&](const double* p) { return worse(straight_plan(p[0], p[1])); };
  const double x0 = std::min({0.0, qx}) - 0.25 * d, x1 = std::max({d, qx}) + 0.25 * d;
  const double y0 = std::min(0.0, qy) - 0.25 * d, y1 = std::max(0.0, qy) + 0.25 * d;
  std::vector<std::pair<double, std::vector<double>>> grid;
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 12; ++j) {
      std::vector<double> h{x0 + (x1 - x0) * i / 12, y0 + (y1 - y0) * j / 12};
      grid.push_back({straight(h.data()), h});
    }
  std::sort(grid.begin(), grid.end());
  std::vector<std::vector<double>> starts{{0, 0}, {qx, qy}, {d, 0}, {std::clamp(qx, 0.0, d), 0}};
  for (int i = 1; i < 8; ++i) starts.push_back({d * i / 8, 0}), starts.push_back({qx * i / 8, qy * i / 8});
  for (int k = 0; k < 4; ++k) starts.push_back(grid[k].second);
  auto [value, H] = minimise_n(straight, starts, std::max(1.0, d));
  Plan best = straight_plan(H[0], H[1]);
  std::function<double(const double*)> bent = [&](const double* p) {
    return worse({false, p[0], p[1], p[2], p[3], p[4], p[5]});
  };
  std::vector<std::vector<double>> bent_starts;
  for (const auto& h : {H, grid[0].second, grid[1].second})
    for (const double side : {0.0, 0.25 * d, -0.25 * d}) {
      const Plan p = straight_plan(h[0], h[1]);
      bent_starts.push_back({p.cx, p.cy, p.hx, p.hy, p.bx, p.by + side});
    }
  if (auto [v6, P] = minimise_n(bent, bent_starts, std::max(1.0, d)); v6 < value)
    value = v6, best = {false, P[0], P[1], P[2], P[3], P[4], P[5]};
  // r_1 alone, S -> C -> E -> D (straight: Theorem 5.2's online side).
  std::function<double(const double*)> alone = [&](const double* p) { return worse({true, p[0], p[1], p[2], p[3], d, 0}); };
  std::vector<std::vector<double>> alone_starts{{d / 3, 0, 2 * d / 3, 0}};
  for (const double t : {0.25, 0.5})
    for (const double side : {0.1, -0.1, 0.3, -0.3})
      for (const double turn : {0.3, -0.3}) alone_starts.push_back({t * d, side * d, (t + 1) / 2 * d, (side + turn) * d});
  if (auto [v4, C] = minimise_n(alone, alone_starts, std::max(1.0, d)); v4 <= value)
    value = v4, best = {true, C[0], C[1], C[2], C[3], d, 0};
  r.helper_used = !best.alone;
  r.value = value, r.x = best.hx, r.y = best.hy, r.bend_x = best.bx, r.bend_y = best.by;
  r.walk_bend_x = best.cx, r.walk_bend_y = best.cy;
  const auto path = committed_path(best, d, m, qx, qy);
  r.ratio_a = branch(path, sb, r.opt_a), r.ratio_b = branch(path, -sb, r.opt_b);
  return r;
}

Game_value optimise_helper_position_game(unsigned restarts, unsigned evaluations) {
  // Parameters (v, alpha, m / v, qx / d, qy / d). The value is a min of
  // maxima, not smooth: Nelder–Mead, not BOBYQA.
  const std::vector<double> lower{1.02, 0.02, 0.02, -1, -1}, upper{4, 1.55, 0.98, 2, 1};
  std::function<Game_value(const double*)> game = [](const double* p) {
    const double d = position_geometry(p[0], p[1]).d;
    return helper_position_game(p[0], p[1], p[2] * p[0], p[3] * d, p[4] * d);
  };
  // Theorem 5.2's parameters with the helper beside S, off the axis (where
  // random samples find the helper pays, docs/math.md §7), and the best
  // `restarts` of 100 * restarts random samples.
  std::vector<std::vector<double>> starts;
  for (const double v : {2.7169, 3.0})
    for (const auto& [qx, qy] : {std::pair{-0.25, 0.3}, {0.0, 0.5}, {0.25, 0.3}}) starts.push_back({v, 0.8953, 0.5, qx, qy});
  std::mt19937_64 g(2026);
  std::vector<std::pair<double, std::vector<double>>> samples;
  for (unsigned k = 0; k < 100 * restarts; ++k) {
    std::vector<double> x(5);
    for (int i = 0; i < 5; ++i) x[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(g);
    try {
      samples.push_back({-game(x.data()).value, x});
    } catch (const Input_error&) {
    }
  }
  std::sort(samples.begin(), samples.end());
  for (std::size_t k = 0; k < std::min<std::size_t>(restarts, samples.size()); ++k) starts.push_back(samples[k].second);
  return maximise_game(game, starts,
                       {nlopt::LN_NELDERMEAD, lower, upper, {0.05, 0.02, 0.02, 0.02, 0.02}, static_cast<int>(evaluations), 1e-7});
}

}  // namespace ponyx
