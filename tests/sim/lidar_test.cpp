// LiDAR: exact ranges against a known layout of SOLID objects, and penetration statistics
// through a grass patch against the stem-density model's closed form.
#include "sim/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/collision_world.hpp"
#include "sim/scene.hpp"
#include "sim/vegetation_model.hpp"
#include "tests/sim/test_worlds.hpp"

namespace ob::sim {
namespace {

Eigen::Isometry3d sensorAt(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

//! A world, its collision world and vegetation model, and an LMS111 (noise-free by default).
struct Rig {
  static LidarConfig noiseFree() {
    LidarConfig lc;
    lc.range_noise = 0;
    return lc;
  }
  explicit Rig(const WorldConfig& w, const LidarConfig& lc = noiseFree())
      : scene(Scene::build(w, 1)), world(scene), veg(scene), lidar(lc, world, veg) {}
  Scene scene;
  CollisionWorld world;
  VegetationModel veg;
  Lidar2d lidar;
};

std::size_t beamAt(const msgs::LaserScan& s, double angle) {
  return static_cast<std::size_t>(std::lround((angle - s.angle_min) / s.angle_increment));
}

TEST(Lidar2d, Lms111Geometry) {
  const Rig rig(test::emptyWorld(), LidarConfig{});
  Rng rng(1);
  const msgs::LaserScan s = rig.lidar.scan(sensorAt(10, 10, 0.4), msgs::Time::fromSeconds(2.0), rng);
  EXPECT_EQ(s.size(), 541U);
  EXPECT_NEAR(s.angle_min, -135.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(s.angle_max, 135.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(s.angle_increment, 0.5 * M_PI / 180, 1e-7);
  EXPECT_FLOAT_EQ(s.range_min, 0.5F);
  EXPECT_FLOAT_EQ(s.range_max, 20.0F);
  EXPECT_FLOAT_EQ(s.scan_time, 0.04F);
  EXPECT_EQ(s.header.frame_id, "laser");
  EXPECT_EQ(s.header.stamp, msgs::Time::fromSeconds(2.0));
  // Nothing but flat ground below a level scanner: no returns.
  for (float r : s.ranges) EXPECT_TRUE(std::isinf(r) && r > 0) << r;
}

TEST(Lidar2d, FullCircleHasNoRepeatedBeam) {
  // 360° at 0.5°: 720 beams from -180° to 179.5°; a 721st at +180° would repeat the first.
  LidarConfig lc = Rig::noiseFree();
  lc.fov = 2 * M_PI;
  const Rig rig(test::emptyWorld(), lc);
  Rng rng(1);
  const msgs::LaserScan s = rig.lidar.scan(sensorAt(10, 10, 0.4), msgs::Time::fromSeconds(2.0), rng);
  EXPECT_EQ(s.size(), 720U);
  EXPECT_NEAR(s.angle_min, -M_PI, 1e-6);
  EXPECT_NEAR(s.angle_max, M_PI - 0.5 * M_PI / 180, 1e-5);
  EXPECT_NEAR(s.angle_min + (s.size() - 1) * s.angle_increment, s.angle_max, 1e-5);
}

TEST(Lidar2d, ExactRangesToAWallAndAPost) {
  WorldConfig w = test::emptyWorld(30, 30);
  // A wall: a long crate whose near face is the plane x = 8.
  w.obstacles.push_back(test::crate(8.25, 10, 0.5, 12.0, 1.0));
  // A post at (5, 13): its mesh has a vertex pointing at -x, so a +x beam meets it at x = 5 - r.
  w.obstacles.push_back(test::post(5, 13, 0.1, 1.0));
  const Rig rig(w);
  Rng rng(1);
  const msgs::LaserScan s = rig.lidar.scan(sensorAt(2, 10, 0.4), {}, rng);
  // Beams at angle a meet the wall plane at 6 / cos(a) while they stay on its 12 m face.
  for (double deg : {0.0, 10.0, -20.0, 30.0, -40.0}) {
    const double a = deg * M_PI / 180;
    const std::size_t i = beamAt(s, a);
    ASSERT_NEAR(s.angle(i), a, 1e-6);
    EXPECT_NEAR(s.ranges[i], 6.0 / std::cos(a), 1e-4) << deg << " deg";
  }
  // Behind the sensor there is nothing to hit: no return.
  EXPECT_TRUE(std::isinf(s.ranges[beamAt(s, 2.3)]));
  // The post, from a scanner on its row facing +x.
  const msgs::LaserScan p = rig.lidar.scan(sensorAt(2, 13, 0.4), {}, rng);
  EXPECT_NEAR(p.ranges[beamAt(p, 0.0)], 3.0 - 0.1, 1e-4);
}

TEST(Lidar2d, RangesOutsideTheSensorsLimits) {
  WorldConfig w = test::emptyWorld(30, 30);
  w.obstacles.push_back(test::crate(2.5, 10, 0.2, 4.0, 1.0));  // face at x = 2.4, 0.4 m ahead
  const Rig rig(w);
  Rng rng(1);
  const msgs::LaserScan s = rig.lidar.scan(sensorAt(2, 10, 0.4), {}, rng);
  const float r = s.ranges[beamAt(s, 0.0)];
  EXPECT_TRUE(std::isinf(r) && r < 0) << "closer than range_min must be -inf (REP 117), got " << r;
}

TEST(Lidar2d, RangeNoiseHasTheConfiguredSpread) {
  WorldConfig w = test::emptyWorld(30, 30);
  w.obstacles.push_back(test::crate(8.25, 10, 0.5, 12.0, 1.0));
  const Rig rig(w, LidarConfig{});  // sigma 12 mm
  const Lidar2d& lidar = rig.lidar;
  Rng rng(4);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const msgs::LaserScan s = lidar.scan(sensorAt(2, 10, 0.4), {}, rng);
    const double e = s.ranges[beamAt(s, 0.0)] - 6.0;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.012 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.012, 0.003);
}

//! A scanner in front of a grass strip of depth L with stems taller than the beam, no divergence:
//! the extinction is λ = k·n·(d + w) everywhere inside, so a beam at angle a crossing a path of
//! L / cos(a) gets through with probability exp(−λ L / cos a) and otherwise returns at a depth
//! with the truncated exponential's mean.
TEST(Lidar2d, PenetrationThroughGrassMatchesTheStemDensityModel) {
  WorldConfig w = test::emptyWorld(40, 40);
  PatchConfig g = test::grass(5, 5, 6.5, 35, 40, 1.0, 0.0);  // 1.5 m deep, 1 m tall, uniform height
  g.blade_width = 0.01;
  g.extinction_k = 1.0;
  w.patches.push_back(g);
  LidarConfig lc = Rig::noiseFree();
  lc.beam_divergence = 0.0;
  lc.beam_exit_diameter = 0.008;
  const Rig rig(w, lc);
  const Lidar2d& lidar = rig.lidar;
  const double lambda = 1.0 * 40 * (0.01 + 0.008);  // 0.72 per metre
  const double x0 = 3.0;                            // sensor 2 m in front of the strip
  Rng rng(2024);
  const std::vector<double> degrees{0.0, 20.0, -35.0};
  const int scans = 3000;
  std::vector<int> passed(degrees.size(), 0), returned(degrees.size(), 0);
  std::vector<double> depth_sum(degrees.size(), 0.0);
  for (int k = 0; k < scans; ++k) {
    const msgs::LaserScan s = lidar.scan(sensorAt(x0, 20, 0.4), {}, rng);
    for (std::size_t j = 0; j < degrees.size(); ++j) {
      const double a = degrees[j] * M_PI / 180;
      const double entry = 2.0 / std::cos(a), path = 1.5 / std::cos(a);
      const float r = s.ranges[beamAt(s, a)];
      if (std::isinf(r)) {
        ++passed[j];
        continue;
      }
      ++returned[j];
      depth_sum[j] += r - entry;
      ASSERT_GE(r, entry - 1e-4);
      ASSERT_LE(r, entry + path + 1e-4);
    }
  }
  for (std::size_t j = 0; j < degrees.size(); ++j) {
    const double a = degrees[j] * M_PI / 180;
    const double path = 1.5 / std::cos(a);
    const double p_pass = std::exp(-lambda * path);
    const double mean_depth = 1.0 / lambda - path * p_pass / (1.0 - p_pass);  // truncated exponential
    const double pass_sd = std::sqrt(p_pass * (1 - p_pass) / scans);
    EXPECT_NEAR(static_cast<double>(passed[j]) / scans, p_pass, 4 * pass_sd) << degrees[j] << " deg";
    // The depth spread of a truncated exponential is below 1/λ: 4/(λ√n) is a safe 4σ bound.
    EXPECT_NEAR(depth_sum[j] / returned[j], mean_depth, 4.0 / (lambda * std::sqrt(returned[j])))
        << degrees[j] << " deg";
  }
}

TEST(VegetationModel, BeamAboveTheStemsPassesAndOpticalDepthGrowsWithWidth) {
  WorldConfig w = test::emptyWorld(40, 40);
  w.patches.push_back(test::grass(5, 5, 10, 35, 40, 0.3, 0.0));
  const Scene scene = Scene::build(w, 1);
  const VegetationModel veg(scene);
  Ray high{{2, 20, 0.4}, {1, 0, 0}, 20};
  Ray low{{2, 20, 0.2}, {1, 0, 0}, 20};
  const BeamModel narrow{0.008, 0.0}, wide{0.008, 0.015};
  EXPECT_DOUBLE_EQ(veg.opticalDepth(high, 20, narrow), 0.0);
  EXPECT_NEAR(veg.opticalDepth(low, 20, narrow), 40 * (0.01 + 0.008) * 5.0, 1e-9);
  // Beam width grows linearly from 3 m to 8 m: ∫ n (d + w0 + div s) ds over [3, 8].
  const double expected = 40 * ((0.01 + 0.008) * 5.0 + 0.015 * (8 * 8 - 3 * 3) / 2.0);
  EXPECT_NEAR(veg.opticalDepth(low, 20, wide), expected, 1e-9);
  // A SOLID hit before the patch hides it.
  EXPECT_DOUBLE_EQ(veg.opticalDepth(low, 2.5, narrow), 0.0);
}

//! A beam sloping down through stems of mixed heights: the sampled pass rate matches
//! exp(−∫ k·n·(d + w(s))·P(h > z(s)) ds), integrated here independently in 0.1 mm steps.
TEST(VegetationModel, SlopingBeamThroughStemsOfMixedHeights) {
  WorldConfig w = test::emptyWorld(40, 40);
  PatchConfig g = test::grass(5, 5, 9, 35, 30, 0.45, 0.12);
  w.patches.push_back(g);
  const Scene scene = Scene::build(w, 1);
  const VegetationModel veg(scene);
  const VegetationVolume& v = scene.vegetation().at(0);
  // From 0.9 m up at x = 3, reaching the ground at x = 12: it enters the stems' height range
  // inside the patch and leaves the patch before the ground.
  const Eigen::Vector3d dir = Eigen::Vector3d(9.0, 0.0, -0.9).normalized();
  const Ray ray{{3, 20, 0.9}, dir, 20};
  const BeamModel beam{0.008, 0.015};
  double tau = 0.0;
  for (double t = 0.0; t < 9.0 / dir.x(); t += 1e-4) {
    const Eigen::Vector3d p = ray.origin + dir * (t + 5e-5);
    if (p.x() >= 5 && p.x() <= 9)
      tau += VegetationModel::stemExtinction(v, p.z(), beam.width(t + 5e-5)) * 1e-4;
  }
  EXPECT_NEAR(veg.opticalDepth(ray, 20, beam), tau, 0.01 * tau);
  const auto candidates = veg.near({3, 20}, 20);
  Rng rng(77);
  const int n = 20000;
  int passed = 0;
  for (int k = 0; k < n; ++k) passed += std::isinf(veg.sampleReturn(ray, 20, beam, candidates, rng).distance);
  const double p = std::exp(-tau);
  EXPECT_GT(tau, 0.3);
  EXPECT_NEAR(static_cast<double>(passed) / n, p, 4 * std::sqrt(p * (1 - p) / n));
}

TEST(Lidar3d, RingsColumnsAndGroundReturns) {
  const Scene scene = Scene::build(test::emptyWorld(200, 200), 1);
  const CollisionWorld world(scene);
  const VegetationModel veg(scene);
  Lidar3dConfig lc;
  lc.range_noise = 0;
  const Lidar3d lidar(lc, world, veg);
  Rng rng(1);
  const msgs::PointCloud c = lidar.scan(sensorAt(100, 100, 0.75), {}, rng);
  EXPECT_EQ(c.height, 16U);
  EXPECT_EQ(c.width, 1800U);
  EXPECT_FALSE(c.is_dense);
  ASSERT_EQ(c.points.size(), 16U * 1800U);
  // Ring 0 (−15°) hits the ground at 0.75 / tan(15°) = 2.80 m; rings at or above 0° see nothing.
  const auto& p = c.points[0];
  EXPECT_NEAR(std::hypot(p.x, p.y), 0.75 / std::tan(15 * M_PI / 180), 1e-3);
  EXPECT_NEAR(p.z, -0.75, 1e-4);
  EXPECT_TRUE(std::isnan(c.points[15 * 1800 + 7].x));
}

TEST(Lidar3d, VelodyneFieldsRingTimeAndIntensity) {
  // A post 3 m ahead (+x) and a grass patch behind (−x): the solid return is brighter than the
  // vegetation one at a similar range, and both fall with range.
  sim::WorldConfig w = test::emptyWorld(40, 40);
  w.obstacles.push_back(test::post(23, 20, 0.15, 2.0));
  w.patches.push_back(test::grass(12, 17, 18.5, 23, 400, 1.5, 0.05));
  const Scene scene = Scene::build(w, 1);
  const CollisionWorld world(scene);
  const VegetationModel veg(scene);
  Lidar3dConfig lc;
  lc.range_noise = 0;
  const Lidar3d lidar(lc, world, veg);
  Rng rng(3);
  const msgs::PointCloud c = lidar.scan(sensorAt(20, 20, 0.75), msgs::Time::fromSeconds(1.0), rng);
  ASSERT_EQ(c.intensity.size(), c.size());
  ASSERT_EQ(c.ring.size(), c.size());
  ASSERT_EQ(c.time.size(), c.size());
  EXPECT_TRUE(c.channelsConsistent());
  const std::size_t cols = c.width;
  // Ring index = row; time = column / (columns · rate), the last column just short of 0.1 s.
  EXPECT_EQ(c.ring[0], 0);
  EXPECT_EQ(c.ring[5 * cols + 17], 5);
  EXPECT_EQ(c.ring[15 * cols + cols - 1], 15);
  EXPECT_FLOAT_EQ(c.time[3 * cols], 0.0F);
  EXPECT_FLOAT_EQ(c.time[3 * cols + 900], static_cast<float>(900.0 / (1800 * 10.0)));
  EXPECT_NEAR(c.time[cols - 1], 0.1 - 1.0 / (1800 * 10.0), 1e-7);
  // Ring 8 (+1°) at column 900 (az 0, +x) hits the post at ~2.85 m (solid); at column 0 (az −180°,
  // −x) it meets the grass 1.5 m away (vegetation: 1.5 m tall, dense).
  const std::size_t ahead = 8 * cols + 900, behind = 8 * cols + 0;
  ASSERT_FALSE(std::isnan(c.points[ahead].x));
  ASSERT_FALSE(std::isnan(c.points[behind].x));
  const double r_ahead = std::hypot(c.points[ahead].x, c.points[ahead].y, c.points[ahead].z);
  const double r_behind = std::hypot(c.points[behind].x, c.points[behind].y, c.points[behind].z);
  EXPECT_NEAR(c.intensity[ahead], lidarIntensity(BeamReturn::kSolid, r_ahead), 1e-3) << r_ahead;
  EXPECT_NEAR(c.intensity[behind], lidarIntensity(BeamReturn::kVegetation, r_behind), 1e-3) << r_behind;
  EXPECT_GT(c.intensity[ahead], 2.0 * c.intensity[behind]);
  // A NaN point (a ring above the horizon, into the open sky sideways) has intensity 0.
  EXPECT_TRUE(std::isnan(c.points[15 * cols + 450].x));
  EXPECT_EQ(c.intensity[15 * cols + 450], 0.0F);
  EXPECT_GT(lidarIntensity(BeamReturn::kSolid, 2.0), lidarIntensity(BeamReturn::kSolid, 20.0));
  EXPECT_EQ(lidarIntensity(BeamReturn::kNone, 2.0), 0.0F);
}

TEST(Lidar3d, ObjectIdsNameWhatEachReturnCameFromAndChangeNoRange) {
  // The post ahead and the grass behind of the test above, and the ground below: each point's
  // object id is the Scene object it came from (render --pcd's label), 0 where NaN; the sweep is
  // the same point for point as one cast without ids.
  sim::WorldConfig w = test::emptyWorld(40, 40);
  w.obstacles.push_back(test::post(23, 20, 0.15, 2.0));
  w.patches.push_back(test::grass(12, 17, 18.5, 23, 400, 1.5, 0.05));
  const Scene scene = Scene::build(w, 1);
  const CollisionWorld world(scene);
  const VegetationModel veg(scene);
  const Lidar3d lidar(Lidar3dConfig{}, world, veg);
  Rng a(3), b(3);
  std::vector<std::uint32_t> ids;
  const msgs::PointCloud plain = lidar.scan(sensorAt(20, 20, 0.75), msgs::Time::fromSeconds(1.0), a);
  const msgs::PointCloud c = lidar.scan(sensorAt(20, 20, 0.75), msgs::Time::fromSeconds(1.0), b, &ids);
  ASSERT_EQ(ids.size(), c.size());
  ASSERT_EQ(plain.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool nan = std::isnan(c.points[i].x);
    ASSERT_EQ(nan, std::isnan(plain.points[i].x)) << i;
    if (!nan) {
      ASSERT_EQ(c.points[i].x, plain.points[i].x) << i;
    }
    EXPECT_EQ(nan, ids[i] == 0) << i;
  }
  const auto kindAt = [&](std::size_t i) {
    const SceneObject* o = scene.object(ids[i]);
    return o ? o->info.kind : ObjectKind::kGround;
  };
  const std::size_t cols = c.width;
  ASSERT_NE(ids[8 * cols + 900], 0U);
  EXPECT_EQ(kindAt(8 * cols + 900), ObjectKind::kPost);  // ahead, +x
  ASSERT_NE(ids[8 * cols + 0], 0U);
  EXPECT_EQ(kindAt(8 * cols + 0), ObjectKind::kGrass);  // behind, −x
  ASSERT_NE(ids[0 * cols + 450], 0U);                   // the lowest ring, sideways: the ground
  EXPECT_EQ(kindAt(0 * cols + 450), ObjectKind::kGround);
}

TEST(Lidar3d, ReturnKindsLeaveTheRandomDrawsAndRangesAlone) {
  sim::WorldConfig w = test::emptyWorld(40, 40);
  w.patches.push_back(test::grass(15, 15, 25, 25, 300, 0.6, 0.1));
  const Scene scene = Scene::build(w, 2);
  const CollisionWorld world(scene);
  const VegetationModel veg(scene);
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < 360; ++i)
    dirs.emplace_back(std::cos(i * M_PI / 180) * std::cos(-0.1), std::sin(i * M_PI / 180) * std::cos(-0.1),
                      std::sin(-0.1));
  BeamScratch scratch;
  std::vector<double> a, b;
  std::vector<BeamReturn> kinds;
  Rng ra(7), rb(7);
  castBeams(dirs, sensorAt(20, 20, 0.75), 30.0, {0.009, 0.003}, 0.03, 0.0, world, veg, ra, scratch, a);
  castBeams(dirs, sensorAt(20, 20, 0.75), 30.0, {0.009, 0.003}, 0.03, 0.0, world, veg, rb, scratch, b,
            &kinds);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "beam " << i;
  EXPECT_EQ(ra(), rb());  // the same number of draws
  int veg_returns = 0;
  for (const auto k : kinds) veg_returns += k == BeamReturn::kVegetation ? 1 : 0;
  EXPECT_GT(veg_returns, 100);  // inside the grass, most beams end on a blade
}

TEST(VegetationModel, RisingBeamsLeaveThinningStemsWithTheSameReturnsAndDraws) {
  // Tall grass round the sensor (lidar3d_tall_grass's and taller, sparse and dense), on a
  // sloping ground, from inside and outside the patches; beams rising (most) and falling.
  sim::WorldConfig w = test::emptyWorld(40, 40);
  w.ground.slope_x = 0.03;
  w.ground.slope_y = -0.02;
  w.patches.push_back(test::grass(8, 3, 14, 13, 100, 0.7, 0.1));
  w.patches.push_back(test::grass(16, 3, 30, 13, 400, 0.5, 0.25));
  w.patches.push_back(test::grass(4, 20, 30, 30, 20, 0.9, 0.02));
  const Scene scene = Scene::build(w, 2);
  const VegetationModel veg(scene);
  int returned = 0, passed = 0;
  for (const Vec2 origin : {Vec2{11, 8}, Vec2{3, 8}, Vec2{18, 10}, Vec2{10, 25}, Vec2{35, 15}}) {
    const auto candidates = veg.near(origin, 100.0);
    Rng pick(3);
    std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-0.1, 0.27);
    for (int i = 0; i < 4000; ++i) {
      const double a = az(pick), e = el(pick);
      const Ray ray{Eigen::Vector3d(origin.x, origin.y, 0.75),
                    Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)),
                    100.0};
      for (const BeamModel beam : {BeamModel{0.009, 0.003}, BeamModel{0.0, 0.0}, BeamModel{0.05, 0.02}}) {
        Rng ra(static_cast<std::uint64_t>(i)), rb(static_cast<std::uint64_t>(i));
        const auto cut = veg.sampleReturn(ray, 100.0, beam, candidates, ra);
        const auto every = veg.sampleReturnEveryStep(ray, 100.0, beam, candidates, rb);
        ASSERT_EQ(cut.distance, every.distance) << "ray " << i << " azimuth " << a << " elevation " << e;
        ASSERT_EQ(cut.object_id, every.object_id) << "ray " << i;
        ASSERT_EQ(ra(), rb()) << "ray " << i << ": another number of draws";
        ++(std::isinf(every.distance) ? passed : returned);
      }
    }
  }
  EXPECT_GT(returned, 5000);  // both outcomes, many times
  EXPECT_GT(passed, 5000);
}

TEST(VegetationModel, CandidatesByAzimuthGiveTheSameReturnsAndDraws) {
  // Patches, bushes and canopies all round the sensor; rays in every direction, rising and falling.
  sim::WorldConfig w = test::emptyWorld(40, 40);
  w.rows.count = 3;
  w.rows.origin = {4, 4};
  w.rows.row_spacing = 6;
  w.rows.tree_spacing = 4;
  w.rows.trees_per_row = 8;
  w.patches.push_back(test::grass(6, 8, 30, 12, 150, 0.6, 0.1));
  w.patches.push_back(test::grass(12, 13, 14, 15, 80, 0.3, 0.05));
  const Scene scene = Scene::build(w, 4);
  const VegetationModel veg(scene);
  for (const Vec2 origin : {Vec2{10, 10}, Vec2{20, 3}, Vec2{13, 14}}) {
    const auto all = veg.near(origin, 100.0);
    ASSERT_GT(all.size(), 10U);
    std::vector<std::vector<std::size_t>> bins{{99}};  // a stale list from an earlier scan is cleared
    veg.candidatesByAzimuth(origin, all, 720, bins);
    ASSERT_EQ(bins.size(), 720U);
    std::size_t binned_total = 0;
    for (const auto& b : bins) binned_total += b.size();
    EXPECT_LT(binned_total, all.size() * 720 / 4) << "the bins should hold far fewer than all candidates";
    Rng pick(11);
    std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-0.3, 0.3);
    for (int i = 0; i < 4000; ++i) {
      const double a = az(pick), e = el(pick);
      Ray ray{Eigen::Vector3d(origin.x, origin.y, 0.75),
              Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)), 60.0};
      Rng ra(static_cast<std::uint64_t>(i)), rb(static_cast<std::uint64_t>(i));
      const auto full = veg.sampleReturn(ray, 60.0, {0.009, 0.003}, all, ra);
      const auto& mine = bins[static_cast<std::size_t>(VegetationModel::azimuthBin(ray.direction, 720))];
      const auto part = veg.sampleReturn(ray, 60.0, {0.009, 0.003}, mine, rb);
      ASSERT_EQ(full.distance, part.distance) << "ray " << i << " azimuth " << a << " elevation " << e;
      ASSERT_EQ(full.object_id, part.object_id) << "ray " << i;
      ASSERT_EQ(ra(), rb()) << "ray " << i << ": another number of draws";
    }
  }
}

}  // namespace
}  // namespace ob::sim
