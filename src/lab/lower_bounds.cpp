// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/error.hpp>
#include <ponyx/lab/lower_bounds.hpp>
#include <ponyx/solve.hpp>

#include <nlopt.hpp>

#include <cmath>
#include <functional>
#include <random>

namespace ponyx {
namespace {

double dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

Result certified_optimum(const Instance& in) {
  return solve(in, Method::automatic, options_with_bits(32));
}

// min over X of f(X): Nelder–Mead from each start, the best kept.
std::pair<double, std::vector<double>> minimise(const std::function<double(double, double)>& f,
                                                const std::vector<std::pair<double, double>>& starts, double scale) {
  double best = INFINITY;
  std::vector<double> best_x{0, 0};
  for (auto [sx, sy] : starts) {
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 2);
    auto obj = [](unsigned, const double* x, double*, void* data) {
      return (*static_cast<const std::function<double(double, double)>*>(data))(x[0], x[1]);
    };
    opt.set_min_objective(obj, const_cast<std::function<double(double, double)>*>(&f));
    opt.set_xtol_abs(1e-12);
    opt.set_ftol_abs(1e-15);
    opt.set_maxeval(4000);
    opt.set_initial_step(0.05 * scale);
    std::vector<double> x{sx, sy};
    double v = 0;
    try {
      opt.optimize(x, v);
    } catch (const std::exception&) {
      v = f(x[0], x[1]);
    }
    if (v < best) best = v, best_x = x;
  }
  return {best, best_x};
}

Game_value optimise(const std::function<Game_value(double, double)>& game, double v0, double a0, unsigned restarts) {
  Game_value best;
  best.value = -1;
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> uv(1.05, 4), ua(0.05, 1.52);
  for (unsigned r = 0; r <= restarts; ++r) {
    std::vector<double> x = r == 0 ? std::vector<double>{v0, a0} : std::vector<double>{uv(g), ua(g)};
    nlopt::opt opt(nlopt::LN_BOBYQA, 2);
    opt.set_lower_bounds({1.02, 0.02});
    opt.set_upper_bounds({4.0, 1.55});
    opt.set_initial_step(0.05);
    opt.set_maxeval(60);
    opt.set_xtol_rel(1e-6);
    auto obj = [](const std::vector<double>& p, std::vector<double>&, void* data) {
      try {
        return (*static_cast<const std::function<Game_value(double, double)>*>(data))(p[0], p[1]).value;
      } catch (const Input_error&) {
        return 0.0;  // no such configuration
      }
    };
    opt.set_max_objective(obj, const_cast<std::function<Game_value(double, double)>*>(&game));
    double v = 0;
    try {
      opt.optimize(x, v);
    } catch (const std::exception&) {
    }
    try {
      Game_value here = game(x[0], x[1]);
      if (here.value > best.value) best = here;
    } catch (const Input_error&) {
    }
  }
  return best;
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
  if (!(v > 1)) throw Input_error("position game: v must exceed 1");
  const double w = v * v - 1, d = std::sqrt(1 + v * v * v * v - 2 * v * v * std::cos(2 * alpha)) / w;
  const double sc = 1 / w, cd = v * v / w;
  const double cb = (d * d + sc * sc - cd * cd) / (2 * d * sc);
  if (!(std::fabs(cb) <= 1)) throw Input_error("position game: no beta for these v, alpha");
  const double sb = std::sqrt(1 - cb * cb);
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

}  // namespace ponyx
