#include "pipeline/costmap/costmap_stack.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/image_header.hpp"
#include "pipeline/costmap/costmap_layer.hpp"
#include "pipeline/costmap/layer_factory.hpp"
#include "pipeline/costmap/params_util.hpp"
#include "pipeline/costmap/static_layer.hpp"

namespace ob::costmap {

namespace {

//! Costmap2DROS parameters that mean nothing without ROS (publishing, tf, sim time) or that
//! only a layer reads (when that layer is absent); accepted without a warning.
const std::vector<std::string> kNoEffectParams = {"publish_frequency",
                                                  "always_send_full_costmap",
                                                  "use_sim_time",
                                                  "transform_tolerance",
                                                  "observation_sources",
                                                  "map_topic",
                                                  "lethal_cost_threshold",
                                                  "unknown_cost_value",
                                                  "trinary_costmap",
                                                  "use_maximum",
                                                  "map_vis_z",
                                                  "clearable_layers",
                                                  "initial_transform_timeout",
                                                  "subscribe_to_stamped_footprint"};

//! Nav2's plugins and types when `plugins` is not given.
std::string defaultPluginType(const std::string& name) {
  if (name == "static_layer") return kStaticLayerType;
  if (name == "obstacle_layer") return kObstacleLayerType;
  if (name == "inflation_layer") return kInflationLayerType;
  return "";
}

}  // namespace

CostmapStackConfig CostmapStackConfig::fromParams(const ob::YamlParams& p) {
  CostmapStackConfig c;
  c.global_frame = p.get("global_frame", c.global_frame);
  c.robot_base_frame = p.get("robot_base_frame", c.robot_base_frame);
  c.width = p.getInRange("width", c.width, 1, 1000000);
  c.height = p.getInRange("height", c.height, 1, 1000000);
  c.resolution = p.get("resolution", c.resolution);
  if (!(c.resolution > 0.0)) p.fail("resolution", "a number > 0 [m/cell]");
  // The window is allocated as it is given (several bytes a cell per layer): bounded, as a map
  // image is (common/image_header.hpp).
  const double cells = std::ceil(c.width / c.resolution) * std::ceil(c.height / c.resolution);
  if (cells > static_cast<double>(kMaxImagePixels)) {
    p.fail("resolution", "a resolution that keeps the " + std::to_string(c.width) + " m x " +
                             std::to_string(c.height) + " m window at most " +
                             std::to_string(kMaxImagePixels) + " cells");
  }
  c.origin_x = p.get("origin_x", c.origin_x);
  c.origin_y = p.get("origin_y", c.origin_y);
  c.rolling_window = p.get("rolling_window", c.rolling_window);
  c.track_unknown_space = p.get("track_unknown_space", c.track_unknown_space);
  c.update_frequency = getNonNegative(p, "update_frequency", c.update_frequency);
  c.footprint = p.get("footprint", c.footprint);
  if (c.footprint != "" && c.footprint != "[]") {
    Footprint fp;
    if (!makeFootprintFromString(c.footprint, fp)) {
      p.fail("footprint", "a polygon \"[[x0, y0], [x1, y1], [x2, y2], ...]\" with at least 3 points");
    }
  }
  c.robot_radius = getNonNegative(p, "robot_radius", c.robot_radius);
  c.footprint_padding = p.get("footprint_padding", c.footprint_padding);
  c.plugins = p.getList<std::string>("plugins", c.plugins);
  for (std::size_t i = 0; i < c.plugins.size(); ++i) {
    if (c.plugins[i].empty()) p.fail("plugins", "plugin names, not an empty string");
    for (std::size_t j = 0; j < i; ++j) {
      if (c.plugins[i] == c.plugins[j])
        p.fail("plugins", "distinct plugin names (\"" + c.plugins[i] + "\" twice)");
    }
  }
  const std::vector<std::string> filters = p.getList<std::string>("filters", {});
  if (!filters.empty()) {
    spdlog::warn("{}:{}: {}: costmap filters are not implemented; ignored", p.file(), p.line("filters"),
                 p.keyPath("filters"));
  }
  return c;
}

void CostmapStackConfig::validate() const {
  auto fail = [](const std::string& field, const std::string& expected) {
    throw ob::UserError("CostmapStackConfig." + field + ": expected " + expected);
  };
  if (width < 1) fail("width", "an integer >= 1 [m], got " + std::to_string(width));
  if (height < 1) fail("height", "an integer >= 1 [m], got " + std::to_string(height));
  if (!(resolution > 0.0)) fail("resolution", "a number > 0 [m/cell], got " + std::to_string(resolution));
  if (!(update_frequency >= 0.0)) fail("update_frequency", "a number >= 0 [Hz]");
  if (!(robot_radius >= 0.0)) fail("robot_radius", "a number >= 0 [m]");
  Footprint fp;
  if (footprint != "" && footprint != "[]" && !makeFootprintFromString(footprint, fp)) {
    fail("footprint", "a polygon \"[[x0, y0], [x1, y1], [x2, y2], ...]\", got \"" + footprint + "\"");
  }
}

Footprint CostmapStackConfig::unpaddedFootprint() const {
  Footprint fp;
  if (footprint != "" && footprint != "[]" && makeFootprintFromString(footprint, fp)) return fp;
  return makeFootprintFromRadius(robot_radius);
}

CostmapStack CostmapStack::fromParams(const ob::YamlParams& root, const std::string& node_name,
                                      const CostmapStackOptions& options) {
  const ob::YamlParams ros =
      root.requireChild(node_name).requireChild(node_name).requireChild("ros__parameters");
  const CostmapStackConfig config = CostmapStackConfig::fromParams(ros);
  CostmapStack stack(config, node_name);

  const bool default_plugins = !ros.has("plugins");
  const LayerFactory& factory = LayerFactory::instance();
  std::vector<std::string> types;
  for (const auto& name : config.plugins) {
    types.push_back(factory.typeOf(ros, name, default_plugins ? defaultPluginType(name) : ""));
  }
  const bool has_static = std::find(types.begin(), types.end(), kStaticLayerType) != types.end();
  if (options.ensure_static_layer && !has_static) {
    if (std::find(config.plugins.begin(), config.plugins.end(), "static_layer") != config.plugins.end()) {
      throw ob::UserError(ros.file() + ":" + std::to_string(ros.line("plugins")) + ": " +
                          ros.keyPath("plugins") +
                          ": a plugin named static_layer that is not a StaticLayer; cannot add the map");
    }
    // The section of an unlisted static_layer (as nav2_bringup's local costmap has) still applies.
    stack.addLayer("static_layer", std::make_unique<StaticLayer>(
                                       StaticLayerConfig::fromParams(ros.child("static_layer"), ros)));
  }
  for (std::size_t i = 0; i < config.plugins.size(); ++i) {
    stack.addLayer(config.plugins[i], factory.create(ros, config.plugins[i], types[i]));
  }
  checkCostmapKeys(ros, kNoEffectParams);
  return stack;
}

CostmapStack::CostmapStack(const CostmapStackConfig& config, std::string name)
    : name_(std::move(name)), config_(config) {
  config_.validate();
  layered_ = std::make_unique<LayeredCostmap>(config_.global_frame, config_.rolling_window,
                                              config_.track_unknown_space);
  // Nav2 truncates: a 10 m costmap at 0.05 m/cell has 200 cells.
  layered_->resizeMap(static_cast<unsigned int>(config_.width / config_.resolution),
                      static_cast<unsigned int>(config_.height / config_.resolution), config_.resolution,
                      config_.origin_x, config_.origin_y);
  setRobotFootprint(config_.unpaddedFootprint());
}

CostmapStack::CostmapStack(CostmapStack&&) noexcept = default;
CostmapStack& CostmapStack::operator=(CostmapStack&&) noexcept = default;
CostmapStack::~CostmapStack() = default;

Layer& CostmapStack::addLayer(const std::string& name, std::unique_ptr<Layer> layer) {
  if (findLayer(name) != nullptr)
    throw std::invalid_argument("CostmapStack: a layer named " + name + " exists");
  Layer& added = layered_->addPlugin(std::move(layer));
  added.initialize(layered_.get(), name);
  added.onFootprintChanged();
  return added;
}

void CostmapStack::checkFrame(const std::string& frame_id, const char* what) {
  if (frame_id.empty() || frame_id == config_.global_frame) return;
  if (warned_frames_.insert(frame_id).second) {
    spdlog::warn("costmap '{}': {} is in frame '{}', not the global frame '{}'; used as if it were", name_,
                 what, frame_id, config_.global_frame);
  }
}

template <class Deliver>
void CostmapStack::route(const std::string& topic, Deliver deliver) {
  const std::string t = normalizeTopic(topic);
  bool delivered = false;
  for (const auto& plugin : layered_->getPlugins()) {
    const auto topics = plugin->subscribedTopics();
    if (std::find(topics.begin(), topics.end(), t) == topics.end()) continue;
    deliver(*plugin, t);
    delivered = true;
  }
  if (!delivered && warned_topics_.insert(t).second) {
    spdlog::warn("costmap '{}': no layer subscribes to topic {}; message dropped", name_, t);
  }
}

void CostmapStack::addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                                const msgs::TransformStamped& laser_in_global) {
  checkFrame(laser_in_global.header.frame_id, "a laser transform");
  route(topic, [&](Layer& layer, const std::string& t) { layer.onLaserScan(t, scan, laser_in_global); });
}

void CostmapStack::addPointCloud(const std::string& topic,
                                 const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                                 const msgs::Point& sensor_origin_in_global) {
  checkFrame(cloud_in_global.header.frame_id, "a point cloud");
  route(topic, [&](Layer& layer, const std::string& t) {
    layer.onPointCloud(t, cloud_in_global, sensor_origin_in_global);
  });
}

void CostmapStack::addMap(const std::string& topic, const OccupancyGrid& map) {
  route(topic, [&](Layer& layer, const std::string& t) { layer.onMap(t, map); });
}

int CostmapStack::setMap(const OccupancyGrid& map) {
  int n = 0;
  for (const auto& plugin : layered_->getPlugins()) {
    if (auto* s = dynamic_cast<StaticLayer*>(plugin.get())) {
      s->onMap(s->mapTopic(), map);
      ++n;
    }
  }
  return n;
}

std::vector<std::string> CostmapStack::topics() const {
  std::set<std::string> all;
  for (const auto& plugin : layered_->getPlugins()) {
    for (const auto& t : plugin->subscribedTopics()) all.insert(t);
  }
  return {all.begin(), all.end()};
}

void CostmapStack::updateMap(const msgs::Pose2D& robot_in_global, msgs::Time now) {
  robot_pose_ = robot_in_global;
  layered_->updateMap(robot_in_global.x, robot_in_global.y, robot_in_global.theta, now);
}

msgs::Duration CostmapStack::updatePeriod() const {
  if (config_.update_frequency == 0.0) return msgs::Duration::max();
  return msgs::Duration::fromSeconds(1.0 / config_.update_frequency);
}

void CostmapStack::resetLayers() {
  Costmap2D* top = layered_->getCostmap();
  top->resetMap();
  for (const auto& plugin : layered_->getPlugins()) plugin->reset();
}

void CostmapStack::clearExceptRegion(double reset_distance) { clearRegion(reset_distance, true); }

void CostmapStack::clearAroundRobot(double reset_distance) { clearRegion(reset_distance, false); }

void CostmapStack::clearRegion(double reset_distance, bool invert) {
  for (const auto& plugin : layered_->getPlugins()) {
    if (!plugin->isClearable()) continue;
    auto* layer = dynamic_cast<CostmapLayer*>(plugin.get());
    if (layer == nullptr) continue;
    const double start_x = robot_pose_.x - reset_distance / 2, start_y = robot_pose_.y - reset_distance / 2;
    int sx = 0, sy = 0, ex = 0, ey = 0;
    layer->worldToMapEnforceBounds(start_x, start_y, sx, sy);
    layer->worldToMapEnforceBounds(start_x + reset_distance, start_y + reset_distance, ex, ey);
    layer->clearArea(sx, sy, ex, ey, invert);
    const double ox = layer->getOriginX(), oy = layer->getOriginY();
    layer->addExtraBounds(ox, oy, ox + layer->getSizeInMetersX(), oy + layer->getSizeInMetersY());
  }
}

void CostmapStack::setRobotFootprint(const Footprint& points) {
  unpadded_footprint_ = points;
  padded_footprint_ = points;
  padFootprint(padded_footprint_, config_.footprint_padding);
  layered_->setFootprint(padded_footprint_);
}

Footprint CostmapStack::getOrientedFootprint() const {
  return transformFootprint(robot_pose_.x, robot_pose_.y, robot_pose_.theta, padded_footprint_);
}

bool CostmapStack::setLayerEnabled(const std::string& name, bool enabled) {
  Layer* layer = findLayer(name);
  if (layer == nullptr) return false;
  layer->setEnabled(enabled);
  return true;
}

}  // namespace ob::costmap
