// YOLO-seg rows from label masks, and the dataset folder layout.
#include "sim/dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/atomic_file.hpp"
#include "msgs/image_png.hpp"
#include "tests/sim/test_worlds.hpp"
#include "tests/support/helpers.hpp"

namespace ob::sim {
namespace {

TEST(Dataset, OneRowPerRegionWithThePapersClasses) {
  // 20 × 10 image: object 5 (trunk: obstacle) is a 4 × 4 square at u 2..5, v 3..6; object 7
  // (grass: traversable) fills u 10..17, v 0..9; object 9 (ground) is background.
  const int w = 20, h = 10;
  std::vector<std::uint32_t> objects(w * h, 9);
  std::vector<std::uint8_t> labels(w * h, static_cast<std::uint8_t>(msgs::Label::kGround));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (u >= 2 && u <= 5 && v >= 3 && v <= 6) {
        objects[v * w + u] = 5;
        labels[v * w + u] = static_cast<std::uint8_t>(msgs::Label::kTrunk);
      } else if (u >= 10 && u <= 17) {
        objects[v * w + u] = 7;
        labels[v * w + u] = static_cast<std::uint8_t>(msgs::Label::kGrass);
      }
    }
  }
  DatasetOptions opt;
  opt.min_area = 4;
  const auto rows = yoloRows(objects, labels, w, h, opt);
  ASSERT_EQ(rows.size(), 2U);
  // Raster order of first appearance: the grass (row 0) before the trunk (row 3).
  EXPECT_EQ(rows[0], "1 0.525000 0.050000 0.525000 0.950000 0.875000 0.950000 0.875000 0.050000");
  EXPECT_EQ(rows[1], "0 0.125000 0.350000 0.125000 0.650000 0.275000 0.650000 0.275000 0.350000");
}

TEST(Dataset, RegionsBelowTheMinimumAreaAreNotAnnotated) {
  const int w = 10, h = 10;
  std::vector<std::uint32_t> objects(w * h, 0);
  std::vector<std::uint8_t> labels(w * h, 0);
  objects[55] = 3;
  labels[55] = static_cast<std::uint8_t>(msgs::Label::kRock);
  EXPECT_TRUE(yoloRows(objects, labels, w, h, DatasetOptions{}).empty());
}

TEST(Dataset, WritesTheUltralyticsLayout) {
  namespace fs = std::filesystem;
  const std::string dir = (fs::temp_directory_path() / "ob_sim_dataset_test").string();
  fs::remove_all(dir);
  WorldConfig w = test::emptyWorld(20, 12);
  w.patches.push_back(test::grass(6, 2, 10, 10, 60, 0.5, 0.05));
  w.obstacles.push_back(test::post(12, 6, 0.1, 1.2));
  SensorsConfig s;
  s.camera.width = 160;
  s.camera.height = 100;
  Simulator sim(w, s, 2);
  DatasetOptions opt;
  opt.frames = 4;
  opt.val_fraction = 0.25;
  const DatasetSummary sum = writeYoloDataset(sim, dir, opt, 2);
  EXPECT_EQ(sum.train, 3);
  EXPECT_EQ(sum.val, 1);
  for (const char* f : {"data.yaml", "poses.jsonl", "images/train/000000.png", "labels/train/000002.txt",
                        "masks/val/000003.png", "depth/val/000003.png", "images/val/000003.png"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  const std::string yaml = readFile(dir + "/data.yaml");
  EXPECT_NE(yaml.find("train: images/train\nval: images/val\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("names:\n  0: obstacle\n  1: traversable\n"), std::string::npos) << yaml;
  // Every label row is `<0|1> x y x y x y ...` with at least 3 points in [0, 1].
  std::size_t rows = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/labels")) {
    if (!e.is_regular_file()) continue;
    std::istringstream in(readFile(e.path().string()));
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      int cls = -1;
      ls >> cls;
      EXPECT_TRUE(cls == 0 || cls == 1) << line;
      std::vector<double> xy;
      double v;
      while (ls >> v) xy.push_back(v);
      EXPECT_EQ(xy.size() % 2, 0U) << line;
      EXPECT_GE(xy.size(), 6U) << line;
      for (double c : xy) EXPECT_TRUE(c >= 0 && c <= 1) << line;
      ++rows;
    }
  }
  EXPECT_EQ(rows, sum.rows);
  EXPECT_GT(rows, 0U);
  // The depth PNG is 16-bit millimetres, the mask 8-bit label ids.
  EXPECT_EQ(msgs::decodePng(readFile(dir + "/depth/val/000003.png")).encoding, msgs::encodings::kMono16);
  EXPECT_EQ(msgs::decodePng(readFile(dir + "/masks/val/000003.png")).encoding, msgs::encodings::kMono8);
  // A second run into the same, now non-empty, folder is refused and leaves it alone.
  EXPECT_THROW(writeYoloDataset(sim, dir, opt, 2), UserError);
  EXPECT_TRUE(fs::exists(dir + "/data.yaml"));
  fs::remove_all(dir);
}

TEST(Dataset, AnEmptyTrainOrValSplitIsRefusedBeforeWriting) {
  namespace fs = std::filesystem;
  const std::string dir = (fs::temp_directory_path() / "ob_sim_dataset_empty_split").string();
  fs::remove_all(dir);
  SensorsConfig s;
  s.camera.width = 32;
  s.camera.height = 20;
  Simulator sim(test::emptyWorld(20, 12), s, 2);
  struct Case {
    int frames;
    double val, test;
    const char* expected;
  };
  for (const Case& c :
       {Case{1, 0.2, 0.0,
             "dataset: --frames 1 with --val 0.2 and --test 0 gives 1 train and 0 val images: "
             "expected at least one of each (an Ultralytics data.yaml needs both)"},
        Case{4, 0.0, 0.0,
             "dataset: --frames 4 with --val 0 and --test 0 gives 4 train and 0 val images: "
             "expected at least one of each (an Ultralytics data.yaml needs both)"},
        Case{2, 1.0, 0.0,
             "dataset: --frames 2 with --val 1 and --test 0 gives 0 train and 2 val images: "
             "expected at least one of each (an Ultralytics data.yaml needs both)"},
        Case{3, 0.34, 0.66,
             "dataset: --frames 3 with --val 0.34 and --test 0.66 gives 0 train and 1 val "
             "images: expected at least one of each (an Ultralytics data.yaml needs both)"}}) {
    DatasetOptions opt;
    opt.frames = c.frames;
    opt.val_fraction = c.val;
    opt.test_fraction = c.test;
    EXPECT_EQ(test::errorOf([&] { writeYoloDataset(sim, dir, opt, 2); }), c.expected);
    EXPECT_FALSE(fs::exists(dir)) << "a refused dataset left " << dir << " behind";
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace ob::sim
