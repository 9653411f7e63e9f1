// SimulatorOptions::lazy_camera: two simulators with the same world, sensors and seed, one eager
// and one lazy, driven alike. Every lazy frame arrives as the eager one does minus its pixels,
// render() gives the eager frame's bytes (whenever it is called), and nothing else changes: the
// scans and odometry are the same.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/scenario_sections.hpp"
#include "sim/sensor_io.hpp"
#include "sim/simulator.hpp"
#include "tests/sim/drive.hpp"

namespace ob::sim {
namespace {

//! The orchard lane at 160 x 100 px, with timing noise and dropped frames so that the schedule,
//! the depth stamps and the per-frame noise seeds all vary.
SimScenario scenario(const std::string& depth_encoding) {
  SimScenario sc = loadSimScenario("scenarios/worlds/orchard_grass.yaml");
  sc.sensors.camera.width = 160;
  sc.sensors.camera.height = 100;
  sc.sensors.camera.depth_encoding = depth_encoding;
  sc.sensors.camera.timing.jitter = 0.004;
  sc.sensors.camera.timing.drop_probability = 0.2;
  sc.sensors.camera.depth_stamp_jitter = 0.002;
  return sc;
}

//! Everything a run delivered, step by step.
struct Run {
  std::vector<CameraFrame> frames;
  std::vector<std::string> scans;  // JSON
  std::vector<msgs::Odometry> odometry;
  std::vector<std::size_t> frames_per_step;
};

//! 1.2 s in 0.04 s steps, turning half way. `on_frame` sees each frame as it is delivered.
template <class OnFrame>
Run drive(Simulator& sim, OnFrame on_frame) {
  Run run;
  test::driveTurningHalfWay(sim, 0.04, [&](SimOutput& out) {
    run.frames_per_step.push_back(out.camera.size());
    for (auto& f : out.camera) {
      on_frame(f, run.frames.size());
      run.frames.push_back(std::move(f));
    }
    for (const auto& s : out.scans) run.scans.push_back(toJson(s.get()));
    for (auto& o : out.odometry) run.odometry.push_back(std::move(o));
  });
  return run;
}

void expectSameShell(const msgs::Image& lazy, const msgs::Image& eager, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(lazy.header.stamp, eager.header.stamp);
  EXPECT_EQ(lazy.header.frame_id, eager.header.frame_id);
  EXPECT_EQ(lazy.width, eager.width);
  EXPECT_EQ(lazy.height, eager.height);
  EXPECT_EQ(lazy.encoding, eager.encoding);
  EXPECT_EQ(lazy.step, eager.step);
  EXPECT_FALSE(eager.data.empty());
}

void expectSamePose2D(const msgs::Pose2D& a, const msgs::Pose2D& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.theta, b.theta);
}

//! Everything but the pixels: the images' headers and sizes, info, poses and noise seed.
void expectSameButPixels(const CameraFrame& lazy, const CameraFrame& eager) {
  expectSameShell(lazy.rgb, eager.rgb, "rgb");
  expectSameShell(lazy.depth, eager.depth, "depth");
  expectSameShell(lazy.labels, eager.labels, "labels");
  EXPECT_EQ(toJson(lazy.info), toJson(eager.info));
  EXPECT_EQ(toJson(lazy.camera_pose), toJson(eager.camera_pose));
  expectSamePose2D(lazy.robot_pose, eager.robot_pose);
  EXPECT_EQ(lazy.render_seed, eager.render_seed);
}

void checkLazyAgainstEager(const std::string& depth_encoding) {
  const SimScenario sc = scenario(depth_encoding);
  const std::uint64_t seed = 11;
  Simulator eager(sc.world, sc.sensors, seed);
  SimulatorOptions options;
  options.lazy_camera = true;
  Simulator lazy(sc.world, sc.sensors, seed, options);

  const Run e = drive(eager, [](CameraFrame&, std::size_t) {});
  // Half the frames are rendered as they arrive (as a consumer that uses them at once), the rest
  // only after the run, newest first: the pixels may not depend on when render() is called.
  Run l = drive(lazy, [&](CameraFrame& f, std::size_t index) {
    EXPECT_FALSE(f.rendered) << "frame " << index;
    EXPECT_TRUE(f.rgb.data.empty() && f.depth.data.empty() && f.labels.data.empty()) << "frame " << index;
    EXPECT_TRUE(f.true_depth.empty() && f.objects.empty()) << "frame " << index;
    if (index % 2 == 0) lazy.render(f);
  });

  ASSERT_GE(e.frames.size(), 10U) << "about 15 Hz for 1.2 s, less the dropped ones";
  ASSERT_EQ(l.frames.size(), e.frames.size());
  EXPECT_EQ(l.frames_per_step, e.frames_per_step) << "delivered in the same steps";
  for (std::size_t i = 0; i < e.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const CameraFrame& ef = e.frames[i];
    const CameraFrame& lf = l.frames[i];
    EXPECT_TRUE(ef.rendered);
    expectSameButPixels(lf, ef);
  }
  for (std::size_t i = l.frames.size(); i-- > 0;) {
    if (i % 2 == 1) lazy.render(l.frames[i]);
  }
  for (std::size_t i = 0; i < e.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const CameraFrame& ef = e.frames[i];
    const CameraFrame& lf = l.frames[i];
    EXPECT_TRUE(lf.rendered);
    EXPECT_EQ(lf.rgb.data, ef.rgb.data);
    EXPECT_EQ(lf.depth.data, ef.depth.data);
    EXPECT_EQ(lf.labels.data, ef.labels.data);
    EXPECT_EQ(lf.true_depth, ef.true_depth);
    EXPECT_EQ(lf.objects, ef.objects);
    expectSameButPixels(lf, ef);
  }
  // render() on a rendered frame is a no-op: a mark made in its pixels survives it.
  CameraFrame& first = l.frames.front();
  first.rgb.data[0] ^= 0xFF;
  const CameraFrame before = first;
  lazy.render(first);
  EXPECT_EQ(first.rgb.data, before.rgb.data);
  EXPECT_EQ(first.depth.data, before.depth.data);
  // An eager frame too.
  CameraFrame eager_frame = e.frames.back();
  eager_frame.labels.data[0] ^= 0xFF;
  const std::vector<std::uint8_t> marked = eager_frame.labels.data;
  eager.render(eager_frame);
  EXPECT_EQ(eager_frame.labels.data, marked);

  // Rendering, early, late or not at all, changes nothing else.
  ASSERT_GE(e.scans.size(), 20U);
  EXPECT_EQ(l.scans, e.scans);
  ASSERT_EQ(l.odometry.size(), e.odometry.size());
  for (std::size_t i = 0; i < e.odometry.size(); ++i) {
    SCOPED_TRACE("odometry " + std::to_string(i));
    EXPECT_EQ(l.odometry[i].header.stamp, e.odometry[i].header.stamp);
    EXPECT_EQ(toJson(l.odometry[i].pose), toJson(e.odometry[i].pose));
    EXPECT_EQ(l.odometry[i].twist.linear.x, e.odometry[i].twist.linear.x);
    EXPECT_EQ(l.odometry[i].twist.angular.z, e.odometry[i].twist.angular.z);
  }
  expectSamePose2D(lazy.robot().pose(), eager.robot().pose());
}

TEST(LazyCamera, FramesWithoutPixelsRenderToTheEagerBytesAndChangeNothingElse) {
  checkLazyAgainstEager("16UC1");
}

TEST(LazyCamera, MetricDepthToo) { checkLazyAgainstEager("32FC1"); }

}  // namespace
}  // namespace ob::sim
