#include "pipeline/costmap/footprint.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

namespace ob::costmap {
namespace {

//! Distance from point p to segment ab [m].
double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

}  // namespace

bool makeFootprintFromString(const std::string& text, Footprint& footprint) {
  // Grammar: '[' point (',' point)* ']' with point = '[' number ',' number ']'.
  std::size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  auto expect = [&](char c) {
    skip();
    if (i < text.size() && text[i] == c) {
      ++i;
      return true;
    }
    return false;
  };
  auto number = [&](double& v) {
    skip();
    const char* begin = text.c_str() + i;
    char* end = nullptr;
    v = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(v)) return false;
    i += static_cast<std::size_t>(end - begin);
    return true;
  };
  Footprint out;
  if (!expect('[')) return false;
  do {
    WorldPoint p;
    if (!expect('[') || !number(p.x) || !expect(',') || !number(p.y) || !expect(']')) return false;
    out.push_back(p);
  } while (expect(','));
  if (!expect(']')) return false;
  skip();
  if (i != text.size() || out.size() < 3) return false;
  footprint = std::move(out);
  return true;
}

Footprint makeFootprintFromRadius(double radius) {
  constexpr int kPoints = 16;
  Footprint fp;
  for (int i = 0; i < kPoints; ++i) {
    const double a = i * 2.0 * M_PI / kPoints;
    fp.push_back({std::cos(a) * radius, std::sin(a) * radius});
  }
  return fp;
}

void padFootprint(Footprint& footprint, double padding) {
  for (auto& p : footprint) {
    p.x += (p.x > 0.0 ? 1.0 : (p.x < 0.0 ? -1.0 : 0.0)) * padding;
    p.y += (p.y > 0.0 ? 1.0 : (p.y < 0.0 ? -1.0 : 0.0)) * padding;
  }
}

void calculateMinAndMaxDistances(const Footprint& footprint, double& min_dist, double& max_dist) {
  min_dist = std::numeric_limits<double>::max();
  max_dist = 0.0;
  if (footprint.size() <= 2) {
    min_dist = 0.0;
    return;
  }
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const auto& a = footprint[i];
    const auto& b = footprint[(i + 1) % footprint.size()];
    max_dist = std::max(max_dist, std::hypot(a.x, a.y));
    min_dist = std::min(min_dist, distanceToSegment(0.0, 0.0, a.x, a.y, b.x, b.y));
  }
}

Footprint transformFootprint(double x, double y, double theta, const Footprint& footprint) {
  const double c = std::cos(theta), s = std::sin(theta);
  Footprint out;
  out.reserve(footprint.size());
  for (const auto& p : footprint) out.push_back({x + p.x * c - p.y * s, y + p.x * s + p.y * c});
  return out;
}

std::string footprintToString(const Footprint& footprint) {
  std::ostringstream ss;
  ss << "[";
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    ss << (i ? ", " : "") << "[" << footprint[i].x << ", " << footprint[i].y << "]";
  }
  ss << "]";
  return ss.str();
}

}  // namespace ob::costmap
