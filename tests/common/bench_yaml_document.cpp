// What the bounded loader (common/yaml_document: text check + the event pre-scan + yaml-cpp's
// load) costs against yaml-cpp's load alone, on the shipped files the runs read most: the Nav2
// params of the default suite and a scenario. Figures: results/BENCHMARKS.md.
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include "common/yaml_document.hpp"
#include "common/yaml_params.hpp"

namespace {

const char* kFiles[] = {"scenarios/params/orchard_nav2_params.yaml", "scenarios/default/_base.yaml"};

void BM_YamlCppLoadFile(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(YAML::LoadFile(kFiles[state.range(0)]));
}
BENCHMARK(BM_YamlCppLoadFile)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_LoadYamlDocument(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ob::loadYamlDocument(kFiles[state.range(0)]));
}
BENCHMARK(BM_LoadYamlDocument)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

//! The whole of YamlParams::loadFile (the above plus the duplicate-key walk).
void BM_YamlParamsLoadFile(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ob::YamlParams::loadFile(kFiles[state.range(0)]));
}
BENCHMARK(BM_YamlParamsLoadFile)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

//! The 400-byte "billion laughs" file, refused from its counts.
void BM_AliasBombRefused(benchmark::State& state) {
  const char* path = "tests/common/bad_inputs/files/alias_bomb.yaml";
  for (auto _ : state) {
    try {
      ob::loadYamlDocument(path);
    } catch (const ob::UserError&) {
    }
  }
}
BENCHMARK(BM_AliasBombRefused)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
