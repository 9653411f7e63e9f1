// sim/localisation: the localiser's output model (map → odom) and its `localisation:` section.
#include "sim/localisation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "msgs/pose2d.hpp"
#include "sim/scene.hpp"
#include "test_worlds.hpp"

namespace ob::sim {
namespace {

LocalisationConfig parse(const std::string& yaml) {
  return LocalisationConfig::fromParams(YamlParams::fromString(yaml, "s.yaml").child("localisation"));
}

std::string errorOf(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

LocalisationConfig corrected(double sigma_xy, double sigma_yaw) {
  LocalisationConfig c;
  c.mode = LocalisationMode::kCorrected;
  c.sigma_xy = sigma_xy;
  c.sigma_yaw = sigma_yaw;
  c.update_min_d = 0.0;
  c.update_min_a = 0.0;
  return c;
}

//! The estimate map → odom → base_link.
msgs::Pose2D estimate(const Localisation& l, const msgs::Pose2D& odom) {
  return msgs::compose(l.mapToOdom(), odom);
}

TEST(LocalisationConfig, AbsentIsPerfectAndEveryKeyIsRead) {
  EXPECT_EQ(parse("other: 1\n").mode, LocalisationMode::kPerfect);
  const LocalisationConfig c = parse(R"(localisation:
  mode: corrected
  rate: 5
  sigma_xy: 0.015
  sigma_yaw: 0.01
  update_min_d: 0
  update_min_a: 0
  outages: {under_canopy: true, canopy_margin: 0.3, regions: [{min: [1, 2], max: [3, 4]}]}
)");
  EXPECT_EQ(c.mode, LocalisationMode::kCorrected);
  EXPECT_DOUBLE_EQ(c.rate, 5);
  EXPECT_DOUBLE_EQ(c.sigma_xy, 0.015);
  EXPECT_TRUE(c.outage_under_canopy);
  EXPECT_DOUBLE_EQ(c.canopy_margin, 0.3);
  ASSERT_EQ(c.outage_regions.size(), 1U);
  EXPECT_DOUBLE_EQ(c.outage_regions[0].max.y, 4);
  // nav2_amcl's thresholds are the defaults.
  const LocalisationConfig d = parse("localisation: {mode: corrected}\n");
  EXPECT_DOUBLE_EQ(d.update_min_d, 0.25);
  EXPECT_DOUBLE_EQ(d.update_min_a, 0.2);
}

TEST(LocalisationConfig, BadInputIsOneLineWithFileLineAndKey) {
  EXPECT_EQ(errorOf("localisation: {mode: amcl}\n"),
            "s.yaml:1: localisation.mode: expected one of: perfect, odometry, corrected, got \"amcl\"");
  EXPECT_EQ(errorOf("localisation:\n  mode: odometry\n  rate: 10\n"),
            "s.yaml:3: localisation.rate: applies only to mode: corrected (the mode here is odometry)");
  EXPECT_NE(errorOf("localisation: {mode: corrected, rate: 0}\n").find("localisation.rate"),
            std::string::npos);
  EXPECT_NE(errorOf("localisation: {mode: corrected, sigma_xy: -1}\n").find("localisation.sigma_xy"),
            std::string::npos);
  EXPECT_NE(errorOf("localisation: {mode: corrected, sigmaxy: 1}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(errorOf("localisation: {mode: corrected, outages: {regions: [{min: [3, 3], max: [1, 5]}]}}\n")
                .find("localisation.outages.regions[0].max"),
            std::string::npos)
      << errorOf("localisation: {mode: corrected, outages: {regions: [{min: [3, 3], max: [1, 5]}]}}\n");
  EXPECT_NE(errorOf("localisation: {mode: corrected, outages: {canopy_margin: 1}}\n").find("under_canopy"),
            std::string::npos);
  for (const char* bad : {"localisation: 3\n", "localisation: [a]\n"})
    EXPECT_NE(errorOf(bad).find("s.yaml:1: localisation"), std::string::npos) << bad << ": " << errorOf(bad);
}

class LocalisationModel : public ::testing::Test {
 protected:
  LocalisationModel() : scene_(Scene::build(test::emptyWorld(), 1)) {}
  Scene scene_;
};

TEST_F(LocalisationModel, OdometryModeHoldsTheExactStartFix) {
  LocalisationConfig c;
  c.mode = LocalisationMode::kOdometry;
  const msgs::Pose2D start{3, 4, 0.5};
  Localisation l(c, scene_, 1, start, {});
  const msgs::Pose2D e0 = estimate(l, {});
  EXPECT_NEAR(e0.x, 3, 1e-12);
  EXPECT_NEAR(e0.theta, 0.5, 1e-12);
  // The odometry drifted 0.4 m off the truth: nothing corrects it.
  l.update(msgs::Time::fromSeconds(5), {5, 4, 0.5}, {1.6, 0.0, 0.0});
  const msgs::Pose2D e = estimate(l, {1.6, 0.0, 0.0});
  EXPECT_NEAR(e.x, 3 + 1.6 * std::cos(0.5), 1e-12);
  EXPECT_EQ(l.corrections(), 0U);
}

TEST_F(LocalisationModel, ANoiselessCorrectionPutsTheEstimateOnTheTruthAtItsRate) {
  LocalisationConfig c = corrected(0.0, 0.0);
  c.rate = 2.0;  // every 0.5 s
  Localisation l(c, scene_, 1, {1, 1, 0}, {});
  const msgs::Pose2D odom{2.0, 0.1, 0.05};  // odometry says (3, 1.1); the truth is (2.7, 1.3)
  const msgs::Pose2D truth{2.7, 1.3, -0.1};
  l.update(msgs::Time::fromSeconds(0.4), truth, odom);
  EXPECT_EQ(l.corrections(), 0U) << "not due before 0.5 s";
  l.update(msgs::Time::fromSeconds(0.5), truth, odom);
  EXPECT_EQ(l.corrections(), 1U);
  const msgs::Pose2D e = estimate(l, odom);
  EXPECT_NEAR(e.x, truth.x, 1e-12);
  EXPECT_NEAR(e.y, truth.y, 1e-12);
  EXPECT_NEAR(e.theta, truth.theta, 1e-12);
}

TEST_F(LocalisationModel, ErrorsHaveTheConfiguredSpreadAndAreSeeded) {
  const LocalisationConfig c = corrected(0.05, 0.02);
  Localisation a(c, scene_, 7, {}, {}), b(c, scene_, 7, {}, {}), other(c, scene_, 8, {}, {});
  double sum2_x = 0, sum2_yaw = 0;
  const int n = 4000;
  for (int k = 1; k <= n; ++k) {
    const msgs::Time t = msgs::Time::fromSeconds(k * 0.1);
    for (Localisation* l : {&a, &b, &other}) l->update(t, {}, {});
    EXPECT_EQ(a.mapToOdom().x, b.mapToOdom().x);
    sum2_x += a.mapToOdom().x * a.mapToOdom().x;
    sum2_yaw += a.mapToOdom().theta * a.mapToOdom().theta;
  }
  EXPECT_NE(a.mapToOdom().x, other.mapToOdom().x);
  EXPECT_NEAR(std::sqrt(sum2_x / n), 0.05, 0.003);
  EXPECT_NEAR(std::sqrt(sum2_yaw / n), 0.02, 0.0012);
}

TEST_F(LocalisationModel, AmclThresholdsWaitForMotion) {
  LocalisationConfig c = corrected(0.0, 0.0);
  c.update_min_d = 0.25;
  c.update_min_a = 0.2;
  Localisation l(c, scene_, 1, {}, {});
  l.update(msgs::Time::fromSeconds(1.0), {0.1, 0, 0}, {0.2, 0, 0});  // moved 0.2 m < 0.25
  EXPECT_EQ(l.corrections(), 0U);
  l.update(msgs::Time::fromSeconds(2.0), {0.2, 0, 0}, {0.2, 0, 0.25});  // turned 0.25 rad
  EXPECT_EQ(l.corrections(), 1U);
  l.update(msgs::Time::fromSeconds(3.0), {0.4, 0, 0}, {0.5, 0, 0.25});  // 0.3 m since that fix
  EXPECT_EQ(l.corrections(), 2U);
}

TEST_F(LocalisationModel, NoFixInsideAnOutageRegionOrUnderACanopy) {
  LocalisationConfig c = corrected(0.0, 0.0);
  c.outage_regions.push_back({{4, 4}, {6, 6}});
  Localisation l(c, scene_, 1, {}, {});
  l.update(msgs::Time::fromSeconds(1), {5, 5, 0}, {4.5, 5, 0});
  EXPECT_TRUE(l.inOutage());
  EXPECT_EQ(l.corrections(), 0U);
  l.update(msgs::Time::fromSeconds(2), {7, 5, 0}, {6.5, 5, 0});
  EXPECT_FALSE(l.inOutage());
  EXPECT_EQ(l.corrections(), 1U);

  // A tree row: canopies over (10, 5) and (13, 5).
  WorldConfig w = test::emptyWorld(30, 12);
  w.rows.count = 1;
  w.rows.origin = {10, 5};
  w.rows.heading = 0.0;
  w.rows.trees_per_row = 2;
  w.rows.tree_spacing = 3.0;
  w.rows.canopy_radius = 1.0;
  w.rows.jitter = 0.0;
  w.rows.missing = 0.0;
  const Scene trees = Scene::build(w, 1);
  LocalisationConfig u = corrected(0.0, 0.0);
  u.outage_under_canopy = true;
  u.canopy_margin = 0.5;
  Localisation under(u, trees, 1, {}, {});
  under.update(msgs::Time::fromSeconds(1), {10.2, 5.1, 0}, {});  // under the first canopy
  EXPECT_TRUE(under.inOutage());
  under.update(msgs::Time::fromSeconds(2), {11.3, 5, 0}, {});  // 0.3 m outside its outline: margin
  EXPECT_TRUE(under.inOutage());
  under.update(msgs::Time::fromSeconds(3), {11.5, 8, 0}, {});  // clear sky
  EXPECT_FALSE(under.inOutage());
  EXPECT_EQ(under.corrections(), 1U);
}

}  // namespace
}  // namespace ob::sim
