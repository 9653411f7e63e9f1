// The uneven ground (sim/ground.hpp): a flat config is exactly the plane; a rough one is a seeded
// Gaussian field with the configured std and correlation length, the same surface in
// Ground::height(), in Bullet and under every object; the robot and its sensors
// tilt with it, and its bumps reach the LiDARs.
#include "sim/ground.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sim/collision_world.hpp"
#include "sim/lidar.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/transforms.hpp"
#include "sim/vegetation_model.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

WorldConfig roughWorld(double sx, double sy, double std, double corr) {
  WorldConfig w = test::emptyWorld(sx, sy);
  w.ground.roughness.std = std;
  w.ground.roughness.correlation_length = corr;
  return w;
}

//! Correlation coefficient of the field at a lag of `lag` cells along x.
double correlationAlongX(const Ground& g, int lag) {
  double sum = 0.0, sq = 0.0;
  long n = 0;
  for (int j = 0; j < g.nodesY(); ++j) {
    for (int i = 0; i + lag < g.nodesX(); ++i) {
      sum += g.field(i, j) * g.field(i + lag, j);
      ++n;
    }
  }
  for (int j = 0; j < g.nodesY(); ++j)
    for (int i = 0; i < g.nodesX(); ++i) sq += g.field(i, j) * g.field(i, j);
  const double var = sq / (static_cast<double>(g.nodesX()) * g.nodesY());
  return sum / static_cast<double>(n) / var;
}

TEST(Ground, WithoutRoughnessItIsExactlyThePlane) {
  GroundConfig c;
  c.size = {20, 10};
  c.slope_x = 0.05;
  c.slope_y = -0.02;
  c.roughness.correlation_length = 2.0;  // std 0: off whatever the other keys say
  const Ground g = Ground::build(c, 3);
  EXPECT_FALSE(g.rough());
  for (double x : {0.0, 3.3, 19.9})
    for (double y : {0.0, 7.1}) {
      EXPECT_EQ(g.height(x, y), 0.05 * x + -0.02 * y);
      EXPECT_EQ(g.normal(x, y), Eigen::Vector3d(-0.05, 0.02, 1.0).normalized());
    }
}

TEST(Ground, FieldHasTheConfiguredStdAndCorrelationLength) {
  const double std = 0.05, corr = 2.0;
  const Scene s = Scene::build(roughWorld(80, 80, std, corr), 7);
  const Ground& g = s.ground();
  ASSERT_TRUE(g.rough());
  EXPECT_LE(g.cellX(), corr / 4 + 1e-12);
  EXPECT_LE(g.cellY(), corr / 4 + 1e-12);
  double sum = 0.0, sq = 0.0;
  const double n = static_cast<double>(g.nodesX()) * g.nodesY();
  for (int j = 0; j < g.nodesY(); ++j)
    for (int i = 0; i < g.nodesX(); ++i) {
      sum += g.field(i, j);
      sq += g.field(i, j) * g.field(i, j);
    }
  EXPECT_NEAR(sum / n, 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(sq / n), std, 1e-12);  // rescaled to the std exactly
  // Covariance std²·exp(−r²/ℓ²): 1/e at r = ℓ, exp(−1/4) at ℓ/2. An 80 m field holds ~1600
  // correlation areas, so the estimates scatter by a few hundredths.
  const int lag = static_cast<int>(std::lround(corr / g.cellX()));
  const double r_full = correlationAlongX(g, lag), r_half = correlationAlongX(g, lag / 2);
  std::printf("correlation at l: %.3f (expected %.3f), at l/2: %.3f (expected %.3f)\n", r_full,
              std::exp(-1.0), r_half, std::exp(-0.25));
  EXPECT_NEAR(r_full, std::exp(-1.0), 0.08);
  EXPECT_NEAR(r_half, std::exp(-0.25), 0.06);
}

TEST(Ground, SeededAndOnItsOwnStream) {
  WorldConfig w = roughWorld(20, 20, 0.05, 2.0);
  w.rows.count = 1;
  w.rows.trees_per_row = 3;
  const Scene a = Scene::build(w, 5), b = Scene::build(w, 5), c = Scene::build(w, 6);
  EXPECT_EQ(a.ground().height(7.3, 4.1), b.ground().height(7.3, 4.1));
  EXPECT_NE(a.ground().height(7.3, 4.1), c.ground().height(7.3, 4.1));
  // The trees' draws do not shift with the ground: same x, y as on the flat ground.
  w.ground.roughness.std = 0.0;
  const Scene flat = Scene::build(w, 5);
  ASSERT_EQ(flat.objects().size(), a.objects().size());
  for (std::size_t i = 0; i < a.objects().size(); ++i) {
    EXPECT_EQ(a.objects()[i].info.pose.position.x, flat.objects()[i].info.pose.position.x);
    EXPECT_EQ(a.objects()[i].info.pose.position.y, flat.objects()[i].info.pose.position.y);
  }
}

TEST(Ground, HeightIsBulletsSurfaceAndObjectsStandOnIt) {
  WorldConfig w = roughWorld(24, 16, 0.06, 1.5);
  w.ground.origin = {-4, 3};
  w.ground.slope_x = 0.04;
  w.ground.slope_y = -0.03;
  w.obstacles.push_back(test::rock(5, 9, 0.4, 0.3, 0.25));
  w.obstacles.push_back(test::post(8, 7, 0.05, 1.0));
  const Scene s = Scene::build(w, 2);
  const CollisionWorld world(s);
  const Ground& g = s.ground();
  Rng rng(9);
  std::uniform_real_distribution<double> ux(g.min.x + 0.01, g.max.x - 0.01),
      uy(g.min.y + 0.01, g.max.y - 0.01);
  double worst = 0.0;
  std::ostringstream bad;
  for (int k = 0; k < 4000; ++k) {
    const double x = ux(rng), y = uy(rng);
    Ray down;
    down.origin = Eigen::Vector3d(x, y, g.maxHeight() + 1.0);
    down.direction = -Eigen::Vector3d::UnitZ();
    down.max_range = g.maxHeight() - g.minHeight() + 2.0;
    const RayHit h = world.castRay(down, kGroupGround);
    ASSERT_TRUE(h.hit) << "no ground under (" << x << ", " << y << ")";
    const double err = std::abs(down.origin.z() - h.distance - g.height(x, y));
    if (err > worst) {
      worst = err;
      bad.str("");
      bad << "(" << x << ", " << y << "): Bullet " << down.origin.z() - h.distance << ", height() "
          << g.height(x, y);
    }
  }
  // Float heights in Bullet against double here; a wrong diagonal would be off by millimetres.
  EXPECT_LT(worst, 1e-4) << bad.str();
  for (const SceneObject& o : s.objects())
    EXPECT_EQ(o.info.pose.position.z, g.height(o.info.pose.position.x, o.info.pose.position.y));
  // The facet normal is perpendicular to the surface inside a triangle.
  const double x = 3.1, y = 8.07, e = 1e-4;
  const Eigen::Vector3d n = g.normal(x, y);
  const Eigen::Vector3d tx(2 * e, 0, g.height(x + e, y) - g.height(x - e, y));
  const Eigen::Vector3d ty(0, 2 * e, g.height(x, y + e) - g.height(x, y - e));
  EXPECT_NEAR(n.dot(tx.normalized()), 0.0, 1e-6);
  EXPECT_NEAR(n.dot(ty.normalized()), 0.0, 1e-6);
}

//! Along a line across the field, the pose whose body pitches most nose-down.
msgs::Pose2D mostNoseDown(const Scene& s, double y, double& pitch) {
  msgs::Pose2D best{0, y, 0};
  pitch = 0.0;
  for (double x = 3.0; x < 12.0; x += 0.05) {
    const msgs::Pose2D p{x, y, 0.0};
    const Eigen::Isometry3d t = Robot::pose3dAt(p, s.ground(), s.config().robot);
    const double down = -std::asin(t.linear().col(0).z());  // > 0: nose down
    if (down > pitch) {
      pitch = down;
      best = p;
    }
  }
  return best;
}

TEST(Ground, RobotRestsOnItsWheelContacts) {
  const Scene s = Scene::build(roughWorld(20, 20, 0.05, 1.5), 4);
  const RobotConfig& rc = s.config().robot;
  const msgs::Pose2D p{9.0, 11.0, 0.7};
  const Eigen::Isometry3d t = Robot::pose3dAt(p, s.ground(), rc);
  const Eigen::Matrix3d r = t.linear();
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_EQ(t.translation().x(), p.x);
  EXPECT_EQ(t.translation().y(), p.y);
  // Heading kept: forward projects onto the planar heading.
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), p.theta, 1e-12);
  double mean = 0.0, front = 0.0, rear = 0.0;
  for (double su : {1.0, -1.0})
    for (double sv : {1.0, -1.0}) {
      const double u = su * rc.wheelbase / 2, v = sv * rc.track / 2;
      const double h = s.ground().height(p.x + std::cos(p.theta) * u - std::sin(p.theta) * v,
                                         p.y + std::sin(p.theta) * u + std::cos(p.theta) * v);
      mean += h / 4;
      (su > 0 ? front : rear) += h / 2;
    }
  EXPECT_NEAR(t.translation().z(), mean, 1e-12);
  // Pitch: the rise from the rear axle to the front one over the wheelbase.
  EXPECT_NEAR(r.col(0).z() / std::hypot(r(0, 0), r(1, 0)), (front - rear) / rc.wheelbase, 1e-9);
}

TEST(Ground, APitchedRobotsScanSeesBumpsThatAFlatGroundHides) {
  LidarConfig lc;
  lc.range_noise = 0;
  const auto groundReturns = [&](const WorldConfig& w, double& pitch, double& err) {
    const Scene s = Scene::build(w, 3);
    const CollisionWorld world(s);
    const VegetationModel veg(s);
    const Lidar2d lidar(lc, world, veg);
    const msgs::Pose2D p = mostNoseDown(s, 10.0, pitch);
    // The sensor tilts with the body through pose3dAt, as Simulator::lidarPoseAt composes it.
    const Eigen::Isometry3d sensor =
        Robot::pose3dAt(p, s.ground(), s.config().robot) * mountTransform(lc.mount);
    Rng rng(1);
    const msgs::LaserScan scan = lidar.scan(sensor, {}, rng);
    int n = 0;
    err = 0.0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!std::isfinite(scan.ranges[i])) continue;
      ++n;
      const double a = scan.angle(i);
      const Eigen::Vector3d hit = sensor * (Eigen::Vector3d(std::cos(a), std::sin(a), 0.0) * scan.ranges[i]);
      err = std::max(err, std::abs(hit.z() - s.ground().height(hit.x(), hit.y())));
    }
    return n;
  };
  double flat_pitch = 0.0, rough_pitch = 0.0, flat_err = 0.0, rough_err = 0.0;
  const int flat = groundReturns(test::emptyWorld(40, 20), flat_pitch, flat_err);
  const int rough = groundReturns(roughWorld(40, 20, 0.05, 1.5), rough_pitch, rough_err);
  std::printf(
      "flat: %d returns (pitch %.4f rad); rough: %d returns, pitch %.4f rad, worst |z - ground| %.1e m\n",
      flat, flat_pitch, rough, rough_pitch, rough_err);
  EXPECT_EQ(flat, 0);
  EXPECT_EQ(flat_pitch, 0.0);
  EXPECT_GT(rough_pitch, 0.02);
  EXPECT_GT(rough, 20);
  EXPECT_LT(rough_err, 0.01);  // every return is the ground's surface
}

TEST(Ground, PitchedLidarSeesTheGroundCloserAhead) {
  // The same scanner at the same place: level on a plane it sees nothing; pitched nose-down by
  // the body on a rough ground, its forward beam meets the ground, nearer the more it pitches.
  const Scene s = Scene::build(roughWorld(40, 20, 0.05, 1.5), 3);
  const CollisionWorld world(s);
  LidarConfig lc;
  double pitch = 0.0;
  const msgs::Pose2D p = mostNoseDown(s, 10.0, pitch);
  const Eigen::Isometry3d sensor =
      Robot::pose3dAt(p, s.ground(), s.config().robot) * mountTransform(lc.mount);
  Ray ray;
  ray.origin = sensor.translation();
  ray.direction = sensor.linear().col(0);
  ray.max_range = 100.0;
  const RayHit h = world.castRay(ray, kGroupGround);
  ASSERT_TRUE(h.hit);
  // Above the mean ground by about the mount height, the beam meets it after ≈ height / pitch.
  const double above = ray.origin.z() - s.ground().height(p.x, p.y);
  std::printf(
      "pitch %.4f rad, %.3f m above the ground: forward beam hits at %.2f m (height/tan(pitch) %.2f m)\n",
      pitch, above, h.distance, above / std::tan(pitch));
  EXPECT_LT(h.distance, lc.range_max);
  EXPECT_LT(h.distance, 3.0 * above / std::tan(pitch));
}

TEST(Ground, Lidar3dReturnsLieOnTheRoughGround) {
  const Scene s = Scene::build(roughWorld(60, 60, 0.05, 2.0), 8);
  const CollisionWorld world(s);
  const VegetationModel veg(s);
  Lidar3dConfig lc;
  lc.range_noise = 0;
  const Lidar3d lidar(lc, world, veg);
  const Eigen::Isometry3d sensor =
      Robot::pose3dAt({30, 30, 0.4}, s.ground(), s.config().robot) * mountTransform(lc.mount);
  Rng rng(1);
  const msgs::PointCloud c = lidar.scan(sensor, {}, rng);
  int n = 0;
  double worst = 0.0, spread_lo = INFINITY, spread_hi = -INFINITY;
  for (const auto& q : c.points) {
    if (!std::isfinite(q.x)) continue;
    const Eigen::Vector3d w = sensor * Eigen::Vector3d(q.x, q.y, q.z);
    const double dz = w.z() - s.ground().height(w.x(), w.y());
    worst = std::max(worst, std::abs(dz));
    spread_lo = std::min(spread_lo, w.z());
    spread_hi = std::max(spread_hi, w.z());
    ++n;
  }
  EXPECT_GT(n, 1000);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(spread_hi - spread_lo, 0.1);  // the returns follow the bumps, not one plane
}

}  // namespace
}  // namespace ob::sim
