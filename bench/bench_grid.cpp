// SPDX-License-Identifier: LGPL-3.0-or-later
// Google Benchmark: the implicit grid of Algorithm 3 (src/grid.cpp).
// Instances: S = (0, 0), D = (100, 0), k robots uniform in [0, 100] x [-50, 50]
// with one-decimal speeds in [1, 10] (fixed seed); eps' is chosen so that the
// bounding box of the grid holds about B vertices. Arguments: B, k, and
// goal-directed (1: A* with the L1/v_max bound) or plain Dijkstra (0).
// Counters: vertices labelled, box vertices, labelled vertices per second.
// Run: ./build/bench/bench_grid
#include <ponyx/grid.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

ponyx::Instance make(std::size_t k, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto r = [&](long lo, long hi, long den) {
    ponyx::Rational x(lo + static_cast<long>(g() % static_cast<unsigned long>(hi - lo + 1)), den);
    x.canonicalize();
    return x;
  };
  ponyx::Instance in{{0, 0}, {100, 0}, {}};
  for (std::size_t i = 0; i < k; ++i)
    in.robots.push_back({"r" + std::to_string(i), {r(0, 1000, 10), r(-500, 500, 10)}, r(10, 100, 10)});
  return in;
}

void BM_Grid(benchmark::State& state) {
  const double box = static_cast<double>(state.range(0));
  const std::size_t k = static_cast<std::size_t>(state.range(1));
  ponyx::Instance in = make(k, 7 + k);
  ponyx::Rational vmin = in.robots[0].speed;
  for (const auto& r : in.robots) vmin = std::min(vmin, r.speed);
  // box ~ (N + 1) x (N + 1) for robots spread over a 100 x 100 square: N = sqrt(box)
  const long N = std::lround(std::sqrt(box));
  ponyx::Solve_options o;
  o.bits = 32;
  o.grid.epsilon_prime = ponyx::Rational(static_cast<long>(k) * 100, N) / vmin;
  o.grid.goal_directed = state.range(2) != 0;
  o.grid.max_nodes = 100000000;
  ponyx::Grid_stats st;
  for (auto _ : state) {
    ponyx::Result res = ponyx::solve_grid(in, o, &st);
    benchmark::DoNotOptimize(res.delivery_time.lower);
  }
  state.counters["labelled"] = static_cast<double>(st.nodes_labelled);
  state.counters["box"] = st.box_nodes.get_d();
  state.counters["labelled_per_s"] =
      benchmark::Counter(static_cast<double>(st.nodes_labelled), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_Grid)
    ->ArgsProduct({{10000, 100000, 1000000, 10000000}, {2, 10, 32}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_MAIN();
