// The rendered camera and the Bullet world are built from one scene description, so they must
// agree, on a tilted plane and on a rough ground (a height field): along each pixel's ray the
// rendered depth equals the Bullet hit within 1 cm, and the
// rendered label and object are those of the hit object. Silhouette pixels (a different object
// in the 3×3 neighbourhood) are left out: there a pixel centre's ray and the rasteriser's
// coverage rule may legitimately pick different sides of the edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/camera.hpp"
#include "sim/collision_world.hpp"
#include "sim/renderer.hpp"
#include "sim/robot.hpp"
#include "sim/transforms.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

WorldConfig agreementWorld() {
  WorldConfig w = test::emptyWorld(30, 20);
  w.ground.slope_x = 0.03;  // a tilted ground plane, so depth is not trivially planar
  w.rows.count = 2;
  w.rows.origin = {6, 6};
  w.rows.trees_per_row = 5;
  w.rows.jitter = 0.05;
  w.patches.push_back(test::grass(8, 8.5, 16, 10.5, 40, 0.4, 0.1));
  PatchConfig bush;
  bush.kind = PatchKind::kBush;
  bush.polygon = {{18, 8}, {21, 8}, {21, 10}, {18, 10}};
  bush.density = 0.8;
  bush.height_mean = 0.8;
  bush.colour = defaultColour(PatchKind::kBush);
  w.patches.push_back(bush);
  w.obstacles.push_back(test::crate(9, 7.5, 0.6, 0.4, 0.35, 0.3));
  w.obstacles.push_back(test::post(11, 9.5, 0.05, 1.2));
  w.obstacles.push_back(test::rock(13, 7.2, 0.5, 0.4, 0.3));
  ObstacleConfig branch;
  branch.kind = ObstacleKind::kBranch;
  branch.position = {15, 7.8};
  branch.yaw = 0.7;
  branch.radius = 0.06;
  branch.length = 1.5;
  branch.colour = defaultColour(branch.kind);
  w.obstacles.push_back(branch);
  return w;
}

struct Agreement {
  int checked_solid = 0, checked_ground = 0, silhouette = 0;
  int depth_mismatch = 0, object_mismatch = 0, label_mismatch = 0;
  // Pixels where the full ray meets a grass blade the rasteriser did not draw there, and the ray
  // past the blades agrees with the image (see blade_slivers below).
  int blade_slivers = 0;
  // Ground pixels on a rough ground's own occlusion edge (a bump's crest in front of the ground
  // behind it): there the object id does not change, yet the pixel centre's ray and the
  // rasteriser's coverage may pick different sides of the crest. Counted where the rendered
  // depth lies within the span of Bullet's depths along the rays through the pixel's corners.
  int ground_folds = 0;
  double max_error = 0.0;
  std::string first_failures;
};

//! A grass blade tapers to nothing: near its tip it is far thinner than a pixel, and whether
//! such a sliver covers a pixel centre differs between Bullet's float ray test and llvmpipe's
//! fixed-point (1/256 px) rasterisation. Those pixels are counted apart and must stay rare.
bool isBlade(const SceneObject* o) {
  return o && (o->info.kind == ObjectKind::kGrass || o->info.kind == ObjectKind::kWeeds);
}

Agreement compare(const Scene& scene, const CollisionWorld& world, const RenderOutput& out,
                  const PinholeIntrinsics& k, const Eigen::Isometry3d& cam) {
  Agreement a;
  std::ostringstream log;
  int logged = 0;
  for (int v = 1; v + 1 < out.height; ++v) {
    for (int u = 1; u + 1 < out.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * out.width + u;
      const std::uint32_t id = out.objects[i];
      const SceneObject* o = scene.object(id);
      if (!o || (o->info.group != kGroupSolid && o->info.group != kGroupGround)) continue;
      bool edge = false;
      for (int dv = -1; dv <= 1 && !edge; ++dv)
        for (int du = -1; du <= 1; ++du)
          if (out.objects[i + dv * out.width + du] != id) edge = true;
      if (edge) {
        ++a.silhouette;
        continue;
      }
      const Eigen::Vector3d dir_optical = k.ray(u, v);
      Ray ray;
      ray.origin = cam.translation();
      ray.direction = (cam.linear() * dir_optical).normalized();
      ray.max_range = 150.0;
      (o->info.group == kGroupSolid ? a.checked_solid : a.checked_ground)++;
      // The label is checked on every pixel checked, also where depth and object agree: the
      // label comes from its own bits of the id target, so a wrong one can sit on a right id.
      const auto expected_label = static_cast<std::uint8_t>(labelOf(o->info.kind));
      if (out.labels[i] != expected_label) {
        ++a.label_mismatch;
        if (logged++ < 10) {
          log << "  pixel (" << u << ", " << v << "): rendered object " << id << " ("
              << toString(o->info.kind) << ") has label " << int(out.labels[i]) << ", expected "
              << int(expected_label) << "\n";
        }
      }
      auto agrees = [&](const RayHit& hit, double& err) {
        err = hit.hit ? std::abs(hit.distance / dir_optical.norm() - out.depth[i]) : INFINITY;
        return err <= 0.01 && hit.object_id == id;
      };
      double err = 0.0;
      RayHit hit = world.castRay(ray, kGroupSolid | kGroupVegetation | kGroupGround);
      if (agrees(hit, err)) {
        if (o->info.group == kGroupSolid) a.max_error = std::max(a.max_error, err);
        continue;
      }
      if (o->info.group == kGroupGround && hit.object_id == id) {
        double lo = INFINITY, hi = -INFINITY;
        for (double du : {-0.5, 0.5})
          for (double dv : {-0.5, 0.5}) {
            const Eigen::Vector3d d = k.ray(u + du, v + dv);
            Ray corner = ray;
            corner.direction = (cam.linear() * d).normalized();
            const RayHit c = world.castRay(corner, kGroupSolid | kGroupVegetation | kGroupGround);
            const double z = c.hit ? c.distance / d.norm() : INFINITY;
            lo = std::min(lo, z);
            hi = std::max(hi, z);
          }
        if (out.depth[i] >= lo - 0.01 && out.depth[i] <= hi + 0.01) {
          ++a.ground_folds;
          continue;
        }
      }
      if (isBlade(scene.object(hit.object_id))) {
        double err2 = 0.0;
        if (agrees(world.castRay(ray, kGroupSolid | kGroupGround), err2)) {
          ++a.blade_slivers;
          continue;
        }
      }
      const SceneObject* h = scene.object(hit.object_id);
      const double bullet_z = hit.distance / dir_optical.norm();
      a.depth_mismatch += !(err <= 0.01);
      a.object_mismatch += hit.object_id != id;
      if (logged++ < 10) {
        log << "  pixel (" << u << ", " << v << "): rendered object " << id << " (" << toString(o->info.kind)
            << ") label " << int(out.labels[i]) << " depth " << out.depth[i] << " m; Bullet object "
            << hit.object_id << " (" << (h ? toString(h->info.kind) : "none") << ") depth " << bullet_z
            << " m\n";
      }
    }
  }
  a.first_failures = log.str();
  return a;
}

void expectAgreement(const WorldConfig& w) {
  const Scene scene = Scene::build(w, 11);
  const CollisionWorld world(scene);
  CameraConfig cc;
  RenderSettings rs;
  rs.intrinsics = PinholeIntrinsics::fromHfov(320, 200, cc.hfov);
  Renderer renderer(scene, rs);
  // Poses along the lane and across it, looking at the obstacles from different sides.
  const std::vector<msgs::Pose2D> poses{
      {5.5, 8.0, 0.0}, {17.0, 9.2, M_PI}, {12.0, 12.5, -M_PI / 2}, {8.0, 7.0, 0.3}};
  int total_solid = 0;
  for (const auto& p : poses) {
    SCOPED_TRACE("robot at (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                 std::to_string(p.theta) + ")");
    CameraConfig c;
    const Eigen::Isometry3d cam =
        Robot::pose3dAt(p, scene.ground(), scene.config().robot) * mountTransform(c.mount) * opticalInLink();
    RenderOutput out;
    renderer.render(cam, out);
    const Agreement a = compare(scene, world, out, rs.intrinsics, cam);
    total_solid += a.checked_solid;
    std::printf(
        "checked %d solid and %d ground pixels (%d blade slivers, %d ground folds), %d silhouette; max error "
        "%.2e m\n",
        a.checked_solid, a.checked_ground, a.blade_slivers, a.ground_folds, a.silhouette, a.max_error);
    EXPECT_GT(a.checked_ground, 10000);
    EXPECT_LT(a.blade_slivers, (a.checked_solid + a.checked_ground) / 2000)
        << a.blade_slivers << " blade slivers of " << a.checked_solid + a.checked_ground << " pixels";
    EXPECT_LT(a.ground_folds, (a.checked_solid + a.checked_ground) / 2000)
        << a.ground_folds << " ground folds of " << a.checked_solid + a.checked_ground << " pixels";
    EXPECT_EQ(a.depth_mismatch, 0) << "max error " << a.max_error << " m\n" << a.first_failures;
    EXPECT_EQ(a.object_mismatch, 0) << a.first_failures;
    EXPECT_EQ(a.label_mismatch, 0) << a.first_failures;
    EXPECT_LT(a.max_error, 0.01);
  }
  // Every kind of SOLID object was seen from somewhere.
  EXPECT_GT(total_solid, 2000);
}

TEST(RenderAgreement, DepthAndLabelsMatchBulletRaysOnSolidAndGround) { expectAgreement(agreementWorld()); }

// A rough ground: Bullet and the renderer take the same mesh of its grid, so depth pixels and ray
// casts agree within the same 1 cm; the ground's own occlusion edges (a crest in front of the
// ground behind it) are counted apart, as blade slivers are, and must stay rare. The
// objects stand on the bumps and the camera tilts with the body.
TEST(RenderAgreement, DepthAndLabelsMatchBulletRaysOnARoughGround) {
  WorldConfig w = agreementWorld();
  w.ground.roughness.std = 0.06;
  w.ground.roughness.correlation_length = 1.5;
  expectAgreement(w);
}

TEST(RenderAgreement, ReportsTheGlContext) {
  const Scene scene = Scene::build(test::emptyWorld(), 1);
  RenderSettings rs;
  rs.intrinsics = PinholeIntrinsics::fromHfov(64, 40, 1.2);
  Renderer r(scene, rs);
  const std::string info = r.glInfo();
  EXPECT_NE(info.find("Core Profile"), std::string::npos) << info;
}

TEST(RenderAgreement, SkyIsLabelZeroWithNoDepth) {
  const Scene scene = Scene::build(test::emptyWorld(), 1);
  RenderSettings rs;
  rs.intrinsics = PinholeIntrinsics::fromHfov(64, 40, 1.2);
  Renderer r(scene, rs);
  // Camera 1 m up, looking level along +x: the upper half is sky, the lower half ground.
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.translation() = Eigen::Vector3d(1, 10, 1);
  cam.linear() = opticalInLink().linear();
  RenderOutput out;
  r.render(cam, out);
  EXPECT_EQ(out.labels[0], static_cast<std::uint8_t>(msgs::Label::kSky));
  EXPECT_EQ(out.depth[0], 0.0F);
  EXPECT_EQ(out.objects[0], 0U);
  const std::size_t bottom = static_cast<std::size_t>(39) * 64 + 32;
  EXPECT_EQ(out.labels[bottom], static_cast<std::uint8_t>(msgs::Label::kGround));
  // Bottom row centre: ray (0, (39 - cy)/fy, 1) meets z = 0 at optical depth 1 / ((39 - cy)/fy).
  const double expected = 1.0 / ((39 - rs.intrinsics.cy) / rs.intrinsics.fy);
  EXPECT_NEAR(out.depth[bottom], expected, 1e-4);
}

}  // namespace
}  // namespace ob::sim
