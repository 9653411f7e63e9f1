// PerceptionPipeline: params, sync and rate gate, waiting for odometry, simulated latency, scans,
// header-only images through an upstream FrameSync, and end to end: a frame with a patch of grass in front of
// the robot gives a traversable cloud whose costmap cells are exactly the grass cells.
#include "pipeline/perception/perception_pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include "common/error.hpp"
#include "pipeline/perception/rigid_transform.hpp"
#include "tests/pipeline/perception/ground_frame.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"
#include "tests/support/ascii_costmap.hpp"

namespace ob::perception {
namespace {

using msgs::Time;

struct RecordingSink : CostmapSink {
  struct Cloud {
    std::string topic;
    msgs::PointCloud cloud;
    msgs::Point origin;
  };
  std::vector<Cloud> clouds;
  std::vector<std::pair<std::string, msgs::TransformStamped>> scans;
  void addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud,
                     const msgs::Point& origin) override {
    clouds.push_back({topic, cloud.get(), origin});  // makes a lazy cloud, as a costmap reading it
  }
  void addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>&,
                    const msgs::TransformStamped& tf) override {
    scans.push_back({topic, tf});
  }
};

ImageConstPtr share(msgs::Image im, Time stamp) {
  im.header.stamp = stamp;
  return std::make_shared<const msgs::Image>(std::move(im));
}

msgs::Pose pose2d(double x, double y, double yaw) {
  msgs::Pose p;
  p.position = {x, y, 0.0};
  p.orientation = msgs::Quaternion::fromYaw(yaw);
  return p;
}

PerceptionConfig oracleConfig() {
  PerceptionConfig c;
  c.segmenter.backend = "oracle";
  return c;
}

std::unique_ptr<PerceptionPipeline> oraclePipeline(const PerceptionConfig& c, CostmapSink* sink) {
  return std::make_unique<PerceptionPipeline>(c, makeSegmenter(c.segmenter), sink);
}

TEST(PerceptionConfig, ReadsItsSectionWithDefaultsAndClearErrors) {
  const auto root = YamlParams::fromString(R"(
perception:
  ros__parameters:
    sync_slop: 0.05
    segmentation_rate: 2.0
    segmenter: oracle
    oracle: {miss_rate: 0.2, latency: 0.1}
    cloud: {max_range: 6.0, voxel_size: 0.05}
    traversable_topic: /traversable_cloud
    obstacle_topic: obstacle_cloud
    camera_pose: [0.3, 0.0, 0.6, 0.0, 0.25, 0.0]
)",
                                           "nav2_params.yaml");
  const PerceptionConfig c = PerceptionConfig::fromParams(root, "/params");
  EXPECT_DOUBLE_EQ(c.sync_slop, 0.05);
  EXPECT_EQ(c.sync_queue_size, 10U);  // default
  EXPECT_DOUBLE_EQ(c.segmentation_rate, 2.0);
  EXPECT_DOUBLE_EQ(c.segmenter.oracle.miss_rate, 0.2);
  EXPECT_DOUBLE_EQ(c.max_range, 6.0);
  EXPECT_DOUBLE_EQ(c.camera_mount.z, 0.6);
  EXPECT_DOUBLE_EQ(c.camera_mount.pitch, 0.25);
  // No section at all: every default.
  EXPECT_EQ(PerceptionConfig::fromParams(YamlParams::fromString("local_costmap: {}\n"), "").traversable_topic,
            "traversable_cloud");

  auto expectError = [](const std::string& yaml, const std::string& needle) {
    try {
      PerceptionConfig::fromParams(YamlParams::fromString(yaml, "p.yaml"), "/params");
      FAIL() << yaml;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("perception:\n  ros__parameters:\n    segmenter: cnn\n",
              "p.yaml:3: perception.ros__parameters.segmenter: expected one of");
  expectError("perception:\n  ros__parameters:\n    sync_slop: 4000\n",
              "p.yaml:3: perception.ros__parameters.sync_slop");
  expectError("perception:\n  ros__parameters:\n    sync_slop: .nan\n",
              "p.yaml:3: perception.ros__parameters.sync_slop");
  expectError("perception:\n  ros__parameters:\n    camera_pose: [1, 2]\n",
              "camera_pose: expected [x, y, z, roll, pitch, yaw]");
  expectError("perception:\n  ros__parameters:\n    segmenter: forest\n", "model: expected a model file");
  expectError("perception:\n  ros__parameters:\n    oracle: {miss_rate: 3}\n", "miss_rate");
  // A relative model path is relative to the params file's folder.
  const auto yolo = YamlParams::fromString(
      "perception:\n  ros__parameters:\n    segmenter: yolov8-onnx\n    model: models/yolo.onnx\n", "p.yaml");
  EXPECT_EQ(PerceptionConfig::fromParams(yolo, "/params").segmenter.model, "/params/models/yolo.onnx");
}

TEST(PerceptionPipeline, SynchronisesRgbDepthLabelsAndGatesTheRate) {
  PerceptionConfig c = oracleConfig();
  c.segmentation_rate = 2.0;  // the paper's node
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  const auto frame = test::makeSyntheticFrame({}, 1);
  p->setCameraInfo(frame.camera_info);
  for (int k = 0; k <= 50; ++k) p->addPose(Time::fromSeconds(0.1 * k), pose2d(0.1 * k, 0, 0));
  // 10 Hz RGB; depth 20 ms later; labels with the RGB stamp.
  for (int k = 0; k < 40; ++k) {
    const Time t = Time::fromSeconds(0.1 * k);
    p->addImage(share(frame.rgb, t));
    p->addLabels(share(frame.labels, t));
    p->addDepth(share(frame.depth, t + msgs::Duration::fromSeconds(0.02)));
  }
  // Each set is published once the next RGB proves it optimal: 39 of 40.
  EXPECT_EQ(p->stats().synced_sets, 39U);
  // At 2 Hz: the sets at 0, 0.5, ..., 3.5 s.
  EXPECT_EQ(p->stats().segmented, 8U);
  EXPECT_EQ(p->stats().skipped_by_rate, 31U);
  EXPECT_EQ(sink.clouds.size(), 8U);
  for (const auto& cloud : sink.clouds) {
    EXPECT_EQ(cloud.topic, "traversable_cloud");
    EXPECT_EQ(cloud.cloud.header.frame_id, "odom");
    EXPECT_FALSE(cloud.cloud.empty());
  }
}

// sync_slop as message_filters' max_interval_duration: unset (or < 0) is unbounded, 0 accepts only
// identical stamps (Python's slop=0), a positive slop bounds a set's spread.
TEST(PerceptionConfig, SyncSlopZeroIsExactAndOnlyAnUnsetSlopIsUnbounded) {
  auto slopOf = [](const std::string& value) {
    const std::string yaml =
        "perception:\n  ros__parameters:\n" + (value.empty() ? "" : "    sync_slop: " + value + "\n");
    return PerceptionConfig::fromParams(YamlParams::fromString(yaml, "p.yaml"), "").sync_slop;
  };
  EXPECT_LT(slopOf(""), 0.0);
  EXPECT_DOUBLE_EQ(slopOf("0"), 0.0);
  EXPECT_DOUBLE_EQ(slopOf("-1"), -1.0);
  EXPECT_DOUBLE_EQ(slopOf("0.1"), 0.1);
  // Sets published for RGB + labels at k s and depth `offset` s later, 10 frames.
  auto synced = [](double slop, double offset) {
    PerceptionConfig c = oracleConfig();
    c.sync_slop = slop;
    auto p = oraclePipeline(c, nullptr);
    const auto frame = test::makeSyntheticFrame({}, 1);
    p->setCameraInfo(frame.camera_info);
    for (int k = 0; k < 10; ++k) {
      const Time t = Time::fromSeconds(1.0 * k);
      p->addImage(share(frame.rgb, t));
      p->addLabels(share(frame.labels, t));
      p->addDepth(share(frame.depth, t + msgs::Duration::fromSeconds(offset)));
    }
    return p->stats().synced_sets;
  };
  EXPECT_EQ(synced(0.0, 0.0), 10U) << "identical stamps: each set at once";
  EXPECT_EQ(synced(0.0, 0.001), 0U) << "slop 0: 1 ms apart is no set";
  EXPECT_EQ(synced(0.1, 0.02), 9U);
  EXPECT_EQ(synced(0.1, 0.3), 0U);
  EXPECT_EQ(synced(-1.0, 0.3), 9U) << "unbounded";
  EXPECT_EQ(synced(PerceptionConfig{}.sync_slop, 0.3), 9U) << "the default is unbounded";
}

TEST(PerceptionPipeline, MissingCameraInfoIsAClearError) {
  auto p = oraclePipeline(oracleConfig(), nullptr);
  const auto frame = test::makeSyntheticFrame({}, 1);
  try {
    p->processFrame(frame.rgb, frame.depth, &frame.labels, false);
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("no camera info"), std::string::npos) << e.what();
  }
  const msgs::CameraInfo uncalibrated = test::makeSyntheticFrame({}, 1).camera_info;
  msgs::CameraInfo no_focal = uncalibrated;
  std::fill(std::begin(no_focal.k), std::end(no_focal.k), 0.0);
  std::fill(std::begin(no_focal.p), std::end(no_focal.p), 0.0);
  EXPECT_THROW(p->setCameraInfo(no_focal), UserError);  // no focal length
  msgs::CameraInfo other = frame.camera_info;
  other.width = 640;
  p->setCameraInfo(other);
  EXPECT_THROW(p->processFrame(frame.rgb, frame.depth, &frame.labels, false), UserError);  // wrong size
}

TEST(PerceptionPipeline, FramesWaitForOdometryAtTheirStampAndOldOnesAreDropped) {
  RecordingSink sink;
  auto p = oraclePipeline(oracleConfig(), &sink);
  const auto frame = test::makeSyntheticFrame({}, 1);
  p->setCameraInfo(frame.camera_info);
  p->addPose(Time::fromSeconds(0.0), pose2d(0, 0, 0));
  const Time t = Time::fromSeconds(0.5);
  p->addImage(share(frame.rgb, t));
  p->addLabels(share(frame.labels, t));
  p->addDepth(share(frame.depth, t));
  // Exact stamps on every topic: published at once, but the pose at 0.5 s is not known yet.
  EXPECT_EQ(p->stats().segmented, 1U);
  EXPECT_TRUE(sink.clouds.empty());
  p->addPose(Time::fromSeconds(1.0), pose2d(1.0, 0, 0));
  ASSERT_EQ(sink.clouds.size(), 1U);
  // The camera was half way (the pose interpolated at the image stamp).
  EXPECT_NEAR(sink.clouds[0].origin.x, 0.5 + 0.3, 1e-9);
  EXPECT_NEAR(sink.clouds[0].origin.z, 0.62, 1e-9);  // the default camera mount height
  // A frame older than the pose buffer can never be placed: dropped and counted.
  for (int k = 2; k <= 120; ++k) p->addPose(Time::fromSeconds(0.1 * k), pose2d(0.1 * k, 0, 0));
  const Time old = Time::fromSeconds(0.2);
  p->addImage(share(frame.rgb, old));
  p->addLabels(share(frame.labels, old));
  p->addDepth(share(frame.depth, old));
  EXPECT_EQ(p->stats().dropped_no_pose, 1U);
  EXPECT_EQ(sink.clouds.size(), 1U);
}

TEST(PerceptionPipeline, OracleLatencyDelaysTheResult) {
  PerceptionConfig c = oracleConfig();
  c.segmenter.oracle.latency = 0.3;
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  const auto frame = test::makeSyntheticFrame({}, 1);
  p->setCameraInfo(frame.camera_info);
  p->addPose(Time::fromSeconds(0.0), pose2d(0, 0, 0));
  p->addPose(Time::fromSeconds(2.0), pose2d(2, 0, 0));
  const Time t = Time::fromSeconds(1.0);
  p->addImage(share(frame.rgb, t));
  p->addLabels(share(frame.labels, t));
  p->addDepth(share(frame.depth, t));
  p->spinUntil(Time::fromSeconds(1.29));
  EXPECT_TRUE(sink.clouds.empty());
  p->spinUntil(Time::fromSeconds(1.3));
  EXPECT_EQ(sink.clouds.size(), 1U);
  // Placed where the camera was at the image stamp, not at delivery.
  EXPECT_NEAR(sink.clouds[0].origin.x, 1.0 + 0.3, 1e-9);
}

TEST(PerceptionPipeline, ForwardsScansWithTheLaserPoseAtTheirStamp) {
  PerceptionConfig c = oracleConfig();
  c.laser_mount = {0.4, 0.0, 0.3, 0.0, 0.0, 0.0};
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  msgs::LaserScan scan;
  scan.header.stamp = Time::fromSeconds(1.5);
  scan.header.frame_id = "laser";
  p->addLaserScan(scan);  // no pose yet: waits
  EXPECT_TRUE(sink.scans.empty());
  p->addPose(Time::fromSeconds(1.0), pose2d(0, 0, M_PI / 2));
  p->addPose(Time::fromSeconds(2.0), pose2d(0, 2, M_PI / 2));
  ASSERT_EQ(sink.scans.size(), 1U);
  EXPECT_EQ(sink.scans[0].first, "scan");
  const auto& tf = sink.scans[0].second;
  EXPECT_EQ(tf.header.frame_id, "odom");
  EXPECT_EQ(tf.child_frame_id, "laser");
  EXPECT_NEAR(tf.translation.x, 0.0, 1e-9);  // 0.4 m ahead of a robot facing +y
  EXPECT_NEAR(tf.translation.y, 1.0 + 0.4, 1e-9);
  EXPECT_NEAR(tf.translation.z, 0.3, 1e-9);
}

TEST(PerceptionPipeline, Lidar3dCloudsArePlacedWithTheirMountAtTheStampWithoutTheirNaNPoints) {
  PerceptionConfig c = oracleConfig();
  c.lidar3d_mount = {0.1, 0.0, 0.75, 0.0, 0.0, 0.0};
  c.lidar3d_topic = "/points";
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  // An organised 2 x 2 cloud in the sensor frame: one NaN return, the channels filled.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  msgs::PointCloud cloud;
  cloud.header.stamp = Time::fromSeconds(1.5);
  cloud.header.frame_id = "lidar3d";
  cloud.height = 2;
  cloud.width = 2;
  cloud.is_dense = false;
  cloud.points = {{1, 0, 0}, {nan, nan, nan}, {0, 2, -0.75F}, {3, 0, 0.25F}};
  cloud.intensity = {10, 0, 20, 30};
  cloud.ring = {0, 0, 1, 1};
  cloud.time = {0.0F, 0.05F, 0.0F, 0.05F};
  p->addPointCloud(cloud);  // no pose yet: waits
  EXPECT_TRUE(sink.clouds.empty());
  EXPECT_EQ(p->stats().lidar3d_clouds, 0U);
  p->addPose(Time::fromSeconds(1.0), pose2d(0, 0, M_PI / 2));
  p->addPose(Time::fromSeconds(2.0), pose2d(0, 2, M_PI / 2));
  ASSERT_EQ(sink.clouds.size(), 1U);
  const auto& out = sink.clouds[0];
  EXPECT_EQ(out.topic, "points");
  EXPECT_EQ(out.cloud.header.frame_id, "odom");
  EXPECT_EQ(out.cloud.header.stamp, Time::fromSeconds(1.5));
  // The robot at (0, 1) facing +y; the sensor 0.1 m ahead of it and 0.75 m up.
  EXPECT_NEAR(out.origin.x, 0.0, 1e-9);
  EXPECT_NEAR(out.origin.y, 1.1, 1e-9);
  EXPECT_NEAR(out.origin.z, 0.75, 1e-9);
  ASSERT_EQ(out.cloud.size(), 3U) << "the NaN point is dropped";
  EXPECT_EQ(out.cloud.height, 1U);
  EXPECT_EQ(out.cloud.width, 3U);
  EXPECT_TRUE(out.cloud.is_dense);
  ASSERT_TRUE(out.cloud.channelsConsistent());
  // Sensor x = 1 is global +y; sensor y = 2 is global -x.
  EXPECT_NEAR(out.cloud.points[0].x, 0.0, 1e-6);
  EXPECT_NEAR(out.cloud.points[0].y, 2.1, 1e-6);
  EXPECT_NEAR(out.cloud.points[0].z, 0.75, 1e-6);
  EXPECT_NEAR(out.cloud.points[1].x, -2.0, 1e-6);
  EXPECT_NEAR(out.cloud.points[1].y, 1.1, 1e-6);
  EXPECT_NEAR(out.cloud.points[1].z, 0.0, 1e-6);
  EXPECT_EQ(out.cloud.intensity, (std::vector<float>{10, 20, 30}));
  EXPECT_EQ(out.cloud.ring, (std::vector<std::uint16_t>{0, 1, 1}));
  EXPECT_EQ(out.cloud.time, (std::vector<float>{0.0F, 0.0F, 0.05F}));
  EXPECT_EQ(p->stats().lidar3d_clouds, 1U);
  EXPECT_EQ(p->stats().lidar3d_points, 3U);
  // A cloud older than the pose buffer is dropped and counted.
  p->addPose(Time::fromSeconds(20.0), pose2d(0, 2, 0));
  msgs::PointCloud old = cloud;
  old.header.stamp = Time::fromSeconds(1.0);
  const auto dropped = p->stats().dropped_no_pose;
  p->addPointCloud(old);
  EXPECT_EQ(p->stats().dropped_no_pose, dropped + 1);
  EXPECT_EQ(sink.clouds.size(), 1U);
}

TEST(PerceptionPipeline, ALidar3dCloudWithoutAPoseWithinTheTransformToleranceIsGivenUp) {
  PerceptionConfig c = oracleConfig();
  c.transform_tolerance = 0.3;
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  p->addPose(Time::fromSeconds(1.0), pose2d(0, 0, 0));
  msgs::PointCloud cloud;
  cloud.header.stamp = Time::fromSeconds(2.0);
  cloud.points = {{1, 0, 0}};
  cloud.width = 1;
  p->addPointCloud(cloud);  // newer than the newest pose: waits
  p->spinUntil(Time::fromSeconds(2.2));
  EXPECT_EQ(p->stats().dropped_transform_timeout, 0U);
  p->spinUntil(Time::fromSeconds(2.4));
  EXPECT_EQ(p->stats().dropped_transform_timeout, 1U);
  p->addPose(Time::fromSeconds(3.0), pose2d(1, 0, 0));
  EXPECT_TRUE(sink.clouds.empty()) << "a cloud given up is not placed later";
}

TEST(PerceptionPipeline, AnEmptyLidar3dTopicForwardsNothing) {
  PerceptionConfig c = oracleConfig();
  c.lidar3d_topic = "";
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  p->addPose(Time::fromSeconds(1.0), pose2d(0, 0, 0));
  msgs::PointCloud cloud;
  cloud.header.stamp = Time::fromSeconds(1.0);
  cloud.points = {{1, 0, 0}};
  cloud.width = 1;
  p->addPointCloud(cloud);
  EXPECT_TRUE(sink.clouds.empty());
  EXPECT_EQ(p->stats().lidar3d_clouds, 0U);
}

TEST(PerceptionConfig, ReadsTheLidar3dTopicAndMount) {
  const auto params = YamlParams::fromString(
      "perception:\n  ros__parameters:\n    lidar3d_topic: /velodyne\n    lidar3d_pose: [0.1, 0, 0.9, 0, 0, "
      "0]\n",
      "p.yaml");
  const PerceptionConfig c = PerceptionConfig::fromParams(params, ".");
  EXPECT_EQ(c.lidar3d_topic, "/velodyne");
  EXPECT_DOUBLE_EQ(c.lidar3d_mount.z, 0.9);
  EXPECT_EQ(PerceptionConfig().lidar3d_topic, "velodyne_points");
  EXPECT_DOUBLE_EQ(PerceptionConfig().lidar3d_mount.z, 0.75);
  try {
    PerceptionConfig::fromParams(
        YamlParams::fromString("perception:\n  ros__parameters:\n    lidar3d_pose: [0, 0, 1]\n", "p.yaml"),
        ".");
    ADD_FAILURE() << "a three-number lidar3d_pose must be refused";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:3: perception.ros__parameters.lidar3d_pose: expected"),
              std::string::npos)
        << e.what();
  }
}

// ---- Header-only images through an upstream FrameSync ------------------------------------------------

//! Segments every pixel whose green channel is above its red and blue: a stand-in back-end that
//! reads the RGB pixels and not the labels (the pipeline then synchronises RGB and depth only).
class GreenSegmenter : public Segmenter {
 public:
  std::string name() const override { return "green"; }
  Segmentation segment(const SegmenterInput& input) override {
    checkSegmenterInput(input, "green segmenter");
    const msgs::Image& rgb = *input.rgb;
    msgs::Image classes = msgs::Image::make(rgb.width, rgb.height, msgs::encodings::k8UC1, rgb.header);
    for (std::uint32_t v = 0; v < rgb.height; ++v) {
      for (std::uint32_t u = 0; u < rgb.width; ++u) {
        const std::uint8_t* px = rgb.row<std::uint8_t>(v) + 3 * u;
        classes.row<std::uint8_t>(v)[u] = static_cast<std::uint8_t>(
            px[1] > px[0] && px[1] > px[2] ? msgs::SegClass::kTraversable : msgs::SegClass::kBackground);
      }
    }
    Segmentation seg;
    seg.header = rgb.header;
    seg.instances = instancesFromClassImage(classes, {msgs::SegClass::kTraversable}, 1);
    seg.classes = composeClassImage(rgb.width, rgb.height, seg.instances);
    return seg;
  }
};

//! What one pipeline handed on, and the RGB stamps of the sets the upstream sync passed on.
struct Outcome {
  RecordingSink sink;
  PerceptionStats stats;
  std::vector<Time> materialized;
};

//! 24 different frames at 10 Hz (depth 20 ms after RGB, labels with the RGB stamp) into a
//! pipeline with `segmenter`; with `header_only`, the images lose their pixels (sizes, encodings
//! and headers stay) and go through a FrameSync of the producer's, whose sets are handed to
//! addSyncedFrame() with the full images put back.
Outcome runFrames(const PerceptionConfig& c, std::unique_ptr<Segmenter> segmenter, bool header_only) {
  Outcome out;
  PerceptionPipeline p(c, std::move(segmenter), &out.sink);
  const bool with_labels = p.segmenter().needsLabels();
  std::map<std::int64_t, ImageConstPtr> full_rgb, full_depth, full_labels;  // by stamp [ns]
  auto shell = [](const ImageConstPtr& full) {
    msgs::Image im;  // no pixel buffer at all (a cleared copy would keep the old one allocated)
    im.header = full->header;
    im.width = full->width;
    im.height = full->height;
    im.encoding = full->encoding;
    im.step = full->step;
    return std::make_shared<const msgs::Image>(std::move(im));
  };
  // The producer's own input stage on headers: only the sets it lets through get their pixels.
  FrameSync upstream(c, with_labels);
  upstream.setCallback(
      [&](const ImageConstPtr& rgb, const ImageConstPtr& depth, const ImageConstPtr& labels) {
        out.materialized.push_back(rgb->header.stamp);
        EXPECT_TRUE(rgb->data.empty() && depth->data.empty()) << "the sync gets the images handed in";
        EXPECT_EQ(labels != nullptr, with_labels);
        p.addSyncedFrame(full_rgb.at(rgb->header.stamp.ns), full_depth.at(depth->header.stamp.ns),
                         labels ? full_labels.at(labels->header.stamp.ns) : nullptr);
      });
  for (int k = 0; k <= 30; ++k) p.addPose(Time::fromSeconds(0.1 * k), pose2d(0.1 * k, 0.02 * k, 0.01 * k));
  bool camera_info_set = false;
  for (int k = 0; k < 24; ++k) {
    const auto frame = test::makeSyntheticFrame({}, static_cast<std::uint64_t>(k + 1));
    if (!camera_info_set) {
      p.setCameraInfo(frame.camera_info);
      camera_info_set = true;
    }
    const Time t = Time::fromSeconds(0.1 * k);
    const ImageConstPtr rgb = share(frame.rgb, t);
    const ImageConstPtr labels = share(frame.labels, t);
    const ImageConstPtr depth = share(frame.depth, t + msgs::Duration::fromSeconds(0.02));
    full_rgb[rgb->header.stamp.ns] = rgb;
    full_labels[labels->header.stamp.ns] = labels;
    full_depth[depth->header.stamp.ns] = depth;
    if (header_only) {
      upstream.addImage(shell(rgb));
      upstream.addLabels(shell(labels));
      upstream.addDepth(shell(depth));
    } else {
      p.addImage(rgb);
      p.addLabels(labels);
      p.addDepth(depth);
    }
  }
  out.stats = p.stats();
  if (header_only) {
    EXPECT_EQ(out.stats.synced_sets, 0U) << "the pipeline's own sync saw nothing";
    out.stats.synced_sets = upstream.syncedSets();
    out.stats.skipped_by_rate = upstream.skippedByRate();
  }
  return out;
}

void expectSameOutput(const Outcome& eager, const Outcome& lazy) {
  const auto& a = eager.sink.clouds;
  const auto& b = lazy.sink.clouds;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("cloud " + std::to_string(i) + " on " + a[i].topic);
    EXPECT_EQ(a[i].topic, b[i].topic);
    EXPECT_EQ(a[i].cloud.header.stamp, b[i].cloud.header.stamp);
    EXPECT_EQ(a[i].cloud.header.frame_id, b[i].cloud.header.frame_id);
    EXPECT_EQ(a[i].cloud.width, b[i].cloud.width);
    EXPECT_EQ(a[i].cloud.height, b[i].cloud.height);
    ASSERT_EQ(a[i].cloud.points.size(), b[i].cloud.points.size());
    for (std::size_t k = 0; k < a[i].cloud.points.size(); ++k) {
      const auto& p = a[i].cloud.points[k];
      const auto& q = b[i].cloud.points[k];
      ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z)
          << "point " << k << ": (" << p.x << ", " << p.y << ", " << p.z << ") vs (" << q.x << ", " << q.y
          << ", " << q.z << ")";
    }
    EXPECT_EQ(a[i].origin.x, b[i].origin.x);
    EXPECT_EQ(a[i].origin.y, b[i].origin.y);
    EXPECT_EQ(a[i].origin.z, b[i].origin.z);
  }
  const PerceptionStats& s = eager.stats;
  const PerceptionStats& t = lazy.stats;
  EXPECT_EQ(s.synced_sets, t.synced_sets);
  EXPECT_EQ(s.skipped_by_rate, t.skipped_by_rate);
  EXPECT_EQ(s.segmented, t.segmented);
  EXPECT_EQ(s.dropped_no_pose, t.dropped_no_pose);
  EXPECT_EQ(s.dropped_transform_queue, t.dropped_transform_queue);
  EXPECT_EQ(s.traversable_clouds, t.traversable_clouds);
  EXPECT_EQ(s.obstacle_clouds, t.obstacle_clouds);
  EXPECT_EQ(s.scans, t.scans);
  EXPECT_EQ(s.empty_masks, t.empty_masks);
  EXPECT_EQ(s.traversable_points, t.traversable_points);
}

//! RGB stamps of the sets a 3 Hz gate lets through at 10 Hz: every fourth, 0 .. 2.0 s (the 24th
//! frame has no successor to publish its set).
std::vector<Time> gatedStamps() {
  std::vector<Time> out;
  for (int k = 0; k <= 20; k += 4) out.push_back(Time::fromSeconds(0.1 * k));
  return out;
}

TEST(PerceptionPipeline, AnUpstreamSyncOnHeadersGivesTheCloudsOfFullImagesAndPassesOnlyTheGatedSets) {
  PerceptionConfig c = oracleConfig();
  c.segmentation_rate = 3.0;
  c.obstacle_topic = "obstacle_cloud";
  c.voxel_size = 0.05;
  c.max_range = 8.0;
  const Outcome eager = runFrames(c, makeSegmenter(c.segmenter), false);
  const Outcome lazy = runFrames(c, makeSegmenter(c.segmenter), true);
  EXPECT_EQ(eager.stats.synced_sets, 23U);
  EXPECT_EQ(eager.stats.segmented, 6U);
  EXPECT_EQ(eager.stats.skipped_by_rate, 17U);
  ASSERT_EQ(eager.sink.clouds.size(), 12U) << "a traversable and an obstacle cloud per segmented set";
  expectSameOutput(eager, lazy);
  EXPECT_EQ(lazy.materialized, gatedStamps());
  EXPECT_TRUE(eager.materialized.empty());
}

TEST(PerceptionPipeline, AnUpstreamSyncWithoutLabelsForABackEndThatReadsThePixels) {
  PerceptionConfig c;
  c.segmentation_rate = 3.0;
  const Outcome eager = runFrames(c, std::make_unique<GreenSegmenter>(), false);
  const Outcome lazy = runFrames(c, std::make_unique<GreenSegmenter>(), true);
  EXPECT_EQ(eager.stats.segmented, 6U);
  ASSERT_GT(eager.stats.traversable_points, 0U) << "the stand-in back-end finds green pixels";
  expectSameOutput(eager, lazy);
  EXPECT_EQ(lazy.materialized, gatedStamps());
}

// ---- End to end -------------------------------------------------------------------------------

TEST(PerceptionPipelineEndToEnd, GrassInFrontOfTheRobotMapsToExactlyTheGrassCells) {
  PerceptionConfig c = oracleConfig();
  c.camera_mount = {0.3, 0.0, 0.6, 0.0, 0.35, 0.0};  // pitched down 20 deg
  RecordingSink sink;
  auto p = oraclePipeline(c, &sink);
  const double res = 0.1;
  const msgs::Pose base = pose2d(1.0, 2.0, 0.3);
  // Grass 1.2..2.2 m ahead and across the view, cut by the image border (odom, cell-aligned).
  const test::GroundFrame g =
      test::renderGroundFrame(compose(base, c.cameraOpticalInBase()), 2.2, 0.5, 3.2, 4.5, res);
  ASSERT_GT(g.grass_cells.size(), 20U);
  p->setCameraInfo(g.frame.camera_info);
  p->addPose(Time::fromSeconds(0.0), base);
  p->addPose(Time::fromSeconds(2.0), base);
  const Time t = Time::fromSeconds(1.0);
  p->addImage(share(g.frame.rgb, t));
  p->addLabels(share(g.frame.labels, t));
  p->addDepth(share(g.frame.depth, t));
  ASSERT_EQ(sink.clouds.size(), 1U);
  // Every point on the ground, and the set of cells the cloud covers is the grass set.
  std::set<std::pair<int, int>> cloud_cells;
  for (const auto& pt : sink.clouds[0].cloud.points) {
    EXPECT_NEAR(pt.z, 0.0, 0.01);
    cloud_cells.insert({static_cast<int>(std::floor(pt.x / res)), static_cast<int>(std::floor(pt.y / res))});
  }
  auto draw = [](const std::set<std::pair<int, int>>& cells) {
    costmap::Costmap2D map(40, 40, 0.1, 0.0, 0.0, costmap::LETHAL_OBSTACLE);
    for (const auto& [x, y] : cells)
      if (x >= 0 && y >= 0 && x < 40 && y < 40)
        map.setCost(static_cast<unsigned>(x), static_cast<unsigned>(y), 0);
    return test::toAscii(map);
  };
  EXPECT_EQ(cloud_cells, g.grass_cells) << "cells of the cloud ('.'):\n"
                                        << draw(cloud_cells) << "grass cells ('.'):\n"
                                        << draw(g.grass_cells);
  // The camera origin handed on is the optical centre in odom.
  const msgs::Pose cam = compose(base, c.cameraOpticalInBase());
  EXPECT_NEAR(sink.clouds[0].origin.x, cam.position.x, 1e-9);
  EXPECT_NEAR(sink.clouds[0].origin.z, 0.6, 1e-9);
}

}  // namespace
}  // namespace ob::perception
