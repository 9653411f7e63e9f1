#include "runner/sensor_wiring.hpp"

#include <map>

#include "common/error.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::runner {
namespace {

using costmap::SourceDataType;

const char* typeName(SourceDataType t) {
  return t == SourceDataType::LaserScan ? "LaserScan" : "PointCloud2";
}

//! What one topic carries and who publishes it.
struct Publication {
  SourceDataType type = SourceDataType::PointCloud2;
  std::string publisher;  // e.g. "sensors.lidar3d via perception lidar3d_topic"
  bool active = false;    // false: its sensor is disabled (kept for the hint in messages)
};

//! `FILE:LINE: KEY: expected EXPECTED, got ...` for `key` under `parent`: its own line and value
//! when present, else the nearest line the file has and `got_default`.
[[noreturn]] void failAt(const YamlParams& parent, const std::string& key, const std::string& expected,
                         const std::string& got_default) {
  if (parent.has(key)) parent.fail(key, expected);
  throw UserError(parent.fileOf(parent.path()) + ":" + std::to_string(parent.line()) + ": " +
                  parent.keyPath(key) + ": expected " + expected + ", got " + got_default);
}

//! The scenario's `sensors.<name>` mapping, or the scenario root when the scenario has no such
//! section (a sensor enabled by default), for failAt().
[[noreturn]] void failSensor(const YamlParams& scenario, const std::string& name,
                             const std::string& expected) {
  const YamlParams sensors = scenario.child("sensors");
  const YamlParams sensor = sensors.child(name);
  if (sensor.has("enabled")) sensor.fail("enabled", expected);
  const YamlParams& nearest = sensors.has(name) ? sensor : scenario;
  const int line = sensors.has(name)         ? sensors.line(name)
                   : scenario.has("sensors") ? scenario.line("sensors")
                                             : 1;
  throw UserError(nearest.fileOf(sensor.path()) + ":" + std::to_string(line) + ": sensors." + name +
                  ".enabled: expected " + expected + ", got true (the default)");
}

}  // namespace

void checkSensorWiring(const sim::SensorsConfig& sensors, const perception::PerceptionConfig& perception,
                       const std::vector<WiredCostmap>& costmaps, const YamlParams& scenario,
                       const YamlParams& nav2) {
  const std::string scan_topic = costmap::normalizeTopic(perception.scan_topic);
  const std::string lidar3d_topic = costmap::normalizeTopic(perception.lidar3d_topic);
  const std::string traversable_topic = costmap::normalizeTopic(perception.traversable_topic);
  const std::string obstacle_topic = costmap::normalizeTopic(perception.obstacle_topic);
  const YamlParams perception_params = nav2.child("perception").child("ros__parameters");

  // --- what is published ------------------------------------------------------------------------
  std::map<std::string, Publication> published;
  auto publish = [&](const std::string& topic, SourceDataType type, const std::string& publisher, bool active,
                     const char* key) {
    if (topic.empty()) return;
    auto it = published.find(topic);
    if (it != published.end()) {
      if (!(active && it->second.active)) {
        if (active) it->second = {type, publisher, active};
        return;
      }
      failAt(perception_params, key, "a topic of its own (" + it->second.publisher + " publishes on it)",
             "'" + topic + "'");
    }
    published[topic] = {type, publisher, active};
  };
  publish(scan_topic, SourceDataType::LaserScan, "sensors.lidar via perception scan_topic",
          sensors.lidar.enabled, "scan_topic");
  publish(lidar3d_topic, SourceDataType::PointCloud2, "sensors.lidar3d via perception lidar3d_topic",
          sensors.lidar3d.enabled, "lidar3d_topic");
  publish(traversable_topic, SourceDataType::PointCloud2,
          "the camera's segmentation (perception traversable_topic)", sensors.camera.enabled,
          "traversable_topic");
  publish(obstacle_topic, SourceDataType::PointCloud2,
          "the camera's segmentation (perception obstacle_topic)", sensors.camera.enabled, "obstacle_topic");

  std::string active_list;
  for (const auto& [topic, pub] : published) {
    if (!pub.active) continue;
    active_list += (active_list.empty() ? "" : ", ") + topic + " (" + typeName(pub.type) + ")";
  }
  if (active_list.empty()) active_list = "none: every sensor is disabled";

  // --- every source listens to something published, with its type -------------------------------
  std::map<std::string, std::vector<SourceDataType>> consumed;  // topic -> the types sources expect
  for (const auto& c : costmaps) {
    const YamlParams ros = nav2.child(c.node).child(c.node).child("ros__parameters");
    for (const auto& layer : c.stack->layered().getPlugins()) {
      const YamlParams layer_params = ros.child(layer->getName());
      for (const auto& source : layer->observationSources()) {
        const YamlParams sp = layer_params.child(source.name);
        const auto it = published.find(source.topic);
        if (it == published.end() || !it->second.active) {
          std::string hint;
          if (it != published.end())
            hint = "; " + it->second.publisher + " would, but that sensor is disabled";
          failAt(sp, "topic", "a topic that a sensor or the pipeline publishes (" + active_list + ")" + hint,
                 "'" + source.topic + "' (the default: the source's name)");
        }
        if (it->second.type != source.data_type) {
          failAt(sp, "data_type",
                 std::string(typeName(it->second.type)) + " (what " + it->second.publisher +
                     " publishes on " + source.topic + ")",
                 std::string(typeName(source.data_type)) + " (the layer's default)");
        }
        consumed[source.topic].push_back(source.data_type);
      }
    }
  }

  // --- every enabled sensor reaches a source ----------------------------------------------------
  auto consumes = [&](const std::string& topic, SourceDataType type) {
    const auto it = consumed.find(topic);
    if (topic.empty() || it == consumed.end()) return false;
    for (const auto t : it->second)
      if (t == type) return true;
    return false;
  };
  if (sensors.lidar.enabled && scan_topic.empty())
    failSensor(scenario, "lidar", "false (perception scan_topic is empty: the scans go nowhere)");
  if (sensors.lidar.enabled && !consumes(scan_topic, SourceDataType::LaserScan)) {
    failSensor(scenario, "lidar",
               "false, or an observation source (data_type LaserScan) on perception scan_topic '" +
                   scan_topic +
                   "' in local_costmap or global_costmap: nothing consumes the 2-D LiDAR's scans");
  }
  if (sensors.lidar3d.enabled && lidar3d_topic.empty())
    failSensor(scenario, "lidar3d", "false (perception lidar3d_topic is empty: the clouds go nowhere)");
  if (sensors.lidar3d.enabled && !consumes(lidar3d_topic, SourceDataType::PointCloud2)) {
    failSensor(scenario, "lidar3d",
               "false, or an observation source (data_type PointCloud2) on perception lidar3d_topic '" +
                   lidar3d_topic +
                   "' in local_costmap or global_costmap: nothing consumes the 3-D LiDAR's clouds");
  }
  if (sensors.camera.enabled && !consumes(traversable_topic, SourceDataType::PointCloud2) &&
      !consumes(obstacle_topic, SourceDataType::PointCloud2)) {
    failSensor(
        scenario, "camera",
        "false, or an observation source on perception traversable_topic '" + traversable_topic +
            "' or obstacle_topic '" + obstacle_topic +
            "' (e.g. a TraversabilityLayer): nothing consumes what the camera's segmentation publishes");
  }
}

}  // namespace ob::runner
