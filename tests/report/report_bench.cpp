// Cost of the report on a suite the size of `full` (30 seeds): the statistics (dominated by the
// bootstrap intervals) and the whole report with its figures. Figures: results/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include "report/analysis.hpp"
#include "report/report.hpp"
#include "tests/runner/support/synthetic_results.hpp"

namespace {

const std::string& folder() {
  static const std::string dir = ob::test::exampleFolder("bench_report", 30);
  return dir;
}

void BM_Analyse(benchmark::State& state) {
  const auto rs = ob::report::loadResultSet(folder());
  for (auto _ : state) benchmark::DoNotOptimize(ob::report::analyse(rs));
  state.counters["goal_records"] = static_cast<double>(rs.records.size());
}
BENCHMARK(BM_Analyse)->Unit(benchmark::kMillisecond);

void BM_WriteReport(benchmark::State& state) {
  ob::report::ReportOptions o;
  o.out_dir = folder() + "/bench_out";
  for (auto _ : state) benchmark::DoNotOptimize(ob::report::writeReport(folder(), o));
}
BENCHMARK(BM_WriteReport)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
