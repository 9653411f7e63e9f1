#include "sim/scenario_sections.hpp"

namespace ob::sim {

SimScenario readSimScenario(const YamlParams& root) {
  SimScenario s;
  s.world = parseWorldConfig(root.requireChild("world"));
  s.sensors = parseSensorsConfig(root.child("sensors"));
  s.localisation = LocalisationConfig::fromParams(root.child("localisation"));
  s.seed = root.get<unsigned long long>("seed", 1ULL);
  return s;
}

SimScenario loadSimScenario(const std::string& path) { return readSimScenario(YamlParams::loadFile(path)); }

}  // namespace ob::sim
