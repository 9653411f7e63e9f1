#include "runner/nav2_params.hpp"

#include <filesystem>

#include "common/error.hpp"
#include "common/nav2_plugins.hpp"
#include "common/yaml_document.hpp"
#include "pipeline/costmap/layer_factory.hpp"
#include "runner/scenario.hpp"

namespace ob::runner {
namespace fs = std::filesystem;

namespace {

YAML::Node loadParamsFile(const std::string& path, const std::string& where) {
  if (!fs::exists(path)) throw UserError(where + ": costmap: no such Nav2 params file " + path);
  if (!fs::is_regular_file(path))
    throw UserError(where + ": costmap: expected a Nav2 params file, got a folder or device: " + path);
  YAML::Node doc = loadYamlDocument(path);  // bounded: size, UTF-8 text, nodes, depth
  YamlParams::rejectDuplicateKeys(doc, path);
  return doc;
}

//! {a: {b: {c: value}}} for a path a.b.c.
YAML::Node nested(const std::vector<std::string>& path, const YAML::Node& value) {
  // reset() rebinds the handle: `out = m` would assign through it into `value`'s node, which is
  // the scenario's own (yaml-cpp handles share their node).
  YAML::Node out = value;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    YAML::Node m(YAML::NodeType::Map);
    m[*it] = out;
    out.reset(m);
  }
  return out;
}

//! planner_server's first planner id (`planner_plugins[0]`), Nav2's "GridBased" when unset.
std::string firstPlannerId(YAML::Node doc) {
  // The non-const operator[]: a missing key gives an empty node, not an invalid one (and
  // inserts nothing, since nothing is assigned).
  const YAML::Node ids = doc["planner_server"]["ros__parameters"]["planner_plugins"];
  if (ids && ids.IsSequence() && ids.size() > 0 && ids[0].IsScalar()) return ids[0].Scalar();
  return "GridBased";
}

}  // namespace

YamlParams Nav2Params::params() const { return YamlParams(doc, file, "", sources); }

std::vector<std::string> Nav2Params::pluginsOfType(const std::string& costmap_node,
                                                   const std::string& type) const {
  std::vector<std::string> out;
  YAML::Node d = doc;  // a handle: the non-const operator[] chains over missing keys, as above
  const YAML::Node ros = d[costmap_node][costmap_node]["ros__parameters"];
  if (!ros || !ros["plugins"] || !ros["plugins"].IsSequence()) return out;
  for (const auto& name : ros["plugins"]) {
    if (!name.IsScalar()) continue;
    const YAML::Node layer = ros[name.Scalar()];  // const: a missing layer section is just absent
    if (layer && layer["plugin"] && layer["plugin"].IsScalar() &&
        samePluginType(layer["plugin"].Scalar(), type))
      out.push_back(name.Scalar());
  }
  return out;
}

std::string Nav2Params::yaml() const {
  YAML::Emitter out;
  out << doc;
  return std::string(out.c_str()) + "\n";
}

Nav2Params composeNav2Params(const Scenario& scenario, const YamlParams& root, const YAML::Node& resolved,
                             const Variant& variant) {
  Nav2Params p;
  if (!root.has("costmap")) {
    throw UserError(root.fileOf("") +
                    ":1: costmap: missing key (expected the path of a Nav2 params file, "
                    "e.g. assets/params/orchard_nav2_params.yaml, or its content as a mapping)");
  }
  const YAML::Node costmap = resolved["costmap"];
  root.markUsed("costmap");
  if (costmap.IsScalar()) {
    p.file = scenario.resolvePath("costmap", costmap.Scalar());
    p.doc.reset(loadParamsFile(p.file, root.fileOf("costmap") + ":" + std::to_string(root.line("costmap"))));
  } else if (costmap.IsMap()) {
    p.file = root.fileOf("costmap");
    p.doc.reset(costmap);
  } else {
    root.fail("costmap", "the path of a Nav2 params file or a mapping of its content");
  }
  p.dir = fs::path(p.file).parent_path().string();
  if (!p.doc.IsMap()) throw UserError(p.file + ":1: expected a Nav2 params mapping at the top level");
  p.sources = std::make_shared<YamlParams::SourceMap>();
  (*p.sources)[""] = p.file;

  // Scenario overrides into the params document; their keys keep pointing at the scenario file.
  auto overlay = [&](const char* scenario_key, const std::vector<std::string>& target) {
    if (!root.has(scenario_key)) return;
    const YamlParams section = root.child(scenario_key);  // a mapping, or an error naming the key
    std::string prefix;
    for (const auto& t : target) prefix += (prefix.empty() ? "" : ".") + t;
    for (const auto& k : section.keys()) (*p.sources)[prefix + "." + k] = root.fileOf(section.keyPath(k));
    // A copy of the section's mapping (its values shared), so that what is changed below is ours.
    YAML::Node content(YAML::NodeType::Map);
    for (const auto& kv : section.node()) content[kv.first.as<std::string>()] = kv.second;
    if (std::string(scenario_key) == "pipeline" && section.has("model")) {
      // A model named in the scenario is relative to the scenario file that names it; the params
      // file's own paths stay relative to the params file.
      const std::string model = section.get<std::string>("model", "");
      if (!model.empty())
        content["model"] = YAML::Node(absolutePathNextTo(root.fileOf(section.keyPath("model")), model));
    }
    p.doc.reset(mergeYaml(p.doc, nested(target, content)));
  };
  overlay("pipeline", {"perception", "ros__parameters"});
  overlay("planner", {"planner_server", "ros__parameters", firstPlannerId(p.doc)});
  if (root.has("navigator")) {
    // The section's own keys are the project's (an error, with a hint); what lies below them is
    // Nav2's, checked by the navigator with Nav2's rule once merged (messages name this file).
    const YamlParams nav = root.child("navigator");
    nav.markUsed("controller_server");
    nav.markUsed("behavior_server");
    nav.rejectUnknownKeys();
    for (const auto& k : nav.keys()) {
      const YamlParams sub = nav.child(k);
      for (const auto& kk : sub.keys())
        (*p.sources)[k + ".ros__parameters." + kk] = root.fileOf(sub.keyPath(kk));
      p.doc.reset(mergeYaml(p.doc, nested({k, "ros__parameters"}, sub.node())));
    }
  }

  // The variant's switch: every TraversabilityLayer of both costmaps.
  int traversability_layers = 0;
  for (const char* node : {kLocalCostmap, kGlobalCostmap}) {
    std::vector<std::string> names = p.pluginsOfType(node, costmap::kTraversabilityLayerType);
    for (const auto& n : p.pluginsOfType(node, costmap::kTraversabilityLayerRosType)) names.push_back(n);
    for (const auto& name : names) {
      ++traversability_layers;
      YAML::Node patch(YAML::NodeType::Map);
      patch["enabled"] = variant.layer;
      if (variant.clearing_policy) patch["clearing_policy"] = records::toString(*variant.clearing_policy);
      p.doc.reset(mergeYaml(p.doc, nested({node, node, "ros__parameters", name}, patch)));
    }
  }
  if (traversability_layers == 0) {
    const int line = costmap.IsMap() ? root.line("costmap") : 1;
    throw UserError(p.file + ":" + std::to_string(line) + ": no " +
                    std::string(costmap::kTraversabilityLayerType) +
                    " in the plugins of local_costmap or global_costmap: the variants' layer switch would "
                    "compare nothing");
  }
  return p;
}

}  // namespace ob::runner
