#include "report/artefacts.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace ob::report {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double number(const std::string& cell, const std::string& where, const std::string& column) {
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw UserError(where + ": " + column + ": expected a number, got \"" + cell + "\"");
}

//! Reads a CSV whose header must hold `columns` (in any order); calls `row` with their values.
template <class F>
void readCsv(const std::string& path, const std::vector<std::string>& columns, F row) {
  if (!fs::exists(path)) return;
  std::istringstream in(readFile(path));
  std::string line;
  if (!std::getline(in, line)) return;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto header = splitCsv(line);
  std::vector<std::size_t> index;
  for (const auto& c : columns) {
    const auto it = std::find(header.begin(), header.end(), c);
    if (it == header.end()) throw UserError(path + ":1: expected a column \"" + c + "\" in the header");
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  int line_no = 1;
  std::vector<double> values(columns.size());
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = splitCsv(line);
    const std::string where = path + ":" + std::to_string(line_no);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (index[i] >= cells.size()) throw UserError(where + ": " + columns[i] + ": missing value");
      values[i] = number(cells[index[i]], where, columns[i]);
    }
    row(values);
  }
}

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
  const fs::path png(png_path);
  const fs::path meta = fs::path(png).replace_extension(".json");
  if (!fs::exists(png) || !fs::exists(meta)) return std::nullopt;
  GeoImage g;
  g.png_path = png_path;
  try {
    const auto j = nlohmann::json::parse(readFile(meta.string()));
    g.origin_x = j.at("origin_x").get<double>();
    g.origin_y = j.at("origin_y").get<double>();
    g.resolution = j.at("resolution").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw UserError(meta.string() + ": malformed image geometry: " + e.what());
  }
  if (!(g.resolution > 0)) {
    throw UserError(meta.string() + ": resolution: expected a positive number [m/px], got " +
                    std::to_string(g.resolution));
  }
  return g;
}

std::map<int, WorldPoints> readTrajectory(const std::string& csv_path) {
  std::map<int, WorldPoints> out;
  readCsv(csv_path, {"x", "y", "goal_index"},
          [&](const std::vector<double>& v) { out[static_cast<int>(v[2])].emplace_back(v[0], v[1]); });
  return out;
}

std::map<int, WorldPoints> readPlans(const std::string& csv_path) {
  std::map<int, WorldPoints> out;
  readCsv(csv_path, {"goal_index", "x", "y"},
          [&](const std::vector<double>& v) { out[static_cast<int>(v[0])].emplace_back(v[1], v[2]); });
  return out;
}

std::map<std::string, std::string> flattenYamlSection(const std::string& yaml_path, const std::string& key) {
  std::map<std::string, std::string> out;
  if (!fs::exists(yaml_path)) return out;
  YAML::Node n;
  try {
    n = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw UserError(yaml_path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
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

}  // namespace ob::report
