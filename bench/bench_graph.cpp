// SPDX-License-Identifier: LGPL-3.0-or-later
// Google Benchmark: fast delivery on road-like graphs (src/solvers/graph_delivery.cpp).
// Instances as scripts/road_graph.py draws them: a side x side grid, each
// grid edge kept with probability 0.95 and a diagonal in each cell with
// probability 0.6 (about 2.5 edges a node), integer lengths 80-120 (113-170
// for diagonals); k agents at random nodes with speeds 1-10 in tenths,
// released at 0; the package from one corner to the opposite one (fixed
// seed). Arguments: side, k. The graph is built outside the timed loop.
// Counters: nodes, edges, agent labels, package states.
// Run: ./build/bench/bench_graph
#include <ponyx/graph_delivery.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

struct Road {
  std::size_t n;
  std::vector<ponyx::Graph_edge> edges;
  std::vector<ponyx::Graph_agent> agents;
};

Road make(std::size_t side, std::size_t k, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto uniform = [&](long lo, long hi) { return lo + static_cast<long>(g() % static_cast<unsigned long>(hi - lo + 1)); };
  auto chance = [&](double p) { return static_cast<double>(g() >> 11) * 0x1p-53 < p; };
  Road r{side * side, {}, {}};
  const auto node = [&](std::size_t i, std::size_t j) { return i * side + j; };
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j) {
      if (j + 1 < side && chance(0.95)) r.edges.push_back({node(i, j), node(i, j + 1), uniform(80, 120)});
      if (i + 1 < side && chance(0.95)) r.edges.push_back({node(i, j), node(i + 1, j), uniform(80, 120)});
      if (i + 1 < side && j + 1 < side && chance(0.6)) {
        if (chance(0.5))
          r.edges.push_back({node(i, j), node(i + 1, j + 1), uniform(113, 170)});
        else
          r.edges.push_back({node(i, j + 1), node(i + 1, j), uniform(113, 170)});
      }
    }
  for (std::size_t a = 0; a < k; ++a) {
    ponyx::Rational v(uniform(10, 100), 10);
    v.canonicalize();
    r.agents.push_back({"a" + std::to_string(a), static_cast<std::size_t>(g() % r.n), v});
  }
  return r;
}

void BM_GraphRoad(benchmark::State& state) {
  const std::size_t side = static_cast<std::size_t>(state.range(0)), k = static_cast<std::size_t>(state.range(1));
  const Road road = make(side, k, 1000 * side + k);
  ponyx::Graph_delivery d;
  for (auto _ : state) {
    d = ponyx::fast_delivery(road.n, road.edges, road.agents, 0, road.n - 1);
    benchmark::DoNotOptimize(d.time);
  }
  state.counters["nodes"] = static_cast<double>(road.n);
  state.counters["edges"] = static_cast<double>(road.edges.size());
  state.counters["agent_labels"] = static_cast<double>(d.agent_labels);
  state.counters["package_states"] = static_cast<double>(d.package_states);
}

}  // namespace

// Growth in n (10^4 .. 10^6 nodes) at k = 10 and 100, and in k (1 .. 10^4)
// at n = 10^5 (bench/plot_graph_growth.py draws both).
BENCHMARK(BM_GraphRoad)
    ->ArgsProduct({{100, 173, 316, 548, 1000}, {10, 100}})
    ->ArgsProduct({{316}, {1, 1000, 10000}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_MAIN();
