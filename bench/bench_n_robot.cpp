// SPDX-License-Identifier: LGPL-3.0-or-later
// Google Benchmark: the exact n-robot solver (src/n_robot.cpp) on random
// instances (points uniform in [0, 100]^2 with two decimals, speeds uniform
// in [1, 10]; fixed seed), n = 4 .. 64. Counters: chains solved and pruned
// prefixes per instance, and the fraction of the 2^n - 1 chains (for
// distinct speeds) that the branch and bound never had to solve; and fleets
// of 10^3 to 10^5 robots (BM_ExactFleet); one or two threads (BM_ExactThreads);
// one chain of k robots (BM_ChainFilter: the filter of docs/math.md §4.1;
// BM_ChainFull: solve_chain, the polish and the rational certificate); the
// cost of the target gap (BM_ExactGap).
// Run: ./build/bench/bench_n_robot
#include <ponyx/n_robot.hpp>
#include <ponyx/lab/validate.hpp>

#include "solvers/chain_filter.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

namespace {

std::vector<ponyx::Instance> make(std::size_t n, std::size_t count) {
  std::mt19937_64 g(4242 + n);
  std::vector<ponyx::Instance> all;
  for (std::size_t t = 0; t < count; ++t) all.push_back(ponyx::random_instance(g, n, 0, 10000, 100, 1000));
  return all;
}

void BM_ExactNRobot(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::vector<ponyx::Instance> all = make(n, 20);
  std::size_t i = 0;
  double chains = 0, pruned = 0, cheap = 0, instances = 0, worst_gap = 0;
  for (auto _ : state) {
    ponyx::Exact_stats st;
    ponyx::Result r = ponyx::solve_exact(all[i++ % all.size()], {}, &st);
    benchmark::DoNotOptimize(r.delivery_time.lower);
    chains += static_cast<double>(st.chains_solved);
    pruned += static_cast<double>(st.pruned);
    cheap += static_cast<double>(st.pruned_cheaply);
    worst_gap = std::max(worst_gap, *r.relative_gap);
    instances += 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["chains_solved"] = chains / instances;
  state.counters["pruned"] = pruned / instances;
  state.counters["pruned_cheaply"] = cheap / instances;
  state.counters["chains_never_solved"] = 1 - chains / instances / (std::ldexp(1.0, static_cast<int>(n)) - 1);
  state.counters["worst_gap"] = worst_gap;
}

// Fleets: n robots uniform in [-10, 10]^2 (three decimals), speeds uniform in
// [0.5, 3] (four decimals), S = (0, 0), D = (1, 0); one instance per n.
ponyx::Instance fleet(std::size_t n) {
  std::mt19937_64 g(77 + n);
  ponyx::Instance in{{0, 0}, {1, 0}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    ponyx::Rational x(static_cast<long>(g() % 20001) - 10000, 1000), y(static_cast<long>(g() % 20001) - 10000, 1000);
    ponyx::Rational v(static_cast<long>(5000 + g() % 25001), 10000);
    x.canonicalize(), y.canonicalize(), v.canonicalize();
    in.robots.push_back({"r" + std::to_string(i), {x, y}, v});
  }
  return in;
}

void BM_ExactFleet(benchmark::State& state) {
  const ponyx::Instance in = fleet(static_cast<std::size_t>(state.range(0)));
  double chains = 0, cheap = 0, runs = 0, gap = 0;
  for (auto _ : state) {
    ponyx::Exact_stats st;
    ponyx::Result r = ponyx::solve_exact(in, {}, &st);
    benchmark::DoNotOptimize(r.delivery_time.lower);
    chains += static_cast<double>(st.chains_solved);
    cheap += static_cast<double>(st.pruned_cheaply);
    gap = std::max(gap, *r.relative_gap);
    runs += 1;
  }
  state.counters["chains_solved"] = chains / runs;
  state.counters["pruned_cheaply"] = cheap / runs;
  state.counters["relative_gap"] = gap;
}

// The random instances of BM_ExactNRobot, the children of each node solved
// on state.range(1) threads (Exact_options::threads; the result is the
// same): the speed-up of the parallel branch and bound.
void BM_ExactThreads(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::vector<ponyx::Instance> all = make(n, 4);
  ponyx::Solve_options o;
  o.exact.threads = static_cast<unsigned>(state.range(1));
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve_exact(all[i++ % all.size()], o);
    benchmark::DoNotOptimize(r.delivery_time.lower);
  }
  state.SetItemsProcessed(state.iterations());
}

using Chains = std::vector<std::pair<ponyx::Instance, std::vector<std::size_t>>>;

// Each chain timed alone, in turn: the mean per chain, and the median as a
// counter.
template <class Solve>
void time_chains(benchmark::State& state, const Chains& chains, Solve solve) {
  std::vector<double> times;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [in, chain] = chains[i++ % chains.size()];
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(solve(in, chain));
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  state.counters["median_us"] = times[times.size() / 2];
  state.SetItemsProcessed(state.iterations());
}

bool filtered(const ponyx::Instance& in, const std::vector<std::size_t>& chain) {
  return ponyx::internal::filtered_chain(in, chain, 0).has_value();
}

// Chains of k robots with increasing speeds from the random instances of
// BM_ExactNRobot (n = 8), each timed alone: median and mean per chain.
template <class Solve>
void chain_benchmark(benchmark::State& state, Solve solve) {
  const std::size_t k = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 g(99 + k);
  Chains chains;
  for (const ponyx::Instance& in : make(8, 200)) {
    std::vector<std::size_t> order(in.robots.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), g);
    order.resize(k);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return in.robots[a].speed < in.robots[b].speed; });
    if (std::adjacent_find(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
          return in.robots[a].speed == in.robots[b].speed;
        }) == order.end())
      chains.emplace_back(in, order);
  }
  time_chains(state, chains, solve);
}

void BM_ChainFilter(benchmark::State& state) { chain_benchmark(state, filtered); }

// Chains where every robot carries (the common case in the search, where
// the filter's Newton step on the optimality conditions applies): the
// first k robots of random relay-like instances, robot j at distance ~j
// along SD with speed growing with j, and a random offset.
void BM_ChainFilterCarrying(benchmark::State& state) {
  const std::size_t k = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 g(1234 + k);
  Chains chains;
  for (int t = 0; t < 200; ++t) {
    ponyx::Instance in{{0, 0}, {static_cast<long>(k), 0}, {}};
    for (std::size_t j = 0; j < k; ++j) {
      const ponyx::Rational x(static_cast<long>(1000 * j + g() % 600), 1000), y(static_cast<long>(g() % 2001) - 1000, 1000);
      const ponyx::Rational v(static_cast<long>(1000 + 700 * j + g() % 300), 1000);
      in.robots.push_back({"r" + std::to_string(j), {x, y}, v});
    }
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), 0);
    chains.emplace_back(in, order);
  }
  time_chains(state, chains, filtered);
}

void BM_ChainFull(benchmark::State& state) {
  chain_benchmark(state, [](const ponyx::Instance& in, const std::vector<std::size_t>& c) {
    return ponyx::solve_chain(in, c).lower > 0;
  });
}

// The precision of docs/math.md §4.1, "Precision": random 8-robot instances
// at the target gap 10^-range (9: the default, long double; 30, 100, 300:
// the deciding chains certified again in MPFR).
void BM_ExactGap(benchmark::State& state) {
  const std::vector<ponyx::Instance> all = make(8, 20);
  ponyx::Solve_options o;
  o.exact.gap = std::pow(10.0, -static_cast<double>(state.range(0)));
  std::size_t i = 0, met = 0, runs = 0;
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve_exact(all[i++ % all.size()], o);
    benchmark::DoNotOptimize(r.delivery_time.lower);
    met += *r.relative_gap <= o.exact.gap;
    ++runs;
  }
  state.counters["gap_met"] = static_cast<double>(met) / static_cast<double>(runs);
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_ExactThreads)->Args({32, 1})->Args({32, 2})->Args({64, 1})->Args({64, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExactNRobot)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactFleet)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainFilter)->DenseRange(2, 8, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChainFilterCarrying)->DenseRange(2, 8, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ChainFull)->DenseRange(2, 8, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ExactGap)->Arg(9)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
