#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::costmap {

//! Plugin type names, as Nav2 spells them in `plugin:`.
inline constexpr const char* kStaticLayerType = "nav2_costmap_2d::StaticLayer";
inline constexpr const char* kObstacleLayerType = "nav2_costmap_2d::ObstacleLayer";
inline constexpr const char* kVoxelLayerType = "nav2_costmap_2d::VoxelLayer";
inline constexpr const char* kInflationLayerType = "nav2_costmap_2d::InflationLayer";
inline constexpr const char* kTraversabilityLayerType = "orchard_bench::TraversabilityLayer";
//! The name a ROS 2 port of the layer would export (docs/costmap.md): the same layer here.
inline constexpr const char* kTraversabilityLayerRosType = "orchard_costmap_plugins::TraversabilityLayer";

//! Creates layers by plugin type name — the ROS-free stand-in for pluginlib.
class LayerFactory {
 public:
  //! Builds a layer from its section (`layer`) and the costmap's ros__parameters (`costmap`,
  //! for the few layer settings Nav2 keeps at the costmap level).
  using Maker =
      std::function<std::unique_ptr<Layer>(const ob::YamlParams& layer, const ob::YamlParams& costmap)>;

  //! The factory with every layer of this library registered.
  static LayerFactory& instance();

  //! Registers (or replaces) a type, e.g. a project-specific layer.
  void registerType(const std::string& type, Maker maker);
  bool hasType(const std::string& type) const { return makers_.count(type) > 0; }
  //! Registered type names, sorted.
  std::vector<std::string> types() const;

  //! Reads `<plugin_name>.plugin` from the costmap's parameters and builds that layer. An unknown
  //! type, or an absent one without `default_type`, is a UserError naming file, line and key.
  std::unique_ptr<Layer> create(const ob::YamlParams& costmap, const std::string& plugin_name,
                                const std::string& default_type = "") const;
  //! The type name of plugin `plugin_name` (validated as in create()).
  std::string typeOf(const ob::YamlParams& costmap, const std::string& plugin_name,
                     const std::string& default_type = "") const;

 private:
  LayerFactory();
  std::map<std::string, Maker> makers_;
};

}  // namespace ob::costmap
