// tools/segmenters/onnx_yolo_seg (Node.js + ONNX Runtime) against the C++ yolov8-onnx back-end
// (OpenCV DNN) on the fixture net of scripts/make_onnx_fixture.py, whose decode tests
// (tests/pipeline/perception/yolo_segmenter_test.cpp) are the specification: the same frames must
// give the same instances through both, and the scores the fixture's JSON expects. Then the
// client's flags, class mapping, errors and determinism, all through the external protocol.
//
// Tolerances (the decode is the same; the two runtimes' float arithmetic is not):
//   score |delta| <= 1e-3 against OpenCV DNN, and <= 2e-3 against the script's JSON (as the C++
//   test). The fixture's class scores are sigmoids of the frame's mean colour (an AveragePool over
//   the letterboxed input): on the uniform "red" frame, whose input tensor is the same bit for
//   bit through both letterboxes, OpenCV DNN 4.6 gives 0.92027 and ONNX Runtime 0.92075 (torch,
//   in the script: 0.92059), so runtime differences reach 5e-4 there. Same class and class id,
//   mask ROI edges within 1 px, mask IoU >= 0.98 per instance, class image >= 99.5 % equal.
//
// Without node or tools/segmenters/onnx_yolo_seg/node_modules these tests skip, unless the build
// was configured with OB_REQUIRE_ONNX_CLIENT=ON (CI: .ci/run), where they fail instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "pipeline/perception/external_segmenter.hpp"
#include "pipeline/perception/yolo_segmenter.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {

const std::string kClientDir = OB_ONNX_CLIENT_DIR;
const std::string kFixture = "tests/fixtures/perception/yolov8_seg_fixture.onnx";
constexpr bool kRequired = OB_REQUIRE_ONNX_CLIENT != 0;

//! Why the client cannot run here, "" when it can.
std::string clientMissing() {
  if (std::system("node --version >/dev/null 2>&1") != 0) return "node is not on PATH";
  if (!std::filesystem::exists(kClientDir + "/node_modules/onnxruntime-node/package.json"))
    return kClientDir + "/node_modules has no onnxruntime-node (run tools/segmenters/onnx_yolo_seg/install)";
  return "";
}

#define REQUIRE_CLIENT()                                                                          \
  do {                                                                                            \
    const std::string missing = clientMissing();                                                  \
    if (!missing.empty()) {                                                                       \
      if (kRequired) FAIL() << missing << "; this build requires it (OB_REQUIRE_ONNX_CLIENT=ON)"; \
      GTEST_SKIP() << missing                                                                     \
                   << "; skipped because this build does not require the ONNX client "            \
                      "(configure with -DOB_REQUIRE_ONNX_CLIENT=ON to make this a failure)";      \
    }                                                                                             \
  } while (0)

ExternalParams clientParams(std::vector<std::string> flags, const std::string& model = kFixture) {
  ExternalParams p;
  p.command = {"node", kClientDir + "/onnx_yolo_seg.mjs"};
  if (!model.empty()) {
    p.command.push_back("--model");
    p.command.push_back(model);
  }
  p.command.insert(p.command.end(), flags.begin(), flags.end());
  p.timeout = 30.0;  // a loaded CI box; nothing here waits for a timeout
  p.startup_timeout = 60.0;
  return p;
}

nlohmann::json fixtureJson() {
  return nlohmann::json::parse(readFile("tests/fixtures/perception/yolov8_seg_fixture.json"));
}

//! The fixture script's test image (its spec: size, background colour, an optional disk), scaled
//! to `w` x `h` (the spec's own size when 0).
msgs::Image render(const nlohmann::json& spec, int w = 0, int h = 0) {
  const int sw = spec["size"][0], sh = spec["size"][1];
  if (w == 0) w = sw;
  if (h == 0) h = sh;
  auto im =
      msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), msgs::encodings::kRgb8);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      nlohmann::json colour = spec["background"];
      if (!spec["disk"].is_null()) {
        const double su = (u + 0.5) * sw / w - 0.5, sv = (v + 0.5) * sh / h - 0.5;
        const double cx = spec["disk"][0][0], cy = spec["disk"][0][1], r = spec["disk"][1];
        if ((su - cx) * (su - cx) + (sv - cy) * (sv - cy) <= r * r) colour = spec["disk"][2];
      }
      for (int c = 0; c < 3; ++c) im.row<std::uint8_t>(static_cast<std::uint32_t>(v))[3 * u + c] = colour[c];
    }
  }
  return im;
}

bool inMask(const Instance& inst, int u, int v) {
  const int mu = u - inst.mask_roi.x, mv = v - inst.mask_roi.y;
  return mu >= 0 && mv >= 0 && mu < inst.mask_roi.width && mv < inst.mask_roi.height &&
         inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(mv))[mu] != 0;
}

double maskIou(const Instance& a, const Instance& b, int w, int h) {
  std::size_t inter = 0, uni = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const bool ma = inMask(a, u, v), mb = inMask(b, u, v);
      inter += ma && mb;
      uni += ma || mb;
    }
  }
  return uni ? static_cast<double>(inter) / static_cast<double>(uni) : 1.0;
}

void expectSameInstances(const Segmentation& opencv, const Segmentation& node, int w, int h,
                         const std::string& what) {
  ASSERT_EQ(node.instances.size(), opencv.instances.size()) << what;
  for (std::size_t i = 0; i < node.instances.size(); ++i) {
    const Instance& a = opencv.instances[i];
    const Instance& b = node.instances[i];
    const std::string at = what + " #" + std::to_string(i);
    EXPECT_EQ(b.seg_class, a.seg_class) << at;
    EXPECT_EQ(b.class_id, a.class_id) << at;
    EXPECT_NEAR(b.confidence, a.confidence, 1e-3) << at;
    EXPECT_NEAR(b.mask_roi.x, a.mask_roi.x, 1) << at;
    EXPECT_NEAR(b.mask_roi.y, a.mask_roi.y, 1) << at;
    EXPECT_NEAR(b.mask_roi.x + b.mask_roi.width, a.mask_roi.x + a.mask_roi.width, 1) << at;
    EXPECT_NEAR(b.mask_roi.y + b.mask_roi.height, a.mask_roi.y + a.mask_roi.height, 1) << at;
    EXPECT_GE(maskIou(a, b, w, h), 0.98) << at;
  }
  std::size_t same = 0;
  for (std::size_t k = 0; k < node.classes.data.size(); ++k)
    same += node.classes.data[k] == opencv.classes.data[k];
  EXPECT_GE(static_cast<double>(same) / static_cast<double>(node.classes.data.size()), 0.995) << what;
}

TEST(OnnxYoloSegClient, SameInstancesAsTheOpenCvBackEndOnTheFixtureFrames) {
  REQUIRE_CLIENT();
  const auto fixture = fixtureJson();
  for (const float iou : {0.7F, 0.9F}) {
    YoloParams yp;
    yp.model = kFixture;
    yp.decode.iou = iou;
    YoloSegmenter opencv(yp);
    // The spec's own size (an exact 2x reduction into the 160x160 input), and sizes that take
    // the general bilinear path (4x, 640x400 as the harness's camera) and odd padding.
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{0, 0}, {640, 400}, {333, 211}}) {
      ExternalSegmenter node(clientParams({"--iou", iou > 0.8F ? "0.9" : "0.7"}));
      for (const auto& [name, image] : fixture["images"].items()) {
        const msgs::Image rgb = render(image["spec"], w, h);
        const std::string what = name + " " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                                 " iou " + std::to_string(iou);
        const Segmentation a = opencv.segment({&rgb, nullptr, nullptr});
        const Segmentation b = node.segment({&rgb, nullptr, nullptr});
        expectSameInstances(a, b, static_cast<int>(rgb.width), static_cast<int>(rgb.height), what);
        if (w == 0) {
          // And the scores the fixture script computed independently (numpy + torch).
          const auto& want = image[iou > 0.8F ? "detections_iou_0_9" : "detections"];
          if (want.is_null()) continue;
          ASSERT_EQ(b.instances.size(), want.size()) << what;
          for (std::size_t i = 0; i < want.size(); ++i) {
            EXPECT_EQ(b.instances[i].class_id, want[i]["class_id"].get<int>()) << what << " #" << i;
            EXPECT_NEAR(b.instances[i].confidence, want[i]["score"].get<double>(), 2e-3) << what << " #" << i;
          }
        }
      }
      EXPECT_EQ(node.replyForm(), "instances");
      EXPECT_EQ(node.childClasses(), "obstacle=obstacle, traversable=traversable");
    }
  }
}

TEST(OnnxYoloSegClient, SameInstancesOnARenderedOrchardLikeFrame) {
  REQUIRE_CLIENT();
  const test::SyntheticFrame f = test::makeSyntheticFrame({640, 400}, 42);
  YoloParams yp;
  yp.model = kFixture;
  YoloSegmenter opencv(yp);
  ExternalSegmenter node(clientParams({}));
  const Segmentation a = opencv.segment({&f.rgb, nullptr, nullptr});
  const Segmentation b = node.segment({&f.rgb, nullptr, nullptr});
  EXPECT_FALSE(a.instances.empty());
  expectSameInstances(a, b, 640, 400, "synthetic 640x400");
}

TEST(OnnxYoloSegClient, ADynamicExportTakesItsSizeFromTheMetadataOrTheFlag) {
  REQUIRE_CLIENT();
  // The fixture with its input declared [batch, 3, height, width] (export dynamic=True), which the
  // OpenCV back-end refuses; the client sizes it from the `imgsz` metadata ([160, 160]), or from
  // --imgsz rounded up to the stride (150 -> 160).
  const std::string dir = ::testing::TempDir() + "onnx_yolo_seg_dynamic";
  std::filesystem::create_directories(dir);
  const std::string dynamic = dir + "/fixture_dynamic.onnx";
  ASSERT_EQ(
      std::system(("node " + std::string(OB_TESTS_DIR) + "/make_dynamic_onnx.mjs " + kFixture + " " + dynamic)
                      .c_str()),
      0);
  YoloParams bad;
  bad.model = dynamic;
  EXPECT_THROW(YoloSegmenter{bad}, UserError);
  YoloParams yp;
  yp.model = kFixture;
  YoloSegmenter opencv(yp);
  const auto fixture = fixtureJson();
  for (const auto& flags : std::vector<std::vector<std::string>>{{}, {"--imgsz", "150"}}) {
    ExternalSegmenter node(clientParams(flags, dynamic));
    for (const auto& [name, image] : fixture["images"].items()) {
      const msgs::Image rgb = render(image["spec"], 640, 400);
      expectSameInstances(opencv.segment({&rgb, nullptr, nullptr}), node.segment({&rgb, nullptr, nullptr}),
                          640, 400, "dynamic " + name + (flags.empty() ? "" : " --imgsz 150"));
    }
  }
}

TEST(OnnxYoloSegClient, ConfidenceMaxDetAndTheClassMapFollowTheFlags) {
  REQUIRE_CLIENT();
  const auto fixture = fixtureJson();
  const msgs::Image rgb = render(fixture["images"]["green_disk"]["spec"]);
  auto classesOf = [&](const std::vector<std::string>& flags) {
    ExternalSegmenter node(clientParams(flags));
    std::vector<std::pair<int, msgs::SegClass>> out;
    for (const auto& inst : node.segment({&rgb, nullptr, nullptr}).instances)
      out.emplace_back(inst.class_id, inst.seg_class);
    return std::make_pair(out, node.childClasses());
  };
  using S = msgs::SegClass;
  // Default: B 0.70 (obstacle), A 0.60 (traversable), C 0.50 (obstacle).
  auto [all, ready] = classesOf({});
  EXPECT_EQ(all,
            (std::vector<std::pair<int, S>>{{0, S::kObstacle}, {1, S::kTraversable}, {0, S::kObstacle}}));
  EXPECT_EQ(classesOf({"--conf", "0.55"}).first.size(), 2U);
  EXPECT_EQ(classesOf({"--max-det", "1"}).first.size(), 1U);
  // Obstacles dropped by the map; by name and by id.
  auto [trav, ready2] = classesOf({"--map", "obstacle=background", "--map", "1=traversable"});
  EXPECT_EQ(trav, (std::vector<std::pair<int, S>>{{1, S::kTraversable}}));
  EXPECT_EQ(ready2, "obstacle=background, traversable=traversable");
  // A --map names only what it names: the rest is dropped.
  EXPECT_EQ(classesOf({"--map", "traversable=obstacle"}).first,
            (std::vector<std::pair<int, S>>{{1, S::kObstacle}}));
}

TEST(OnnxYoloSegClient, SameBytesWithMoreThreadsAndOnEveryRun) {
  REQUIRE_CLIENT();
  const test::SyntheticFrame f = test::makeSyntheticFrame({640, 400}, 7);
  auto run = [&](const std::string& threads) {
    ExternalSegmenter node(clientParams({"--threads", threads}));
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 2; ++k) {
      const Segmentation s = node.segment({&f.rgb, nullptr, nullptr});
      for (const auto& inst : s.instances) {
        const auto* c = reinterpret_cast<const std::uint8_t*>(&inst.confidence);
        bytes.insert(bytes.end(), c, c + sizeof(float));
        bytes.insert(bytes.end(), inst.mask.data.begin(), inst.mask.data.end());
      }
    }
    return bytes;
  };
  const auto one = run("1");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(run("1"), one);
  EXPECT_EQ(run("2"), one);
}

std::string failureOf(const ExternalParams& p) {
  ExternalSegmenter node(p);
  const msgs::Image rgb = render(fixtureJson()["images"]["red"]["spec"]);
  try {
    node.segment({&rgb, nullptr, nullptr});
  } catch (const SegmenterProcessError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OnnxYoloSegClient, BadModelsAndFlagsAreOneLineErrors) {
  REQUIRE_CLIENT();
  auto expectHas = [](const std::string& what, const std::string& needle) {
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  };
  // After HELLO: an ERROR message, the run fails with its text.
  expectHas(failureOf(clientParams({}, "tests/fixtures/perception/no_such_model.onnx")),
            "sent ERROR instead of READY: tests/fixtures/perception/no_such_model.onnx: cannot read the "
            "model (ENOENT)");
  expectHas(failureOf(clientParams({"--map", "grass=traversable"})),
            "--map grass: the model has no such class (its classes: 0=obstacle, 1=traversable)");
  expectHas(failureOf(clientParams({}, "tests/fixtures/perception/dynamic_input.onnx")),
            "expected a YOLOv8/11-seg model with one input and two outputs");
  expectHas(failureOf(clientParams({}, "tests/fixtures/perception/yolov8_seg_fixture.json")),
            "yolov8_seg_fixture.json: ");
  expectHas(failureOf(clientParams({"--imgsz", "320"})),
            "the model's input is static 160x160 (HxW), got 320x320");
  // Bad flags: exit 2 before HELLO is read, the flag's message as the last stderr line.
  expectHas(
      failureOf(clientParams({"--conf", "1.5"})),
      "exited with status 2) while the harness waited for READY (last stderr line: 'onnx_yolo_seg: error: "
      "--conf: expected a number in [0, 1], got '1.5'')");
  expectHas(failureOf(clientParams({"--map", "grass"})),
            "--map: expected NAME=traversable|obstacle|background");
  expectHas(failureOf(clientParams({}, "")), "--model: expected an ONNX file, got none");
}

TEST(OnnxYoloSegClient, NullRepliesNoInstancesWithoutAModel) {
  REQUIRE_CLIENT();
  ExternalSegmenter node(clientParams({"--null"}, ""));
  const test::SyntheticFrame f = test::makeSyntheticFrame({64, 40}, 1);
  const Segmentation s = node.segment({&f.rgb, nullptr, nullptr});
  EXPECT_TRUE(s.instances.empty());
  EXPECT_EQ(std::count(s.classes.data.begin(), s.classes.data.end(), std::uint8_t{2}),
            static_cast<long>(s.classes.data.size()));
}

}  // namespace
}  // namespace ob::perception
