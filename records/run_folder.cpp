#include "records/run_folder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"

namespace ob::records {
namespace fs = std::filesystem;

std::string runId(const std::string& scenario, std::uint64_t seed, const std::string& variant) {
  return scenario + "/seed_" + std::to_string(seed) + "/" + variant;
}

std::string geometryPathOf(const std::string& png_path) {
  return fs::path(png_path).replace_extension(".json").string();
}

std::string geometryJson(const GridGeometry& g) {
  nlohmann::ordered_json j;
  j["origin_x"] = g.origin_x;
  j["origin_y"] = g.origin_y;
  j["resolution"] = g.resolution;
  j["width"] = g.width;
  j["height"] = g.height;
  j["frame_id"] = g.frame_id;
  return dumpJson(j, 2) + "\n";
}

GridGeometry parseGeometryJson(const std::string& text, const std::string& where) {
  GridGeometry g;
  try {
    const auto j = nlohmann::json::parse(text);
    g.origin_x = j.at("origin_x").get<double>();
    g.origin_y = j.at("origin_y").get<double>();
    g.resolution = j.at("resolution").get<double>();
    if (j.contains("width")) g.width = j.at("width").get<unsigned>();
    if (j.contains("height")) g.height = j.at("height").get<unsigned>();
    if (j.contains("frame_id")) g.frame_id = j.at("frame_id").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw UserError(where + ": malformed image geometry: " + e.what());
  }
  if (!(g.resolution > 0)) {
    throw UserError(where + ": resolution: expected a positive number [m/px], got " +
                    std::to_string(g.resolution));
  }
  return g;
}

std::string momentPngPath(const std::string& which, double t) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/%s_t%04ld.png", run_file::kMoments, which.c_str(), std::lround(t));
  return name;
}

std::string momentsJson(const MomentIndex& m) {
  nlohmann::ordered_json j;
  j["period_s"] = m.period;
  j["times_s"] = m.times;
  j["first_vegetation_s"] = m.first_vegetation ? nlohmann::ordered_json(*m.first_vegetation) : nullptr;
  return j.dump(2) + "\n";
}

MomentIndex parseMomentsJson(const std::string& text, const std::string& where) {
  MomentIndex m;
  try {
    const auto j = nlohmann::json::parse(text);
    m.period = j.at("period_s").get<double>();
    m.times = j.at("times_s").get<std::vector<double>>();
    if (!j.at("first_vegetation_s").is_null()) m.first_vegetation = j.at("first_vegetation_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw UserError(where + ": malformed moments index: " + e.what());
  }
  return m;
}

std::string csvRow(std::initializer_list<double> values) {
  std::ostringstream ss;
  ss.precision(9);
  bool first = true;
  for (double x : values) {
    ss << (first ? "" : ",") << x;
    first = false;
  }
  ss << "\n";
  return ss.str();
}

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

//! Reads a CSV whose header holds `columns` (in any order) and calls `row` with their values per
//! line. A missing file reads as nothing; a missing column or a cell that is not a number is a
//! UserError naming file and line.
void readCsvColumns(const std::string& path, const std::vector<std::string>& columns,
                    const std::function<void(const std::vector<double>&)>& row) {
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

}  // namespace

std::map<int, Points> readTrajectory(const std::string& csv_path) {
  std::map<int, Points> out;
  readCsvColumns(csv_path, {"x", "y", "goal_index"},
                 [&](const std::vector<double>& v) { out[static_cast<int>(v[2])].emplace_back(v[0], v[1]); });
  return out;
}

Points readLocalisationError(const std::string& csv_path) {
  Points out;
  if (!fs::exists(csv_path)) return out;
  std::istringstream in(readFile(csv_path));
  std::string header;
  std::getline(in, header);
  if (header.find("loc_error") == std::string::npos) return out;
  readCsvColumns(csv_path, {"t", "loc_error"},
                 [&](const std::vector<double>& v) { out.emplace_back(v[0], v[1]); });
  return out;
}

std::map<int, Points> readPlans(const std::string& csv_path) {
  std::map<int, Points> out;
  readCsvColumns(csv_path, {"goal_index", "x", "y"},
                 [&](const std::vector<double>& v) { out[static_cast<int>(v[0])].emplace_back(v[1], v[2]); });
  return out;
}

}  // namespace ob::records
