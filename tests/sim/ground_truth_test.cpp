// Ground truth for the runner: objects, SOLID rasterisation (ASCII fixtures), clearance, bounds.
#include "sim/ground_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sim/scene.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

//! Top row = largest y, as a map is drawn: '#' a SOLID object, '.' free.
std::string ascii(const SolidRaster& r) {
  std::ostringstream ss;
  for (unsigned j = r.size_y; j-- > 0;) {
    for (unsigned i = 0; i < r.size_x; ++i) ss << (r.at(i, j) ? '#' : '.');
    ss << "\n";
  }
  return ss.str();
}

TEST(GroundTruth, RasterisesSolidObjectsConservatively) {
  WorldConfig w = test::emptyWorld(10, 10);
  w.obstacles.push_back(test::crate(2.0, 2.0, 0.8, 0.4, 0.3));  // x [1.6, 2.4], y [1.8, 2.2]: cells 1-2, 1-2
  w.obstacles.push_back(test::post(4.25, 3.25, 0.05, 1.0));     // inside one 0.5 m cell
  w.patches.push_back(test::grass(0.5, 3.0, 1.5, 4.0, 10, 0.3, 0.05));  // vegetation: not SOLID
  const Scene s = Scene::build(w, 1);
  const GroundTruth gt(s);
  const SolidRaster r = gt.rasterizeSolids(1.0, 1.0, 8, 6, 0.5);  // x [1, 5), y [1, 4)
  const std::string expected =
      "........\n"
      "......#.\n"
      "........\n"
      ".##.....\n"
      ".##.....\n"
      "........\n";
  EXPECT_EQ(ascii(r), expected) << "got:\n" << ascii(r) << "expected:\n" << expected;
  // The cells carry the object ids.
  EXPECT_EQ(s.object(r.at(1, 2))->info.kind, ObjectKind::kCrate);
  EXPECT_EQ(s.object(r.at(6, 4))->info.kind, ObjectKind::kPost);
}

TEST(GroundTruth, HiddenObjectsCanBeLeftOut) {
  WorldConfig w = test::emptyWorld(10, 10);
  w.patches.push_back(test::grass(1, 1, 5, 5, 10, 0.6, 0.05));
  w.obstacles.push_back(test::rock(3, 3, 0.4, 0.4, 0.2));
  const GroundTruth gt(Scene::build(w, 1));
  const auto all = gt.rasterizeSolids(0, 0, 100, 100, 0.1, true);
  const auto visible = gt.rasterizeSolids(0, 0, 100, 100, 0.1, false);
  EXPECT_GT(std::count_if(all.cells.begin(), all.cells.end(), [](std::uint32_t c) { return c != 0; }), 10);
  EXPECT_EQ(std::count_if(visible.cells.begin(), visible.cells.end(), [](std::uint32_t c) { return c != 0; }),
            0);
}

TEST(GroundTruth, MinClearanceToAPost) {
  WorldConfig w = test::emptyWorld(10, 10);
  w.obstacles.push_back(test::post(5, 5, 0.1, 1.0));
  const Scene s = Scene::build(w, 1);
  const GroundTruth gt(s);
  const std::vector<Vec2> husky{{0.495, 0.335}, {-0.495, 0.335}, {-0.495, -0.335}, {0.495, -0.335}};
  std::uint32_t id = 0;
  // Robot centred 2 m left of the post, facing +x: front face at x = 3.495; the post's 16-gon
  // has a vertex at -x, at x = 4.9.
  EXPECT_NEAR(gt.minClearance({3.0, 5.0, 0.0}, husky, &id), 4.9 - 3.495, 1e-6);
  EXPECT_EQ(s.object(id)->info.kind, ObjectKind::kPost);
  // Facing +y, the same robot's side is 0.335 from its centre.
  EXPECT_NEAR(gt.minClearance({3.0, 5.0, M_PI / 2}, husky), 4.9 - 3.335, 1e-6);
  EXPECT_EQ(gt.minClearance({4.8, 5.0, 0.0}, husky), 0.0);  // overlapping
  // No SOLID object at all.
  const GroundTruth empty(Scene::build(test::emptyWorld(), 1));
  EXPECT_TRUE(std::isinf(empty.minClearance({1, 1, 0}, husky)));
}

TEST(GroundTruth, ObjectsAndBounds) {
  WorldConfig w = test::emptyWorld(12, 8);
  w.ground.origin = {-2, -1};
  w.ground.slope_y = 0.1;
  w.obstacles.push_back(test::post(3, 3, 0.05, 1.5));
  const GroundTruth gt(Scene::build(w, 1));
  ASSERT_EQ(gt.objects().size(), 2U);  // ground + post
  for (std::size_t k = 0; k < gt.objects().size(); ++k) EXPECT_EQ(gt.objects()[k].id, k + 1);
  EXPECT_EQ(gt.objects()[0].kind, ObjectKind::kGround);
  const ObjectInfo* p = gt.object(2);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->group, kGroupSolid);
  EXPECT_EQ(p->label, msgs::Label::kObstacle);
  EXPECT_NEAR(p->height, 1.5, 1e-6);
  EXPECT_NEAR(p->pose.position.z, 0.3, 1e-12);  // on the slope
  EXPECT_FALSE(p->hidden);
  EXPECT_EQ(gt.bounds().min.x, -2);
  EXPECT_EQ(gt.bounds().max.y, 7);
  EXPECT_NEAR(gt.bounds().z_min, -0.1, 1e-12);
  EXPECT_NEAR(gt.bounds().z_max, 1.8, 1e-3);
}

TEST(GroundTruth, ConvexDistance) {
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> b{{3, 0}, {4, 0}, {4, 1}};
  EXPECT_DOUBLE_EQ(convexDistance(a, b), 2.0);
  const std::vector<Vec2> c{{0.5, 0.5}, {2, 0.5}, {2, 2}};
  EXPECT_TRUE(convexOverlap(a, c));
  EXPECT_DOUBLE_EQ(convexDistance(a, c), 0.0);
}

}  // namespace
}  // namespace ob::sim
