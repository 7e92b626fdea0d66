// SPDX-License-Identifier: LGPL-3.0-or-later
// Google Benchmark: the certified two-robot solver against the plain double
// solvers (float-sampling, and float-newton, the lean one) on the same
// random instances (fixed seed; a = 0 and a > 0; all cases), with the
// exact-fallback rate and the ratio of median times.
// Run: ./build/bench/bench_two_robot
#include <ponyx/io.hpp>
#include <ponyx/lab/float_solvers.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/lab/validate.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

namespace {

const std::vector<ponyx::Instance>& instances() {
  static const std::vector<ponyx::Instance> all = ponyx::make_family("uniform", 10000, 2026);
  return all;
}

void run_certified(benchmark::State& state, ponyx::Algebraic_output level) {
  const auto& all = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve(all[i++ % all.size()], ponyx::Method::two_robot, {64, level});
    benchmark::DoNotOptimize(r.delivery_time.lower);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TwoRobotCertified(benchmark::State& state) {
  run_certified(state, ponyx::Algebraic_output::none);
  // The exact-kernel fallback rate over the 10^4 instances (goal: < 0.1 %).
  static const double rate = [] {
    std::size_t with_fallback = 0;
    for (const ponyx::Instance& in : instances()) {
      ponyx::Solve_options o;
      o.statistics = true;
      for (const auto& [name, count] : ponyx::solve(in, ponyx::Method::two_robot, o).statistics)
        if (name == "exact_fallbacks" && count > 0) ++with_fallback;
    }
    return static_cast<double>(with_fallback) / static_cast<double>(instances().size());
  }();
  state.counters["fallback_rate"] = rate;
}
void BM_TwoRobotCertifiedWithParameter(benchmark::State& state) {
  run_certified(state, ponyx::Algebraic_output::parameter);
}
// Descriptions of every value of data/paper/circle3.json (a tangent case:
// s of degree 24, x, y and T of degree 90 after the norm over Q(a)).
void BM_TwoRobotDescribeAllCircle3(benchmark::State& state) {
  std::ifstream file(std::string(PONYX_DATA_DIR) + "/paper/circle3.json");
  std::stringstream text;
  text << file.rdbuf();
  const ponyx::Instance in = ponyx::parse_instance(text.str());
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve(in, ponyx::Method::two_robot, ponyx::describing(ponyx::Algebraic_output::all));
    benchmark::DoNotOptimize(r.delivery_time.lower);
  }
}
void run_double(benchmark::State& state, ponyx::Float_result (*solver)(const ponyx::Instance&)) {
  const auto& all = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Float_result r = solver(all[i++ % all.size()]);
    benchmark::DoNotOptimize(r.T);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_TwoRobotDouble(benchmark::State& state) {
  run_double(state, [](const ponyx::Instance& in) { return ponyx::float_sampling(in); });
}
void BM_TwoRobotDoubleNewton(benchmark::State& state) { run_double(state, ponyx::float_newton); }
void BM_Online(benchmark::State& state) {
  const auto& all = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve(all[i++ % all.size()], ponyx::Method::online, {64, ponyx::Algebraic_output::none});
    benchmark::DoNotOptimize(r.delivery_time.lower);
  }
  state.SetItemsProcessed(state.iterations());
}

// Issue 8's ratio is of medians per instance: each instance timed alone
// (certified, enclosures only, then the double solver), once.
void BM_TwoRobotMedianRatio(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  const auto& all = instances();
  std::vector<double> cert, dbl, lean;
  for (auto _ : state) {
    cert.clear();
    dbl.clear();
    lean.clear();
    for (const ponyx::Instance& in : all) {
      auto t0 = clock::now();
      ponyx::Result r = ponyx::solve(in, ponyx::Method::two_robot, {64, ponyx::Algebraic_output::none});
      auto t1 = clock::now();
      ponyx::Float_result d = ponyx::float_sampling(in);
      auto t2 = clock::now();
      ponyx::Float_result n = ponyx::float_newton(in);
      auto t3 = clock::now();
      benchmark::DoNotOptimize(r.delivery_time.lower);
      benchmark::DoNotOptimize(d.T);
      benchmark::DoNotOptimize(n.T);
      cert.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      dbl.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      lean.push_back(std::chrono::duration<double, std::micro>(t3 - t2).count());
    }
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  auto p99 = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() * 99 / 100, v.end());
    return v[v.size() * 99 / 100];
  };
  state.counters["certified_median_us"] = median(cert);
  state.counters["double_median_us"] = median(dbl);
  state.counters["median_ratio"] = median(cert) / median(dbl);
  state.counters["newton_median_us"] = median(lean);
  state.counters["median_ratio_newton"] = median(cert) / median(lean);
  state.counters["certified_p99_us"] = p99(cert);
}

}  // namespace

BENCHMARK(BM_TwoRobotCertified)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotCertifiedWithParameter)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotDescribeAllCircle3)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotDouble)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotDoubleNewton)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_Online)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotMedianRatio)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
