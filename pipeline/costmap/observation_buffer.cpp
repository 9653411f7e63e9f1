#include "pipeline/costmap/observation_buffer.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "pipeline/costmap/laser_projection.hpp"
#include "pipeline/costmap/layer.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

ObservationSourceConfig ObservationSourceConfig::fromParams(const ob::YamlParams& layer_params,
                                                            const std::string& source_name,
                                                            const ObservationSourceConfig& defaults) {
  const ob::YamlParams p = layer_params.child(source_name);
  ObservationSourceConfig c = defaults;
  c.name = source_name;
  c.topic = normalizeTopic(p.get<std::string>("topic", source_name));
  if (c.topic.empty()) p.fail("topic", "a topic name");
  const std::string data_type =
      p.getChoice("data_type", defaults.data_type == SourceDataType::LaserScan ? "LaserScan" : "PointCloud2",
                  {"LaserScan", "PointCloud2"});
  c.data_type = data_type == "LaserScan" ? SourceDataType::LaserScan : SourceDataType::PointCloud2;
  c.observation_persistence = getNonNegative(p, "observation_persistence", c.observation_persistence);
  c.expected_update_rate = getNonNegative(p, "expected_update_rate", c.expected_update_rate);
  c.min_obstacle_height = p.get("min_obstacle_height", c.min_obstacle_height);
  c.max_obstacle_height = p.get("max_obstacle_height", c.max_obstacle_height);
  c.inf_is_valid = p.get("inf_is_valid", c.inf_is_valid);
  c.marking = p.get("marking", c.marking);
  c.clearing = p.get("clearing", c.clearing);
  c.obstacle_max_range = getNonNegative(p, "obstacle_max_range", c.obstacle_max_range);
  c.obstacle_min_range = getNonNegative(p, "obstacle_min_range", c.obstacle_min_range);
  c.raytrace_max_range = getNonNegative(p, "raytrace_max_range", c.raytrace_max_range);
  c.raytrace_min_range = getNonNegative(p, "raytrace_min_range", c.raytrace_min_range);
  // sensor_frame overrides the origin frame in Nav2; here every message comes with its origin.
  checkCostmapKeys(p, {"sensor_frame"});

  if (c.max_obstacle_height < c.min_obstacle_height) {
    spdlog::warn(
        "{}:{}: {}: max_obstacle_height {} is below min_obstacle_height {}: this source drops every point",
        p.file(), layer_params.line(source_name), p.path(), c.max_obstacle_height, c.min_obstacle_height);
  } else if (!p.has("max_obstacle_height") && defaults.max_obstacle_height == 0.0) {
    spdlog::warn(
        "{}:{}: {}: max_obstacle_height not set; Nav2's default 0.0 keeps only points with z in "
        "[min_obstacle_height, 0] (global frame)",
        p.file(), layer_params.line(source_name), p.path());
  }
  if (c.data_type == SourceDataType::PointCloud2 && c.inf_is_valid) {
    spdlog::warn("{}:{}: {}: inf_is_valid is not applicable to PointCloud observations", p.file(),
                 p.line("inf_is_valid"), p.keyPath("inf_is_valid"));
  }
  return c;
}

ObservationSourceConfig ObservationSourceConfig::fromParams(const ob::YamlParams& layer_params,
                                                            const std::string& source_name) {
  return fromParams(layer_params, source_name, ObservationSourceConfig());
}

void ObservationSourceConfig::validate() const {
  auto check = [&](double v, const char* field) {
    if (!(v >= 0.0)) {
      std::ostringstream ss;
      ss << "observation source '" << name << "': " << field << ": expected a number >= 0, got " << v;
      throw ob::UserError(ss.str());
    }
  };
  if (topic.empty()) throw ob::UserError("observation source '" + name + "': topic: expected a topic name");
  check(observation_persistence, "observation_persistence");
  check(expected_update_rate, "expected_update_rate");
  check(obstacle_max_range, "obstacle_max_range");
  check(obstacle_min_range, "obstacle_min_range");
  check(raytrace_max_range, "raytrace_max_range");
  check(raytrace_min_range, "raytrace_min_range");
}

std::vector<ObservationSourceConfig> readObservationSources(const ob::YamlParams& layer_params,
                                                            const std::string& key,
                                                            const ObservationSourceConfig& defaults) {
  std::vector<ObservationSourceConfig> sources;
  std::istringstream names(layer_params.get<std::string>(key, ""));
  std::string name;
  while (names >> name) {
    for (const auto& s : sources) {
      if (s.name == name) layer_params.fail(key, "distinct source names (\"" + name + "\" is listed twice)");
    }
    sources.push_back(ObservationSourceConfig::fromParams(layer_params, name, defaults));
  }
  return sources;
}

ObservationBuffer::ObservationBuffer(ObservationSourceConfig config) : config_(std::move(config)) {}

namespace {

//! The points within [min_z, max_z] (which also drops NaN z, depth_image_proc's invalid pixels)
//! whose x and y are finite.
std::shared_ptr<const std::vector<msgs::Point32>> inHeightBand(const std::vector<msgs::Point32>& points,
                                                               double min_z, double max_z) {
  auto cloud = std::make_shared<std::vector<msgs::Point32>>();
  cloud->reserve(points.size());
  for (const auto& p : points) {
    if (p.z <= max_z && p.z >= min_z && std::isfinite(p.x) && std::isfinite(p.y)) cloud->push_back(p);
  }
  return cloud;
}

}  // namespace

void ObservationBuffer::bufferCloud(const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                                    const msgs::Point& origin) {
  buffer(
      [cloud_in_global, min_z = config_.min_obstacle_height, max_z = config_.max_obstacle_height] {
        return inHeightBand(cloud_in_global.get().points, min_z, max_z);
      },
      origin, cloud_in_global.header.stamp);
}

void ObservationBuffer::bufferScan(const msgs::Lazy<msgs::LaserScan>& scan,
                                   const msgs::TransformStamped& laser_in_global) {
  buffer(
      [scan, laser_in_global, inf_is_valid = config_.inf_is_valid, min_z = config_.min_obstacle_height,
       max_z = config_.max_obstacle_height] {
        return inHeightBand(projectLaserScan(scan.get(), laser_in_global, inf_is_valid), min_z, max_z);
      },
      laser_in_global.translation, scan.header.stamp);
}

void ObservationBuffer::buffer(std::function<std::shared_ptr<const std::vector<msgs::Point32>>()> make_cloud,
                               const msgs::Point& origin, msgs::Time stamp) {
  Entry e;
  e.observation.origin = origin;
  e.observation.stamp = stamp;
  e.observation.obstacle_max_range = config_.obstacle_max_range;
  e.observation.obstacle_min_range = config_.obstacle_min_range;
  e.observation.raytrace_max_range = config_.raytrace_max_range;
  e.observation.raytrace_min_range = config_.raytrace_min_range;
  e.make_cloud = std::move(make_cloud);
  observation_list_.push_front(std::move(e));
  last_updated_ = stamp;
  warned_stale_ = false;
  purgeStaleObservations(stamp);
}

void ObservationBuffer::getObservations(msgs::Time now, std::vector<Observation>& observations) {
  purgeStaleObservations(now);
  for (Entry& e : observation_list_) {
    if (!e.observation.cloud) {
      e.observation.cloud = e.make_cloud();
      e.make_cloud = nullptr;  // frees the message it held
    }
    observations.push_back(e.observation);
  }
}

void ObservationBuffer::purgeStaleObservations(msgs::Time now) {
  if (observation_list_.empty()) return;
  if (config_.observation_persistence == 0.0) {
    // Keeping observations for no time means: only the latest one.
    observation_list_.erase(std::next(observation_list_.begin()), observation_list_.end());
    return;
  }
  const msgs::Duration keep = msgs::Duration::fromSeconds(config_.observation_persistence);
  for (auto it = observation_list_.begin(); it != observation_list_.end(); ++it) {
    if (now - it->observation.stamp > keep) {
      // Newest first: this one and every older one are stale.
      observation_list_.erase(it, observation_list_.end());
      return;
    }
  }
}

bool ObservationBuffer::isCurrent(msgs::Time now) {
  if (config_.expected_update_rate == 0.0) return true;
  if (!last_updated_) last_updated_ = now;  // the first query starts the clock, as activation does
  const msgs::Duration since = now - *last_updated_;
  const bool current = since <= msgs::Duration::fromSeconds(config_.expected_update_rate);
  if (!current && !warned_stale_) {
    spdlog::warn(
        "observation source '{}' (topic {}) has not been updated for {:.2f} s and should be updated every "
        "{:.2f} s",
        config_.name, config_.topic, since.seconds(), config_.expected_update_rate);
    warned_stale_ = true;
  }
  return current;
}

std::vector<ObservationBuffer*> buffersFor(const std::vector<std::unique_ptr<ObservationBuffer>>& buffers,
                                           const std::string& topic, SourceDataType type,
                                           const std::string& log_prefix) {
  std::vector<ObservationBuffer*> out;
  for (const auto& b : buffers) {
    if (b->config().topic != topic) continue;
    if (b->config().data_type != type) {
      spdlog::warn("{}source '{}' on topic {} expects {}; message ignored", log_prefix, b->config().name,
                   topic, b->config().data_type == SourceDataType::LaserScan ? "LaserScan" : "PointCloud2");
      continue;
    }
    out.push_back(b.get());
  }
  return out;
}

}  // namespace ob::costmap
