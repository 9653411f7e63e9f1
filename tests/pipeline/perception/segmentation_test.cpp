// Instance merging (the paper's OR), region-level truth (regionSegClasses), the mask AND depth
// rule, and the segmentation metrics.
#include "pipeline/perception/segmentation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/random.hpp"
#include "pipeline/perception/image_cv.hpp"
#include "pipeline/perception/masked_depth.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"
#include "tests/pipeline/perception/label_art.hpp"

namespace ob::perception {
namespace {

using msgs::SegClass;

//! A full-image instance of `cls` from ASCII art ('#' inside).
Instance instanceFromArt(SegClass cls, const std::vector<std::string>& rows) {
  return test::instanceArt(cls, 0.9F, 0, 0, rows);
}

std::string maskArt(const msgs::Image& m) {
  std::string s;
  for (std::uint32_t v = 0; v < m.height; ++v) {
    for (std::uint32_t u = 0; u < m.width; ++u) s += m.row<std::uint8_t>(v)[u] ? '#' : '.';
    s += '\n';
  }
  return s;
}

TEST(Segmentation, TraversableInstancesAreOrMergedAndOnlyThose) {
  const std::vector<Instance> instances = {
      instanceFromArt(SegClass::kTraversable, {"##....", "##....", "......"}),
      instanceFromArt(SegClass::kTraversable, {".###..", "......", "......"}),
      instanceFromArt(SegClass::kObstacle, {"......", "...###", "...###"}),
  };
  const msgs::Image merged = mergeInstanceMasks(6, 3, instances, SegClass::kTraversable);
  EXPECT_EQ(maskArt(merged), "####..\n##....\n......\n");
  // The class image: traversable wins where it overlaps an obstacle instance (it is what the
  // pipeline hands to the costmap), obstacle elsewhere, background in the rest.
  auto overlap = instances;
  overlap.push_back(instanceFromArt(SegClass::kTraversable, {"......", "....#.", "......"}));
  const msgs::Image classes = composeClassImage(6, 3, overlap);
  std::string art;
  for (std::uint32_t v = 0; v < 3; ++v) {
    for (std::uint32_t u = 0; u < 6; ++u) art += "ot."[classes.row<std::uint8_t>(v)[u]];
    art += '\n';
  }
  EXPECT_EQ(art, "tttt..\ntt.oto\n...ooo\n");
}

TEST(Segmentation, InstancesWithRoiMasksLandAtTheirOffset) {
  Instance inst;
  inst.seg_class = SegClass::kTraversable;
  inst.mask_roi = {4, 1, 2, 2};
  inst.mask = msgs::Image::make(2, 2, msgs::encodings::k8UC1);
  std::fill(inst.mask.data.begin(), inst.mask.data.end(), 255);
  // The ROI runs off the right edge of a 5-wide image: clipped, not an error.
  EXPECT_EQ(maskArt(mergeInstanceMasks(5, 4, {inst}, SegClass::kTraversable)),
            ".....\n....#\n....#\n.....\n");
}

TEST(Segmentation, ComponentsBecomeInstances) {
  auto classes = msgs::Image::make(8, 3, msgs::encodings::k8UC1);
  std::fill(classes.data.begin(), classes.data.end(), static_cast<std::uint8_t>(SegClass::kBackground));
  for (int u : {0, 1, 5, 6, 7})
    classes.row<std::uint8_t>(1)[u] = static_cast<std::uint8_t>(SegClass::kTraversable);
  classes.row<std::uint8_t>(0)[3] = static_cast<std::uint8_t>(SegClass::kObstacle);
  const auto inst = instancesFromClassImage(classes, {SegClass::kTraversable, SegClass::kObstacle}, 2);
  ASSERT_EQ(inst.size(), 2U);  // the 1-px obstacle is below min_area
  EXPECT_FLOAT_EQ(inst[0].box.x1, 0.0F);
  EXPECT_FLOAT_EQ(inst[0].box.x2, 2.0F);
  EXPECT_FLOAT_EQ(inst[1].box.x1, 5.0F);
  EXPECT_EQ(inst[1].mask_roi.width, 3);
  EXPECT_FLOAT_EQ(iou(inst[0].box, inst[0].box), 1.0F);
  EXPECT_FLOAT_EQ(iou(inst[0].box, inst[1].box), 0.0F);
  EXPECT_FLOAT_EQ(iou({0, 0, 2, 2}, {1, 0, 3, 2}), 2.0F / 6.0F);
}

// ---- Region-level truth ------------------------------------------------------------------------

//! The class art of regionSegClasses(labelArt(rows), closing_px), with input and radius for the
//! failure message.
std::string regionArt(const std::vector<std::string>& rows, int closing_px) {
  return test::classArt(regionSegClasses(test::labelArt(rows), closing_px));
}

//! `rows` copies of one row: vertical stripes that run off the top and bottom of the image, so a
//! closing acts along the row only (the disk's middle row reaches closing_px to each side).
std::vector<std::string> stripes(const std::string& row, int rows = 5) {
  return std::vector<std::string>(static_cast<std::size_t>(rows), row);
}

TEST(RegionSegClasses, GroundGapsUpToTwiceTheRadiusBetweenGrassBecomeTraversable) {
  // Grass (and weeds) 3 px wide with ground gaps of 1, 2, 3, 5 and 9 px; the outer blocks touch
  // the left and right image borders.
  const std::string row = "ggg.www..ggg...ggg.....ggg.........ggg";
  const struct {
    int closing_px;
    std::string expected;
  } cases[] = {
      {0, "ggg.ggg..ggg...ggg.....ggg.........ggg"},
      {1, "gggggggggggg...ggg.....ggg.........ggg"},
      {2, "gggggggggggggggggg.....ggg.........ggg"},
      {4, "gggggggggggggggggggggggggg.........ggg"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(regionArt(stripes(row), c.closing_px), test::joinRows(stripes(c.expected)))
        << "labels: " << row << "\nclosing_px " << c.closing_px;
  }
}

TEST(RegionSegClasses, ZeroIsThePixelExactTruthAndKeepsTheHeader) {
  const std::vector<std::string> rows = {"sssss", "g.g.t", "gg.wg", ".rgg."};
  msgs::Image labels = test::labelArt(rows);
  labels.header.stamp = msgs::Time::fromSeconds(4.5);
  labels.header.frame_id = "camera_color_optical_frame";
  const msgs::Image exact = segClassesOfLabels(labels);
  for (const int r : {0, -1}) {
    const msgs::Image out = regionSegClasses(labels, r);
    EXPECT_EQ(out.data, exact.data) << "closing_px " << r;
  }
  const msgs::Image closed = regionSegClasses(labels, 2);
  EXPECT_EQ(closed.header.stamp, labels.header.stamp);
  EXPECT_EQ(closed.header.frame_id, labels.header.frame_id);
  EXPECT_EQ(closed.encoding, msgs::encodings::k8UC1);
  EXPECT_EQ(closed.width, 5U);
  EXPECT_EQ(closed.height, 4U);
  EXPECT_EQ(labels.data, test::labelArt(rows).data) << "the input is not modified";
}

TEST(RegionSegClasses, TheLastResultIsReusedOnlyForTheSameLabelsAndRadius) {
  // regionSegClasses keeps its last input and result: a repeated call must give what a first
  // call gives, and any other labels (one pixel changed in the same buffer, another size, another
  // radius) must be closed afresh.
  const std::vector<std::string> a = {"ggg...gg", "ggg...gg", "g.g.t.gg"};
  std::vector<std::string> b = a;
  b[2][4] = 'g';  // the trunk pixel becomes grass
  const std::string closed_a = regionArt(a, 2), closed_a1 = regionArt(a, 1), closed_b = regionArt(b, 2);
  ASSERT_NE(closed_a, closed_a1) << "the fixture must tell the radii apart";
  ASSERT_NE(closed_a, closed_b) << "the fixture must tell the labels apart";
  msgs::Image labels = test::labelArt(a);
  labels.header.stamp = msgs::Time::fromSeconds(1.0);
  EXPECT_EQ(test::classArt(regionSegClasses(labels, 2)), closed_a);
  labels.header.stamp = msgs::Time::fromSeconds(2.0);
  const msgs::Image again = regionSegClasses(labels, 2);
  EXPECT_EQ(test::classArt(again), closed_a);
  EXPECT_EQ(again.header.stamp, labels.header.stamp) << "the header is the new input's";
  EXPECT_EQ(test::classArt(regionSegClasses(labels, 1)), closed_a1);
  labels.data = test::labelArt(b).data;  // same size, one pixel changed
  EXPECT_EQ(test::classArt(regionSegClasses(labels, 2)), closed_b);
  EXPECT_EQ(regionArt(stripes("g..g.g", 2), 2), regionArt(stripes("g..g.g", 2), 2));
  EXPECT_EQ(test::classArt(regionSegClasses(test::labelArt(a), 2)), closed_a);
  // The cached result is a copy: changing a returned image does not change the next one.
  msgs::Image mine = regionSegClasses(test::labelArt(a), 2);
  std::fill(mine.data.begin(), mine.data.end(), 0);
  EXPECT_EQ(test::classArt(regionSegClasses(test::labelArt(a), 2)), closed_a);
}

TEST(RegionSegClasses, AHoleInGrassFillsButATrunkInGrassStaysAnObstacle) {
  const std::vector<std::string> labels = {
      "gggggggggg",  //
      "gg.gggtggg",  // a one-pixel ground hole, a one-pixel trunk
      "gggggggggg",  //
      "gggg.ttggg",  // a trunk with ground beside it
      "gggggggggg",
  };
  EXPECT_EQ(regionArt(labels, 0), test::joinRows(labels));
  for (const int r : {1, 2, 4}) {
    EXPECT_EQ(regionArt(labels, r), test::joinRows({
                                        "gggggggggg",
                                        "ggggggtggg",
                                        "gggggggggg",
                                        "gggggttggg",
                                        "gggggggggg",
                                    }))
        << "closing_px " << r;
  }
}

TEST(RegionSegClasses, ATrunkThroughTheGrassIsAGapTheClosingMustSpan) {
  // A 2-px trunk running through the whole image with one ground pixel on each side: a 4-px gap
  // in the traversable class. Radius 1 spans 2 px and leaves the ground; radius 2 spans it and
  // paints the ground, never the trunk.
  const std::string row = "gggg.tt.gggg";
  EXPECT_EQ(regionArt(stripes(row), 1), test::joinRows(stripes("gggg.tt.gggg")));
  EXPECT_EQ(regionArt(stripes(row), 2), test::joinRows(stripes("gggggttggggg")));
  EXPECT_EQ(regionArt(stripes(row), 4), test::joinRows(stripes("gggggttggggg")));
  // Every obstacle label stays an obstacle, whatever surrounds it.
  const std::string obstacles = "ggbggcggrggoggtgg";
  for (const int r : {1, 2, 4}) {
    EXPECT_EQ(regionArt(stripes(obstacles), r), test::joinRows(stripes("ggtggtggtggtggtgg")))
        << "closing_px " << r;
  }
}

TEST(RegionSegClasses, SkyEnclosedByGrassIsBackgroundLikeGround) {
  // Both sky and ground are background: sky seen between the tips of tall grass fills too.
  EXPECT_EQ(regionArt(stripes("ggsgg"), 1), test::joinRows(stripes("ggggg")));
}

TEST(RegionSegClasses, GrassAtTheImageBorderKeepsItsRim) {
  // The erosion half of the closing does not eat grass that runs out of the frame: blocks in two
  // corners, and a band from border to border (with more than closing_px of ground to the top and
  // bottom borders: see the next test).
  std::vector<std::string> corners(16, std::string(24, '.'));
  for (int v = 0; v < 3; ++v) corners[v].replace(0, 3, "ggg");
  for (int v = 13; v < 16; ++v) corners[v].replace(18, 6, "gggggg");
  std::vector<std::string> band(11, std::string(24, '.'));
  band[5] = std::string(24, 'g');
  for (const int r : {1, 2, 4}) {
    EXPECT_EQ(regionArt(corners, r), test::joinRows(corners)) << "closing_px " << r;
    EXPECT_EQ(regionArt(band, r), test::joinRows(band)) << "closing_px " << r;
  }
}

TEST(RegionSegClasses, GroundBetweenGrassAndTheImageBorderFillsWithinTheRadius) {
  // OpenCV's closing counts the outside of the image as traversable when it erodes, so ground
  // between grass and the border, though not enclosed, fills when it is at most closing_px wide.
  const std::string row = "..gggggggggg...";  // 2 px of ground on the left, 3 on the right
  EXPECT_EQ(regionArt(stripes(row), 1), test::joinRows(stripes("..gggggggggg...")));
  EXPECT_EQ(regionArt(stripes(row), 2), test::joinRows(stripes("gggggggggggg...")));
  EXPECT_EQ(regionArt(stripes(row), 4), test::joinRows(stripes("ggggggggggggggg")));
}

TEST(MaskedDepth, MaskAndValidDepthAreKeptEverythingElseIsInvalid) {
  // Depth row: valid, valid, 0 (no return), valid; mask: keep, drop, keep, keep.
  auto depth = msgs::Image::make(4, 1, msgs::encodings::k16UC1);
  const std::uint16_t d[4] = {1200, 1300, 0, 1500};
  std::copy(d, d + 4, depth.row<std::uint16_t>(0));
  depth.header.stamp = msgs::Time::fromSeconds(3.0);
  auto mask = msgs::Image::make(4, 1, msgs::encodings::k8UC1);
  const std::uint8_t m[4] = {255, 0, 255, 1};
  std::copy(m, m + 4, mask.row<std::uint8_t>(0));
  const msgs::Image out = maskDepth(depth, mask);
  EXPECT_EQ(out.header.stamp, depth.header.stamp);
  const std::uint16_t* o = out.row<std::uint16_t>(0);
  EXPECT_EQ(o[0], 1200);
  EXPECT_EQ(o[1], 0);     // masked
  EXPECT_EQ(o[2], 0);     // traversable, but no depth: stays invalid
  EXPECT_EQ(o[3], 1500);  // any non-zero mask value keeps
  EXPECT_EQ(countMaskedValid(depth, mask), 2U);

  auto metres = msgs::Image::make(3, 1, msgs::encodings::k32FC1);
  const float f[3] = {1.5F, NAN, 2.5F};
  std::copy(f, f + 3, metres.row<float>(0));
  auto mask3 = msgs::Image::make(3, 1, msgs::encodings::k8UC1);
  mask3.row<std::uint8_t>(0)[1] = 255;
  mask3.row<std::uint8_t>(0)[2] = 255;
  const msgs::Image out3 = maskDepth(metres, mask3);
  EXPECT_TRUE(std::isnan(out3.row<float>(0)[0]));
  EXPECT_TRUE(std::isnan(out3.row<float>(0)[1]));
  EXPECT_FLOAT_EQ(out3.row<float>(0)[2], 2.5F);
  EXPECT_THROW(maskDepth(metres, mask), UserError);  // size mismatch
}

TEST(SegmentationMetrics, ConfusionMatrixPrecisionRecallIou) {
  // Truth labels: grass grass trunk sky ; predicted: trav obstacle trav trav.
  auto truth = msgs::Image::make(4, 1, msgs::encodings::k8UC1);
  const std::uint8_t t[4] = {
      static_cast<std::uint8_t>(msgs::Label::kGrass), static_cast<std::uint8_t>(msgs::Label::kGrass),
      static_cast<std::uint8_t>(msgs::Label::kTrunk), static_cast<std::uint8_t>(msgs::Label::kSky)};
  std::copy(t, t + 4, truth.row<std::uint8_t>(0));
  auto pred = msgs::Image::make(4, 1, msgs::encodings::k8UC1);
  const std::uint8_t p[4] = {1, 0, 1, 1};
  std::copy(p, p + 4, pred.row<std::uint8_t>(0));
  ConfusionMatrix cm;
  cm.addFrame(pred, truth);
  EXPECT_EQ(cm.count(SegClass::kTraversable, SegClass::kTraversable), 1U);
  EXPECT_EQ(cm.count(SegClass::kTraversable, SegClass::kObstacle), 1U);
  EXPECT_EQ(cm.count(SegClass::kObstacle, SegClass::kTraversable), 1U);
  EXPECT_EQ(cm.count(SegClass::kBackground, SegClass::kTraversable), 1U);
  const ClassMetrics trav = cm.metrics(SegClass::kTraversable);
  EXPECT_DOUBLE_EQ(trav.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(trav.recall, 0.5);
  EXPECT_DOUBLE_EQ(trav.iou, 0.25);
  const ClassMetrics obst = cm.metrics(SegClass::kObstacle);
  EXPECT_DOUBLE_EQ(obst.precision, 0.0);
  EXPECT_DOUBLE_EQ(obst.recall, 0.0);
  EXPECT_TRUE(std::isnan(cm.metrics(SegClass::kBackground).precision));  // nothing predicted background
  // Accumulating sums the matrices (pixel-weighted), not the per-frame ratios.
  ConfusionMatrix second;
  second.addFrame(pred, truth);
  second.addFrame(pred, truth);
  cm += second;
  EXPECT_EQ(cm.total(), 12U);
  EXPECT_DOUBLE_EQ(cm.metrics(SegClass::kTraversable).iou, 0.25);
  EXPECT_DOUBLE_EQ(cm.pixelAccuracy(), 0.25);
}

TEST(ConnectedComponents8, IsOpenCvsAndWhatItHandedOutStaysAsItWas) {
  // Three random masks labelled in turn, twice over, through the two-entry cache: every result
  // is OpenCV's own, and the labels and stats handed out first do not change while the cache
  // takes other inputs (an entry is refilled in new buffers, never in the ones handed out).
  Rng rng(5);
  std::uniform_int_distribution<int> bit(0, 2);
  std::vector<cv::Mat> masks, want_labels, want_stats;
  std::vector<int> want_n;
  for (int m = 0; m < 3; ++m) {
    cv::Mat mask(30, 40, CV_8UC1);
    for (int r = 0; r < mask.rows; ++r)
      for (int c = 0; c < mask.cols; ++c) mask.at<std::uint8_t>(r, c) = bit(rng) == 0 ? 255 : 0;
    cv::Mat labels, stats, centroids;
    want_n.push_back(cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S));
    masks.push_back(mask);
    want_labels.push_back(labels);
    want_stats.push_back(stats);
  }
  const auto same = [](const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
  };
  cv::Mat held_labels, held_stats;
  ASSERT_EQ(connectedComponents8(masks[0], held_labels, held_stats), want_n[0]);
  const cv::Mat held_labels_copy = held_labels.clone(), held_stats_copy = held_stats.clone();
  for (int round = 0; round < 2; ++round) {
    for (int m = 0; m < 3; ++m) {
      cv::Mat labels, stats;
      ASSERT_EQ(connectedComponents8(masks[m], labels, stats), want_n[m])
          << "round " << round << " mask " << m;
      EXPECT_TRUE(same(labels, want_labels[m])) << "round " << round << " mask " << m;
      EXPECT_TRUE(same(stats, want_stats[m])) << "round " << round << " mask " << m;
    }
  }
  EXPECT_TRUE(same(held_labels, held_labels_copy));
  EXPECT_TRUE(same(held_stats, held_stats_copy));
}

}  // namespace
}  // namespace ob::perception
