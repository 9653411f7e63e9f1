// bench_onnx_yolo_seg: tools/segmenters/onnx_yolo_seg (Node.js + ONNX Runtime) as an external
// segmenter, one 640x400 procedural rgb8 frame out (no depth: YOLO does not use it), instance
// masks back; wall time per frame, the child's included.
//   /0 numpy_segmenter.py --null   the Python protocol client doing no work (the reference)
//   /1 onnx_yolo_seg.mjs --null    the Node client doing no work (no model loaded)
//   /2 onnx_yolo_seg.mjs --model tests/fixtures/perception/yolov8_seg_fixture.onnx
//      (the fixture net of scripts/make_onnx_fixture.py: 160x160 input, NOT a trained model)
// Counters (from the client's --timing stderr lines): model_ms, the client's whole per-frame
// work (letterbox, ONNX Runtime, decode, masks); ort_ms, ONNX Runtime's run() alone;
// overhead_ms = round trip - model_ms; convert_ms, the part of it the harness spends making the
// class image of the instances. Figures: results/BENCHMARKS.md. Never asserted on.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pipeline/perception/external_segmenter.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {

const std::string kClientDir = OB_ONNX_CLIENT_DIR;
const std::string kToolsDir = OB_TOOLS_SEGMENTERS;

const test::SyntheticFrame& frame640() {
  static const test::SyntheticFrame f = test::makeSyntheticFrame({640, 400}, 42);
  return f;
}

double numberAfter(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  return at == std::string::npos ? -1.0 : std::stod(line.substr(at + key.size()));
}

void BM_OnnxYoloSegRoundTrip(benchmark::State& state) {
  ExternalParams p;
  p.timeout = 30.0;
  p.startup_timeout = 60.0;
  if (state.range(0) == 0) {
    std::string python;
    for (const std::string cand : {"python3", "/usr/bin/python3"})
      if (python.empty() && std::system((cand + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0)
        python = cand;
    if (python.empty()) {
      state.SkipWithError("no python3 with numpy");
      return;
    }
    p.command = {python, "-B", kToolsDir + "/numpy_segmenter.py", "--timing", "--null"};
  } else {
    if (std::system("node --version >/dev/null 2>&1") != 0 ||
        !std::filesystem::exists(kClientDir + "/node_modules/onnxruntime-node/package.json")) {
      state.SkipWithError("node or onnxruntime-node missing (tools/segmenters/onnx_yolo_seg/install)");
      return;
    }
    p.command = {"node", kClientDir + "/onnx_yolo_seg.mjs", "--timing"};
    if (state.range(0) == 1) {
      p.command.push_back("--null");
    } else {
      p.command.push_back("--model");
      p.command.push_back("tests/fixtures/perception/yolov8_seg_fixture.onnx");
    }
  }
  double model_ms = 0.0, ort_ms = 0.0;
  int lines = 0;
  ExternalSegmenter seg(p, [&](const std::string& line) {
    const double m = numberAfter(line, "segment_ms=");
    if (m < 0) return;
    model_ms += m;
    ort_ms += std::max(0.0, numberAfter(line, "ort_ms="));
    ++lines;
  });
  const auto& f = frame640();
  seg.segment({&f.rgb, nullptr, nullptr});  // start and handshake outside the timing
  // 50 untimed frames: V8 compiles the client's hot loops only after many calls (the first
  // frames take 10x the steady state).
  for (int k = 0; k < 50; ++k) seg.segment({&f.rgb, nullptr, nullptr});
  const double warm_total = seg.stats().total_s, warm_convert = seg.stats().convert_s;
  const auto warm_frames = seg.stats().frames;
  model_ms = ort_ms = 0.0;
  lines = 0;
  std::size_t instances = 0;
  for (auto _ : state) instances = seg.segment({&f.rgb, nullptr, nullptr}).instances.size();
  const auto& st = seg.stats();
  const double frames = static_cast<double>(st.frames - warm_frames);
  const double round_trip_ms = frames > 0 ? 1e3 * (st.total_s - warm_total) / frames : 0.0;
  const double mean_model_ms = lines > 0 ? model_ms / lines : 0.0;
  state.counters["startup_s"] = st.startup_s;
  state.counters["model_ms"] = mean_model_ms;
  state.counters["ort_ms"] = lines > 0 ? ort_ms / lines : 0.0;
  state.counters["overhead_ms"] = round_trip_ms - mean_model_ms;
  state.counters["convert_ms"] = frames > 0 ? 1e3 * (st.convert_s - warm_convert) / frames : 0.0;
  state.counters["instances"] = static_cast<double>(instances);
}
BENCHMARK(BM_OnnxYoloSegRoundTrip)->Arg(0)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ob::perception

BENCHMARK_MAIN();
