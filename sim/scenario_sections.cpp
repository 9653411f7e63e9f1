#include "sim/scenario_sections.hpp"

#include "sim/world_budget.hpp"

namespace ob::sim {

SimScenario readSimScenario(const YamlParams& root) {
  SimScenario s;
  const YamlParams world = root.requireChild("world");
  s.world = parseWorldConfig(world);
  checkWorldBudget(s.world, world);  // before any run builds it: 1000 rows x 400 trees is ~20 GiB
  s.sensors = parseSensorsConfig(root.child("sensors"));
  s.localisation = LocalisationConfig::fromParams(root.child("localisation"));
  s.seed = root.get<unsigned long long>("seed", 1ULL);
  return s;
}

SimScenario loadSimScenario(const std::string& path) { return readSimScenario(YamlParams::loadFile(path)); }

}  // namespace ob::sim
