// The `forest` back-end on procedural labelled frames (synthetic_scene.hpp): its flattened trees
// agree with OpenCV's RTrees::predict, a saved model loads back to the same predictions, bad model
// files are clear errors, and — the honest comparison — on held-out frames it beats the best
// excess-green colour threshold tuned on the same training frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "pipeline/perception/forest_segmenter.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {

LabelledFrame labelled(const test::SyntheticFrame& f, std::uint64_t seed) {
  return {"synthetic_" + std::to_string(seed), f.rgb, f.depth, segClassesOfLabels(f.labels)};
}

std::vector<LabelledFrame> frames(std::uint64_t seed0, int n) {
  std::vector<LabelledFrame> out;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(i);
    out.push_back(labelled(test::makeSyntheticFrame({}, seed), seed));
  }
  return out;
}

//! The colour-threshold baseline: a pixel is traversable when its excess green
//! (2G - R - B) / (R + G + B) exceeds `t`, otherwise obstacle.
msgs::Image thresholdSegment(const msgs::Image& rgb, double t) {
  msgs::Image out = msgs::Image::make(rgb.width, rgb.height, msgs::encodings::k8UC1);
  for (std::uint32_t v = 0; v < rgb.height; ++v) {
    const std::uint8_t* p = rgb.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < rgb.width; ++u) {
      const double r = p[3 * u], g = p[3 * u + 1], b = p[3 * u + 2];
      const double exg = (2 * g - r - b) / (r + g + b + 1.0);
      out.row<std::uint8_t>(v)[u] =
          static_cast<std::uint8_t>(exg > t ? msgs::SegClass::kTraversable : msgs::SegClass::kObstacle);
    }
  }
  return out;
}

double traversableIou(const std::vector<LabelledFrame>& set,
                      const std::function<msgs::Image(const LabelledFrame&)>& f) {
  ConfusionMatrix cm;
  for (const auto& fr : set) cm.addFrameClasses(f(fr), fr.classes);
  return cm.metrics(msgs::SegClass::kTraversable).iou;
}

class ForestTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    train_ = new std::vector<LabelledFrame>(frames(1000, 24));
    held_out_ = new std::vector<LabelledFrame>(frames(5000, 12));
    ForestTrainingParams params;
    params.seed = 7;
    model_ = new ForestModel(ForestModel::train(*train_, params));
  }
  static void TearDownTestSuite() {
    delete train_;
    delete held_out_;
    delete model_;
  }
  static std::vector<LabelledFrame>* train_;
  static std::vector<LabelledFrame>* held_out_;
  static ForestModel* model_;
};
std::vector<LabelledFrame>* ForestTest::train_ = nullptr;
std::vector<LabelledFrame>* ForestTest::held_out_ = nullptr;
ForestModel* ForestTest::model_ = nullptr;

TEST_F(ForestTest, FlatTreesAgreeWithOpenCvPredict) {
  int checked = 0;
  for (const auto& fr : *held_out_) {
    const auto grid = computeForestFeatures(fr.rgb, &fr.depth, model_->cellPx(), true);
    for (int r = 0; r < grid.rows; ++r)
      for (int c = 0; c < grid.cols; ++c, ++checked)
        ASSERT_EQ(model_->predictClass(grid.cell(r, c)), model_->predictClassWithOpenCv(grid.cell(r, c)))
            << fr.name << " cell (" << r << ", " << c << ")";
  }
  EXPECT_GT(checked, 10000);
}

TEST_F(ForestTest, BeatsTheBestColourThresholdOnHeldOutFrames) {
  // Tune the threshold on the training frames, as the forest was.
  double best_t = 0.0, best_train_iou = -1.0;
  for (double t = -0.1; t <= 0.4; t += 0.01) {
    const double iou =
        traversableIou(*train_, [&](const LabelledFrame& f) { return thresholdSegment(f.rgb, t); });
    if (iou > best_train_iou) {
      best_train_iou = iou;
      best_t = t;
    }
  }
  const double threshold_iou =
      traversableIou(*held_out_, [&](const LabelledFrame& f) { return thresholdSegment(f.rgb, best_t); });
  ForestSegmenter forest(ForestModel::load([&] {
    const std::string path = (std::filesystem::temp_directory_path() / "ob_forest_test_model.yml").string();
    model_->save(path);
    return path;
  }()));
  const double forest_iou = traversableIou(*held_out_, [&](const LabelledFrame& f) {
    return forest.segment({&f.rgb, &f.depth, nullptr}).classes;
  });
  std::cout << "held-out traversable IoU: forest " << forest_iou << ", excess-green threshold "
            << threshold_iou << " (t = " << best_t << ", training IoU " << best_train_iou << ")\n";
  EXPECT_GT(forest_iou, threshold_iou + 0.05);
}

TEST_F(ForestTest, SavedModelLoadsBackToTheSamePredictions) {
  const std::string path = (std::filesystem::temp_directory_path() / "ob_forest_roundtrip.yml").string();
  model_->save(path);
  const ForestModel loaded = ForestModel::load(path);
  EXPECT_EQ(loaded.cellPx(), model_->cellPx());
  EXPECT_EQ(loaded.usesDepth(), model_->usesDepth());
  EXPECT_EQ(loaded.trees(), model_->trees());
  const auto& fr = held_out_->front();
  msgs::Image a, b, ca, cb;
  model_->segment(fr.rgb, &fr.depth, a, ca);
  loaded.segment(fr.rgb, &fr.depth, b, cb);
  EXPECT_EQ(a.data, b.data);
}

TEST_F(ForestTest, NeedsDepthWhenTrainedWithIt) {
  ForestSegmenter forest(ForestModel::load([&] {
    const std::string path = (std::filesystem::temp_directory_path() / "ob_forest_depth.yml").string();
    model_->save(path);
    return path;
  }()));
  const auto& fr = held_out_->front();
  EXPECT_THROW(forest.segment({&fr.rgb, nullptr, nullptr}), UserError);
  const auto small = msgs::Image::make(8, 8, msgs::encodings::k16UC1);
  EXPECT_THROW(forest.segment({&fr.rgb, &small, nullptr}), UserError);  // wrong depth size
}

TEST(ForestModelFile, BadFilesAreClearUserErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  auto expectError = [](const std::string& path, const std::string& needle) {
    try {
      ForestModel::load(path);
      FAIL() << "expected a UserError for " << path;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    }
  };
  expectError((dir / "ob_no_such_model.yml").string(), "cannot open");
  const std::string garbage = (dir / "ob_garbage_model.yml").string();
  writeFileAtomic(garbage, "this: [is not: a forest\n");
  expectError(garbage, "expected an orchard-bench forest model");
  const std::string other = (dir / "ob_other_yaml.yml").string();
  writeFileAtomic(other, "%YAML:1.0\n---\nsomething_else: 1\n");
  expectError(other, "found no 'orchard_bench_forest' node");
  const std::string no_trees = (dir / "ob_no_trees.yml").string();
  writeFileAtomic(no_trees,
                  "%YAML:1.0\n---\norchard_bench_forest:\n  format_version: 1\n  cell_px: 4\n  use_depth: 0\n"
                  "  features: [chroma_r]\n");
  expectError(no_trees, "features");
}

TEST(ForestTraining, ReportsMissingDepthAndMissingClasses) {
  auto set = frames(10, 2);
  set[1].depth = msgs::Image{};
  EXPECT_THROW(ForestModel::train(set, ForestTrainingParams{}), UserError);
  ForestTrainingParams no_depth;
  no_depth.use_depth = false;
  for (auto& f : set) std::fill(f.classes.data.begin(), f.classes.data.end(), 2);  // background only
  EXPECT_THROW(ForestModel::train(set, no_depth), UserError);
  ForestTrainingParams bad;
  bad.cell_px = 0;
  EXPECT_THROW(bad.validate(), UserError);
}

}  // namespace
}  // namespace ob::perception
