// The one ground truth (annotateFrame): region classes, obstacle instances per object id (or per
// label component without ids), vegetation instances per region component, their order, min_area,
// and the label image of an annotation (annotatedLabels) whose classes are the annotation's.
#include "pipeline/perception/annotation.hpp"

#include <gtest/gtest.h>

#include "tests/pipeline/perception/label_art.hpp"
#include "tests/support/helpers.hpp"

namespace ob::perception {
namespace {

using msgs::SegClass;

//! Object ids as art: one character per pixel, '.' = 0 (sky), digits and letters their code.
std::vector<std::uint32_t> objectArt(const std::vector<std::string>& rows) {
  std::vector<std::uint32_t> ids;
  for (const auto& r : rows)
    for (const char c : r) ids.push_back(c == '.' ? 0U : static_cast<std::uint32_t>(c));
  return ids;
}

//! An instance as art over the whole width x height image: '#' inside, '.' outside.
std::string instanceArt(const Instance& inst, std::uint32_t width, std::uint32_t height) {
  std::string s;
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) {
      const int x = static_cast<int>(u) - inst.mask_roi.x, y = static_cast<int>(v) - inst.mask_roi.y;
      const bool in = x >= 0 && y >= 0 && x < inst.mask_roi.width && y < inst.mask_roi.height &&
                      inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(y))[x] != 0;
      s += in ? '#' : '.';
    }
    s += '\n';
  }
  return s;
}

//! "class@x,y:art" of every instance, to compare whole annotations in one message.
std::string describe(const Annotation& a) {
  std::string s;
  for (const auto& inst : a.instances) {
    s += inst.seg_class == SegClass::kTraversable ? "traversable" : "obstacle";
    s += "\n" + instanceArt(inst, a.classes.width, a.classes.height);
  }
  return s;
}

// Two tree trunks (objects 'A', 'B'; B's canopy 'c' is the same object), a rock split in two by
// a grass blade (one object 'R'), and two grass swards (objects 'G', 'H') of which the left has
// ground showing between its blades.
const std::vector<std::string> kLabels = {
    "ssssssssssssssss",  //
    "sssssscccsssssss",  //
    "..t...ctc.......",  //
    "g.t.g.gtg.rgr.gg",  //
    "gggggg.t..rgr.gg",  //
    "gg.ggg.t......gg",  //
};
const std::vector<std::string> kObjects = {
    "................",  //
    "......BBB.......",  //
    "11A111BBB1111111",  //
    "G1A1G1GBG1RHR1HH",  //
    "GGGGGG1B11RHR1HH",  //
    "GG1GGG1B111111HH",  //
};

TEST(AnnotateFrame, ClassesAreTheRegionTruth) {
  const msgs::Image labels = test::labelArt(kLabels);
  const auto objects = objectArt(kObjects);
  for (const int r : {0, 1, 4}) {
    const Annotation a = annotateFrame(labels, &objects, r);
    EXPECT_EQ(test::classArt(a.classes), test::classArt(regionSegClasses(labels, r))) << "closing_px " << r;
  }
  EXPECT_EQ(kAnnotationClosingPx, 4);
  EXPECT_EQ(annotateFrame(labels, &objects).classes.data, regionSegClasses(labels, 4).data)
      << "the default closing is kAnnotationClosingPx";
}

TEST(AnnotateFrame, ObstaclesPerObjectIdVegetationPerRegionInRasterOrder) {
  const msgs::Image labels = test::labelArt(kLabels);
  const auto objects = objectArt(kObjects);
  const Annotation a = annotateFrame(labels, &objects, 1);
  // Radius 1: the left sward's one-pixel ground gaps close, the gap of two beside trunk A does
  // not; the grass blade in the rock is its own region; the right sward closes the one-pixel gap
  // to the rock on row 4 (the blade beyond the rock lends it the dilation).
  ASSERT_EQ(test::classArt(a.classes), test::joinRows({
                                           "................",
                                           "......ttt.......",
                                           "..t...ttt.......",
                                           "g.t.g.gtg.tgt.gg",
                                           "gggggg.t..tgtggg",
                                           "gggggg.t......gg",
                                       }));
  EXPECT_EQ(describe(a),
            "obstacle\n"  // B (canopy and trunk), first at row 1
            "................\n......###.......\n......###.......\n.......#........\n"
            ".......#........\n.......#........\n"
            "obstacle\n"  // A
            "................\n................\n..#.............\n..#.............\n"
            "................\n................\n"
            "traversable\n"  // the left sward, first at row 3 column 0
            "................\n................\n................\n#...#.#.........\n"
            "######..........\n######..........\n"
            "traversable\n"  // grass right of B's trunk (the left blade joins the sward)
            "................\n................\n................\n........#.......\n"
            "................\n................\n"
            "obstacle\n"  // the rock, both parts one instance
            "................\n................\n................\n..........#.#...\n"
            "..........#.#...\n................\n"
            "traversable\n"  // the blade in the rock
            "................\n................\n................\n...........#....\n"
            "...........#....\n................\n"
            "traversable\n"  // the right sward, with the ground between it and the rock
            "................\n................\n................\n..............##\n"
            ".............###\n..............##\n");
  for (const auto& inst : a.instances) {
    EXPECT_FLOAT_EQ(inst.confidence, 1.0F);
    EXPECT_EQ(inst.class_id, -1);
    EXPECT_FLOAT_EQ(inst.box.x1, static_cast<float>(inst.mask_roi.x));
    EXPECT_FLOAT_EQ(inst.box.y2, static_cast<float>(inst.mask_roi.y + inst.mask_roi.height));
    EXPECT_EQ(inst.mask.width, static_cast<std::uint32_t>(inst.mask_roi.width));
    EXPECT_EQ(inst.mask.height, static_cast<std::uint32_t>(inst.mask_roi.height));
  }
}

TEST(AnnotateFrame, WithoutObjectIdsObstaclesAreComponentsOfEachLabel) {
  const Annotation a = annotateFrame(test::labelArt(kLabels), nullptr, 1);
  // B's canopy and trunk are two instances now, the rock's two parts too.
  std::vector<std::string> obstacles;
  for (const auto& inst : a.instances)
    if (inst.seg_class == SegClass::kObstacle) obstacles.push_back(instanceArt(inst, 16, 6));
  EXPECT_EQ(obstacles, (std::vector<std::string>{
                           "................\n......###.......\n......#.#.......\n................\n"
                           "................\n................\n",  // canopy
                           "................\n................\n..#.............\n..#.............\n"
                           "................\n................\n",  // trunk A
                           "................\n................\n.......#........\n.......#........\n"
                           ".......#........\n.......#........\n",  // trunk B
                           "................\n................\n................\n..........#.....\n"
                           "..........#.....\n................\n",  // rock, left part
                           "................\n................\n................\n............#...\n"
                           "............#...\n................\n",  // rock, right part
                       }));
  // The vegetation instances do not depend on the object ids.
  const auto objects = objectArt(kObjects);
  std::vector<std::string> with, without;
  for (const auto& inst : annotateFrame(test::labelArt(kLabels), &objects, 1).instances)
    if (inst.seg_class == SegClass::kTraversable) with.push_back(instanceArt(inst, 16, 6));
  for (const auto& inst : a.instances)
    if (inst.seg_class == SegClass::kTraversable) without.push_back(instanceArt(inst, 16, 6));
  EXPECT_EQ(with, without);
}

TEST(AnnotateFrame, SmallInstancesAreLeftOutButKeepTheirClass) {
  const msgs::Image labels = test::labelArt(kLabels);
  const auto objects = objectArt(kObjects);
  const Annotation all = annotateFrame(labels, &objects, 1, 1);
  const Annotation big = annotateFrame(labels, &objects, 1, 5);
  // Left: B (8 px), the left sward (14), the right sward (7); A (2), the rock (4) and the blades
  // (2 each) go.
  EXPECT_EQ(all.instances.size(), 7U);
  ASSERT_EQ(big.instances.size(), 3U) << describe(big);
  EXPECT_EQ(big.instances[0].seg_class, SegClass::kObstacle);
  EXPECT_EQ(big.instances[1].mask_roi.x, 0);
  EXPECT_EQ(big.instances[2].mask_roi.x, 13);
  EXPECT_EQ(big.classes.data, all.classes.data);
}

TEST(AnnotateFrame, TheClosingMakesASwardOneRegion) {
  // Blades with ground between them: pixel-exact, 5 regions; region-level, one.
  const std::vector<std::string> rows(6, "g.g..g.g..gg");
  const auto count = [&](int r) {
    int n = 0;
    for (const auto& inst : annotateFrame(test::labelArt(rows), nullptr, r).instances)
      n += inst.seg_class == SegClass::kTraversable;
    return n;
  };
  EXPECT_EQ(count(0), 5);
  EXPECT_EQ(count(kAnnotationClosingPx), 1);
}

TEST(AnnotateFrame, RejectsWhatItCannotRead) {
  const msgs::Image labels = test::labelArt(kLabels);
  const std::vector<std::uint32_t> short_ids(10, 1);
  EXPECT_EQ(test::errorOf([&] { annotateFrame(labels, &short_ids); }),
            "annotateFrame: expected one object id per pixel of the 16x6 label image, got 10");
  msgs::Image rgb = msgs::Image::make(4, 4, msgs::encodings::kRgb8);
  EXPECT_EQ(test::errorOf([&] { annotateFrame(rgb, nullptr); }),
            "annotateFrame: expected an 8UC1 label image, got encoding 'rgb8'");
}

TEST(AnnotatedLabels, GroundInARegionTakesItsMajorityVegetationLabel) {
  const msgs::Image labels = test::labelArt({
      "w.ww.w....g.g",  //
      "ww.w.w....g.g",  //
      "w.g.ww....g.g",  //
      "wwwwww....ggg",  //
      "..........t..",  //
      "..........t..",  //
  });
  const Annotation a = annotateFrame(labels, nullptr, 1);
  const msgs::Image out = annotatedLabels(labels, a.classes);
  EXPECT_EQ(out.data, test::labelArt({
                                         "wwwwww....ggg",  // weeds outnumber the grass on the left
                                         "wwwwww....ggg",
                                         "wwgwww....ggg",
                                         "wwwwww....ggg",
                                         "..........t..",
                                         "..........t..",
                                     })
                          .data)
      << test::classArt(a.classes);
  EXPECT_EQ(segClassesOfLabels(out).data, a.classes.data);
  // The label image is its own region truth: closing it again changes nothing.
  EXPECT_EQ(regionSegClasses(out, 1).data, segClassesOfLabels(out).data);
}

}  // namespace
}  // namespace ob::perception
