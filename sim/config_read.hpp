#pragma once
// Readers for the value shapes scenario files use beyond YamlParams' scalars and lists: points,
// polygons, colour ranges, positive numbers. Every failure has YamlParams' one-line form
// `FILE:LINE: KEY: expected WHAT, got VALUE`.

#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! A number > 0 (or its fallback when absent; `required` makes absence an error).
double readPositive(const YamlParams& p, const std::string& key, double fallback, bool required = false);
//! A number >= 0.
double readNonNegative(const YamlParams& p, const std::string& key, double fallback);
//! `[x, y]`.
Vec2 readVec2(const YamlParams& p, const std::string& key, Vec2 fallback, bool required = false);
//! `[[x, y], [x, y], ...]` with at least 3 points; a bad element is reported at its own line.
std::vector<Vec2> readPolygon(const YamlParams& p, const std::string& key);
//! `{min: [r, g, b], max: [r, g, b]}`, channels in [0, 255], min <= max.
ColourRange readColour(const YamlParams& p, const std::string& key, const ColourRange& fallback);

}  // namespace ob::sim
