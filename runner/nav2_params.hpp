#pragma once
// The Nav2 params document of one run, composed in one place: the scenario's `costmap:` file
// (or inline mapping), the scenario's `pipeline:`, `planner:` and `navigator:` sections laid over
// it, and the variant's switch of every TraversabilityLayer. Everything downstream reads this
// document through YamlParams (file:line messages), never by walking raw YAML again.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"

namespace ob::runner {

class Scenario;
struct Variant;

//! The node names of the two costmaps in a Nav2 params file (Costmap2DROS instances).
inline constexpr const char* kLocalCostmap = "local_costmap";
inline constexpr const char* kGlobalCostmap = "global_costmap";

struct Nav2Params {
  YAML::Node doc;    //!< the document the run uses (written as nav2_params.yaml)
  std::string file;  //!< where it came from (the scenario file when the scenario holds it inline)
  std::string dir;   //!< relative paths inside it (maps, models) resolve against this
  //! Which file each overridden key came from (the scenario's overrides keep pointing at it).
  std::shared_ptr<YamlParams::SourceMap> sources;

  //! The document with file/line attribution for messages.
  YamlParams params() const;
  //! The plugin names of costmap `costmap_node` whose `plugin:` is `type`, in plugin order.
  std::vector<std::string> pluginsOfType(const std::string& costmap_node, const std::string& type) const;
  //! The document as YAML text, as nav2_params.yaml holds it.
  std::string yaml() const;
};

//! Composes the document of one run from its resolved scenario (`root`: its parameters, `resolved`:
//! the same document as YAML). Throws UserError naming file, line and key: a missing or unreadable
//! params file, overrides that are not mappings, no TraversabilityLayer to switch.
Nav2Params composeNav2Params(const Scenario& scenario, const YamlParams& root, const YAML::Node& resolved,
                             const Variant& variant);

}  // namespace ob::runner
