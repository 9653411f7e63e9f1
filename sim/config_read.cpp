#include "sim/config_read.hpp"

#include <cmath>

#include "common/text.hpp"

namespace ob::sim {
namespace {

std::string describe(const YAML::Node& n) {
  if (!n || n.IsNull()) return "null";
  if (n.IsScalar()) return "\"" + escapeForMessage(n.Scalar()) + "\"";  // one line, whatever the value
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  return "a mapping";
}

[[noreturn]] void failAt(const YamlParams& p, const YAML::Node& n, const std::string& key_path,
                         const std::string& expected) {
  throw UserError(p.fileOf(key_path) + ":" + std::to_string(n.Mark().line + 1) + ": " + key_path +
                  ": expected " + expected + ", got " + describe(n));
}

bool asDouble(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);
}

//! .nan and .inf are YAML numbers: an element that is one is named as what it is, not as a list
//! of the wrong shape. `n` is a list of `size` elements that asDouble rejected.
void failNonFinite(const YamlParams& p, const YAML::Node& n, std::size_t size, const std::string& key_path) {
  if (!n.IsSequence() || n.size() != size) return;
  for (std::size_t i = 0; i < size; ++i) {
    double v = 0;
    if (asDouble(n[i], v) || !n[i].IsScalar()) continue;
    try {
      v = n[i].as<double>();
    } catch (const YAML::Exception&) {
      continue;
    }
    failAt(p, n[i], key_path + "[" + std::to_string(i) + "]", "a finite number");
  }
}

}  // namespace

double readPositive(const YamlParams& p, const std::string& key, double fallback, bool required) {
  const double v = required ? p.require<double>(key) : p.get<double>(key, fallback);
  if (!(v > 0.0)) p.fail(key, "a positive number");
  return v;
}

double readNonNegative(const YamlParams& p, const std::string& key, double fallback) {
  const double v = p.get<double>(key, fallback);
  if (v < 0.0) p.fail(key, "a number >= 0");
  return v;
}

Vec2 readVec2(const YamlParams& p, const std::string& key, Vec2 fallback, bool required) {
  if (!p.has(key)) {
    if (required) {
      throw UserError(p.fileOf(p.path()) + ":" + std::to_string(p.line()) + ": " + p.keyPath(key) +
                      ": missing key (expected a list of 2 numbers [x, y])");
    }
    p.markUsed(key);
    return fallback;
  }
  const YAML::Node n = p.node()[key];
  p.markUsed(key);
  double x = 0, y = 0;
  if (!n.IsSequence() || n.size() != 2 || !asDouble(n[0], x) || !asDouble(n[1], y)) {
    failNonFinite(p, n, 2, p.keyPath(key));
    p.fail(key, "a list of 2 numbers [x, y]");
  }
  return {x, y};
}

std::vector<Vec2> readPolygon(const YamlParams& p, const std::string& key) {
  const YAML::Node n = p.node()[key];
  p.markUsed(key);
  if (!n.IsSequence()) p.fail(key, "a list of [x, y] points");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    double x = 0, y = 0;
    if (!e.IsSequence() || e.size() != 2 || !asDouble(e[0], x) || !asDouble(e[1], y)) {
      failNonFinite(p, e, 2, p.keyPath(key) + "[" + std::to_string(i) + "]");
      failAt(p, e, p.keyPath(key) + "[" + std::to_string(i) + "]", "a point [x, y] (2 numbers)");
    }
    out.push_back({x, y});
  }
  if (out.size() < 3) {
    throw UserError(p.fileOf(p.keyPath(key)) + ":" + std::to_string(p.line(key)) + ": " + p.keyPath(key) +
                    ": expected a polygon of at least 3 points, got " + std::to_string(out.size()));
  }
  return out;
}

ColourRange readColour(const YamlParams& p, const std::string& key, const ColourRange& fallback) {
  if (!p.has(key)) {
    p.markUsed(key);
    return fallback;
  }
  const YamlParams c = p.child(key);
  ColourRange out;
  for (const char* k : {"min", "max"}) {
    const std::vector<double> v = c.getList<double>(k, {});
    if (v.size() != 3 || v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] > 255 || v[1] > 255 || v[2] > 255)
      c.fail(k, "a list of 3 numbers in [0, 255] [r, g, b]");
    (std::string(k) == "min" ? out.min : out.max) = {v[0], v[1], v[2]};
  }
  for (int i = 0; i < 3; ++i) {
    if (out.min[i] > out.max[i]) c.fail("max", "each channel >= the one of `min`");
  }
  c.rejectUnknownKeys();
  return out;
}

}  // namespace ob::sim
