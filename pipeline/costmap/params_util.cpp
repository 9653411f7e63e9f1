#include "pipeline/costmap/params_util.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace ob::costmap {

void warnUnusedKeys(const ob::YamlParams& params, const std::vector<std::string>& no_effect) {
  for (const auto& key : params.unusedKeys()) {
    if (std::find(no_effect.begin(), no_effect.end(), key) != no_effect.end()) {
      params.markUsed(key);
      continue;
    }
    spdlog::warn("{}:{}: {}: unknown parameter, ignored", params.file(), params.line(key),
                 params.keyPath(key));
  }
}

namespace {

//! Parameters of nav2_costmap_2d's Costmap2DROS, layers and observation sources (Humble and later):
//! never taken for misspellings of the keys this project reads.
const std::vector<std::string> kNav2CostmapKeys = {"always_send_full_costmap",
                                                   "clearing",
                                                   "clearing_endpoints",
                                                   "combination_method",
                                                   "cost_scaling_factor",
                                                   "custom_inscribed_radius",
                                                   "data_type",
                                                   "enabled",
                                                   "expected_update_rate",
                                                   "filters",
                                                   "footprint",
                                                   "footprint_clearing_enabled",
                                                   "footprint_padding",
                                                   "global_frame",
                                                   "height",
                                                   "inf_is_valid",
                                                   "inflate_around_unknown",
                                                   "inflate_unknown",
                                                   "inflation_radius",
                                                   "initial_transform_timeout",
                                                   "inscribed_obstacle_cost_value",
                                                   "lethal_cost_threshold",
                                                   "map_subscribe_transient_local",
                                                   "map_topic",
                                                   "map_vis_z",
                                                   "mark_threshold",
                                                   "marking",
                                                   "max_obstacle_height",
                                                   "min_obstacle_height",
                                                   "num_threads",
                                                   "observation_persistence",
                                                   "observation_sources",
                                                   "obstacle_max_range",
                                                   "obstacle_min_range",
                                                   "origin_x",
                                                   "origin_y",
                                                   "origin_z",
                                                   "plugins",
                                                   "publish_frequency",
                                                   "publish_voxel_map",
                                                   "raytrace_max_range",
                                                   "raytrace_min_range",
                                                   "resolution",
                                                   "restore_cleared_footprint",
                                                   "robot_base_frame",
                                                   "robot_radius",
                                                   "rolling_window",
                                                   "sensor_frame",
                                                   "subscribe_to_stamped_footprint",
                                                   "subscribe_to_updates",
                                                   "tf_filter_tolerance",
                                                   "topic",
                                                   "track_unknown_space",
                                                   "transform_tolerance",
                                                   "transport_type",
                                                   "trinary_costmap",
                                                   "unknown_cost_value",
                                                   "unknown_threshold",
                                                   "update_frequency",
                                                   "use_maximum",
                                                   "use_sim_time",
                                                   "width",
                                                   "z_resolution",
                                                   "z_voxels",
                                                   "group_connectivity_type",
                                                   "minimal_group_size",
                                                   "introspection_mode"};

}  // namespace

void checkCostmapKeys(const ob::YamlParams& params, const std::vector<std::string>& no_effect) {
  params.checkNav2Keys(kNav2CostmapKeys, no_effect);
}

double getNonNegative(const ob::YamlParams& params, const std::string& key, double fallback) {
  const double v = params.get(key, fallback);
  if (!(v >= 0.0)) params.fail(key, "a number >= 0");
  return v;
}

double getPositive(const ob::YamlParams& params, const std::string& key, double fallback) {
  const double v = params.get(key, fallback);
  if (!(v > 0.0)) params.fail(key, "a number > 0");
  return v;
}

}  // namespace ob::costmap
