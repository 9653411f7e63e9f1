// The dataset writer: YOLO-seg rows from the one ground truth (annotateFrame), the folder layout,
// a data.yaml that survives moving the folder, and, on rendered orchard frames, polygons that
// Ultralytics would rasterise into the masks/ the forest trains on.
#include "runner/dataset_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "msgs/image_png.hpp"
#include "pipeline/perception/segmentation.hpp"
#include "pipeline/perception/segmentation_dataset.hpp"
#include "sim/scenario_sections.hpp"
#include "tests/sim/test_worlds.hpp"
#include "tests/support/helpers.hpp"

namespace ob::runner {
namespace {

namespace fs = std::filesystem;
using msgs::SegClass;

//! A class image as art: 'g' traversable, 't' obstacle, '.' background.
std::string classArt(const msgs::Image& classes) {
  std::string out;
  for (std::uint32_t v = 0; v < classes.height; ++v) {
    for (std::uint32_t u = 0; u < classes.width; ++u) out += "tg."[classes.row<std::uint8_t>(v)[u]];
    out += '\n';
  }
  return out;
}

//! A w x h label image and object ids, every pixel ground (object 9).
struct Frame {
  int w, h;
  msgs::Image labels;
  std::vector<std::uint32_t> objects;
  Frame(int width, int height)
      : w(width),
        h(height),
        labels(msgs::Image::make(static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height),
                                 msgs::encodings::k8UC1)),
        objects(static_cast<std::size_t>(width) * height, 9) {
    std::fill(labels.data.begin(), labels.data.end(), static_cast<std::uint8_t>(msgs::Label::kGround));
  }
  void paint(int u0, int u1, int v0, int v1, msgs::Label label, std::uint32_t object) {
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        labels.data[static_cast<std::size_t>(v) * w + u] = static_cast<std::uint8_t>(label);
        objects[static_cast<std::size_t>(v) * w + u] = object;
      }
  }
  perception::Annotation annotate(int min_area) const {
    return perception::annotateFrame(labels, &objects, perception::kAnnotationClosingPx, min_area);
  }
};

//! Reads one `<class> x y x y ...` row into its class and pixel vertices, as Ultralytics does:
//! denormalised by the image size, then truncated to int32 (polygon2mask).
std::pair<int, std::vector<cv::Point>> parseRow(const std::string& line, int w, int h) {
  std::istringstream ls(line);
  int cls = -1;
  ls >> cls;
  std::vector<cv::Point> poly;
  double x, y;
  while (ls >> x >> y) poly.emplace_back(static_cast<int>(x * w), static_cast<int>(y * h));
  return {cls, poly};
}

//! The class image Ultralytics trains a YOLO-seg model on for one labels/*.txt (overlap_mask:
//! polygon2mask per row, sorted by area, largest first, each later one painted over the earlier
//! ones, so the smaller mask is on top). Rasterised at the image's own size (downsample 1).
msgs::Image rasteriseUltralytics(const std::string& text, int w, int h) {
  std::vector<std::pair<int, cv::Mat>> masks;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    auto [cls, poly] = parseRow(line, w, h);
    cv::Mat m = cv::Mat::zeros(h, w, CV_8UC1);
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(1));
    masks.emplace_back(cls, m);
  }
  std::vector<std::size_t> order(masks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cv::countNonZero(masks[a].second) > cv::countNonZero(masks[b].second);
  });
  msgs::Image out =
      msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), msgs::encodings::k8UC1);
  std::fill(out.data.begin(), out.data.end(), static_cast<std::uint8_t>(SegClass::kBackground));
  cv::Mat classes(h, w, CV_8UC1, out.data.data());
  for (const std::size_t i : order) classes.setTo(masks[i].first, masks[i].second);
  return out;
}

//! IoU of class `c` in two class images; -1 when neither has it.
double classIou(const msgs::Image& a, const msgs::Image& b, SegClass c) {
  std::size_t inter = 0, uni = 0;
  const auto k = static_cast<std::uint8_t>(c);
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    const bool x = a.data[i] == k, y = b.data[i] == k;
    inter += x && y;
    uni += x || y;
  }
  return uni ? static_cast<double>(inter) / static_cast<double>(uni) : -1.0;
}

TEST(DatasetWriter, OneRowPerInstanceWithThePapersClasses) {
  // 30 x 10: object 5 (trunk: obstacle) is a 4 x 4 square at u 2..5, v 3..6; object 7 (grass)
  // fills u 12..19, v 0..9, object 9 (ground) the rest. The annotation closes the grass over the
  // ground within 4 px of the top and bottom borders only (there is grass on one side only
  // elsewhere), so its region is the grass's rectangle.
  Frame f(30, 10);
  f.paint(2, 5, 3, 6, msgs::Label::kTrunk, 5);
  f.paint(12, 19, 0, 9, msgs::Label::kGrass, 7);
  const auto rows = yoloRows(f.annotate(4), 1.0);
  ASSERT_EQ(rows.size(), 2U);
  // Raster order of the instances' first pixels: the grass (row 0) before the trunk (row 3).
  EXPECT_EQ(rows[0], "1 0.416667 0.050000 0.416667 0.950000 0.650000 0.950000 0.650000 0.050000");
  EXPECT_EQ(rows[1], "0 0.083333 0.350000 0.083333 0.650000 0.183333 0.650000 0.183333 0.350000");
}

TEST(DatasetWriter, InstancesBelowTheMinimumAreaGetNoRow) {
  Frame f(10, 10);
  f.paint(5, 5, 5, 5, msgs::Label::kRock, 3);
  EXPECT_TRUE(yoloRows(f.annotate(DatasetOptions{}.min_area), 1.0).empty());
  EXPECT_TRUE(yoloRows(f.annotate(1), 1.0).empty()) << "a 1-px instance has no 3-point outline";
}

//! Pixels of class `c` in `truth` that `drawn` lacks, and pixels of `c` in `drawn` that
//! `truth` lacks.
std::pair<int, int> missingAndExtra(const msgs::Image& drawn, const msgs::Image& truth, SegClass c) {
  int missing = 0, extra = 0;
  const auto k = static_cast<std::uint8_t>(c);
  for (std::size_t i = 0; i < truth.data.size(); ++i) {
    missing += truth.data[i] == k && drawn.data[i] != k;
    extra += truth.data[i] != k && drawn.data[i] == k;
  }
  return {missing, extra};
}

TEST(DatasetWriter, AnObjectSplitInTwoIsOneRowThatDrawsBothParts) {
  // A fallen branch (object 4, rows 5..7) with a 6-px grass tuft (object 7) across its middle:
  // one obstacle instance of two parts, one row. Drawn, it covers both parts; the only extra is
  // the bridge between them, a 1-px line across the tuft (here the branch's mask, bridge
  // included, is the smaller, so it is drawn over the tuft and the line shows).
  Frame f(30, 12);
  f.paint(2, 27, 5, 7, msgs::Label::kObstacle, 4);
  f.paint(12, 17, 2, 10, msgs::Label::kGrass, 7);
  const perception::Annotation a = f.annotate(1);
  ASSERT_EQ(a.instances.size(), 2U);
  const auto rows = yoloRows(a, 0.5);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0].substr(0, 2), "1 ");
  EXPECT_EQ(rows[1].substr(0, 2), "0 ");
  const std::string text = rows[0] + "\n" + rows[1] + "\n";
  const msgs::Image drawn = rasteriseUltralytics(text, f.w, f.h);
  const auto [missing, extra] = missingAndExtra(drawn, a.classes, SegClass::kObstacle);
  EXPECT_EQ(missing, 0) << text << classArt(drawn) << "expected\n" << classArt(a.classes);
  EXPECT_LE(extra, 6) << text << classArt(drawn) << "expected\n" << classArt(a.classes);
}

TEST(DatasetWriter, AHoleInARegionStaysAHole) {
  // A sward with a 10 x 10 patch of bare ground in it, too wide for the closing (which rounds
  // its corners): one row whose even-odd fill leaves the ground out, up to a pixel along the
  // rounded corners.
  Frame f(30, 20);
  f.paint(2, 27, 1, 18, msgs::Label::kGrass, 7);
  f.paint(10, 19, 5, 14, msgs::Label::kGround, 9);
  const perception::Annotation a = f.annotate(1);
  ASSERT_EQ(a.instances.size(), 1U);
  const auto rows = yoloRows(a, 0.5);
  ASSERT_EQ(rows.size(), 1U);
  const msgs::Image drawn = rasteriseUltralytics(rows[0], f.w, f.h);
  const auto [missing, extra] = missingAndExtra(drawn, a.classes, SegClass::kBackground);
  EXPECT_LE(missing + extra, 4) << rows[0] << "\n" << classArt(drawn) << "expected\n" << classArt(a.classes);
  EXPECT_EQ(a.classes.row<std::uint8_t>(9)[14], static_cast<std::uint8_t>(SegClass::kBackground));
  EXPECT_EQ(drawn.row<std::uint8_t>(9)[14], static_cast<std::uint8_t>(SegClass::kBackground));
}

TEST(DatasetWriter, PolygonsAndMasksAreOneTruthOnRenderedFrames) {
  // The orchard lane at the OAK-D's 640 x 400 (trunks, canopies, grass and weed patches, rocks),
  // 12 random poses. On every frame where a class is present, the polygons as Ultralytics
  // rasterises them agree with masks/ to IoU >= 0.95 (measured: >= 0.97 traversable, >= 0.99
  // obstacle; with 1-px simplification and outer contours only, small patches with ground
  // showing through fell to 0.88).
  const std::string dir = (fs::temp_directory_path() / "ob_dataset_writer_truth").string();
  fs::remove_all(dir);
  sim::SimScenario sc = sim::loadSimScenario("scenarios/worlds/orchard_grass.yaml");
  ASSERT_EQ(sc.sensors.camera.width, 640);
  sim::Simulator sim(sc.world, sc.sensors, 7);
  DatasetOptions opt;
  opt.frames = 12;
  opt.val_fraction = 0.25;
  writeYoloDataset(sim, dir, opt, 7);
  int frames = 0, with_traversable = 0;
  for (const char* split : {"train", "val"}) {
    for (const auto& e : fs::directory_iterator(dir + "/masks/" + split)) {
      const std::string name = std::string(split) + "/" + e.path().stem().string();
      const msgs::Image mask = msgs::decodePng(readFile(e.path().string()));
      const msgs::Image truth = perception::segClassesOfLabels(mask);
      const msgs::Image drawn =
          rasteriseUltralytics(readFile(dir + "/labels/" + name + ".txt"), static_cast<int>(mask.width),
                               static_cast<int>(mask.height));
      for (const SegClass c : {SegClass::kTraversable, SegClass::kObstacle}) {
        const double iou = classIou(drawn, truth, c);
        if (iou < 0) continue;  // neither has the class
        with_traversable += c == SegClass::kTraversable;
        EXPECT_GE(iou, 0.95) << name << (c == SegClass::kTraversable ? ": traversable" : ": obstacle");
      }
      // masks/ is its own region truth: scoring against it with the closing or without agrees.
      EXPECT_EQ(perception::regionSegClasses(mask, perception::kAnnotationClosingPx).data, truth.data)
          << name;
      ++frames;
    }
  }
  EXPECT_EQ(frames, 12);
  EXPECT_GE(with_traversable, 6) << "too few frames see vegetation to test it";
  fs::remove_all(dir);
}

TEST(DatasetWriter, WritesTheUltralyticsLayout) {
  const std::string dir = (fs::temp_directory_path() / "ob_dataset_writer_layout").string();
  fs::remove_all(dir);
  sim::WorldConfig w = test::emptyWorld(20, 12);
  w.patches.push_back(test::grass(6, 2, 10, 10, 60, 0.5, 0.05));
  w.obstacles.push_back(test::post(12, 6, 0.1, 1.2));
  sim::SensorsConfig s;
  s.camera.width = 160;
  s.camera.height = 100;
  sim::Simulator sim(w, s, 2);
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

TEST(DatasetWriter, AMovedDatasetStillReads) {
  // Ultralytics resolves a relative `path:` against its datasets_dir setting and takes the yaml's
  // own folder when there is none: data.yaml has none, so the folder can go anywhere.
  const std::string dir = (fs::temp_directory_path() / "ob_dataset_writer_move").string();
  const std::string moved = (fs::temp_directory_path() / "ob_dataset_writer_moved" / "copy").string();
  fs::remove_all(dir);
  fs::remove_all(fs::path(moved).parent_path());
  sim::SensorsConfig s;
  s.camera.width = 64;
  s.camera.height = 40;
  sim::WorldConfig w = test::emptyWorld(20, 12);
  w.patches.push_back(test::grass(2, 2, 18, 10, 60, 0.5, 0.05));
  sim::Simulator sim(w, s, 3);
  DatasetOptions opt;
  opt.frames = 2;
  opt.val_fraction = 0.5;
  writeYoloDataset(sim, dir, opt, 3);
  const std::string yaml = readFile(dir + "/data.yaml");
  std::istringstream lines(yaml);
  for (std::string line; std::getline(lines, line);)
    EXPECT_NE(line.rfind("path:", 0), 0U) << "data.yaml names a folder:\n" << yaml;
  const perception::LabelledFrame before =
      perception::loadDatasetFrame(perception::readDatasetInfo(dir), "val", "000001");
  fs::create_directories(fs::path(moved).parent_path());
  fs::rename(dir, moved);
  const perception::DatasetInfo info = perception::readDatasetInfo(moved);
  EXPECT_EQ(perception::datasetStems(info, "train"), std::vector<std::string>{"000000"});
  const perception::LabelledFrame after = perception::loadDatasetFrame(info, "val", "000001");
  EXPECT_EQ(after.classes.data, before.classes.data);
  EXPECT_EQ(after.rgb.data, before.rgb.data);
  // A data.yaml written before, with an absolute `path:` that no longer exists, reads the same.
  writeFileAtomic(moved + "/data.yaml", "path: " + dir + "\n" + yaml);
  EXPECT_EQ(perception::loadDatasetFrame(perception::readDatasetInfo(moved), "val", "000001").classes.data,
            before.classes.data);
  fs::remove_all(fs::path(moved).parent_path());
}

TEST(DatasetWriter, AnEmptyTrainOrValSplitIsRefusedBeforeWriting) {
  const std::string dir = (fs::temp_directory_path() / "ob_dataset_writer_empty_split").string();
  fs::remove_all(dir);
  sim::SensorsConfig s;
  s.camera.width = 32;
  s.camera.height = 20;
  sim::Simulator sim(test::emptyWorld(20, 12), s, 2);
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
}  // namespace ob::runner
