#include "pipeline/perception/pcd_io.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace ob::perception {
namespace {

void appendFloat(std::string& out, float v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  // 9 significant digits round-trip a float exactly.
  const int n = std::snprintf(buf, sizeof(buf), "%.9g", static_cast<double>(v));
  out.append(buf, static_cast<std::size_t>(n));
}

}  // namespace

std::string encodePcd(const msgs::PointCloud& cloud, PcdFormat format) {
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         << "WIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\n"
         << "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.points.size() << "\n"
         << "DATA " << (format == PcdFormat::kAscii ? "ascii" : "binary") << "\n";
  std::string out = header.str();
  if (format == PcdFormat::kAscii) {
    out.reserve(out.size() + cloud.points.size() * 30);
    for (const auto& p : cloud.points) {
      appendFloat(out, p.x);
      out += ' ';
      appendFloat(out, p.y);
      out += ' ';
      appendFloat(out, p.z);
      out += '\n';
    }
  } else {
    static_assert(sizeof(msgs::Point32) == 12, "Point32 must be three packed floats");
    const std::size_t offset = out.size();
    out.resize(offset + cloud.points.size() * sizeof(msgs::Point32));
    if (!cloud.points.empty())
      std::memcpy(&out[offset], cloud.points.data(), cloud.points.size() * sizeof(msgs::Point32));
  }
  return out;
}

void writePcd(const std::string& path, const msgs::PointCloud& cloud, PcdFormat format) {
  writeFileAtomic(path, encodePcd(cloud, format));
}

msgs::PointCloud readPcd(const std::string& path) { return decodePcd(readFile(path), path); }

msgs::PointCloud decodePcd(const std::string& content, const std::string& file_name) {
  auto fail = [&](int line, const std::string& what) -> void {
    throw UserError(file_name + ":" + std::to_string(line) + ": " + what);
  };
  std::size_t pos = 0;
  int line_no = 0;
  std::vector<std::string> fields, sizes, types;
  std::uint32_t width = 0, height = 1;
  std::size_t points = 0;
  std::string data;
  while (data.empty()) {
    if (pos >= content.size()) fail(line_no, "expected a DATA line before the end of the header");
    const std::size_t eol = content.find('\n', pos);
    const std::string line = content.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? content.size() : eol + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    std::vector<std::string> values;
    for (std::string v; ls >> v;) values.push_back(v);
    try {
      if (key == "FIELDS") fields = values;
      if (key == "SIZE") sizes = values;
      if (key == "TYPE") types = values;
      if (key == "WIDTH") width = static_cast<std::uint32_t>(std::stoul(values.at(0)));
      if (key == "HEIGHT") height = static_cast<std::uint32_t>(std::stoul(values.at(0)));
      if (key == "POINTS") points = std::stoul(values.at(0));
      if (key == "DATA") data = values.at(0);
    } catch (const std::exception&) {
      fail(line_no, key + ": expected a number, got '" + line + "'");
    }
  }
  if (data != "ascii" && data != "binary") fail(line_no, "DATA: expected ascii or binary, got " + data);
  if (fields.size() != sizes.size() || fields.size() != types.size() || fields.empty())
    fail(line_no, "expected FIELDS, SIZE and TYPE of the same length");
  int ix = -1, iy = -1, iz = -1;
  std::size_t stride = 0;
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    offsets.push_back(stride);
    stride += std::stoul(sizes[i]);
    const bool is_float = types[i] == "F" && sizes[i] == "4";
    if (fields[i] == "x" && is_float) ix = static_cast<int>(i);
    if (fields[i] == "y" && is_float) iy = static_cast<int>(i);
    if (fields[i] == "z" && is_float) iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) fail(line_no, "expected float32 fields x, y and z");
  if (static_cast<std::size_t>(width) * height != points)
    fail(line_no, "expected POINTS = WIDTH x HEIGHT, got " + std::to_string(points));

  msgs::PointCloud cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.points.resize(points);
  if (data == "binary") {
    if (content.size() - pos < points * stride)
      fail(line_no, "expected " + std::to_string(points * stride) + " bytes of binary data, got " +
                        std::to_string(content.size() - pos));
    for (std::size_t k = 0; k < points; ++k) {
      const char* rec = content.data() + pos + k * stride;
      std::memcpy(&cloud.points[k].x, rec + offsets[ix], 4);
      std::memcpy(&cloud.points[k].y, rec + offsets[iy], 4);
      std::memcpy(&cloud.points[k].z, rec + offsets[iz], 4);
    }
  } else {
    std::istringstream in(content.substr(pos));
    for (std::size_t k = 0; k < points; ++k) {
      std::string row;
      if (!std::getline(in, row))
        fail(line_no + static_cast<int>(k) + 1, "expected " + std::to_string(points) + " points");
      std::istringstream rs(row);
      std::vector<float> v(fields.size());
      for (std::size_t i = 0; i < fields.size(); ++i) {
        std::string tok;
        rs >> tok;
        if (tok == "nan" || tok == "NaN") {
          v[i] = std::numeric_limits<float>::quiet_NaN();
        } else {
          try {
            v[i] = std::stof(tok);
          } catch (const std::exception&) {
            fail(line_no + static_cast<int>(k) + 1,
                 "expected " + std::to_string(fields.size()) + " numbers, got '" + row + "'");
          }
        }
      }
      cloud.points[k] = {v[ix], v[iy], v[iz]};
    }
  }
  cloud.is_dense = true;
  for (const auto& p : cloud.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) cloud.is_dense = false;
  return cloud;
}

}  // namespace ob::perception
