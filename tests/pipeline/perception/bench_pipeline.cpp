// bench_pipeline: per-frame cost of the perception pipeline at the OAK-D-like 640x400.
//   BM_PipelineFrameWithoutSegmenter  sync -> OR-merge -> mask AND depth -> cloud -> odom -> sink,
//                                     with a segmenter that hands back a precomputed result
//                                     (goal <= 2 ms); /1 adds a 5 cm voxel filter
//   BM_ForestSegment                  the forest back-end (goal <= 10 ms; the paper's yolov8n
//                                     took 32.9 ms on an i7)
//   BM_YoloFixtureSegment             the yolov8-onnx back-end on the 160x160 test fixture
//                                     (letterbox, OpenCV DNN forward, decode, masks)
//   BM_OracleSegment                  the oracle with every degradation on
//   BM_AnnotateFrame                  the ground truth (annotateFrame, 4 px closing) the runner
//                                     scores each segmented frame against; /0 without object
//                                     ids, /1 with one id per label component
//   BM_ExternalSegmenterRoundTrip     the external back-end, 640x400 RGB + 32FC1 depth out, a
//                                     class image back (wall time, the child's included):
//                                     /0 the C++ peer replying "all background" (the protocol's
//                                     own cost), /1 the NumPy client with --null (the same from
//                                     Python), /2 the NumPy client segmenting. Counters: model_ms
//                                     (the client's own segment() time, from its --timing
//                                     stderr lines), overhead_ms = round trip - model_ms
//                                     (goal: <= 3 ms), and convert_ms, the part of it spent
//                                     making instances of the class image (connected components)
// CPU time is the whole process's (OpenCV may use worker threads). Figures: results/BENCHMARKS.md.
// Never asserted on.
#include <benchmark/benchmark.h>

#include <memory>

#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/external_segmenter.hpp"
#include "pipeline/perception/forest_segmenter.hpp"
#include "pipeline/perception/oracle_segmenter.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "pipeline/perception/yolo_segmenter.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {

constexpr std::uint32_t kWidth = 640, kHeight = 400;

const test::SyntheticFrame& frame640() {
  static const test::SyntheticFrame f = test::makeSyntheticFrame({kWidth, kHeight}, 42);
  return f;
}

//! Hands back one precomputed segmentation: the pipeline's own cost, without a model.
class FixedSegmenter : public Segmenter {
 public:
  explicit FixedSegmenter(Segmentation seg) : seg_(std::move(seg)) {}
  std::string name() const override { return "fixed"; }
  Segmentation segment(const SegmenterInput& input) override {
    Segmentation out = seg_;
    out.header = input.rgb->header;
    return out;
  }

 private:
  Segmentation seg_;
};

struct CountingSink : CostmapSink {
  std::size_t points = 0;
  void addPointCloud(const std::string&, const msgs::Lazy<msgs::PointCloud>& cloud,
                     const msgs::Point&) override {
    points += cloud.get().size();
  }
  void addLaserScan(const std::string&, const msgs::Lazy<msgs::LaserScan>&,
                    const msgs::TransformStamped&) override {}
};

void BM_PipelineFrameWithoutSegmenter(benchmark::State& state) {
  const auto& f = frame640();
  const Segmentation precomputed = OracleSegmenter({}).segment({&f.rgb, nullptr, &f.labels});
  PerceptionConfig config;
  config.voxel_size = state.range(0) ? 0.05 : 0.0;
  config.max_range = 10.0;
  CountingSink sink;
  PerceptionPipeline pipeline(config, std::make_unique<FixedSegmenter>(precomputed), &sink);
  pipeline.setCameraInfo(f.camera_info);
  msgs::Pose pose;
  pipeline.addPose(msgs::Time{}, pose);
  auto rgb = std::make_shared<msgs::Image>(f.rgb);
  auto depth = std::make_shared<msgs::Image>(f.depth);
  std::int64_t k = 0;
  for (auto _ : state) {
    // A new stamp each frame (exact RGB/depth match), the pose known at it.
    const msgs::Time t = msgs::Time::fromNanoseconds(++k * 100'000'000);
    state.PauseTiming();
    pipeline.addPose(t, pose);
    auto r = std::make_shared<msgs::Image>(*rgb);
    auto d = std::make_shared<msgs::Image>(*depth);
    r->header.stamp = t;
    d->header.stamp = t;
    state.ResumeTiming();
    pipeline.addImage(r);
    pipeline.addDepth(d);
  }
  state.counters["points_per_frame"] = benchmark::Counter(static_cast<double>(sink.points) /
                                                          static_cast<double>(std::max<std::int64_t>(k, 1)));
}
BENCHMARK(BM_PipelineFrameWithoutSegmenter)
    ->Arg(0)
    ->Arg(1)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_ForestSegment(benchmark::State& state) {
  // Trained at setup on 320x200 procedural frames (the features are per 4-px cell, so a
  // 640x400 frame has 4x the cells: the measured cost is that of the full-size frame).
  std::vector<LabelledFrame> train;
  for (std::uint64_t s = 0; s < 8; ++s) {
    const auto t = test::makeSyntheticFrame({320, 200}, 100 + s);
    train.push_back({"train", t.rgb, t.depth, segClassesOfLabels(t.labels)});
  }
  ForestSegmenter forest(ForestModel::train(train, ForestTrainingParams{}));
  const auto& f = frame640();
  for (auto _ : state) benchmark::DoNotOptimize(forest.segment({&f.rgb, &f.depth, nullptr}));
  state.counters["trees"] = forest.model().trees();
}
BENCHMARK(BM_ForestSegment)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_YoloFixtureSegment(benchmark::State& state) {
  YoloParams params;
  params.model = "tests/fixtures/perception/yolov8_seg_fixture.onnx";
  YoloSegmenter yolo(params);
  const auto& f = frame640();
  for (auto _ : state) benchmark::DoNotOptimize(yolo.segment({&f.rgb, nullptr, nullptr}));
}
BENCHMARK(BM_YoloFixtureSegment)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_OracleSegment(benchmark::State& state) {
  OracleParams p;
  p.instance_drop_rate = 0.1;
  p.boundary_px = 2;
  p.miss_rate = 0.1;
  p.false_traversable_rate = 0.05;
  OracleSegmenter oracle(p);
  const auto& f = frame640();
  for (auto _ : state) benchmark::DoNotOptimize(oracle.segment({&f.rgb, nullptr, &f.labels}));
}
BENCHMARK(BM_OracleSegment)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_AnnotateFrame(benchmark::State& state) {
  const auto& f = frame640();
  // The synthetic frame has no object ids: one id per instance of the id-less annotation stands
  // in for the simulator's (an object per label component, a region per vegetation patch).
  std::vector<std::uint32_t> objects(static_cast<std::size_t>(kWidth) * kHeight, 0);
  const Annotation components = annotateFrame(f.labels, nullptr);
  for (std::size_t k = 0; k < components.instances.size(); ++k) {
    const Instance& inst = components.instances[k];
    for (int v = 0; v < inst.mask_roi.height; ++v)
      for (int u = 0; u < inst.mask_roi.width; ++u)
        if (inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(v))[u] != 0)
          objects[static_cast<std::size_t>(inst.mask_roi.y + v) * kWidth + inst.mask_roi.x + u] =
              static_cast<std::uint32_t>(k + 1);
  }
  const std::vector<std::uint32_t>* ids = state.range(0) ? &objects : nullptr;
  std::size_t instances = 0;
  for (auto _ : state) {
    const Annotation a = annotateFrame(f.labels, ids);
    instances = a.instances.size();
    benchmark::DoNotOptimize(a.classes.data.data());
  }
  state.counters["instances"] = static_cast<double>(instances);
}
BENCHMARK(BM_AnnotateFrame)->Arg(0)->Arg(1)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
//! A python3 that imports numpy, "" if none.
std::string pythonWithNumpy() {
  for (const std::string cand : {"python3", "/usr/bin/python3"})
    if (std::system((cand + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0) return cand;
  return "";
}

void BM_ExternalSegmenterRoundTrip(benchmark::State& state) {
  ExternalParams p;
  p.send_depth = true;
  p.timeout = 30.0;
  if (state.range(0) == 0) {
    p.command = {OB_SEGMENTER_PEER, "--mode", "null"};
  } else {
    const std::string python = pythonWithNumpy();
    if (python.empty()) {
      state.SkipWithError("no python3 with numpy");
      return;
    }
    p.command = {python, "-B", "numpy_segmenter.py", "--timing"};
    if (state.range(0) == 1) p.command.push_back("--null");
    p.working_dir = OB_TOOLS_SEGMENTERS;
  }
  // The client's own segment() time per frame, from its stderr (--timing).
  double model_ms = 0.0;
  int model_frames = 0;
  ExternalSegmenter seg(p, [&](const std::string& line) {
    const auto at = line.find("segment_ms=");
    if (at == std::string::npos) return;
    model_ms += std::stod(line.substr(at + 11));
    ++model_frames;
  });
  const auto& f = frame640();
  seg.setCameraInfo(f.camera_info);
  seg.segment({&f.rgb, &f.depth, nullptr});  // start and handshake outside the timing
  const double warm_total = seg.stats().total_s, warm_convert = seg.stats().convert_s;
  model_ms = 0.0;
  model_frames = 0;
  for (auto _ : state) benchmark::DoNotOptimize(seg.segment({&f.rgb, &f.depth, nullptr}));
  const auto& st = seg.stats();
  const double frames = static_cast<double>(st.frames - 1);
  const double round_trip_ms = frames > 0 ? 1e3 * (st.total_s - warm_total) / frames : 0.0;
  // The last frame's timing line may still be in the pipe: average over the lines that came.
  const double mean_model_ms = model_frames > 0 ? model_ms / model_frames : 0.0;
  state.counters["startup_s"] = st.startup_s;
  state.counters["model_ms"] = mean_model_ms;
  state.counters["overhead_ms"] = round_trip_ms - mean_model_ms;
  state.counters["convert_ms"] = frames > 0 ? 1e3 * (st.convert_s - warm_convert) / frames : 0.0;
}
BENCHMARK(BM_ExternalSegmenterRoundTrip)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ob::perception

BENCHMARK_MAIN();
