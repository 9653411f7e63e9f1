#pragma once
// The simulator's part of a scenario file: its `world:`, `sensors:` and `localisation:` sections and the
// top-level `seed:`. Other top-level sections belong to the runner and are left alone.

#include <cstdint>
#include <string>

#include "common/yaml_params.hpp"
#include "sim/localisation.hpp"
#include "sim/sensor_config.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

struct SimScenario {
  WorldConfig world;
  SensorsConfig sensors;
  LocalisationConfig localisation;
  std::uint64_t seed = 1;  // the file's top-level `seed:` (default 1)
};

//! Reads `world:` (required), `sensors:` and `localisation:` (optional) and `seed:` from a scenario's root
//! mapping.
SimScenario readSimScenario(const YamlParams& root);
//! loadFile() + readSimScenario(). Throws UserError naming the file and line.
SimScenario loadSimScenario(const std::string& path);

}  // namespace ob::sim
