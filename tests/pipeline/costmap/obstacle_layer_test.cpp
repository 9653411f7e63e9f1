#include "pipeline/costmap/obstacle_layer.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::laserAt;
using test::makeCloud;
using test::makeScan;
using test::normalize;
using test::toAscii;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

ObservationSourceConfig scanSource() {
  ObservationSourceConfig s;
  s.name = s.topic = "scan";
  s.data_type = SourceDataType::LaserScan;
  s.marking = true;
  s.clearing = true;
  s.max_obstacle_height = 2.0;
  s.obstacle_max_range = 10.0;
  s.raytrace_max_range = 10.0;
  return s;
}

ObservationSourceConfig cloudSource() {
  ObservationSourceConfig s;
  s.name = s.topic = "cloud";
  s.data_type = SourceDataType::PointCloud2;
  s.marking = true;
  s.max_obstacle_height = 3.0;
  s.obstacle_max_range = 10.0;
  return s;
}

//! A 10 x 5 m costmap at 1 m/cell with an obstacle layer (optionally over a painted layer).
struct Fixture {
  explicit Fixture(ObstacleLayerConfig config, bool track_unknown = false, const std::string& paint = "")
      : layered("map", false, track_unknown) {
    layered.resizeMap(10, 5, 1.0, 0.0, 0.0);
    if (!paint.empty()) {
      test::addLayer<test::PaintLayer>(layered, "paint", paint);
    }
    layer = &test::addLayer<ObstacleLayer>(layered, "obstacle_layer", config);
  }
  //! One beam straight along +x from the laser at cell (0, 2).
  void beam(float range, double t = 0.0, float range_max = 20.0F) {
    layer->onLaserScan("scan", makeScan({range}, 0.0F, 0.01F, range_max, 0.0F, t),
                       laserAt(0.5, 2.5, 0.3, 0.0, t));
  }
  void update(double t = 0.0, double x = 0.5, double y = 2.5) {
    layered.updateMap(x, y, 0.0, msgs::Time::fromSeconds(t));
  }
  std::string master() const { return toAscii(*layered.getCostmap()); }

  LayeredCostmap layered;
  ObstacleLayer* layer = nullptr;
};

ObstacleLayerConfig withSources(std::vector<ObservationSourceConfig> sources) {
  ObstacleLayerConfig c;
  c.footprint_clearing_enabled = false;
  c.observation_sources = std::move(sources);
  return c;
}

TEST(ObstacleLayer, MarksTheHitAndRaytraceClearsEarlierMarksAlongTheBeam) {
  Fixture f(withSources({scanSource()}));
  f.beam(3.0F);  // hits cell (3, 2)
  f.update();
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ...#......
    ..........
    ..........
  )")) << f.master();
  f.beam(8.0F);  // passes through (3, 2): cleared; hits (8, 2)
  f.update(0.1);
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ........#.
    ..........
    ..........
  )")) << f.master();
}

TEST(ObstacleLayer, RaytraceStopsAtRaytraceMaxRange) {
  auto source = scanSource();
  source.raytrace_max_range = 5.0;  // clears cells 0..5 of the beam
  Fixture f(withSources({source}));
  f.beam(6.0F);
  f.update();
  f.beam(9.0F);
  f.update(0.1);
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ......#..#
    ..........
    ..........
  )")) << "the mark 6 cells out is beyond raytrace_max_range and stays\n"
       << f.master();
}

TEST(ObstacleLayer, ObstacleRangeIsMeasuredInCells) {
  auto source = scanSource();
  source.obstacle_max_range = 5.0;  // 5 cells
  source.obstacle_min_range = 2.0;  // 2 cells
  Fixture f(withSources({source}));
  // Hits at 1, 5 and 7 cells from the laser cell: only the one at 5 is in [2, 5].
  f.layer->onLaserScan("scan", makeScan({1.0F}, 0.0F, 0.01F, 20.0F), laserAt(0.5, 2.5, 0.3));
  f.update();
  f.beam(5.0F, 0.1);
  f.update(0.1);
  f.beam(7.0F, 0.2);
  f.update(0.2);
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ..........
    ..........
    ..........
  )")) << "the 7-cell hit cleared the 5-cell mark and is itself out of range\n"
       << f.master();
  f.beam(5.0F, 0.3);
  f.update(0.3);
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(f.layered.getCostmap()->worldToMap(5.5, 2.5, mx, my));
  EXPECT_EQ(f.layered.getCostmap()->getCost(mx, my), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, HeightBandsOfTheSourceAndOfTheLayer) {
  auto source = cloudSource();
  source.min_obstacle_height = 0.5;  // dropped on arrival below 0.5 m
  auto config = withSources({source});
  config.max_obstacle_height = 2.0;  // the layer does not mark above 2 m
  Fixture f(config);
  f.layer->onPointCloud(
      "cloud", makeCloud({{1.5F, 0.5F, 0.2F}, {2.5F, 0.5F, 1.0F}, {3.5F, 0.5F, 2.5F}, {4.5F, 0.5F, kNaN}}),
      {0.5, 0.5, 1.0});
  f.update();
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ..........
    ..........
    ..#.......
  )")) << f.master();
}

TEST(ObstacleLayer, InfIsValidClearsAlongAnInfiniteBeam) {
  for (bool inf_is_valid : {false, true}) {
    auto source = scanSource();
    source.inf_is_valid = inf_is_valid;
    source.obstacle_max_range = 2.5;  // the beam's end (range_max) is not an obstacle
    Fixture f(withSources({source}));
    f.beam(3.0F);
    f.update();
    f.beam(kInf, 0.1, 6.0F);
    f.update(0.1);
    unsigned mx = 0, my = 0;
    ASSERT_TRUE(f.layered.getCostmap()->worldToMap(3.5, 2.5, mx, my));
    EXPECT_EQ(f.layered.getCostmap()->getCost(mx, my), inf_is_valid ? FREE_SPACE : LETHAL_OBSTACLE)
        << "inf_is_valid " << inf_is_valid << "\n"
        << f.master();
  }
}

TEST(ObstacleLayer, FootprintClearing) {
  for (bool clearing : {false, true}) {
    auto config = withSources({scanSource()});
    config.footprint_clearing_enabled = clearing;
    Fixture f(config);
    f.layered.setFootprint({{0.6, 0.6}, {0.6, -0.6}, {-0.6, -0.6}, {-0.6, 0.6}});
    f.beam(4.0F);             // marks (4, 2)
    f.update(0.0, 4.5, 2.5);  // the robot stands on it
    const std::string expected = clearing ? R"(
      ..........
      ..........
      ..........
      ..........
      ..........
    )"
                                          : R"(
      ..........
      ..........
      ....#.....
      ..........
      ..........
    )";
    EXPECT_EQ(f.master(), normalize(expected)) << "footprint_clearing_enabled " << clearing << "\n"
                                               << f.master();
  }
}

TEST(ObstacleLayer, CombinationMethods) {
  // Master under the obstacle layer: 200 everywhere, unknown where the beam ends.
  const std::string paint = R"(
    8888888888
    8888888888
    88888?8888
    8888888888
    8888888888
  )";
  struct Case {
    CombinationMethod method;
    const char* row;  // row y = 2 after a beam from (0, 2) to (5, 2)
  };
  for (const Case& c :
       {Case{CombinationMethod::Overwrite, ".....#8888"}, Case{CombinationMethod::Max, "88888#8888"},
        Case{CombinationMethod::MaxWithoutUnknownOverwrite, "88888?8888"}}) {
    auto config = withSources({scanSource()});
    config.combination_method = c.method;
    Fixture f(config, /*track_unknown=*/true, paint);
    f.beam(5.0F);
    f.update();
    EXPECT_EQ(test::splitRows(f.master())[2], c.row) << toString(c.method) << "\n" << f.master();
    EXPECT_EQ(test::splitRows(f.master())[0], "8888888888") << "untouched cells stay " << toString(c.method);
  }
}

TEST(ObstacleLayer, ResetForgetsMarksButKeepsTheLatestObservation) {
  Fixture f(withSources({scanSource()}));
  f.beam(3.0F);
  f.update();
  f.layer->reset();
  EXPECT_FALSE(f.layer->isCurrent());
  for (auto c : f.layer->data()) ASSERT_EQ(c, FREE_SPACE);
  f.update(0.1);  // Nav2's buffers survive a reset: the last scan marks again
  EXPECT_TRUE(f.layer->isCurrent());
  unsigned mx = 0, my = 0;
  ASSERT_TRUE(f.layer->worldToMap(3.5, 2.5, mx, my));
  EXPECT_EQ(f.layer->getCost(mx, my), LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, ExpectedUpdateRateMakesTheLayerNotCurrent) {
  auto source = scanSource();
  source.expected_update_rate = 0.5;  // [s]
  Fixture f(withSources({source}));
  f.beam(3.0F, 1.0);
  f.update(1.2);
  EXPECT_TRUE(f.layer->isCurrent());
  f.update(1.6);
  EXPECT_FALSE(f.layer->isCurrent());
  EXPECT_FALSE(f.layered.isCurrent());
  f.beam(3.0F, 1.7);
  f.update(1.8);
  EXPECT_TRUE(f.layer->isCurrent());
}

TEST(ObstacleLayer, IgnoresOtherTopicsAndOtherMessageTypes) {
  Fixture f(withSources({scanSource(), cloudSource()}));
  EXPECT_EQ(f.layer->subscribedTopics(), (std::vector<std::string>{"scan", "cloud"}));
  f.layer->onLaserScan("other", makeScan({3.0F}, 0.0F, 0.01F), laserAt(0.5, 2.5));
  f.layer->onLaserScan("cloud", makeScan({3.0F}, 0.0F, 0.01F), laserAt(0.5, 2.5));  // wrong type: ignored
  f.layer->onPointCloud("scan", makeCloud({{3.5F, 2.5F, 0.5F}}), {0.5, 2.5, 0.5});
  f.update();
  EXPECT_EQ(f.master(), normalize(R"(
    ..........
    ..........
    ..........
    ..........
    ..........
  )")) << f.master();
}

TEST(ObservationBuffer, PersistenceKeepsObservationsForThatLong) {
  auto source = cloudSource();
  ObservationBuffer latest_only(source);
  source.observation_persistence = 1.0;
  ObservationBuffer one_second(source);
  for (double t : {0.0, 0.5, 0.9}) {
    latest_only.bufferCloud(makeCloud({{1, 1, 1}}, t), {0, 0, 0});
    one_second.bufferCloud(makeCloud({{1, 1, 1}}, t), {0, 0, 0});
  }
  std::vector<Observation> obs;
  latest_only.getObservations(msgs::Time::fromSeconds(5.0), obs);
  ASSERT_EQ(obs.size(), 1U);
  EXPECT_EQ(obs[0].stamp, msgs::Time::fromSeconds(0.9));
  obs.clear();
  one_second.getObservations(msgs::Time::fromSeconds(1.2), obs);  // 0.0 is 1.2 s old: gone
  ASSERT_EQ(obs.size(), 2U);
  EXPECT_EQ(obs[0].stamp, msgs::Time::fromSeconds(0.9));
  EXPECT_EQ(obs[1].stamp, msgs::Time::fromSeconds(0.5));
  obs.clear();
  one_second.getObservations(msgs::Time::fromSeconds(2.0), obs);
  EXPECT_TRUE(obs.empty());
}

TEST(ObservationBuffer, DropsPointsOutsideTheHeightBandAndNonFinitePoints) {
  auto source = cloudSource();
  source.min_obstacle_height = 0.1;
  source.max_obstacle_height = 1.0;
  ObservationBuffer buffer(source);
  buffer.bufferCloud(makeCloud({{1, 1, 0.05F},
                                {1, 1, 0.1F},
                                {1, 1, 1.0F},
                                {1, 1, 1.01F},
                                {kNaN, 1, 0.5F},
                                {1, 1, kNaN},
                                {kInf, 1, 0.5F}}),
                     {0, 0, 0});
  std::vector<Observation> obs;
  buffer.getObservations({}, obs);
  ASSERT_EQ(obs.size(), 1U);
  ASSERT_EQ(obs[0].cloud->size(), 2U);  // z = 0.1 and z = 1.0: the band is inclusive
  EXPECT_FLOAT_EQ((*obs[0].cloud)[0].z, 0.1F);
  EXPECT_FLOAT_EQ((*obs[0].cloud)[1].z, 1.0F);
  EXPECT_EQ(obs[0].obstacle_max_range, source.obstacle_max_range);
}

TEST(ObservationBuffer, ALazyMessageIsMadeWhenAnUpdateReadsItAndNeverWhenPurgedUnread) {
  // Two buffers on the same scans (two layers, or two costmaps): the newest is made once, the
  // ones purged before any update never; the observation is the one a made scan gives.
  int made = 0;
  auto lazyScan = [&](double t, float range) {
    msgs::Header header{msgs::Time::fromSeconds(t), "laser"};
    return msgs::Lazy<msgs::LaserScan>(header, [&made, t, range] {
      ++made;
      return makeScan({range}, 0.0F, 0.01F, 10.0F, 0.0F, t);
    });
  };
  msgs::TransformStamped laser;
  laser.header.frame_id = "odom";
  laser.translation = {0.5, 2.5, 0.3};
  ObservationBuffer a(scanSource()), b(scanSource()), made_on_arrival(scanSource());
  for (int i = 0; i < 5; ++i) {
    const auto scan = lazyScan(0.04 * i, 1.0F + static_cast<float>(i));
    a.bufferScan(scan, laser);
    b.bufferScan(scan, laser);
  }
  EXPECT_EQ(made, 0) << "buffered by their headers";
  EXPECT_TRUE(a.isCurrent(msgs::Time::fromSeconds(0.2)));
  std::vector<Observation> obs, twice;
  a.getObservations(msgs::Time::fromSeconds(0.2), obs);
  b.getObservations(msgs::Time::fromSeconds(0.2), obs);
  a.getObservations(msgs::Time::fromSeconds(0.25), twice);
  EXPECT_EQ(made, 1) << "only the newest of five, once for both buffers and both reads";
  made_on_arrival.bufferScan(makeScan({5.0F}, 0.0F, 0.01F, 10.0F, 0.0F, 0.16), laser);
  std::vector<Observation> expected;
  made_on_arrival.getObservations(msgs::Time::fromSeconds(0.2), expected);
  ASSERT_EQ(obs.size(), 2U);
  ASSERT_EQ(expected.size(), 1U);
  for (const Observation& o : {obs[0], obs[1], twice[0]}) {
    EXPECT_EQ(o.stamp, msgs::Time::fromSeconds(0.16));
    ASSERT_EQ(o.cloud->size(), 1U);
    EXPECT_EQ((*o.cloud)[0].x, (*expected[0].cloud)[0].x);
    EXPECT_EQ((*o.cloud)[0].y, (*expected[0].cloud)[0].y);
    EXPECT_EQ((*o.cloud)[0].z, (*expected[0].cloud)[0].z);
    EXPECT_EQ(o.origin.x, 0.5);
  }
  EXPECT_FLOAT_EQ((*obs[0].cloud)[0].x, 5.5F);
}

}  // namespace
}  // namespace ob::costmap
