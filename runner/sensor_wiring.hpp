#pragma once
// No silent drops: every enabled sensor's messages reach some consumer, and every observation
// source listens on a topic something publishes, with the type published there. ROS would start
// such a robot without a word — a subscription on a topic nobody publishes simply never fires,
// and a sensor whose topic nobody subscribes to is dropped — so the check runs on every scenario
// before any run (validateScenario) and reports the first problem as one UserError line
// `FILE:LINE: KEY: expected ..., got ...`.
//
// What is published, by the simulator and the perception pipeline (topics normalised):
//   sensors.lidar enabled    -> perception scan_topic     (LaserScan; none when scan_topic is empty)
//   sensors.lidar3d enabled  -> perception lidar3d_topic  (PointCloud2; none when it is empty)
//   sensors.camera enabled   -> perception traversable_topic and obstacle_topic (PointCloud2, after
//                               segmentation; obstacle_topic only when set)
// What consumes: the observation sources of every layer of both costmaps (Layer::observationSources,
// enabled or not — a disabled layer still subscribes, and a variant may switch it on). The camera
// is consumed when some source listens on traversable_topic or obstacle_topic (the pipeline only
// segments for those).

#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "sim/sensor_config.hpp"

namespace ob::runner {

//! One costmap and where its parameters live in the Nav2 params document.
struct WiredCostmap {
  const costmap::CostmapStack* stack = nullptr;
  std::string node;  // "local_costmap" / "global_costmap": `<node>.<node>.ros__parameters`
};

//! Throws UserError on the first enabled sensor nothing consumes or observation source nothing
//! feeds. `scenario` is the resolved scenario (for `sensors.*.enabled`), `nav2` the params
//! document the costmaps and `perception` were read from (for the sources' lines).
void checkSensorWiring(const sim::SensorsConfig& sensors, const perception::PerceptionConfig& perception,
                       const std::vector<WiredCostmap>& costmaps, const YamlParams& scenario,
                       const YamlParams& nav2);

}  // namespace ob::runner
