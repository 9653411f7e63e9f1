#include "sim/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace ob::sim {

bool pointInPolygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double polygonArea(const std::vector<Vec2>& polygon) {
  double s = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    s += polygon[j].x * polygon[i].y - polygon[i].x * polygon[j].y;
  return std::abs(s) / 2.0;
}

bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto orient = [](Vec2 p, Vec2 q, Vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

double segmentPointDistance(Vec2 a, Vec2 b, Vec2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

namespace {

//! True when the projections of a and b on the normals of a's edges are disjoint for some edge.
bool separatedByEdgesOf(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    const double nx = a[i].y - a[j].y, ny = a[j].x - a[i].x;
    double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
    for (const Vec2& p : a) {
      const double d = p.x * nx + p.y * ny;
      amin = std::min(amin, d);
      amax = std::max(amax, d);
    }
    for (const Vec2& p : b) {
      const double d = p.x * nx + p.y * ny;
      bmin = std::min(bmin, d);
      bmax = std::max(bmax, d);
    }
    if (amax < bmin || bmax < amin) return true;
  }
  return false;
}

}  // namespace

bool convexOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() < 2 || b.size() < 2) return false;
  return !separatedByEdgesOf(a, b) && !separatedByEdgesOf(b, a);
}

double convexDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (convexOverlap(a, b)) return 0.0;
  double d = INFINITY;
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    for (const Vec2& p : b) d = std::min(d, segmentPointDistance(a[j], a[i], p));
  }
  for (std::size_t i = 0, j = b.size() - 1; i < b.size(); j = i++) {
    for (const Vec2& p : a) d = std::min(d, segmentPointDistance(b[j], b[i], p));
  }
  return d;
}

std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }),
            pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

bool polygonsIntersect(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() < 3 || b.size() < 3) return false;
  // Either one contains a vertex of the other, or two edges cross.
  if (pointInPolygon(a, b.front()) || pointInPolygon(b, a.front())) return true;
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
    for (std::size_t k = 0, l = b.size() - 1; k < b.size(); l = k++) {
      if (segmentsCross(a[j], a[i], b[l], b[k])) return true;
    }
  }
  return false;
}

}  // namespace ob::sim
