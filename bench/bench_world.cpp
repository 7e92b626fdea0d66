// SPDX-License-Identifier: LGPL-3.0-or-later
// Google Benchmark: regions and obstacles (docs/math.md §4.4, §4.5).
//   BM_Regions/k: k robots (uniform in [-10, 10]^2, speeds 1..5), an
//     L-shaped source region (two convex pieces) and a triangular
//     destination region; counter worst_gap.
//   BM_Obstacles/k/g: k robots, four octagons of 8 vertices (random
//     positions, none containing S, D or a start), --gap 10^-g; counters
//     mean_gap, worst_gap, optimal (the fraction whose interval closed to
//     the gap) and median_s (the median time of one solve, seconds).
// Fixed seeds; 10 instances each, cycled.
// Run: ./build/bench/bench_world
#include <ponyx/obstacles.hpp>
#include <ponyx/solve.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace {

using ponyx::Instance;
using ponyx::Point_2;
using ponyx::Rational;

std::vector<ponyx::Robot> robots(std::mt19937& g, int k) {
  std::uniform_int_distribution<int> c(-10, 10), v(1, 5);
  std::vector<ponyx::Robot> out;
  for (int i = 0; i < k; ++i) out.push_back({"r" + std::to_string(i), {c(g), c(g)}, v(g)});
  return out;
}

std::vector<Instance> regions(int k) {
  std::mt19937 g(11 + k);
  std::uniform_int_distribution<int> c(-10, 10);
  std::vector<Instance> all;
  for (int t = 0; t < 10; ++t) {
    Instance in;
    in.robots = robots(g, k);
    const int x = c(g) - 12, y = c(g);
    in.source_region = {{x, y}, {x + 4, y}, {x + 4, y + 2}, {x + 2, y + 2}, {x + 2, y + 4}, {x, y + 4}};
    in.source = in.source_region[0];
    const int u = c(g) + 12, w = c(g);
    in.destination_region = {{u, w}, {u + 3, w}, {u, w + 2}};
    in.destination = in.destination_region[0];
    all.push_back(in);
  }
  return all;
}

// An octagon of width 6 with its lower left corner at (x, y).
std::vector<Point_2> octagon(int x, int y) {
  const int p[8][2] = {{2, 0}, {4, 0}, {6, 2}, {6, 4}, {4, 6}, {2, 6}, {0, 4}, {0, 2}};
  std::vector<Point_2> out;
  for (const auto& q : p) out.push_back({x + q[0], y + q[1]});
  return out;
}

std::vector<Instance> obstacles(int k) {
  std::mt19937 g(23 + k);
  std::uniform_int_distribution<int> c(-12, 6);
  std::vector<Instance> all;
  while (all.size() < 10) {
    Instance in;
    in.source = {-16, 0};
    in.destination = {16, 0};
    in.robots = robots(g, k);
    for (int i = 0; i < 4; ++i)
      in.obstacles.push_back({"o" + std::to_string(i), "building", octagon(c(g), c(g))});
    bool clear = true;
    std::vector<Point_2> pts{in.source, in.destination};
    for (const auto& r : in.robots) pts.push_back(r.position);
    for (const auto& o : in.obstacles)
      for (const Point_2& p : pts) clear = clear && !(o.polygon[7].x < p.x && p.x < o.polygon[2].x && o.polygon[0].y < p.y && p.y < o.polygon[4].y);
    if (clear) all.push_back(in);
  }
  return all;
}

void BM_Regions(benchmark::State& state) {
  const std::vector<Instance> all = regions(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  double worst = 0;
  for (auto _ : state) {
    const ponyx::Result r = ponyx::solve(all[i++ % all.size()], ponyx::Method::automatic, {});
    benchmark::DoNotOptimize(r.delivery_time.lower);
    worst = std::max(worst, r.relative_gap.value_or(0));
  }
  state.counters["worst_gap"] = worst;
}

void BM_Obstacles(benchmark::State& state) {
  const std::vector<Instance> all = obstacles(static_cast<int>(state.range(0)));
  ponyx::Solve_options o;
  o.exact.gap = std::pow(10.0, -static_cast<double>(state.range(1)));
  std::size_t i = 0;
  double worst = 0, sum = 0, closed = 0, n = 0;
  std::vector<double> seconds;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const ponyx::Result r = ponyx::solve(all[i++ % all.size()], ponyx::Method::automatic, o);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(r.delivery_time.lower);
    const double gap = r.relative_gap.value_or(0);
    worst = std::max(worst, gap);
    sum += gap;
    closed += r.status == "optimal";
    n += 1;
  }
  state.counters["worst_gap"] = worst;
  state.counters["mean_gap"] = sum / n;
  state.counters["optimal"] = closed / n;
  std::sort(seconds.begin(), seconds.end());
  state.counters["median_s"] = seconds[seconds.size() / 2];
}

}  // namespace

BENCHMARK(BM_Regions)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Obstacles)
    ->Args({1, 9})
    ->Args({2, 6})
    ->Args({3, 6})
    ->Args({2, 9})
    ->Args({3, 9})
    ->Args({4, 6})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
