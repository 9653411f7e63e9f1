// The yolov8-onnx back-end on the fixture of scripts/make_onnx_fixture.py: a network with exactly
// the YOLOv8-seg output layout whose detections were designed in advance. The script decodes the
// same test images independently (numpy letterbox, torch forward, Ultralytics' NMS and box
// scaling) into tests/fixtures/perception/yolov8_seg_fixture.json; the C++ decoder must return
// those boxes, classes and scores, and masks that cover the shapes the prototypes encode.
#include "pipeline/perception/yolo_segmenter.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace ob::perception {
namespace {

const char* kFixture = "tests/fixtures/perception/yolov8_seg_fixture.onnx";

nlohmann::json expected() {
  return nlohmann::json::parse(readFile("tests/fixtures/perception/yolov8_seg_fixture.json"));
}

std::unique_ptr<YoloSegmenter> fixtureSegmenter(float iou = 0.7F) {
  YoloParams params;
  params.model = kFixture;
  params.decode.iou = iou;
  return std::make_unique<YoloSegmenter>(params);
}

//! The test image the script renders from the same spec.
msgs::Image render(const nlohmann::json& spec) {
  const int w = spec["size"][0], h = spec["size"][1];
  auto im =
      msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), msgs::encodings::kRgb8);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      nlohmann::json colour = spec["background"];
      if (!spec["disk"].is_null()) {
        const int cx = spec["disk"][0][0], cy = spec["disk"][0][1], r = spec["disk"][1];
        if ((u - cx) * (u - cx) + (v - cy) * (v - cy) <= r * r) colour = spec["disk"][2];
      }
      for (int c = 0; c < 3; ++c) im.row<std::uint8_t>(static_cast<std::uint32_t>(v))[3 * u + c] = colour[c];
    }
  }
  return im;
}

//! IoU of an instance's mask with the pixels where `inside(u, v)` holds.
template <class F>
double maskIou(const Instance& inst, int w, int h, F inside) {
  std::size_t inter = 0, uni = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int mu = u - inst.mask_roi.x, mv = v - inst.mask_roi.y;
      const bool m = mu >= 0 && mv >= 0 && mu < inst.mask_roi.width && mv < inst.mask_roi.height &&
                     inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(mv))[mu] != 0;
      const bool t = inside(u, v);
      inter += m && t;
      uni += m || t;
    }
  }
  return uni ? static_cast<double>(inter) / uni : 0.0;
}

void expectDetections(const std::vector<YoloDetection>& got, const nlohmann::json& want,
                      const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].class_id, want[i]["class_id"].get<int>()) << what << " #" << i;
    // The script's 2x2 average and OpenCV's bilinear halving round differently by < 1/255.
    EXPECT_NEAR(got[i].score, want[i]["score"].get<double>(), 2e-3) << what << " #" << i;
    EXPECT_NEAR(got[i].box.x1, want[i]["box"][0].get<double>(), 1e-3) << what << " #" << i;
    EXPECT_NEAR(got[i].box.y1, want[i]["box"][1].get<double>(), 1e-3) << what << " #" << i;
    EXPECT_NEAR(got[i].box.x2, want[i]["box"][2].get<double>(), 1e-3) << what << " #" << i;
    EXPECT_NEAR(got[i].box.y2, want[i]["box"][3].get<double>(), 1e-3) << what << " #" << i;
  }
}

TEST(YoloSegmenter, ReadsTheModelsOwnInputSizeAndNames) {
  const auto seg = fixtureSegmenter();
  EXPECT_EQ(seg->inputWidth(), 160);
  EXPECT_EQ(seg->inputHeight(), 160);
  EXPECT_EQ(seg->modelInfo().opset, 12);
  EXPECT_EQ(seg->modelInfo().input_name, "images");
  EXPECT_EQ(seg->modelInfo().metadata.at("task"), "segment");
  const auto names = parseUltralyticsNames(seg->modelInfo().metadata.at("names"));
  EXPECT_EQ(names.at(0), "obstacle");
  EXPECT_EQ(names.at(1), "traversable");
}

TEST(YoloSegmenter, DecodesTheDetectionsTheFixtureEncodes) {
  const auto fixture = expected();
  auto seg = fixtureSegmenter();
  for (const auto& [name, image] : fixture["images"].items()) {
    const msgs::Image rgb = render(image["spec"]);
    seg->segment({&rgb, nullptr, nullptr});
    expectDetections(seg->lastDetections(), image["detections"], name);
  }
  // A looser NMS keeps the near-duplicate of A (IoU 0.85 < 0.9).
  auto loose = fixtureSegmenter(0.9F);
  const msgs::Image rgb = render(fixture["images"]["green_disk"]["spec"]);
  loose->segment({&rgb, nullptr, nullptr});
  expectDetections(loose->lastDetections(), fixture["images"]["green_disk"]["detections_iou_0_9"], "iou 0.9");
}

//! Unpacks numpy.packbits hex (MSB first) into 0/1 values.
std::vector<std::uint8_t> unpackBits(const std::string& hex, std::size_t n) {
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int byte = std::stoi(hex.substr(2 * (i / 8), 2), nullptr, 16);
    out[i] = static_cast<std::uint8_t>((byte >> (7 - i % 8)) & 1);
  }
  return out;
}

TEST(YoloSegmenter, InputResolutionMasksMatchUltralyticsProcessMask) {
  const auto fixture = expected();
  auto seg = fixtureSegmenter();
  for (const auto& [name, image] : fixture["images"].items()) {
    const msgs::Image rgb = render(image["spec"]);
    seg->segment({&rgb, nullptr, nullptr});
    const auto& protos = seg->lastPrototypes();
    ASSERT_EQ(protos.mh, 40);
    ASSERT_EQ(seg->lastDetections().size(), image["detections"].size());
    for (std::size_t i = 0; i < seg->lastDetections().size(); ++i) {
      const auto mine = yoloInputMask(seg->lastDetections()[i], protos.data.data(), protos.nm, protos.mh,
                                      protos.mw, seg->inputWidth(), seg->inputHeight());
      const auto theirs = unpackBits(image["detections"][i]["input_mask_bits"], 160 * 160);
      std::size_t differ = 0, area = 0;
      for (std::size_t k = 0; k < theirs.size(); ++k) {
        differ += (mine[k] != 0) != (theirs[k] != 0);
        area += theirs[k];
      }
      // Bilinear weights in float differ between OpenCV and torch only at logits ~ 0.
      EXPECT_LE(differ, area / 200 + 2)
          << name << " #" << i << ": " << differ << " of " << area << " px differ";
      EXPECT_GT(area, 100U) << name << " #" << i;
    }
  }
}

TEST(YoloSegmenter, MasksCoverWhatThePrototypesEncode) {
  const auto fixture = expected();
  auto seg = fixtureSegmenter();
  const msgs::Image rgb = render(fixture["images"]["green_disk"]["spec"]);
  const Segmentation out = seg->segment({&rgb, nullptr, nullptr});
  ASSERT_EQ(out.instances.size(), 3U);
  const int w = 320, h = 200;
  // The crop happens at prototype resolution (stride 4, i.e. 8 px of this image), so mask edges
  // sit up to a prototype cell inside the box, as in Ultralytics without retina_masks.
  // B (obstacle, constant prototype): the box [210, 270) x [100, 180).
  const Instance& b = out.instances[0];
  EXPECT_EQ(b.seg_class, msgs::SegClass::kObstacle);
  EXPECT_GT(maskIou(b, w, h, [](int u, int v) { return u >= 210 && u < 270 && v >= 100 && v < 180; }), 0.75);
  // A (traversable, excess-green prototype): the green disk of radius 30 at (120, 80).
  const Instance& a = out.instances[1];
  EXPECT_EQ(a.seg_class, msgs::SegClass::kTraversable);
  EXPECT_NEAR(a.confidence, fixture["images"]["green_disk"]["detections"][1]["score"].get<double>(), 2e-3);
  EXPECT_GT(maskIou(a, w, h, [](int u, int v) { return (u - 120) * (u - 120) + (v - 80) * (v - 80) <= 900; }),
            0.8);
  // C (obstacle on A's box): the box [80, 160) x [50, 110).
  const Instance& c = out.instances[2];
  EXPECT_GT(maskIou(c, w, h, [](int u, int v) { return u >= 80 && u < 160 && v >= 50 && v < 110; }), 0.7);
  // The class image: the disk is traversable (the paper's OR wins), the rest of C's box obstacle.
  auto cls = [&](int u, int v) { return static_cast<msgs::SegClass>(out.classes.row<std::uint8_t>(v)[u]); };
  EXPECT_EQ(cls(120, 80), msgs::SegClass::kTraversable);
  EXPECT_EQ(cls(85, 55), msgs::SegClass::kObstacle);
  EXPECT_EQ(cls(20, 20), msgs::SegClass::kBackground);
}

TEST(YoloDecode, LetterboxMatchesUltralytics) {
  Letterbox lb = computeLetterbox(640, 400, 640, 640);
  EXPECT_DOUBLE_EQ(lb.gain, 1.0);
  EXPECT_EQ(lb.pad_top, 120);
  EXPECT_EQ(lb.pad_bottom, 120);
  EXPECT_EQ(lb.pad_left, 0);
  lb = computeLetterbox(1280, 720, 640, 640);
  EXPECT_EQ(lb.resized_width, 640);
  EXPECT_EQ(lb.resized_height, 360);
  EXPECT_EQ(lb.pad_top, 140);
  // An odd padding is split round(dh - 0.1) / round(dh + 0.1): 21 above, 22 below.
  lb = computeLetterbox(100, 73, 160, 160);
  EXPECT_EQ(lb.resized_height, 117);
  EXPECT_EQ(lb.pad_top, 21);
  EXPECT_EQ(lb.pad_bottom, 22);
}

TEST(YoloDecode, ThresholdIsStrictNmsIsClassAwareAndMaxDetCaps) {
  // 4 + 2 classes + 1 coefficient rows, 5 anchors.
  const int rows = 7, anchors = 5;
  std::vector<float> out(static_cast<std::size_t>(rows * anchors), 0.0F);
  auto set = [&](int a, float cx, float cy, float w, float h, float s0, float s1) {
    const float v[6] = {cx, cy, w, h, s0, s1};
    for (int r = 0; r < 6; ++r) out[static_cast<std::size_t>(r * anchors + a)] = v[r];
  };
  set(0, 50, 50, 20, 20, 0.0F, 0.9F);   // class 1
  set(1, 51, 50, 20, 20, 0.0F, 0.8F);   // class 1, IoU 0.9 with 0: suppressed
  set(2, 51, 50, 20, 20, 0.85F, 0.0F);  // class 0 at the same place: kept
  set(3, 10, 10, 4, 4, 0.25F, 0.0F);    // exactly at the threshold: not kept (score must be >)
  set(4, 90, 90, 10, 10, 0.3F, 0.1F);   // class 0
  const Letterbox lb = computeLetterbox(100, 100, 100, 100);
  YoloDecodeParams p;
  auto d = decodeYoloDetections(out.data(), rows, anchors, 1, lb, p);
  ASSERT_EQ(d.size(), 3U);
  EXPECT_FLOAT_EQ(d[0].score, 0.9F);
  EXPECT_EQ(d[1].class_id, 0);
  EXPECT_FLOAT_EQ(d[2].score, 0.3F);
  p.max_det = 2;
  EXPECT_EQ(decodeYoloDetections(out.data(), rows, anchors, 1, lb, p).size(), 2U);
}

TEST(YoloSegmenter, BadModelFilesAreOneLineUserErrors) {
  auto expectError = [](const std::string& path, const std::string& needle) {
    YoloParams params;
    params.model = path;
    try {
      YoloSegmenter seg(params);
      FAIL() << "expected a UserError for " << path;
    } catch (const UserError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(needle), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
  };
  expectError("tests/fixtures/perception/no_such_model.onnx", "cannot open");
  expectError("tests/fixtures/perception/yolov8_seg_fixture.json", "expected an ONNX model file");
  expectError("tests/fixtures/perception/dynamic_input.onnx",
              "expected a static shape [1, 3, H, W], got [?, 3, ?, ?]");
  // The part of a real Ultralytics head that OpenCV 4.5/4.6 cannot parse.
  if (!openCvParsesUltralyticsExports()) {
    expectError("tests/fixtures/perception/opencv46_yolov8_head.onnx",
                "real Ultralytics YOLOv8 exports need OpenCV >= 4.7.0");
    expectError("tests/fixtures/perception/opencv46_yolov8_head.onnx", "parseBias");
  } else {
    expectError("tests/fixtures/perception/opencv46_yolov8_head.onnx", "[1, 3, H, W]");
  }
  YoloParams none;
  EXPECT_THROW(YoloSegmenter{none}, UserError);
}

}  // namespace
}  // namespace ob::perception
