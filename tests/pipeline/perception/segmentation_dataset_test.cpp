#include "pipeline/perception/segmentation_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/instance_metrics.hpp"
#include "pipeline/perception/segmentation.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SegmentationDataset, ReadsMasksAndFallsBackToPolygons) {
  const fs::path with = freshDir("ob_dataset_masks");
  const fs::path without = freshDir("ob_dataset_polygons");
  test::writeSyntheticDataset(with.string(), "train", {}, 100, 3, true);
  test::writeSyntheticDataset(without.string(), "train", {}, 100, 3, false);
  const DatasetInfo a = readDatasetInfo(with.string());
  const DatasetInfo b = readDatasetInfo(without.string());
  EXPECT_EQ(a.classes.at(0), msgs::SegClass::kObstacle);
  EXPECT_EQ(a.classes.at(1), msgs::SegClass::kTraversable);
  const auto stems = datasetStems(a, "train");
  ASSERT_EQ(stems.size(), 3U);
  EXPECT_TRUE(datasetStems(a, "val").empty());
  for (const auto& stem : stems) {
    const LabelledFrame exact = loadDatasetFrame(a, "train", stem);
    const LabelledFrame poly = loadDatasetFrame(b, "train", stem);
    const test::SyntheticFrame truth = test::makeSyntheticFrame({}, std::stoull(stem.substr(6)));
    // masks/ are read as the one ground truth: the region-level classes (these masks are pixel-exact).
    EXPECT_EQ(exact.classes.data, regionSegClasses(truth.labels, kAnnotationClosingPx).data) << stem;
    EXPECT_EQ(exact.rgb.data, truth.rgb.data) << stem;
    EXPECT_EQ(exact.depth.data, truth.depth.data) << stem;
    // Polygons lose holes and trace pixel centres: nearly, not exactly, the mask.
    std::size_t same = 0;
    for (std::size_t i = 0; i < exact.classes.data.size(); ++i)
      same += exact.classes.data[i] == poly.classes.data[i];
    EXPECT_GT(static_cast<double>(same) / exact.classes.data.size(), 0.95) << stem;
  }
}

TEST(SegmentationDataset, PolygonRowsAreRasterisedAndCheckedLineByLine) {
  const std::map<int, msgs::SegClass> classes = {{0, msgs::SegClass::kObstacle},
                                                 {1, msgs::SegClass::kTraversable}};
  // A traversable square over the left half, an obstacle square over it in the top-left corner.
  const std::string rows =
      "1 0.05 0.05 0.45 0.05 0.45 0.95 0.05 0.95\n0 0.05 0.05 0.25 0.05 0.25 0.25 0.05 0.25\n";
  const msgs::Image im = rasterisePolygons(rows, "a.txt", 10, 10, classes);
  auto cls = [&](int u, int v) { return static_cast<msgs::SegClass>(im.row<std::uint8_t>(v)[u]); };
  EXPECT_EQ(cls(3, 6), msgs::SegClass::kTraversable);
  EXPECT_EQ(cls(1, 1), msgs::SegClass::kObstacle);
  EXPECT_EQ(cls(8, 5), msgs::SegClass::kBackground);
  auto expectError = [&](const std::string& text, const std::string& needle) {
    try {
      rasterisePolygons(text, "labels/train/x.txt", 10, 10, classes);
      FAIL() << text;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("1 0.1 0.1 0.2 0.2\n", "labels/train/x.txt:1: expected '<class> x1 y1");
  expectError("\n1 0.1 0.1 0.2 0.2 1.5 0.3\n", "x.txt:2:");
  expectError("1 0.1 0.1 0.2 abc 0.3 0.3\n", "x.txt:1:");
  expectError("7 0.1 0.1 0.2 0.2 0.3 0.3\n", "class 7 is not in data.yaml");
}

TEST(SegmentationDataset, OverlapsAreRasterisedAsUltralyticsDrawsThemTheSmallerOnTop) {
  const std::map<int, msgs::SegClass> classes{{0, msgs::SegClass::kObstacle},
                                              {1, msgs::SegClass::kTraversable}};
  // Two traversable squares overlapping in columns 3..4 (one fill of both would cancel there,
  // even-odd), and a small traversable square drawn over an obstacle: the smaller one wins.
  const std::string rows =
      "1 0.05 0.05 0.45 0.05 0.45 0.45 0.05 0.45\n1 0.35 0.05 0.75 0.05 0.75 0.45 0.35 0.45\n"
      "0 0.05 0.55 0.95 0.55 0.95 0.95 0.05 0.95\n1 0.45 0.65 0.55 0.65 0.55 0.75 0.45 0.75\n";
  const msgs::Image im = rasterisePolygons(rows, "a.txt", 10, 10, classes);
  auto cls = [&](int u, int v) { return static_cast<msgs::SegClass>(im.row<std::uint8_t>(v)[u]); };
  EXPECT_EQ(cls(4, 2), msgs::SegClass::kTraversable);  // the overlap of the two squares
  EXPECT_EQ(cls(1, 2), msgs::SegClass::kTraversable);
  EXPECT_EQ(cls(7, 2), msgs::SegClass::kTraversable);
  EXPECT_EQ(cls(9, 2), msgs::SegClass::kBackground);
  EXPECT_EQ(cls(5, 7), msgs::SegClass::kTraversable);  // smaller, on top of the obstacle
  EXPECT_EQ(cls(2, 8), msgs::SegClass::kObstacle);
}

TEST(SegmentationDataset, PolygonRowsAreInstancesWithTheSmallerOnTop) {
  const std::map<int, msgs::SegClass> classes{{0, msgs::SegClass::kObstacle},
                                              {1, msgs::SegClass::kTraversable}};
  // Pixel centres at (u + 0.5) / 10. Row 1: traversable, columns 0..4 of every row (50 px);
  // row 2: obstacle, columns 0..1 of rows 0..1 (4 px), inside the first.
  const std::string rows =
      "1 0.05 0.05 0.45 0.05 0.45 0.95 0.05 0.95\n0 0.05 0.05 0.15 0.05 0.15 0.15 0.05 0.15\n";
  const std::vector<Instance> inst = polygonInstances(rows, "a.txt", 10, 10, classes);
  ASSERT_EQ(inst.size(), 2U);  // one per row, in row order
  EXPECT_EQ(inst[0].seg_class, msgs::SegClass::kTraversable);
  EXPECT_EQ(inst[1].seg_class, msgs::SegClass::kObstacle);
  // The smaller obstacle owns the 4 shared pixels (Ultralytics' overlap masks): 50 - 4 and 4.
  EXPECT_EQ(maskArea(inst[0]), 46U);
  EXPECT_EQ(maskArea(inst[1]), 4U);
  EXPECT_EQ(maskOverlap(inst[0], inst[1]).intersection, 0U);
  EXPECT_EQ(inst[1].mask_roi.x, 0);
  EXPECT_EQ(inst[1].mask_roi.width, 2);
  EXPECT_FLOAT_EQ(inst[0].confidence, 1.0F);
  // Two equal polygons: drawn in row order (a stable sort by area), the second covers the first,
  // which keeps no pixel and an empty mask but stays truth.
  const std::vector<Instance> hidden = polygonInstances(
      "0 0.05 0.05 0.15 0.05 0.15 0.15 0.05 0.15\n1 0.05 0.05 0.15 0.05 0.15 0.15 0.05 0.15\n", "b.txt", 10,
      10, classes);
  ASSERT_EQ(hidden.size(), 2U);
  EXPECT_TRUE(hidden[0].mask.empty());
  EXPECT_EQ(maskArea(hidden[0]), 0U);
  EXPECT_EQ(maskArea(hidden[1]), 4U);
}

TEST(SegmentationDataset, MissingOrForeignDataYamlIsAUserError) {
  const fs::path dir = freshDir("ob_dataset_bad");
  EXPECT_THROW(readDatasetInfo(dir.string()), UserError);
  writeFileAtomic((dir / "data.yaml").string(), "names: {0: person, 1: car}\n");
  try {
    readDatasetInfo(dir.string());
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(
        std::string(e.what()).find("data.yaml:1: names: expected classes named 'obstacle' and 'traversable'"),
        std::string::npos)
        << e.what();
  }
  writeFileAtomic((dir / "data.yaml").string(), "names: [obstacle, traversable]\n");
  EXPECT_EQ(readDatasetInfo(dir.string()).classes.at(1), msgs::SegClass::kTraversable);
}

}  // namespace
}  // namespace ob::perception
