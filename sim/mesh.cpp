#include "sim/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ob::sim {

std::uint32_t Mesh::addVertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                              const std::array<std::uint8_t, 3>& c) {
  positions.push_back(p);
  normals.push_back(n);
  colours.push_back(c);
  return static_cast<std::uint32_t>(positions.size() - 1);
}

void Mesh::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.push_back(a);
  indices.push_back(b);
  indices.push_back(c);
}

void Mesh::append(const Mesh& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  colours.insert(colours.end(), other.colours.begin(), other.colours.end());
  indices.reserve(indices.size() + other.indices.size());
  for (std::uint32_t i : other.indices) indices.push_back(i + offset);
}

void Mesh::bounds(Eigen::Vector3f& min, Eigen::Vector3f& max) const {
  min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const auto& p : positions) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
}

std::array<std::uint8_t, 3> drawColour(const ColourRange& range, Rng& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<std::uint8_t>(std::lround(range.min[i] + (range.max[i] - range.min[i]) * u(rng)));
  return c;
}

std::array<std::uint8_t, 3> scaleColour(const std::array<std::uint8_t, 3>& c, double k) {
  std::array<std::uint8_t, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(c[i] * k), 0L, 255L));
  return out;
}

namespace {

Eigen::Vector3f f(const Eigen::Vector3d& v) { return v.cast<float>(); }

//! Two unit vectors completing `axis` to a right-handed orthonormal frame.
void orthonormalBasis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper =
      std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  u = axis.cross(helper).normalized();
  v = axis.cross(u);
}

}  // namespace

Mesh makeCylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius, double length,
                  int segments, const ColourRange& colour, Rng& rng) {
  Mesh m;
  Eigen::Vector3d u, v;
  orthonormalBasis(axis, u, v);
  const Eigen::Vector3d top = base + axis * length;
  const auto body = drawColour(colour, rng);
  std::uniform_real_distribution<double> jitter(0.92, 1.08);
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    const Eigen::Vector3d n = u * std::cos(a) + v * std::sin(a);
    const auto c = scaleColour(body, jitter(rng));
    m.addVertex(f(base + n * radius), f(n), c);
    m.addVertex(f(top + n * radius), f(n), c);
  }
  for (int i = 0; i < segments; ++i) {
    const auto i0 = static_cast<std::uint32_t>(2 * i),
               i1 = static_cast<std::uint32_t>(2 * ((i + 1) % segments));
    m.addTriangle(i0, i1, i0 + 1);
    m.addTriangle(i1, i1 + 1, i0 + 1);
  }
  // Caps: fans around a centre vertex, flat normals.
  for (int cap = 0; cap < 2; ++cap) {
    const Eigen::Vector3d centre = cap ? top : base;
    const Eigen::Vector3d n = cap ? axis : Eigen::Vector3d(-axis);
    const auto c = scaleColour(body, 0.8);
    const std::uint32_t ci = m.addVertex(f(centre), f(n), c);
    std::vector<std::uint32_t> ring;
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      ring.push_back(m.addVertex(f(centre + (u * std::cos(a) + v * std::sin(a)) * radius), f(n), c));
    }
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = ring[i], b = ring[(i + 1) % segments];
      if (cap) {
        m.addTriangle(ci, a, b);
      } else {
        m.addTriangle(ci, b, a);
      }
    }
  }
  return m;
}

Mesh makeEllipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii, double yaw, int rings,
                   int segments, double lumpiness, const ColourRange& colour, Rng& rng) {
  Mesh m;
  const auto body = drawColour(colour, rng);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Smooth noise on the unit sphere: a sum of three plane waves in random directions.
  struct Wave {
    Eigen::Vector3d dir;
    double freq, phase;
  };
  std::array<Wave, 3> waves{};
  for (auto& w : waves) {
    w.dir = Eigen::Vector3d(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5).normalized();
    w.freq = 2.0 + 3.0 * u01(rng);
    w.phase = 2.0 * M_PI * u01(rng);
  }
  const Eigen::AngleAxisd rot(yaw, Eigen::Vector3d::UnitZ());
  const int rows = rings + 1;
  for (int r = 0; r < rows; ++r) {
    const double lat = -M_PI / 2 + M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double lon = 2.0 * M_PI * s / segments;
      const Eigen::Vector3d d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      double k = 1.0;
      if (lumpiness > 0) {
        double noise = 0.0;
        for (const auto& w : waves) noise += std::sin(w.freq * w.dir.dot(d) + w.phase);
        k = 1.0 + lumpiness * noise / 3.0;
      }
      const Eigen::Vector3d local = d.cwiseProduct(radii) * k;
      // Ellipsoid normal: gradient of (x/a)² + (y/b)² + (z/c)².
      const Eigen::Vector3d n = rot * local.cwiseQuotient(radii.cwiseProduct(radii)).normalized();
      const double shade = 0.85 + 0.3 * u01(rng);
      m.addVertex(f(centre + rot * local), f(n), scaleColour(body, shade));
    }
  }
  auto idx = [segments](int r, int s) { return static_cast<std::uint32_t>(r * segments + (s % segments)); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      // Poles are rings of coincident vertices; skip their degenerate triangles.
      if (r != 0) m.addTriangle(idx(r, s), idx(r, s + 1), idx(r + 1, s + 1));
      if (r != rings - 1) m.addTriangle(idx(r, s), idx(r + 1, s + 1), idx(r + 1, s));
    }
  }
  return m;
}

Mesh makeBox(const Eigen::Vector3d& base, const Eigen::Vector3d& size, double yaw, const ColourRange& colour,
             Rng& rng) {
  Mesh m;
  const auto body = drawColour(colour, rng);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d h = size / 2.0;
  const Eigen::Vector3d centre = base + Eigen::Vector3d(0, 0, h.z());
  std::uniform_real_distribution<double> jitter(0.9, 1.05);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Eigen::Vector3d e1 = Eigen::Vector3d::Zero(), e2 = Eigen::Vector3d::Zero();
      e1[a1] = h[a1];
      e2[a2] = h[a2];
      const Eigen::Vector3d c = n.cwiseProduct(h);
      const auto col = scaleColour(body, jitter(rng));
      const Eigen::Vector3f nw = f(rot * n);
      const std::uint32_t v0 = m.addVertex(f(centre + rot * (c - e1 - e2)), nw, col);
      const std::uint32_t v1 = m.addVertex(f(centre + rot * (c + e1 - e2)), nw, col);
      const std::uint32_t v2 = m.addVertex(f(centre + rot * (c + e1 + e2)), nw, col);
      const std::uint32_t v3 = m.addVertex(f(centre + rot * (c - e1 + e2)), nw, col);
      // e1 × e2 points along +axis, so (v0, v1, v2) is counter-clockwise seen from +axis.
      if (sign > 0) {
        m.addTriangle(v0, v1, v2);
        m.addTriangle(v0, v2, v3);
      } else {
        m.addTriangle(v0, v2, v1);
        m.addTriangle(v0, v3, v2);
      }
    }
  }
  return m;
}

void appendBlade(Mesh& mesh, const Eigen::Vector3d& base, double yaw, double height, double width,
                 double bend, const std::array<std::uint8_t, 3>& colour) {
  const Eigen::Vector3d across(std::cos(yaw), std::sin(yaw), 0.0);  // blade face direction
  const Eigen::Vector3d lean(-std::sin(yaw), std::cos(yaw), 0.0);   // bend direction
  std::array<std::uint32_t, kBladeVertices> v{};
  for (int level = 0; level <= kBladeSegments; ++level) {
    const double s = static_cast<double>(level) / kBladeSegments;
    const Eigen::Vector3d centre = base + lean * (bend * s * s) + Eigen::Vector3d(0, 0, height * s);
    // Tangent of the centre line and the face normal (across × tangent).
    const Eigen::Vector3d tangent = (lean * (2.0 * bend * s) + Eigen::Vector3d(0, 0, height)).normalized();
    const Eigen::Vector3f n = f(across.cross(tangent).normalized());
    const auto c = scaleColour(colour, 0.55 + 0.45 * s);
    if (level < kBladeSegments) {
      const double half = 0.5 * width * (1.0 - s);
      v[2 * level] = mesh.addVertex(f(centre - across * half), n, c);
      v[2 * level + 1] = mesh.addVertex(f(centre + across * half), n, c);
    } else {
      v[2 * level] = mesh.addVertex(f(centre), n, c);
    }
  }
  for (int level = 0; level + 1 < kBladeSegments; ++level) {
    const std::uint32_t a = v[2 * level], b = v[2 * level + 1], c = v[2 * level + 2], d = v[2 * level + 3];
    mesh.addTriangle(a, b, d);
    mesh.addTriangle(a, d, c);
  }
  const int last = 2 * (kBladeSegments - 1);
  mesh.addTriangle(v[last], v[last + 1], v[last + 2]);
}

}  // namespace ob::sim
