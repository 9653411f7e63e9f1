// The scene description: seeded draws, per-stream independence, blade statistics shared with the
// LiDAR model, footprints and the hidden flag.
#include "sim/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/vegetation_model.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

using test::emptyWorld;

const SceneObject* firstOfKind(const Scene& s, ObjectKind k) {
  for (const auto& o : s.objects())
    if (o.info.kind == k) return &o;
  return nullptr;
}

TEST(Scene, SameSeedSameSceneOtherSeedOtherScene) {
  WorldConfig w = emptyWorld(30, 20);
  w.rows.count = 2;
  w.rows.trees_per_row = 5;
  w.rows.jitter = 0.2;
  w.patches.push_back(test::grass(2, 2, 8, 6, 50, 0.4, 0.1));
  const Scene a = Scene::build(w, 5), b = Scene::build(w, 5), c = Scene::build(w, 6);
  ASSERT_EQ(a.objects().size(), b.objects().size());
  for (std::size_t i = 0; i < a.objects().size(); ++i) {
    EXPECT_EQ(a.objects()[i].mesh.positions, b.objects()[i].mesh.positions) << "object " << i + 1;
  }
  const SceneObject* ta = firstOfKind(a, ObjectKind::kTrunk);
  const SceneObject* tc = firstOfKind(c, ObjectKind::kTrunk);
  ASSERT_TRUE(ta && tc);
  EXPECT_NE(ta->info.pose.position.x, tc->info.pose.position.x);
}

TEST(Scene, EachPatchHasItsOwnRandomStream) {
  WorldConfig w = emptyWorld();
  w.patches.push_back(test::grass(1, 1, 4, 4, 40, 0.3, 0.05));
  w.patches.push_back(test::grass(10, 10, 14, 14, 40, 0.3, 0.05));
  const Scene before = Scene::build(w, 3);
  w.patches[0].density = 80;  // changes the draws of patch 0 only
  const Scene after = Scene::build(w, 3);
  const auto& b0 = before.objects()[1].mesh.positions;
  const auto& a0 = after.objects()[1].mesh.positions;
  EXPECT_NE(b0.size(), a0.size());
  EXPECT_EQ(before.objects()[2].mesh.positions, after.objects()[2].mesh.positions);
}

TEST(Scene, BladeCountIsDensityTimesArea) {
  WorldConfig w = emptyWorld();
  w.patches.push_back(test::grass(2, 3, 7, 5, 123, 0.4, 0.1));  // 10 m²
  PatchConfig tri;
  tri.kind = PatchKind::kWeeds;
  tri.polygon = {{10, 10}, {14, 10}, {10, 13}};  // 6 m²
  tri.density = 50;
  w.patches.push_back(tri);
  const Scene s = Scene::build(w, 1);
  EXPECT_EQ(s.bladeCount(), 1230U + 300U);
  const SceneObject* g = firstOfKind(s, ObjectKind::kGrass);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->mesh.triangleCount(), 1230U * kBladeTriangles);
  // Every blade base lies inside its polygon.
  const SceneObject* weeds = firstOfKind(s, ObjectKind::kWeeds);
  ASSERT_TRUE(weeds);
  for (std::size_t i = 0; i < weeds->mesh.positions.size(); i += kBladeVertices) {
    const auto& p0 = weeds->mesh.positions[i];
    const auto& p1 = weeds->mesh.positions[i + 1];
    const Vec2 base{(p0.x() + p1.x()) / 2.0, (p0.y() + p1.y()) / 2.0};
    ASSERT_TRUE(pointInPolygon(tri.polygon, base)) << base.x << ", " << base.y;
  }
}

//! The LiDAR model's P(stem taller than z) and the rendered blades come from one distribution.
TEST(Scene, BladeHeightsFollowTheModelsTruncatedNormal) {
  WorldConfig w = emptyWorld();
  w.patches.push_back(test::grass(1, 1, 11, 11, 100, 0.4, 0.12));  // 10 000 blades
  const Scene s = Scene::build(w, 9);
  const SceneObject* g = firstOfKind(s, ObjectKind::kGrass);
  ASSERT_TRUE(g);
  const VegetationVolume& v = s.vegetation().at(0);
  std::vector<double> tops;
  for (std::size_t i = 0; i < g->mesh.positions.size(); i += kBladeVertices)
    tops.push_back(g->mesh.positions[i + kBladeVertices - 1].z());
  for (double z : {0.2, 0.3, 0.4, 0.5, 0.6}) {
    const double expected =
        VegetationModel::stemExtinction(v, z, 0.0) / (v.k * v.stem_density * v.stem_width);
    const double observed =
        static_cast<double>(std::count_if(tops.begin(), tops.end(), [z](double t) { return t > z; })) /
        tops.size();
    const double sigma = std::sqrt(expected * (1 - expected) / tops.size());
    EXPECT_NEAR(observed, expected, 4 * sigma + 1e-3) << "z = " << z;
  }
}

TEST(Scene, TreesFollowTheRowsAndMissingOnesAreSkipped) {
  WorldConfig w = emptyWorld(40, 20);
  w.rows.count = 3;
  w.rows.trees_per_row = 6;
  w.rows.origin = {4, 4};
  w.rows.jitter = 0.0;
  const Scene full = Scene::build(w, 1);
  int trunks = 0;
  for (const auto& o : full.objects()) {
    if (o.info.kind != ObjectKind::kTrunk) continue;
    const double ix = (o.info.pose.position.x - 4.0) / w.rows.tree_spacing;
    const double iy = (o.info.pose.position.y - 4.0) / w.rows.row_spacing;
    EXPECT_NEAR(ix, std::round(ix), 1e-9);
    EXPECT_NEAR(iy, std::round(iy), 1e-9);
    ++trunks;
  }
  EXPECT_EQ(trunks, 18);
  w.rows.missing = 0.5;
  const Scene sparse = Scene::build(w, 1);
  int left = 0;
  for (const auto& o : sparse.objects()) left += o.info.kind == ObjectKind::kTrunk;
  EXPECT_GT(left, 3);
  EXPECT_LT(left, 15);
}

TEST(Scene, LabelsAndGroupsFollowTheKind) {
  EXPECT_EQ(labelOf(ObjectKind::kTrunk), msgs::Label::kTrunk);
  EXPECT_EQ(labelOf(ObjectKind::kPost), msgs::Label::kObstacle);
  EXPECT_EQ(labelOf(ObjectKind::kBushStem), msgs::Label::kBush);
  EXPECT_EQ(groupOf(ObjectKind::kBushStem), kGroupSolid);
  EXPECT_EQ(groupOf(ObjectKind::kBushFoliage), kGroupVegetation);
  EXPECT_EQ(groupOf(ObjectKind::kCanopy), kGroupVegetation);
  EXPECT_EQ(groupOf(ObjectKind::kRock), kGroupSolid);
  EXPECT_EQ(groupOf(ObjectKind::kGround), kGroupGround);
}

TEST(Scene, CrateFootprintIsItsRotatedRectangle) {
  WorldConfig w = emptyWorld();
  w.obstacles.push_back(test::crate(5, 5, 1.0, 0.5, 0.4, M_PI / 2));
  const Scene s = Scene::build(w, 1);
  const SceneObject* c = firstOfKind(s, ObjectKind::kCrate);
  ASSERT_TRUE(c);
  ASSERT_EQ(c->info.footprint.size(), 4U);
  for (const Vec2& p : c->info.footprint) {
    EXPECT_NEAR(std::abs(p.x - 5), 0.25, 1e-6);
    EXPECT_NEAR(std::abs(p.y - 5), 0.5, 1e-6);
  }
  EXPECT_NEAR(c->info.height, 0.4, 1e-6);
}

TEST(Scene, RockLowerThanTheGrassAroundItIsHidden) {
  WorldConfig w = emptyWorld();
  w.patches.push_back(test::grass(2, 2, 8, 8, 20, 0.5, 0.05));
  w.obstacles.push_back(test::rock(5, 5, 0.4, 0.4, 0.2));    // in the grass, lower: hidden
  w.obstacles.push_back(test::rock(6, 6, 0.4, 0.4, 0.8));    // in the grass, taller: visible
  w.obstacles.push_back(test::rock(15, 15, 0.4, 0.4, 0.2));  // on bare ground: visible
  const Scene s = Scene::build(w, 1);
  std::vector<bool> hidden;
  for (const auto& o : s.objects())
    if (o.info.kind == ObjectKind::kRock) hidden.push_back(o.info.hidden);
  EXPECT_EQ(hidden, (std::vector<bool>{true, false, false}));
}

}  // namespace
}  // namespace ob::sim
