#include "report/artefacts.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/yaml_document.hpp"
#include "records/run_folder.hpp"

namespace ob::report {
namespace fs = std::filesystem;

namespace {

void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (n.IsSequence()) {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    out[prefix] = e.c_str();
  } else if (n.IsScalar()) {
    out[prefix] = n.Scalar();
  } else {
    out[prefix] = "null";
  }
}

}  // namespace

std::optional<GeoImage> readGeoImage(const std::string& png_path) {
  const std::string meta = records::geometryPathOf(png_path);
  if (!fs::exists(png_path) || !fs::exists(meta)) return std::nullopt;
  const records::GridGeometry geometry = records::parseGeometryJson(readFile(meta), meta);
  GeoImage g;
  g.png_path = png_path;
  g.origin_x = geometry.origin_x;
  g.origin_y = geometry.origin_y;
  g.resolution = geometry.resolution;
  return g;
}

std::map<std::string, std::string> flattenYamlSection(const std::string& yaml_path, const std::string& key) {
  std::map<std::string, std::string> out;
  if (!fs::exists(yaml_path)) return out;
  YAML::Node n = loadYamlDocument(yaml_path);
  std::istringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!n.IsMap()) return out;
    const YAML::Node child = static_cast<const YAML::Node&>(n)[part];  // const: never inserts
    if (!child) return out;
    n.reset(child);  // operator= would assign into the document instead of moving the handle
  }
  flatten(n, "", out);
  return out;
}

SegmenterInfo readSegmenterInfo(const std::string& perception_json_path) {
  SegmenterInfo info;
  std::ifstream in(perception_json_path, std::ios::binary);
  if (!in) return info;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw nlohmann::json::type_error::create(302, "not an object", &j);
    const auto text = [&](const char* key) {
      return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
    };
    info.name = text("segmenter");
    info.identity = text("segmenter_identity");
    if (j.contains("external") && j["external"].is_object()) {
      const nlohmann::json& x = j["external"];
      info.external =
          SegmenterInfo::External{x.at("latency_s").get<double>(), x.at("wall_mean_ms").get<double>(),
                                  x.at("wall_max_ms").get<double>(), x.at("frames").get<std::uint64_t>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw UserError(perception_json_path + ": expected a JSON object with a \"segmenter\" name: " + e.what());
  }
  return info;
}

}  // namespace ob::report
