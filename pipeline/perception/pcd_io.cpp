#include "pipeline/perception/pcd_io.hpp"

#include <lzf.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace ob::perception {
namespace {

static_assert(sizeof(msgs::Point32) == 12, "Point32 must be three packed floats");

void appendFloat(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  // 9 significant digits round-trip a float exactly.
  const int n = std::snprintf(buf, sizeof(buf), "%.9g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

//! One field as the writer lays it out: `size` bytes of TYPE `type` per point, copied from
//! `value(k)`'s bytes.
struct OutField {
  const char* name;
  char type;  // 'F' float, 'U' unsigned
  std::size_t size;
  const void* base;  // the channel's first value; point k's is base + k * size
};

std::vector<OutField> outFields(const PcdCloud& pcd) {
  const msgs::PointCloud& c = pcd.cloud;
  const std::size_t n = c.points.size();
  if (!c.channelsConsistent() || (!pcd.label.empty() && pcd.label.size() != n))
    throw std::invalid_argument("encodePcd: a channel does not have one value per point");
  const auto* p = reinterpret_cast<const char*>(c.points.data());
  // x, y, z live interleaved in `points`: they are copied with a 12-byte stride below.
  std::vector<OutField> f = {{"x", 'F', 4, p}, {"y", 'F', 4, p + 4}, {"z", 'F', 4, p + 8}};
  if (c.hasIntensity()) f.push_back({"intensity", 'F', 4, c.intensity.data()});
  if (c.hasRing()) f.push_back({"ring", 'U', 2, c.ring.data()});
  if (c.hasTime()) f.push_back({"time", 'F', 4, c.time.data()});
  if (!pcd.label.empty()) f.push_back({"label", 'U', 4, pcd.label.data()});
  return f;
}

//! Point k's bytes of field i.
const char* fieldBytes(const std::vector<OutField>& f, std::size_t i, std::size_t k) {
  const std::size_t stride = i < 3 ? sizeof(msgs::Point32) : f[i].size;
  return static_cast<const char*>(f[i].base) + k * stride;
}

}  // namespace

const char* toString(PcdFormat format) {
  switch (format) {
    case PcdFormat::kAscii:
      return "ascii";
    case PcdFormat::kBinary:
      return "binary";
    case PcdFormat::kBinaryCompressed:
      return "binary_compressed";
  }
  return "?";
}

PcdFormat pcdFormatFromString(const std::string& text, const std::string& what) {
  for (const auto f : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed})
    if (text == toString(f)) return f;
  throw UserError(what + ": expected ascii, binary or binary_compressed, got \"" + text + "\"");
}

std::string encodePcd(const PcdCloud& pcd, PcdFormat format) {
  const msgs::PointCloud& cloud = pcd.cloud;
  const std::vector<OutField> fields = outFields(pcd);
  const std::size_t n = cloud.points.size();
  std::size_t point_size = 0;
  for (const auto& f : fields) point_size += f.size;

  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  for (const auto& f : fields) out += std::string(" ") + f.name;
  out += "\nSIZE";
  for (const auto& f : fields) out += " " + std::to_string(f.size);
  out += "\nTYPE";
  for (const auto& f : fields) out += std::string(" ") + f.type;
  out += "\nCOUNT";
  for (std::size_t i = 0; i < fields.size(); ++i) out += " 1";
  out +=
      "\nWIDTH " + std::to_string(cloud.width) + "\nHEIGHT " + std::to_string(cloud.height) + "\nVIEWPOINT";
  // As floats, which is what PCL keeps (sensor_origin_ is an Eigen::Vector4f).
  const msgs::Pose& v = pcd.viewpoint;
  for (const double x : {v.position.x, v.position.y, v.position.z, v.orientation.w, v.orientation.x,
                         v.orientation.y, v.orientation.z}) {
    out += ' ';
    appendFloat(out, static_cast<double>(static_cast<float>(x)));
  }
  out += "\nPOINTS " + std::to_string(n) + "\nDATA " + toString(format) + "\n";

  if (format == PcdFormat::kAscii) {
    out.reserve(out.size() + n * 12 * fields.size());
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) out += ' ';
        const char* b = fieldBytes(fields, i, k);
        if (fields[i].type == 'F') {
          float x;
          std::memcpy(&x, b, 4);
          appendFloat(out, x);
        } else if (fields[i].size == 2) {
          std::uint16_t x;
          std::memcpy(&x, b, 2);
          out += std::to_string(x);
        } else {
          std::uint32_t x;
          std::memcpy(&x, b, 4);
          out += std::to_string(x);
        }
      }
      out += '\n';
    }
    return out;
  }

  std::string data(n * point_size, '\0');
  if (format == PcdFormat::kBinary) {
    std::size_t offset = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      for (std::size_t k = 0; k < n; ++k)
        std::memcpy(&data[k * point_size + offset], fieldBytes(fields, i, k), fields[i].size);
      offset += fields[i].size;
    }
    return out + data;
  }
  // binary_compressed: one plane per field, in FIELDS order (PCL's writeBinaryCompressed).
  std::size_t plane = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    for (std::size_t k = 0; k < n; ++k)
      std::memcpy(&data[plane + k * fields[i].size], fieldBytes(fields, i, k), fields[i].size);
    plane += n * fields[i].size;
  }
  if (data.size() > kMaxPcdDataBytes)
    throw std::invalid_argument("encodePcd: " + std::to_string(data.size()) +
                                " bytes exceed kMaxPcdDataBytes");
  const auto data_size = static_cast<std::uint32_t>(data.size());
  std::uint32_t compressed_size = 0;
  // LZF never grows its input by more than 1 byte in 32 (+ 1); an empty cloud is two zero sizes.
  std::string compressed(data.size() + data.size() / 16 + 64, '\0');
  if (data_size > 0) {
    compressed_size =
        lzf_compress(data.data(), data_size, compressed.data(), static_cast<unsigned int>(compressed.size()));
    if (compressed_size == 0) throw std::logic_error("encodePcd: lzf_compress failed");
  }
  char sizes[8];
  std::memcpy(sizes, &compressed_size, 4);
  std::memcpy(sizes + 4, &data_size, 4);
  out.append(sizes, 8);
  out.append(compressed.data(), compressed_size);
  return out;
}

std::string encodePcd(const msgs::PointCloud& cloud, PcdFormat format) {
  PcdCloud pcd;
  pcd.cloud.header = cloud.header;
  pcd.cloud.width = cloud.width;
  pcd.cloud.height = cloud.height;
  pcd.cloud.points = cloud.points;
  return encodePcd(pcd, format);
}

void writePcd(const std::string& path, const PcdCloud& pcd, PcdFormat format) {
  writeFileAtomic(path, encodePcd(pcd, format));
}

void writePcd(const std::string& path, const msgs::PointCloud& cloud, PcdFormat format) {
  writeFileAtomic(path, encodePcd(cloud, format));
}

PcdCloud readPcdCloud(const std::string& path) { return decodePcdCloud(readFile(path), path); }
msgs::PointCloud readPcd(const std::string& path) { return readPcdCloud(path).cloud; }
msgs::PointCloud decodePcd(const std::string& content, const std::string& file_name) {
  return decodePcdCloud(content, file_name).cloud;
}

PcdCloud decodePcdCloud(const std::string& content, const std::string& file_name) {
  auto fail = [&](int line, const std::string& what) -> void {
    throw UserError(file_name + ":" + std::to_string(line) + ": " + what);
  };
  std::size_t pos = 0;
  int line_no = 0;
  std::vector<std::string> fields, sizes, types, counts;
  std::uint64_t width = 0, height = 0, points = 0;
  bool have_points = false;
  std::string data;
  PcdCloud out;
  out.has_viewpoint = false;
  const auto number = [&](const std::string& key, const std::vector<std::string>& values) -> std::uint64_t {
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
      v = std::stoull(values.at(0), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (values.size() != 1 || used != values[0].size() || values[0][0] == '-')
      fail(line_no, key + ": expected one unsigned number, got '" + (values.empty() ? "" : values[0]) + "'");
    return v;
  };
  while (data.empty()) {
    if (pos >= content.size()) fail(line_no, "DATA: expected a DATA line before the end of the header");
    const std::size_t eol = content.find('\n', pos);
    std::string line = content.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? content.size() : eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key.empty() || key[0] == '#') continue;
    std::vector<std::string> values;
    for (std::string v; ls >> v;) values.push_back(v);
    if (key == "FIELDS" || key == "COLUMNS") fields = values;
    if (key == "SIZE") sizes = values;
    if (key == "TYPE") types = values;
    if (key == "COUNT") counts = values;
    if (key == "WIDTH") width = number(key, values);
    if (key == "HEIGHT") height = number(key, values);
    if (key == "POINTS") {
      points = number(key, values);
      have_points = true;
    }
    if (key == "VIEWPOINT") {
      double v[7];
      for (int i = 0; i < 7; ++i) {
        try {
          v[i] = std::stod(values.at(static_cast<std::size_t>(i)));
        } catch (const std::exception&) {
          fail(line_no, "VIEWPOINT: expected 7 numbers (tx ty tz qw qx qy qz), got '" + line + "'");
        }
      }
      out.viewpoint.position = {v[0], v[1], v[2]};
      out.viewpoint.orientation = {v[4], v[5], v[6], v[3]};
      out.has_viewpoint = true;
    }
    if (key == "DATA") {
      if (values.size() != 1)
        fail(line_no, "DATA: expected ascii, binary or binary_compressed, got '" + line + "'");
      data = values[0];
    }
  }
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    fail(line_no, "DATA: expected ascii, binary or binary_compressed, got " + data);
  if (counts.empty()) counts.assign(fields.size(), "1");
  if (fields.empty() || fields.size() != sizes.size() || fields.size() != types.size() ||
      fields.size() != counts.size())
    fail(line_no, "FIELDS: expected FIELDS, SIZE, TYPE (and COUNT) of the same length");
  // PCL: no WIDTH and HEIGHT = an unorganised cloud of POINTS points.
  if (!have_points) points = width * (height == 0 ? 1 : height);
  if (width == 0 && height == 0) width = points;
  if (height == 0) height = 1;
  if (width * height != points)
    fail(line_no, "POINTS: expected WIDTH x HEIGHT = " + std::to_string(width * height) + ", got " +
                      std::to_string(points));

  struct InField {
    char type;
    std::size_t size, count, offset;
  };
  std::vector<InField> in;
  std::uint64_t point_size = 0;
  int ix = -1, iy = -1, iz = -1, ii = -1, ir = -1, it = -1, il = -1;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    InField f{types[i].size() == 1 ? types[i][0] : '?', 0, 0, point_size};
    try {
      f.size = std::stoul(sizes[i]);
      f.count = std::stoul(counts[i]);
    } catch (const std::exception&) {
      fail(line_no, "SIZE: expected numbers for field " + fields[i] + ", got " + sizes[i] + " " + counts[i]);
    }
    const bool ok_type =
        (f.type == 'F' && (f.size == 4 || f.size == 8)) ||
        ((f.type == 'U' || f.type == 'I') && (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
    if (!ok_type || f.count == 0 || f.count > 1'000'000)
      fail(line_no, "TYPE: expected F 4/8 or U/I 1/2/4/8 with a COUNT >= 1 for field " + fields[i] +
                        ", got " + types[i] + " " + sizes[i] + " x " + counts[i]);
    point_size += f.size * f.count;
    in.push_back(f);
    const int idx = static_cast<int>(i);
    const bool f4 = f.type == 'F' && f.size == 4 && f.count == 1;
    if (fields[i] == "x" && f4) ix = idx;
    if (fields[i] == "y" && f4) iy = idx;
    if (fields[i] == "z" && f4) iz = idx;
    if (fields[i] == "intensity" && f4) ii = idx;
    if (fields[i] == "time" && f4) it = idx;
    if (fields[i] == "ring" && f.type == 'U' && f.size == 2 && f.count == 1) ir = idx;
    if (fields[i] == "label" && f.type != 'F' && f.size == 4 && f.count == 1) il = idx;
  }
  if (ix < 0 || iy < 0 || iz < 0) fail(line_no, "FIELDS: expected float32 fields x, y and z");
  if (points > kMaxPcdDataBytes / point_size)
    fail(line_no, "POINTS: expected at most " + std::to_string(kMaxPcdDataBytes) + " bytes of data, got " +
                      std::to_string(points) + " points of " + std::to_string(point_size) + " bytes");
  const std::size_t n = static_cast<std::size_t>(points);
  const std::size_t bytes = n * static_cast<std::size_t>(point_size);

  // The data as packed records (AoS), whichever DATA it was.
  std::string records;
  const char* rec = nullptr;
  if (data == "binary") {
    if (content.size() - pos < bytes)
      fail(line_no, "DATA: expected " + std::to_string(bytes) +
                        " bytes of binary data (POINTS x point size), got " +
                        std::to_string(content.size() - pos));
    rec = content.data() + pos;
  } else if (data == "binary_compressed") {
    if (content.size() - pos < 8)
      fail(line_no, "DATA: expected the compressed and uncompressed sizes (2 x uint32), got " +
                        std::to_string(content.size() - pos) + " bytes");
    std::uint32_t compressed_size = 0, uncompressed_size = 0;
    std::memcpy(&compressed_size, content.data() + pos, 4);
    std::memcpy(&uncompressed_size, content.data() + pos + 4, 4);
    if (uncompressed_size != bytes)
      fail(line_no, "DATA: expected an uncompressed size of " + std::to_string(bytes) +
                        " bytes (POINTS x point size), got " + std::to_string(uncompressed_size));
    if (compressed_size > content.size() - pos - 8)
      fail(line_no, "DATA: expected " + std::to_string(compressed_size) + " bytes of LZF data, got " +
                        std::to_string(content.size() - pos - 8));
    std::string planes(bytes, '\0');
    if (bytes > 0) {
      const unsigned int got =
          lzf_decompress(content.data() + pos + 8, compressed_size, planes.data(), uncompressed_size);
      if (got != uncompressed_size)
        fail(line_no, "DATA: expected LZF data that decompresses to " + std::to_string(bytes) +
                          " bytes, got " +
                          (got == 0 ? std::string("corrupt data") : std::to_string(got) + " bytes"));
    }
    records.assign(bytes, '\0');
    std::size_t plane = 0;
    for (const auto& f : in) {
      const std::size_t fs = f.size * f.count;
      for (std::size_t k = 0; k < n; ++k)
        std::memcpy(&records[k * point_size + f.offset], &planes[plane + k * fs], fs);
      plane += n * fs;
    }
    rec = records.data();
  } else {
    records.assign(bytes, '\0');
    std::size_t total = 0;
    for (const auto& f : in) total += f.count;
    std::istringstream text(content.substr(pos));
    std::vector<std::string> tok;
    for (std::size_t k = 0; k < n; ++k) {
      const int row_line = line_no + static_cast<int>(k) + 1;
      std::string row;
      if (!std::getline(text, row))
        fail(row_line, "DATA: expected " + std::to_string(n) + " points, got " + std::to_string(k));
      std::istringstream rs(row);
      tok.clear();
      for (std::string t; rs >> t;) tok.push_back(t);
      if (tok.size() != total)
        fail(row_line, "DATA: expected " + std::to_string(total) + " numbers, got '" + row + "'");
      std::size_t t = 0;
      for (const auto& f : in) {
        for (std::size_t c = 0; c < f.count; ++c, ++t) {
          char* dst = &records[k * point_size + f.offset + c * f.size];
          try {
            std::size_t used = 0;
            if (f.type == 'F') {
              const double v = tok[t] == "nan" || tok[t] == "NaN" ? std::numeric_limits<double>::quiet_NaN()
                                                                  : std::stod(tok[t], &used);
              if (!std::isnan(v) && used != tok[t].size()) throw std::invalid_argument(tok[t]);
              const float vf = static_cast<float>(v);
              if (f.size == 4)
                std::memcpy(dst, &vf, 4);
              else
                std::memcpy(dst, &v, 8);
            } else {
              // Little-endian two's complement: the low f.size bytes of the 64-bit value.
              const long long v = f.type == 'I' ? std::stoll(tok[t], &used)
                                                : static_cast<long long>(std::stoull(tok[t], &used));
              if (used != tok[t].size()) throw std::invalid_argument(tok[t]);
              std::memcpy(dst, &v, f.size);
            }
          } catch (const std::exception&) {
            fail(row_line, "DATA: expected " + std::to_string(total) + " numbers, got '" + row + "'");
          }
        }
      }
    }
    rec = records.data();
  }

  msgs::PointCloud& cloud = out.cloud;
  cloud.width = static_cast<std::uint32_t>(width);
  cloud.height = static_cast<std::uint32_t>(height);
  cloud.points.resize(n);
  if (ii >= 0) cloud.intensity.resize(n);
  if (ir >= 0) cloud.ring.resize(n);
  if (it >= 0) cloud.time.resize(n);
  if (il >= 0) out.label.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const char* r = rec + k * point_size;
    std::memcpy(&cloud.points[k].x, r + in[ix].offset, 4);
    std::memcpy(&cloud.points[k].y, r + in[iy].offset, 4);
    std::memcpy(&cloud.points[k].z, r + in[iz].offset, 4);
    if (ii >= 0) std::memcpy(&cloud.intensity[k], r + in[ii].offset, 4);
    if (ir >= 0) std::memcpy(&cloud.ring[k], r + in[ir].offset, 2);
    if (it >= 0) std::memcpy(&cloud.time[k], r + in[it].offset, 4);
    if (il >= 0) std::memcpy(&out.label[k], r + in[il].offset, 4);
  }
  cloud.is_dense = true;
  for (const auto& p : cloud.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) cloud.is_dense = false;
  return out;
}

}  // namespace ob::perception
