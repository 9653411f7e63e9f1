// orchard-bench costmap: builds one costmap from a map_server map and a Nav2 params file (and,
// optionally, one laser scan and one PCD cloud) and writes it as a map_server map (YAML + image, in
// map_saver's
// --mode) and a colour PNG.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "apps/cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_export.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/map_io.hpp"
#include "pipeline/costmap/scan_file.hpp"
#include "pipeline/perception/pcd_io.hpp"

namespace ob::cli {
namespace {

struct CostmapOptions {
  std::string map;
  std::string params;
  std::string scan;
  std::string cloud;
  std::string cloud_topic = "obstacle_cloud";
  std::string node = "global_costmap";
  std::string pose;
  std::string out;
  std::string mode = costmap::toString(costmap::MapMode::Trinary);  // map_saver's default
};

//! "x,y,yaw" [m, m, rad].
msgs::Pose2D parsePose(const std::string& text) {
  std::istringstream in(text);
  msgs::Pose2D pose;
  char c1 = 0, c2 = 0;
  if (!(in >> pose.x >> c1 >> pose.y >> c2 >> pose.theta) || c1 != ',' || c2 != ',' ||
      !(in >> std::ws).eof() || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.theta)) {
    throw ob::UserError("--pose: expected X,Y,YAW [m, m, rad], got \"" + text + "\"");
  }
  return pose;
}

int runCostmap(const CostmapOptions& o) {
  using namespace ob::costmap;
  expectNewOutputFolder(o.out);  // before any work, as render, dataset and segment do
  const std::optional<msgs::Pose2D> pose = o.pose.empty() ? std::nullopt : std::optional(parsePose(o.pose));
  const ob::YamlParams params = ob::YamlParams::loadFile(o.params);
  CostmapStackOptions stack_options;
  stack_options.ensure_static_layer = true;
  CostmapStack stack = CostmapStack::fromParams(params, o.node, stack_options);

  OccupancyGrid map = loadMapFromYaml(o.map);
  // A map file has no frame of its own: it is taken to be in the costmap's global frame.
  map.header.frame_id = stack.getGlobalFrameID();
  stack.setMap(map);

  // The robot: --pose, else the scan file's, else the map's centre.
  msgs::Pose2D robot{map.origin.position.x + map.width * map.resolution / 2.0,
                     map.origin.position.y + map.height * map.resolution / 2.0, 0.0};
  msgs::Time now;
  if (!o.scan.empty()) {
    const ScanFile scan = loadScanFile(o.scan);
    robot = scan.robot_pose.value_or(msgs::Pose2D{scan.laser_in_global.translation.x,
                                                  scan.laser_in_global.translation.y,
                                                  scan.laser_in_global.rotation.yaw()});
    now = scan.scan.header.stamp;
    stack.addLaserScan(scan.topic, scan.scan, scan.laser_in_global);
  }
  if (pose) robot = *pose;
  if (!o.cloud.empty()) {
    // The points are in the global frame and VIEWPOINT is the sensor pose there, as render and
    // segment write them (docs/perception.md): its position is the origin the layers raytrace
    // from. PCL's filters write an identity VIEWPOINT whatever they read, and a v0.6 file has
    // none: then the sensor is taken to be at the robot pose, on the ground.
    const perception::PcdCloud pcd = perception::readPcdCloud(o.cloud);
    const msgs::Pose& v = pcd.viewpoint;
    const bool identity = v.position.x == 0 && v.position.y == 0 && v.position.z == 0 &&
                          v.orientation.w == 1 && v.orientation.x == 0 && v.orientation.y == 0 &&
                          v.orientation.z == 0;
    msgs::Point origin = v.position;
    if (!pcd.has_viewpoint || identity) {
      origin = {robot.x, robot.y, 0.0};
      spdlog::warn("{}: {} VIEWPOINT: sensor origin taken at the robot pose ({}, {}, 0)", o.cloud,
                   pcd.has_viewpoint ? "an identity" : "no", robot.x, robot.y);
    }
    msgs::PointCloud cloud = pcd.cloud;
    cloud.header.frame_id = stack.getGlobalFrameID();
    cloud.header.stamp = now;
    const std::size_t read = cloud.size();
    cloud.keepPoints([&](std::size_t i) {
      const msgs::Point32& p = cloud.points[i];
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    });
    stack.addPointCloud(o.cloud_topic, cloud, origin);
    std::cout << "cloud " << o.cloud << ": " << cloud.size() << " of " << read << " points finite, on topic "
              << o.cloud_topic << ", sensor origin (" << origin.x << ", " << origin.y << ", " << origin.z
              << ") in frame " << stack.getGlobalFrameID() << "\n";
  }
  stack.updateMap(robot, now);

  const Costmap2D& costmap = stack.getCostmap();
  const MapMode mode = *mapModeFromString(o.mode);  // checked by the option
  const CostmapFiles files = writeCostmapFiles(costmap, stack.getGlobalFrameID(), o.out, mode);
  // What map_server makes of the files, read by the same loader as --map.
  const MapReadBack back = compareReadBack(costmap, loadMapFromYaml(files.map_yaml_path));

  std::size_t lethal = 0, inscribed = 0, unknown = 0, free = 0;
  for (std::uint8_t c : costmap.data()) {
    lethal += c == LETHAL_OBSTACLE;
    inscribed += c == INSCRIBED_INFLATED_OBSTACLE;
    unknown += c == NO_INFORMATION;
    free += c == FREE_SPACE;
  }
  const auto name = [](const std::string& path) { return std::filesystem::path(path).filename().string(); };
  std::cout << "costmap " << o.node << ": " << costmap.getSizeInCellsX() << " x " << costmap.getSizeInCellsY()
            << " cells at " << costmap.getResolution() << " m/cell in frame " << stack.getGlobalFrameID()
            << ", origin (" << costmap.getOriginX() << ", " << costmap.getOriginY() << "); " << lethal
            << " lethal, " << inscribed << " inscribed, " << unknown << " unknown, " << free
            << " free cells\n"
            << "wrote " << o.out << "/" << name(files.map_image_path) << ", " << name(files.map_yaml_path)
            << " (mode " << toString(mode) << "; map_server reads " << back.free << " free, "
            << back.intermediate << " in 1..99, " << back.occupied << " occupied, " << back.unknown
            << " unknown cells; " << back.known_became_unknown << " known costs became unknown, "
            << back.changed << " cells differ from the published occupancy), " << name(files.png_path)
            << "\n";
  return 0;
}

}  // namespace

void addCostmapCommand(CommandRegistry& registry) {
  auto o = std::make_shared<CostmapOptions>();
  CLI::App* sub =
      registry.add("costmap",
                   "build a costmap from a map_server map and a Nav2 params file (optionally a laser "
                   "scan) and write it as costmap.pgm/.yaml (map_server format) and costmap.png",
                   [o] { return runCostmap(*o); });
  sub->add_option("--map", o->map, "map_server map YAML (its image: PGM or PNG)")->required();
  sub->add_option("--params", o->params, "Nav2 params YAML (<node>: <node>: ros__parameters: ...)")
      ->required();
  sub->add_option("--scan", o->scan,
                  "laser scan file (render's scan_NNNN.json, see docs/costmap.md) fed to the layers");
  sub->add_option("--cloud", o->cloud,
                  "PCD cloud (DATA ascii, binary or binary_compressed): points in the global frame, its "
                  "VIEWPOINT the sensor pose (docs/costmap.md), fed to the layers on --cloud-topic");
  sub->add_option("--cloud-topic", o->cloud_topic,
                  "topic the --cloud is delivered on (default: obstacle_cloud)");
  sub->add_option("--node", o->node, "costmap node in the params file (default: global_costmap)");
  sub->add_option("--pose", o->pose,
                  "robot pose X,Y,YAW [m, m, rad] in the global frame (default: the scan's "
                  "robot/laser pose, else the map's centre)");
  sub->add_option("--out", o->out, "output folder (new or empty)")->required();
  sub->add_option("--mode", o->mode,
                  "map_saver's mode for costmap.pgm/.yaml: trinary (default; costs 66..166 and "
                  "unknown read back as unknown), scale (costmap_scale.png) or raw (the exact "
                  "occupancy values)")
      ->check(CLI::IsMember({toString(costmap::MapMode::Trinary), toString(costmap::MapMode::Scale),
                             toString(costmap::MapMode::Raw)}));
}

}  // namespace ob::cli
