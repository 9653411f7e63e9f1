// The oracle's degradations hit their configured rates (within a tolerance set by the number of
// tiles and instances drawn), its boundary operations move edges by exactly the set pixels, its
// truth is the one ground truth (annotateFrame) by default and regionSegClasses() of another
// region_closing_px when set, and it is deterministic per (seed, stamp).
#include "pipeline/perception/oracle_segmenter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/segmenter_factory.hpp"
#include "tests/pipeline/perception/label_art.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::perception {
namespace {

using msgs::Label;
using msgs::SegClass;
using test::classArt;
using test::joinRows;
using test::labelArt;

std::uint8_t at(const msgs::Image& im, int u, int v) {
  return im.row<std::uint8_t>(static_cast<std::uint32_t>(v))[u];
}

struct Counts {
  double trav_truth = 0, trav_kept = 0, obst_truth = 0, obst_flipped = 0;
};

Counts countAgainstTruth(const msgs::Image& classes, const msgs::Image& labels) {
  Counts c;
  for (std::uint32_t v = 0; v < labels.height; ++v)
    for (std::uint32_t u = 0; u < labels.width; ++u) {
      const SegClass truth = msgs::segClassOf(labels.row<std::uint8_t>(v)[u]);
      const auto pred = static_cast<SegClass>(classes.row<std::uint8_t>(v)[u]);
      if (truth == SegClass::kTraversable) {
        ++c.trav_truth;
        c.trav_kept += pred == SegClass::kTraversable;
      }
      if (truth == SegClass::kObstacle) {
        ++c.obst_truth;
        c.obst_flipped += pred == SegClass::kTraversable;
      }
    }
  return c;
}

TEST(OracleSegmenter, DefaultsReproduceTheTruth) {
  // The truth is the one ground truth the runner scores against (annotation.hpp).
  OracleSegmenter oracle({});
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto f = test::makeSyntheticFrame({}, seed);
    const Segmentation seg = oracle.segment({&f.rgb, &f.depth, &f.labels});
    EXPECT_EQ(seg.classes.data, annotateFrame(f.labels, nullptr).classes.data);
    EXPECT_NE(seg.classes.data, segClassesOfLabels(f.labels).data) << "the closing has ground to fill";
    EXPECT_EQ(seg.header.stamp, f.rgb.header.stamp);
    EXPECT_EQ(seg.latency, msgs::Duration{0});
    for (const auto& inst : seg.instances) EXPECT_FLOAT_EQ(inst.confidence, 1.0F);
  }
}

TEST(OracleSegmenter, MissAndFalseTraversableRatesHitTheirTargets) {
  OracleParams p;
  p.miss_rate = 0.3;
  p.false_traversable_rate = 0.2;
  p.tile_px = 8;
  p.seed = 42;
  OracleSegmenter oracle(p);
  Counts total;
  test::SyntheticSceneParams scene;
  scene.width = 320;
  scene.height = 200;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto f = test::makeSyntheticFrame(scene, seed);
    const Counts c = countAgainstTruth(oracle.segment({&f.rgb, nullptr, &f.labels}).classes, f.labels);
    total.trav_truth += c.trav_truth;
    total.trav_kept += c.trav_kept;
    total.obst_truth += c.obst_truth;
    total.obst_flipped += c.obst_flipped;
  }
  // ~30 frames x ~1000 tiles: the rates are averages over tens of thousands of tile draws, but
  // pixels come in whole tiles of uneven class content, so allow a few percent.
  const double miss = 1.0 - total.trav_kept / total.trav_truth;
  const double false_trav = total.obst_flipped / total.obst_truth;
  EXPECT_NEAR(miss, 0.3, 0.03) << "traversable pixels " << total.trav_truth;
  EXPECT_NEAR(false_trav, 0.2, 0.03) << "obstacle pixels " << total.obst_truth;
}

TEST(OracleSegmenter, InstanceDropRateHitsItsTarget) {
  // 200 separate grass squares per frame, 20 frames: 4000 Bernoulli(0.25) draws.
  std::vector<std::string> rows(60, std::string(200, '.'));
  for (int by = 0; by < 10; ++by)
    for (int bx = 0; bx < 20; ++bx)
      for (int v = 0; v < 3; ++v)
        for (int u = 0; u < 3; ++u) rows[by * 6 + v][bx * 10 + u] = 'g';
  const msgs::Image labels = labelArt(rows);
  OracleParams p;
  p.instance_drop_rate = 0.25;
  p.seed = 3;
  p.region_closing_px = 0;  // the squares are 3 and 7 px apart: the default closing joins them
  OracleSegmenter oracle(p);
  int kept = 0, total = 0;
  for (int frame = 0; frame < 20; ++frame) {
    auto rgb = msgs::Image::make(200, 60, msgs::encodings::kRgb8);
    rgb.header.stamp = msgs::Time::fromSeconds(frame);
    const Segmentation seg = oracle.segment({&rgb, nullptr, &labels});
    total += 200;
    for (const auto& inst : seg.instances) kept += inst.seg_class == SegClass::kTraversable;
  }
  // Binomial(4000, 0.25): sd = 27 instances, i.e. 0.7 %; 3 % is > 4 sd.
  EXPECT_NEAR(1.0 - static_cast<double>(kept) / total, 0.25, 0.03);
}

TEST(OracleSegmenter, BoundaryDilationAndErosionMoveEdgesByThoseManyPixels) {
  const msgs::Image labels = labelArt({
      "..............",
      "..............",
      "....gggggg....",
      "....gggggg..t.",
      "....gggggg..t.",
      "....gggggg....",
      "..............",
      "..............",
  });
  auto rgb = msgs::Image::make(labels.width, labels.height, msgs::encodings::kRgb8);
  // Edges move from the pixel-exact rectangle: the default closing would first fill the two rows
  // of ground between it and the image's top and bottom borders.
  OracleParams exact;
  exact.region_closing_px = 0;
  OracleParams grow = exact;
  grow.boundary_px = 1;
  // A disk of radius 1 is the 4-neighbourhood: the rectangle grows by one pixel on each side,
  // not at the corners.
  const std::string grown =
      "..............\n"
      "....gggggg....\n"
      "...gggggggg...\n"
      "...gggggggg.t.\n"
      "...gggggggg.t.\n"
      "...gggggggg...\n"
      "....gggggg....\n"
      "..............\n";
  EXPECT_EQ(classArt(OracleSegmenter(grow).segment({&rgb, nullptr, &labels}).classes), grown);
  OracleParams shrink = exact;
  shrink.boundary_px = -1;
  const std::string shrunk =
      "..............\n"
      "..............\n"
      "..............\n"
      ".....gggg...t.\n"
      ".....gggg...t.\n"
      "..............\n"
      "..............\n"
      "..............\n";
  EXPECT_EQ(classArt(OracleSegmenter(shrink).segment({&rgb, nullptr, &labels}).classes), shrunk);
  // The trunk is 3 px from the grass: radius 2 stops short of it, radius 3 paints it
  // traversable (the false clears at obstacle edges that dilation stands for).
  for (const int r : {2, 3}) {
    OracleParams p = exact;
    p.boundary_px = r;
    const auto classes = OracleSegmenter(p).segment({&rgb, nullptr, &labels}).classes;
    const auto want = static_cast<std::uint8_t>(r == 3 ? SegClass::kTraversable : SegClass::kObstacle);
    EXPECT_EQ(at(classes, 11, 3), static_cast<std::uint8_t>(SegClass::kTraversable)) << classArt(classes);
    EXPECT_EQ(at(classes, 12, 3), want) << "radius " << r << "\n" << classArt(classes);
    EXPECT_EQ(at(classes, 12, 4), want) << "radius " << r << "\n" << classArt(classes);
  }
}

TEST(OracleSegmenter, DeterministicPerSeedAndStampAndReportsLatency) {
  OracleParams p;
  p.miss_rate = 0.5;
  p.latency = 0.25;
  p.seed = 9;
  const auto f = test::makeSyntheticFrame({}, 5);
  const auto a = OracleSegmenter(p).segment({&f.rgb, nullptr, &f.labels});
  const auto b = OracleSegmenter(p).segment({&f.rgb, nullptr, &f.labels});
  EXPECT_EQ(a.classes.data, b.classes.data);
  EXPECT_EQ(a.latency, msgs::Duration::fromSeconds(0.25));
  p.seed = 10;
  const auto c = OracleSegmenter(p).segment({&f.rgb, nullptr, &f.labels});
  EXPECT_NE(a.classes.data, c.classes.data);
}

TEST(OracleSegmenter, RegionClosingIsTheTruthTheDegradationsStartFrom) {
  // Grass with ground gaps of 1, 2, 3, 5 and 9 px (regionSegClasses' own cases), running off the
  // top and bottom of the image.
  const std::vector<std::string> rows(5, "ggg.www..ggg...ggg.....ggg.........ggg");
  const msgs::Image labels = labelArt(rows);
  auto rgb = msgs::Image::make(labels.width, labels.height, msgs::encodings::kRgb8);
  auto traversableInstances = [](const Segmentation& seg) {
    int n = 0;
    for (const auto& inst : seg.instances) n += inst.seg_class == SegClass::kTraversable;
    return n;
  };
  const struct {
    int closing_px;
    std::string row;
    int instances;
  } cases[] = {
      {0, "ggg.ggg..ggg...ggg.....ggg.........ggg", 6},
      {2, "gggggggggggggggggg.....ggg.........ggg", 3},
      {4, "gggggggggggggggggggggggggg.........ggg", 2},
  };
  for (const auto& c : cases) {
    OracleParams p;
    p.region_closing_px = c.closing_px;
    const Segmentation seg = OracleSegmenter(p).segment({&rgb, nullptr, &labels});
    EXPECT_EQ(classArt(seg.classes), joinRows(std::vector<std::string>(5, c.row)))
        << "closing_px " << c.closing_px;
    EXPECT_EQ(seg.classes.data, regionSegClasses(labels, c.closing_px).data) << "closing_px " << c.closing_px;
    EXPECT_EQ(traversableInstances(seg), c.instances) << "closing_px " << c.closing_px;
  }

  // The closing comes first: an erosion by 1 px of the closed truth keeps the filled gap (the
  // image border is no edge), where eroding first would open it to 3 px, too wide to close.
  const std::vector<std::string> gap(5, "ggg.ggg");
  const msgs::Image gap_labels = labelArt(gap);
  auto gap_rgb = msgs::Image::make(gap_labels.width, gap_labels.height, msgs::encodings::kRgb8);
  OracleParams p;
  p.region_closing_px = 1;
  p.boundary_px = -1;
  EXPECT_EQ(classArt(OracleSegmenter(p).segment({&gap_rgb, nullptr, &gap_labels}).classes),
            joinRows(std::vector<std::string>(5, "ggggggg")));
  p.region_closing_px = 0;
  EXPECT_EQ(classArt(OracleSegmenter(p).segment({&gap_rgb, nullptr, &gap_labels}).classes),
            joinRows(std::vector<std::string>(5, "gg...gg")))
      << "the erosion of the pixel-exact truth";

  // Obstacles stay obstacles, with their own instance.
  const std::vector<std::string> trunk(5, "gggg.tt.gggg");
  const msgs::Image trunk_labels = labelArt(trunk);
  auto trunk_rgb = msgs::Image::make(trunk_labels.width, trunk_labels.height, msgs::encodings::kRgb8);
  p = {};
  p.region_closing_px = 2;
  const Segmentation seg = OracleSegmenter(p).segment({&trunk_rgb, nullptr, &trunk_labels});
  EXPECT_EQ(classArt(seg.classes), joinRows(std::vector<std::string>(5, "gggggttggggg")));
  ASSERT_EQ(seg.instances.size(), 3U) << "two grass regions split by the trunk, one trunk";
  EXPECT_EQ(seg.instances[2].seg_class, SegClass::kObstacle);
  EXPECT_EQ(seg.instances[2].mask_roi.x, 5);
  EXPECT_EQ(seg.instances[2].mask_roi.width, 2);
}

TEST(OracleSegmenter, RegionClosingParamsAreReadAndChecked) {
  EXPECT_EQ(OracleParams{}.region_closing_px, kAnnotationClosingPx) << "the one ground truth by default";
  EXPECT_EQ(OracleParams::fromYaml(YamlParams::fromString("{}\n", "params.yaml")).region_closing_px,
            kAnnotationClosingPx);
  EXPECT_EQ(OracleParams::fromYaml(YamlParams::fromString("region_closing_px: 0\n", "params.yaml"))
                .region_closing_px,
            0);
  const struct {
    std::string yaml, error;
  } bad[] = {
      {"region_closing_px: -1\n",
       "params.yaml:1: region_closing_px: expected an integer in [0, 64], got \"-1\""},
      {"region_closing_px: 65\n",
       "params.yaml:1: region_closing_px: expected an integer in [0, 64], got \"65\""},
      {"region_closing_px: 2.5\n", "params.yaml:1: region_closing_px: expected an integer, got \"2.5\""},
  };
  for (const auto& b : bad) {
    try {
      OracleParams::fromYaml(YamlParams::fromString(b.yaml, "params.yaml"));
      ADD_FAILURE() << "no error for " << b.yaml;
    } catch (const UserError& e) {
      EXPECT_EQ(std::string(e.what()), b.error);
    }
  }
  // In a params file: the key's full path.
  try {
    SegmenterConfig::fromParams(
        YamlParams::fromString("perception:\n  ros__parameters:\n    oracle: {region_closing_px: -3}\n",
                               "nav2_params.yaml")
            .child("perception")
            .child("ros__parameters"),
        "");
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(
        e.what(),
        "nav2_params.yaml:3: perception.ros__parameters.oracle.region_closing_px: expected an integer in "
        "[0, 64], got \"-3\"");
  }
  // Set from code: validate() (and so the constructor) rejects a negative radius.
  OracleParams negative;
  negative.region_closing_px = -2;
  try {
    OracleSegmenter{negative};
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "oracle: region_closing_px: expected >= 0, got -2");
  }
}

TEST(OracleSegmenter, ClearErrors) {
  OracleSegmenter oracle({});
  const auto f = test::makeSyntheticFrame({}, 1);
  EXPECT_THROW(oracle.segment({&f.rgb, nullptr, nullptr}), UserError);  // no labels
  const auto small = msgs::Image::make(10, 10, msgs::encodings::k8UC1);
  try {
    oracle.segment({&f.rgb, nullptr, &small});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a label image of the RGB image's size 160x100, got 10x10"),
              std::string::npos)
        << e.what();
  }
  OracleParams bad;
  bad.miss_rate = 1.5;
  EXPECT_THROW(OracleSegmenter{bad}, UserError);
  const auto params = YamlParams::fromString("miss_rate: 2.0\n", "params.yaml");
  EXPECT_THROW(OracleParams::fromYaml(params), UserError);
}

}  // namespace
}  // namespace ob::perception
