// orchard-bench render SCENARIO --frames N --out DIR: drives the robot from its start pose and
// writes, per frame, what the sensors see and a top-down map (docs/sim.md, "render").
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "apps/cli/commands.hpp"
#include "apps/cli/progress.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "msgs/image_png.hpp"
#include "msgs/labels.hpp"
#include "pipeline/costmap/scan_file.hpp"
#include "pipeline/perception/depth_cloud.hpp"
#include "pipeline/perception/pcd_io.hpp"
#include "sim/camera_model.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/sensor_io.hpp"
#include "sim/simulator.hpp"
#include "sim/top_down_map.hpp"
#include "sim/transforms.hpp"

namespace ob::cli {
namespace {

//! The scan as `costmap --scan` reads it: with the laser's and the robot's pose in the world frame.
std::string scanFile(const msgs::LaserScan& scan, const Eigen::Isometry3d& laser_in_world,
                     const msgs::Pose2D& robot_in_world) {
  costmap::ScanFile f;
  f.scan = scan;
  const msgs::Pose p = sim::toPose(laser_in_world);
  f.laser_in_global.header.stamp = scan.header.stamp;
  f.laser_in_global.child_frame_id = scan.header.frame_id;
  f.laser_in_global.translation = {p.position.x, p.position.y, p.position.z};
  f.laser_in_global.rotation = p.orientation;
  f.robot_pose = robot_in_world;
  return costmap::formatScanFile(f);
}

struct RenderArgs {
  std::string scenario;
  std::string out;
  int frames = 1;
  std::optional<unsigned long long> seed;
  double speed = 0.5;     // [m/s]
  double yaw_rate = 0.0;  // [rad/s]
  int threads = 0;
  bool quiet = false;
  std::string pcd;  // folder for the 3-D LiDAR's clouds; empty: none
  std::string pcd_format = "binary_compressed";
};

int runRender(const RenderArgs& a) {
  if (a.frames < 1) throw UserError("render: --frames: expected at least 1, got " + std::to_string(a.frames));
  sim::SimScenario sc = sim::loadSimScenario(a.scenario);
  if (!sc.sensors.camera.enabled)
    throw UserError(a.scenario + ": sensors.camera.enabled: expected true for render");
  const perception::PcdFormat pcd_format = perception::pcdFormatFromString(a.pcd_format, "--pcd-format");
  if (!a.pcd.empty() && std::filesystem::absolute(a.pcd).lexically_normal() ==
                            std::filesystem::absolute(a.out).lexically_normal())
    throw UserError("render: --pcd: expected a folder other than --out, got " + a.pcd);
  if (!a.pcd.empty() && !sc.sensors.lidar3d.enabled)
    throw UserError(a.scenario +
                    ": sensors.lidar3d.enabled: expected true for render --pcd (the clouds are the "
                    "3-D LiDAR's)");
  const std::uint64_t seed = a.seed.value_or(sc.seed);
  // What step() delivers is dropped here: lazy messages that nothing reads are never made.
  sim::SimulatorOptions options;
  options.render_threads = a.threads;
  options.lazy_camera = true;
  options.lazy_lidar = true;
  sim::Simulator sim(sc.world, sc.sensors, seed, options);
  sim::StagedDirectory dir(a.out);
  std::optional<sim::StagedDirectory> pcd_dir;
  if (!a.pcd.empty()) pcd_dir.emplace(a.pcd);

  // One frame per camera period; the robot drives at the given twist in between.
  const double period = 1.0 / sc.sensors.camera.timing.rate;
  const auto steps = std::max<std::int64_t>(1, std::llround(period / sc.world.robot.step));
  msgs::Twist cmd;
  cmd.linear.x = a.speed;
  cmd.angular.z = a.yaw_rate;
  sim.setCommand(cmd);
  Progress progress("render", "frames", a.frames, a.quiet);
  for (int i = 0; i < a.frames; ++i, progress.advance()) {
    if (i > 0) sim.step(sim.stepDuration() * static_cast<double>(steps));
    const msgs::Pose2D pose = sim.robot().pose();
    const msgs::Time stamp = sim.now();
    sim::CameraFrame f =
        sim.captureCamera(pose, stamp, deriveSeed(seed, "render.frame." + std::to_string(i)));
    const msgs::LaserScan scan =
        sim.captureScan(pose, stamp, deriveSeed(seed, "render.scan." + std::to_string(i)));
    char n[16];
    std::snprintf(n, sizeof(n), "%04d", i);
    const std::string s(n);
    msgs::writePng(dir.file("rgb_" + s + ".png"), f.rgb);
    msgs::writePng(dir.file("depth_" + s + ".png"), sim::depthInMillimetres(f.depth));
    msgs::writePng(dir.file("labels_" + s + ".png"), f.labels);
    msgs::writePng(dir.file("labels_color_" + s + ".png"), sim::colouriseLabels(f.labels));
    writeFileAtomic(dir.file("camera_info_" + s + ".json"), sim::toJson(f.info));
    writeFileAtomic(dir.file("camera_pose_" + s + ".json"), sim::toJson(f.camera_pose));
    writeFileAtomic(dir.file("scan_" + s + ".json"), scanFile(scan, sim.lidarPoseAt(pose), pose));
    const std::vector<sim::Vec2> fp = sim.robot().footprint();
    msgs::writePng(dir.file("map_" + s + ".png"), sim::renderTopDownMap(sim.scene(), &pose, fp));
    if (pcd_dir) {
      // One sweep at the frame's stamp (organised rings x columns, NaN where no return) in the
      // world frame, VIEWPOINT the lidar3d frame's pose there (docs/perception.md, PCD files).
      // `label`: the SegClass of the object each return came from (the label camera's truth:
      // 0 obstacle, 1 traversable, 2 background = ground, and NaN points).
      perception::PcdCloud pcd;
      pcd.viewpoint = sim::toPose(sim.lidar3dPoseAt(pose));
      std::vector<std::uint32_t> object_ids;
      pcd.cloud = perception::transformCloud(
          sim.captureCloud(pose, stamp, deriveSeed(seed, "render.sweep." + std::to_string(i)), &object_ids),
          pcd.viewpoint, "map");
      pcd.label.reserve(object_ids.size());
      for (const std::uint32_t id : object_ids) {
        const sim::SceneObject* o = id == 0 ? nullptr : sim.scene().object(id);
        const msgs::SegClass c =
            o ? msgs::segClassOf(static_cast<std::uint8_t>(o->info.label)) : msgs::SegClass::kBackground;
        pcd.label.push_back(static_cast<std::uint32_t>(c));
      }
      perception::writePcd(pcd_dir->file("cloud_" + s + ".pcd"), pcd, pcd_format);
    }
  }
  progress.finish();
  dir.commit();
  if (pcd_dir) pcd_dir->commit();
  std::printf("render: %d frame(s) of %s (seed %llu) in %s\n", a.frames, a.scenario.c_str(),
              static_cast<unsigned long long>(seed), a.out.c_str());
  spdlog::info("render: {}", sim.camera()->renderer().glInfo());
  return 0;
}

}  // namespace

void addRenderCommand(CommandRegistry& registry) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      registry.add("render", "Render camera frames, LiDAR scans and a top-down map of a scenario's world",
                   [args] { return runRender(*args); });
  cmd->add_option("scenario", args->scenario, "Scenario YAML (its world: and sensors: sections)")->required();
  cmd->add_option("--frames", args->frames, "Number of frames, one per camera period")->required();
  cmd->add_option("--out", args->out, "Output folder (new or empty)")->required();
  cmd->add_option("--seed", args->seed, "Seed (default: the scenario's seed:)")->check(unsignedInteger());
  cmd->add_option("--speed", args->speed, "Robot forward speed between frames [m/s]")->check(finiteNumber());
  cmd->add_option("--yaw-rate", args->yaw_rate, "Robot yaw rate between frames [rad/s]")
      ->check(finiteNumber());
  cmd->add_option(
      "--pcd", args->pcd,
      "Also write the 3-D LiDAR's sweep of each frame as DIR/cloud_NNNN.pcd (new or empty folder; "
      "the scenario needs sensors.lidar3d)");
  cmd->add_option("--pcd-format", args->pcd_format,
                  "DATA of the PCD files: ascii, binary or binary_compressed (default, as PCL's tools)")
      ->check(CLI::IsMember({"ascii", "binary", "binary_compressed"}));
  cmd->add_option("--threads", args->threads,
                  "llvmpipe threads (LP_NUM_THREADS) when the environment sets none");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress output");
}

}  // namespace ob::cli
