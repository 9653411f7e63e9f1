#include "runner/scenario.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "common/error.hpp"
#include "common/text.hpp"
#include "common/yaml_document.hpp"

namespace ob::runner {
namespace fs = std::filesystem;

namespace {

// Top-level sections of a scenario file. Each section is validated by the module that owns it
// (sim for world/sensors/localisation, pipeline, costmap, planner, navigator) when the run is set up.
const std::vector<std::string> kTopLevelKeys = {
    "include", "name",    "description", "mode",  "seeds",    "world",  "sensors", "localisation", "pipeline",
    "costmap", "planner", "navigator",   "goals", "variants", "static", "limits",  "map"};

constexpr int kMaxIncludeDepth = 16;
// Files one scenario may load, includes of includes counted each time: each file is bounded
// (common/yaml_document), and this bounds how often a list of includes can repeat one.
constexpr int kMaxIncludedFiles = 64;

std::string joinPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

YAML::Node loadYamlFile(const std::string& file) {
  YAML::Node doc = loadYamlDocument(file);  // bounded: size, UTF-8 text, nodes, depth
  YamlParams::rejectDuplicateKeys(doc, file);
  return doc;
}

//! Loads `file` with its includes merged underneath it.
YAML::Node loadWithIncludes(const std::string& file, YamlParams::SourceMap& sources,
                            std::vector<std::string>& chain, int* loaded) {
  const std::string canonical = fs::weakly_canonical(fs::path(file)).string();
  for (const auto& c : chain) {
    if (c == canonical)
      throw UserError(file + ":1: include: include cycle (" + escapeForMessage(chain.front()) + " ... " +
                      escapeForMessage(file) + ")");
  }
  if (static_cast<int>(chain.size()) >= kMaxIncludeDepth) {
    throw UserError(file + ":1: include: includes nested deeper than " + std::to_string(kMaxIncludeDepth));
  }
  chain.push_back(canonical);
  if (++*loaded > kMaxIncludedFiles) {
    throw UserError(file + ":1: include: expected at most " + std::to_string(kMaxIncludedFiles) +
                    " files loaded for one scenario (includes counted each time), got more");
  }

  YAML::Node doc = loadYamlFile(file);
  if (!doc.IsMap()) {
    const int line = doc.IsNull() ? 1 : doc.Mark().line + 1;
    throw UserError(file + ":" + std::to_string(line) +
                    ": expected a YAML mapping (a scenario) at the top level");
  }

  YAML::Node merged(YAML::NodeType::Map);
  if (const YAML::Node inc = doc["include"]) {
    std::vector<std::string> files;
    if (inc.IsScalar()) {
      files.push_back(inc.Scalar());
    } else if (inc.IsSequence()) {
      for (const auto& e : inc) {
        if (!e.IsScalar()) {
          throw UserError(file + ":" + std::to_string(e.Mark().line + 1) + ": include: expected a file path");
        }
        files.push_back(e.Scalar());
      }
    } else {
      throw UserError(file + ":" + std::to_string(inc.Mark().line + 1) +
                      ": include: expected a file path or a list of them");
    }
    const fs::path dir = fs::path(file).parent_path();
    for (const auto& f : files) {
      requireText(f, file + ":" + std::to_string(inc.Mark().line + 1) + ": include");
      const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : dir / f;
      if (!fs::exists(p)) {
        throw UserError(file + ":" + std::to_string(inc.Mark().line + 1) + ": include: no such file " +
                        escapeForMessage(p.string()));
      }
      const YAML::Node base = loadWithIncludes(p.string(), sources, chain, loaded);
      merged = mergeYaml(merged, base);  // sources of `base` were recorded when it was loaded
    }
  }
  YAML::Node own(YAML::NodeType::Map);
  for (const auto& kv : doc) {
    if (kv.first.as<std::string>() != "include") own[kv.first.as<std::string>()] = kv.second;
  }
  merged = mergeYaml(merged, own, "", &sources, file);
  chain.pop_back();
  return merged;
}

std::vector<std::uint64_t> parseSeeds(const YamlParams& root) {
  if (!root.has("seeds")) return {0};
  const YAML::Node n = root.node()["seeds"];
  root.markUsed("seeds");
  if (n.IsScalar()) {
    const int count = root.getInRange<int>("seeds", 1, 1, 100000);
    std::vector<std::uint64_t> out;
    for (int i = 0; i < count; ++i) out.push_back(static_cast<std::uint64_t>(i));
    return out;
  }
  const auto list = root.getList<unsigned long long>("seeds", {});
  if (list.empty()) root.fail("seeds", "a seed count >= 1 or a non-empty list of seeds");
  std::set<unsigned long long> unique(list.begin(), list.end());
  if (unique.size() != list.size()) root.fail("seeds", "a list of distinct seeds");
  return std::vector<std::uint64_t>(list.begin(), list.end());
}

std::vector<Variant> parseVariants(const YamlParams& root) {
  std::vector<Variant> out;
  if (!root.has("variants")) {
    Variant off;
    off.name = "layer_off";
    off.layer = false;
    Variant on;
    on.name = "layer_on";
    on.layer = true;
    return {off, on};
  }
  std::set<std::string> names;
  for (const auto& v : root.childList("variants")) {
    Variant var;
    var.name = v.require<std::string>("name");
    if (var.name.empty() || var.name.find_first_of("/\\ \t") != std::string::npos) {
      v.fail("name", "a non-empty name without spaces or slashes");
    }
    if (!names.insert(var.name).second) v.fail("name", "a name not used by another variant");
    var.layer = v.get<bool>("layer", true);
    if (v.has("clearing_policy")) {
      var.clearing_policy = records::parseClearingPolicy(
          v.getChoice("clearing_policy", "clear", records::clearingPolicyNames()));
    }
    if (v.has("set")) {
      const YamlParams s = v.child("set");  // a mapping, or an error naming the key
      for (const auto& k : s.keys()) {
        const bool section = std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), k) != kTopLevelKeys.end();
        if (!section || k == "include" || k == "name" || k == "mode" || k == "seeds" || k == "variants") {
          s.fail(k,
                 "a scenario section to override (world, sensors, localisation, pipeline, costmap, planner, "
                 "navigator, "
                 "goals, static, limits, map, description); a variant cannot change name, mode, include, "
                 "seeds or variants");
        }
        s.markUsed(k);
      }
      var.set = s.node();
      var.set_file = v.fileOf("set");
    }
    v.rejectUnknownKeys();
    out.push_back(std::move(var));
  }
  if (out.empty()) root.fail("variants", "a non-empty list of variants");
  return out;
}

}  // namespace

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over, const std::string& path,
                     YamlParams::SourceMap* sources, const std::string& over_file) {
  if (!over.IsMap() || !base.IsMap()) {
    if (sources) {
      // Forget attributions below the replaced subtree, then attribute the subtree.
      for (auto it = sources->lower_bound(path); it != sources->end() && it->first.rfind(path, 0) == 0;) {
        const char next = it->first.size() > path.size() ? it->first[path.size()] : '\0';
        if (path.empty() || next == '\0' || next == '.' || next == '[') {
          it = sources->erase(it);
        } else {
          ++it;
        }
      }
      (*sources)[path] = over_file;
    }
    return over;  // shares the node, so its line marks stay for error messages
  }
  // A new mapping whose values share the inputs' nodes: neither input is modified.
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) out[kv.first.as<std::string>()] = kv.second;
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node existing = base[key];
    out[key] =
        mergeYaml(existing ? existing : YAML::Node(), kv.second, joinPath(path, key), sources, over_file);
  }
  return out;
}

std::string absolutePathNextTo(const std::string& file, const std::string& value) {
  const fs::path v(value);
  if (v.is_absolute()) return v.lexically_normal().string();
  return fs::absolute(fs::path(file).parent_path() / v).lexically_normal().string();
}

std::string hashHex(const std::string& text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Scenario Scenario::load(const std::string& path) {
  Scenario s;
  s.path_ = path;
  s.sources_ = std::make_shared<YamlParams::SourceMap>();
  std::vector<std::string> chain;
  int loaded = 0;
  s.doc_ = loadWithIncludes(path, *s.sources_, chain, &loaded);

  const YamlParams root = s.params();
  // The name and the path reach run folders and JSON records: both must be text.
  requireText(path, path + ": the scenario's path");
  if (!root.has("name")) requireText(fs::path(path).stem().string(), path + ": name (from the file name)");
  s.name_ = root.get<std::string>("name", fs::path(path).stem().string());
  s.mode_ = *records::parseRunMode(
      root.getChoice("mode", records::toString(Mode::kClosedLoop),
                     {records::toString(Mode::kClosedLoop), records::toString(Mode::kStatic)}));
  s.seeds_ = parseSeeds(root);
  s.variants_ = parseVariants(root);
  checkSections(root);
  if (!root.has("world")) {
    throw UserError(path +
                    ":1: world: missing key (expected the world description, see scenarios/README.md)");
  }
  return s;
}

const Variant& Scenario::variant(const std::string& name) const {
  for (const auto& v : variants_) {
    if (v.name == name) return v;
  }
  std::string list;
  for (const auto& v : variants_) list += (list.empty() ? "" : ", ") + v.name;
  throw UserError(path_ + ": variant \"" + name + "\" not found (scenario has: " + list + ")");
}

YamlParams Scenario::params() const { return YamlParams(doc_, path_, "", sources_); }

void Scenario::checkSections(const YamlParams& root) {
  for (const auto& k : root.keys()) {
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), k) != kTopLevelKeys.end()) continue;
    std::string list;
    for (const auto& t : kTopLevelKeys) list += (list.empty() ? "" : ", ") + t;
    throw UserError(root.fileOf(k) + ":" + std::to_string(root.line(k)) + ": " + k +
                    ": unknown scenario section (expected one of: " + list + ")");
  }
}

YAML::Node Scenario::resolve(std::uint64_t seed, const Variant& variant) const {
  const YAML::Node merged = variant.set.IsMap() ? mergeYaml(doc_, variant.set) : doc_;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : merged) {
    const std::string key = kv.first.as<std::string>();
    if (key != "variants" && key != "seeds") out[key] = kv.second;
  }
  YAML::Node seeds(YAML::NodeType::Sequence);
  seeds.push_back(seed);
  out["seeds"] = seeds;
  YAML::Node v(YAML::NodeType::Map);
  v["name"] = variant.name;
  v["layer"] = variant.layer;
  if (variant.clearing_policy) v["clearing_policy"] = records::toString(*variant.clearing_policy);
  YAML::Node variants(YAML::NodeType::Sequence);
  variants.push_back(v);
  out["variants"] = variants;
  return out;
}

YAML::Node Scenario::withAbsolutePaths(const YAML::Node& resolved, const Variant& variant) const {
  // Paths are relative to the file that set them; the resolved file lives elsewhere. New nodes
  // throughout: assigning into a node of `resolved` would change the scenario's own data (yaml-cpp
  // nodes share it), and the originals keep their line marks for error messages.
  const YamlParams p = paramsOf(resolved, variant);
  auto absolute = [&](const std::string& key_path, const YAML::Node& value) {
    return YAML::Node(absolutePathNextTo(p.fileOf(key_path), value.Scalar()));
  };
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : resolved) out[kv.first.as<std::string>()] = kv.second;
  if (resolved["costmap"] && resolved["costmap"].IsScalar())
    out["costmap"] = absolute("costmap", resolved["costmap"]);
  const YAML::Node pipeline = resolved["pipeline"];
  if (pipeline && pipeline.IsMap() && pipeline["model"] && pipeline["model"].IsScalar()) {
    YAML::Node copy(YAML::NodeType::Map);
    for (const auto& kv : pipeline) copy[kv.first.as<std::string>()] = kv.second;
    copy["model"] = absolute("pipeline.model", pipeline["model"]);
    out["pipeline"] = copy;
  }
  return out;
}

std::string Scenario::resolvedYaml(std::uint64_t seed, const Variant& variant) const {
  YAML::Emitter e;
  e << withAbsolutePaths(resolve(seed, variant), variant);
  return std::string(e.c_str()) + "\n";
}

YamlParams Scenario::paramsOf(const YAML::Node& resolved, const Variant& variant) const {
  if (!variant.set.IsMap()) return YamlParams(resolved, path_, "", sources_);
  auto sources = std::make_shared<YamlParams::SourceMap>(*sources_);
  mergeYaml(doc_, variant.set, "", sources.get(), variant.set_file);
  return YamlParams(resolved, path_, "", sources);
}

std::string Scenario::hash() const {
  YAML::Emitter e;
  e << doc_;
  std::string text = e.c_str();
  // The files the scenario names are part of what it means: a changed Nav2 params file or model
  // must not be mistaken for the same suite on --resume or merge.
  std::set<std::string> files;
  for (const auto& v : variants_) {
    const YAML::Node r = withAbsolutePaths(resolve(0, v), v);
    if (r["costmap"] && r["costmap"].IsScalar()) files.insert(r["costmap"].Scalar());
    if (r["pipeline"] && r["pipeline"].IsMap() && r["pipeline"]["model"] && r["pipeline"]["model"].IsScalar())
      files.insert(r["pipeline"]["model"].Scalar());
  }
  for (const auto& f : files) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) continue;  // reported when the run is set up
    std::ifstream in(f, std::ios::binary);
    text += "\n--- " + fs::path(f).filename().string() + "\n";
    text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return hashHex(text);
}

std::string Scenario::resolvePath(const std::string& key_path, const std::string& value) const {
  const fs::path p(value);
  if (p.is_absolute()) return value;
  const std::string file = params().fileOf(key_path);
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

void Scenario::setSeedCount(int count) {
  seeds_.clear();
  for (int i = 0; i < count; ++i) seeds_.push_back(static_cast<std::uint64_t>(i));
}

}  // namespace ob::runner
