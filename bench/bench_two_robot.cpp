// Google Benchmark: the certified two-robot solver against the plain double
// solver (float-sampling) on the same random instances (fixed seed; a = 0
// and a > 0; all cases). Run: ./build/bench/bench_two_robot
#include <ponyx/float_solvers.hpp>
#include <ponyx/solve.hpp>
#include <ponyx/validate.hpp>

#include <benchmark/benchmark.h>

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

void BM_TwoRobotCertified(benchmark::State& state) { run_certified(state, ponyx::Algebraic_output::none); }
void BM_TwoRobotCertifiedWithParameter(benchmark::State& state) {
  run_certified(state, ponyx::Algebraic_output::parameter);
}
void BM_TwoRobotDouble(benchmark::State& state) {
  const auto& all = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Float_result r = ponyx::float_sampling(all[i++ % all.size()]);
    benchmark::DoNotOptimize(r.T);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_Online(benchmark::State& state) {
  const auto& all = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    ponyx::Result r = ponyx::solve(all[i++ % all.size()], ponyx::Method::online, {64, ponyx::Algebraic_output::none});
    benchmark::DoNotOptimize(r.delivery_time.lower);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_TwoRobotCertified)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotCertifiedWithParameter)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_TwoRobotDouble)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_Online)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_MAIN();
