#include "pipeline/costmap/layer_factory.hpp"

#include "common/nav2_plugins.hpp"
#include "pipeline/costmap/denoise_layer.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/obstacle_layer.hpp"
#include "pipeline/costmap/static_layer.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "pipeline/costmap/voxel_layer.hpp"

namespace ob::costmap {

LayerFactory& LayerFactory::instance() {
  static LayerFactory factory;
  return factory;
}

LayerFactory::LayerFactory() {
  registerType(kStaticLayerType, [](const ob::YamlParams& layer, const ob::YamlParams& costmap) {
    return std::make_unique<StaticLayer>(StaticLayerConfig::fromParams(layer, costmap));
  });
  registerType(kObstacleLayerType, [](const ob::YamlParams& layer, const ob::YamlParams&) {
    return std::make_unique<ObstacleLayer>(ObstacleLayerConfig::fromParams(layer));
  });
  registerType(kVoxelLayerType, [](const ob::YamlParams& layer, const ob::YamlParams&) {
    return std::make_unique<VoxelLayer>(VoxelLayerConfig::fromParams(layer));
  });
  registerType(kInflationLayerType, [](const ob::YamlParams& layer, const ob::YamlParams&) {
    return std::make_unique<InflationLayer>(InflationLayerConfig::fromParams(layer));
  });
  registerType(kDenoiseLayerType, [](const ob::YamlParams& layer, const ob::YamlParams&) {
    return std::make_unique<DenoiseLayer>(DenoiseLayerConfig::fromParams(layer));
  });
  for (const char* type : {kTraversabilityLayerType, kTraversabilityLayerRosType}) {
    registerType(type, [](const ob::YamlParams& layer, const ob::YamlParams&) {
      return std::make_unique<TraversabilityLayer>(TraversabilityLayerConfig::fromParams(layer));
    });
  }
}

void LayerFactory::registerType(const std::string& type, Maker maker) { makers_[type] = std::move(maker); }

std::vector<std::string> LayerFactory::types() const {
  std::vector<std::string> out;
  for (const auto& [type, maker] : makers_) out.push_back(type);
  return out;
}

std::string LayerFactory::typeOf(const ob::YamlParams& costmap, const std::string& plugin_name,
                                 const std::string& default_type) const {
  const ob::YamlParams section = costmap.child(plugin_name);
  if (!section.has("plugin") && !default_type.empty()) return default_type;
  if (!section.has("plugin")) {
    throw ob::UserError(costmap.file() + ":" + std::to_string(costmap.line(plugin_name)) + ": " +
                        section.keyPath("plugin") + ": missing key (expected the plugin type, one of: " +
                        [&] {
                          std::string list;
                          for (const auto& t : types()) list += (list.empty() ? "" : ", ") + t;
                          return list;
                        }() +
                        ")");
  }
  // Either spelling names the class (`pkg::Name`, and Humble's `pkg/Name` of planners).
  const std::string canonical = ob::canonicalPluginType(section.get<std::string>("plugin", ""));
  if (hasType(canonical)) return canonical;
  return section.getChoice("plugin", "", types());
}

std::unique_ptr<Layer> LayerFactory::create(const ob::YamlParams& costmap, const std::string& plugin_name,
                                            const std::string& default_type) const {
  const std::string type = typeOf(costmap, plugin_name, default_type);
  return makers_.at(type)(costmap.child(plugin_name), costmap);
}

}  // namespace ob::costmap
