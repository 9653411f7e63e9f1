#include "pipeline/costmap/layer.hpp"

#include "pipeline/costmap/layered_costmap.hpp"

namespace ob::costmap {

void Layer::initialize(LayeredCostmap* parent, const std::string& name) {
  layered_costmap_ = parent;
  name_ = name;
  onInitialize();
}

void Layer::setEnabled(bool enabled) {
  // Nav2's layers mark themselves not current when re-enabled: their data is stale.
  if (enabled && !enabled_) current_ = false;
  enabled_ = enabled;
}

const Footprint& Layer::getFootprint() const { return layered_costmap_->getFootprint(); }

msgs::Time Layer::now() const { return layered_costmap_->now(); }

std::string normalizeTopic(const std::string& topic) {
  std::size_t b = 0;
  while (b < topic.size() && topic[b] == '/') ++b;
  return topic.substr(b);
}

}  // namespace ob::costmap
