#include "sim/world_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/config_read.hpp"

namespace ob::sim {

const char* toString(PatchKind k) {
  switch (k) {
    case PatchKind::kGrass:
      return "grass";
    case PatchKind::kWeeds:
      return "weeds";
    case PatchKind::kBush:
      return "bush";
  }
  return "?";
}

const char* toString(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kRock:
      return "rock";
    case ObstacleKind::kPost:
      return "post";
    case ObstacleKind::kCrate:
      return "crate";
    case ObstacleKind::kBranch:
      return "branch";
  }
  return "?";
}

ColourRange defaultColour(PatchKind k) {
  // Overlapping ranges on purpose: green-yellow grass, yellow-green weeds and dark bushes share
  // hues with each other and with the dry-grass end of the ground, so colour alone does not give
  // the class away.
  switch (k) {
    case PatchKind::kGrass:
      return {{70, 100, 35}, {150, 170, 80}};
    case PatchKind::kWeeds:
      return {{90, 110, 30}, {170, 180, 70}};
    case PatchKind::kBush:
      return {{35, 75, 25}, {90, 130, 55}};
  }
  return {};
}

double defaultSlowdown(PatchKind k) {
  switch (k) {
    case PatchKind::kGrass:
      return 0.9;
    case PatchKind::kWeeds:
      return 0.8;
    case PatchKind::kBush:
      return 0.5;
  }
  return 1.0;
}

ColourRange defaultColour(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kRock:
      return {{100, 95, 85}, {160, 150, 135}};
    case ObstacleKind::kPost:
      return {{120, 100, 70}, {160, 140, 100}};
    case ObstacleKind::kCrate:
      return {{150, 110, 60}, {200, 160, 100}};
    case ObstacleKind::kBranch:
      return {{80, 60, 40}, {120, 95, 65}};
  }
  return {};
}

namespace {

void requireInsideGround(const YamlParams& p, const std::string& key, Vec2 v, const GroundConfig& g) {
  const double x1 = g.origin.x + g.size.x, y1 = g.origin.y + g.size.y;
  if (v.x < g.origin.x || v.x > x1 || v.y < g.origin.y || v.y > y1) {
    std::ostringstream ss;
    ss << "a point on the ground, x in [" << g.origin.x << ", " << x1 << "] and y in [" << g.origin.y << ", "
       << y1 << "]";
    p.fail(key, ss.str());
  }
}

GroundConfig parseGround(const YamlParams& p) {
  GroundConfig g;
  g.origin = readVec2(p, "origin", g.origin);
  g.size = readVec2(p, "size", g.size, /*required=*/true);
  if (g.size.x <= 0 || g.size.y <= 0) p.fail("size", "two positive numbers [x, y]");
  if (g.size.x > 2000 || g.size.y > 2000) p.fail("size", "at most 2000 m per side");
  g.slope_x = p.getInRange("slope_x", g.slope_x, -0.3, 0.3);
  g.slope_y = p.getInRange("slope_y", g.slope_y, -0.3, 0.3);
  g.colour = readColour(p, "colour", g.colour);
  p.rejectUnknownKeys();
  return g;
}

RowsConfig parseRows(const YamlParams& p, const GroundConfig& ground) {
  RowsConfig r;
  r.count = p.require<int>("count");
  if (r.count < 0 || r.count > 1000) p.fail("count", "an integer in [0, 1000]");
  r.origin = readVec2(p, "origin", r.origin);
  requireInsideGround(p, "origin", r.origin, ground);
  r.heading = p.get("heading", r.heading);
  r.row_spacing = readPositive(p, "row_spacing", r.row_spacing);
  r.tree_spacing = readPositive(p, "tree_spacing", r.tree_spacing);
  r.trees_per_row = p.getInRange("trees_per_row", r.trees_per_row, 1, 10000);
  r.trunk_radius = readPositive(p, "trunk_radius", r.trunk_radius);
  r.trunk_height = readPositive(p, "trunk_height", r.trunk_height);
  r.canopy_radius = readPositive(p, "canopy_radius", r.canopy_radius);
  r.canopy_height = readPositive(p, "canopy_height", r.canopy_height);
  r.canopy_extinction = readNonNegative(p, "canopy_extinction", r.canopy_extinction);
  r.jitter = readNonNegative(p, "jitter", r.jitter);
  r.missing = p.getInRange("missing", r.missing, 0.0, 0.99);
  r.trunk_colour = readColour(p, "trunk_colour", r.trunk_colour);
  r.canopy_colour = readColour(p, "canopy_colour", r.canopy_colour);
  if (r.canopy_radius < r.trunk_radius) p.fail("canopy_radius", "a radius >= trunk_radius");
  // Every nominal tree position must be on the ground (the rows are a rotated rectangle, so
  // checking its corners is enough).
  const double ch = std::cos(r.heading), sh = std::sin(r.heading);
  for (int row : {0, std::max(0, r.count - 1)}) {
    for (int t : {0, r.trees_per_row - 1}) {
      const double ax = t * r.tree_spacing, ay = row * r.row_spacing;
      const Vec2 tree{r.origin.x + ch * ax - sh * ay, r.origin.y + sh * ax + ch * ay};
      const double x1 = ground.origin.x + ground.size.x, y1 = ground.origin.y + ground.size.y;
      if (r.count > 0 &&
          (tree.x < ground.origin.x || tree.x > x1 || tree.y < ground.origin.y || tree.y > y1)) {
        std::ostringstream ss;
        ss << "rows that fit on the ground (tree " << t << " of row " << row << " would be at (" << tree.x
           << ", " << tree.y << "))";
        p.fail("count", ss.str());
      }
    }
  }
  p.rejectUnknownKeys();
  return r;
}

PatchConfig parsePatch(const YamlParams& p, const GroundConfig& ground) {
  PatchConfig c;
  c.line = p.line();
  c.file = p.fileOf(p.path());
  const std::string kind =
      p.has("kind") ? p.getChoice("kind", "", {"grass", "weeds", "bush"}) : p.require<std::string>("kind");
  c.kind = kind == "grass" ? PatchKind::kGrass : kind == "weeds" ? PatchKind::kWeeds : PatchKind::kBush;
  // Kind-specific defaults first, so a file only states what differs.
  if (c.kind == PatchKind::kWeeds) {
    c.height_mean = 0.6;
    c.height_std = 0.15;
    c.blade_width = 0.03;
    c.lean = 0.35;
  } else if (c.kind == PatchKind::kBush) {
    c.height_mean = 0.9;
    c.height_std = 0.2;
  }
  c.slowdown = defaultSlowdown(c.kind);
  c.colour = defaultColour(c.kind);

  const bool has_rect = p.has("rectangle"), has_poly = p.has("polygon");
  p.markUsed("rectangle");  // the two outline keys are alternatives: both are known keys
  p.markUsed("polygon");
  if (has_rect && has_poly) p.fail("polygon", "either `rectangle` or `polygon`, not both");
  if (!has_rect && !has_poly) p.failHere("missing key `rectangle` or `polygon` (the patch's outline)");
  if (has_rect) {
    const YamlParams rect = p.child("rectangle");
    const Vec2 lo = readVec2(rect, "min", {}, true), hi = readVec2(rect, "max", {}, true);
    if (hi.x <= lo.x || hi.y <= lo.y) rect.fail("max", "a corner above and right of `min`");
    rect.rejectUnknownKeys();
    c.polygon = {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}};
    requireInsideGround(rect, "min", lo, ground);
    requireInsideGround(rect, "max", hi, ground);
  } else {
    c.polygon = readPolygon(p, "polygon");
    for (std::size_t i = 0; i < c.polygon.size(); ++i)
      requireInsideGround(p, "polygon", c.polygon[i], ground);
    const std::size_t n = c.polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
        if (segmentsCross(c.polygon[i], c.polygon[(i + 1) % n], c.polygon[j], c.polygon[(j + 1) % n])) {
          p.fail("polygon",
                 "a simple polygon (edges " + std::to_string(i) + " and " + std::to_string(j) + " cross)");
        }
      }
    }
    if (polygonArea(c.polygon) <= 1e-6) p.fail("polygon", "a polygon with a non-zero area");
  }

  c.height_mean = readPositive(p, "height", c.height_mean);
  c.height_std = readNonNegative(p, "height_std", c.height_std);
  c.density = readPositive(p, "density", c.density, /*required=*/true);
  const double max_density = c.kind == PatchKind::kBush ? 10.0 : 5000.0;
  if (c.density > max_density) {
    p.fail("density",
           std::string("at most ") + (c.kind == PatchKind::kBush ? "10 plants" : "5000 blades") + " per m²");
  }
  if (c.kind == PatchKind::kBush) {
    c.bush_radius = readPositive(p, "bush_radius", c.bush_radius);
    c.bush_extinction = readNonNegative(p, "extinction", c.bush_extinction);
    c.stem_radius = readPositive(p, "stem_radius", c.stem_radius);
    if (c.stem_radius >= c.bush_radius) p.fail("stem_radius", "a radius below bush_radius");
  } else {
    c.blade_width = readPositive(p, "blade_width", c.blade_width);
    c.lean = p.getInRange("lean", c.lean, 0.0, 1.0);
    c.extinction_k = readNonNegative(p, "extinction_k", c.extinction_k);
  }
  c.slowdown = p.getInRange("slowdown", c.slowdown, 0.05, 1.0);
  c.colour = readColour(p, "colour", c.colour);
  p.rejectUnknownKeys();
  return c;
}

ObstacleConfig parseObstacle(const YamlParams& p, const GroundConfig& ground) {
  ObstacleConfig o;
  o.line = p.line();
  const std::string kind = p.has("kind") ? p.getChoice("kind", "", {"rock", "post", "crate", "branch"})
                                         : p.require<std::string>("kind");
  o.kind = kind == "rock"    ? ObstacleKind::kRock
           : kind == "post"  ? ObstacleKind::kPost
           : kind == "crate" ? ObstacleKind::kCrate
                             : ObstacleKind::kBranch;
  o.colour = defaultColour(o.kind);
  if (o.kind == ObstacleKind::kPost) {
    o.radius = 0.05;
    o.length = 1.2;
  } else if (o.kind == ObstacleKind::kCrate) {
    o.size = {0.6, 0.4, 0.35};
  } else if (o.kind == ObstacleKind::kBranch) {
    o.radius = 0.06;
    o.length = 1.5;
  }

  const bool has_pos = p.has("position"), has_region = p.has("region");
  // `yaw` belongs to a single obstacle, `count` and `size_jitter` to a region: each is read only in
  // its branch, so the other branch's rejectUnknownKeys() reports it instead of ignoring it.
  if (has_pos && has_region) p.fail("region", "either `position` or `region` + `count`, not both");
  if (!has_pos && !has_region) p.failHere("missing key `position` (or `region` + `count`)");
  if (has_pos) {
    o.position = readVec2(p, "position", {});
    requireInsideGround(p, "position", o.position, ground);
    o.yaw = p.get("yaw", o.yaw);
  } else {
    const YamlParams region = p.child("region");
    o.region_min = readVec2(region, "min", {}, true);
    o.region_max = readVec2(region, "max", {}, true);
    if (o.region_max.x <= o.region_min.x || o.region_max.y <= o.region_min.y)
      region.fail("max", "a corner above and right of `min`");
    requireInsideGround(region, "min", o.region_min, ground);
    requireInsideGround(region, "max", o.region_max, ground);
    region.rejectUnknownKeys();
    o.count = p.require<int>("count");
    if (o.count < 1 || o.count > 100000) p.fail("count", "an integer in [1, 100000]");
    o.size_jitter = p.getInRange("size_jitter", o.size_jitter, 0.0, 0.5);
  }
  if (o.kind == ObstacleKind::kRock || o.kind == ObstacleKind::kCrate) {
    const std::vector<double> s = p.getList<double>("size", {o.size[0], o.size[1], o.size[2]});
    if (s.size() != 3 || s[0] <= 0 || s[1] <= 0 || s[2] <= 0)
      p.fail("size", "a list of 3 positive numbers [x, y, height]");
    o.size = {s[0], s[1], s[2]};
  } else {
    o.radius = readPositive(p, "radius", o.radius);
    o.length = readPositive(p, o.kind == ObstacleKind::kPost ? "height" : "length", o.length);
  }
  o.colour = readColour(p, "colour", o.colour);
  p.rejectUnknownKeys();
  return o;
}

RobotConfig parseRobot(const YamlParams& p, const GroundConfig& ground) {
  RobotConfig r;
  if (p.has("start")) {
    const std::vector<double> s = p.getList<double>("start", {});
    if (s.size() != 3) p.fail("start", "a list of 3 numbers [x, y, yaw]");
    r.start = {s[0], s[1]};
    r.start_yaw = s[2];
    r.line = p.line("start");
    requireInsideGround(p, "start", r.start, ground);
  }
  r.length = readPositive(p, "length", r.length);
  r.width = readPositive(p, "width", r.width);
  r.height = readPositive(p, "height", r.height);
  r.max_linear_vel = readPositive(p, "max_linear_vel", r.max_linear_vel);
  r.max_angular_vel = readPositive(p, "max_angular_vel", r.max_angular_vel);
  r.max_linear_accel = readPositive(p, "max_linear_accel", r.max_linear_accel);
  r.max_angular_accel = readPositive(p, "max_angular_accel", r.max_angular_accel);
  r.step = p.getInRange("step", r.step, 0.001, 0.1);
  r.odometry_drift = p.get("odometry_drift", r.odometry_drift);
  r.odom_linear_scale_std = readNonNegative(p, "odom_linear_scale_std", r.odom_linear_scale_std);
  r.odom_angular_scale_std = readNonNegative(p, "odom_angular_scale_std", r.odom_angular_scale_std);
  r.odom_linear_noise = readNonNegative(p, "odom_linear_noise", r.odom_linear_noise);
  r.odom_angular_noise = readNonNegative(p, "odom_angular_noise", r.odom_angular_noise);
  r.odom_drag_slip = p.getInRange("odom_drag_slip", r.odom_drag_slip, 0.0, 2.0);
  r.odom_turn_slip = p.getInRange("odom_turn_slip", r.odom_turn_slip, -0.5, 2.0);
  p.rejectUnknownKeys();
  return r;
}

}  // namespace

WorldConfig parseWorldConfig(const YamlParams& world) {
  WorldConfig w;
  w.file = world.file();
  if (!world.node().IsMap()) world.failHere("missing section (expected a mapping with at least `ground`)");
  w.ground = parseGround(world.requireChild("ground"));
  if (world.has("rows")) w.rows = parseRows(world.child("rows"), w.ground);
  world.markUsed("rows");  // optional: listed among the expected keys either way
  for (const YamlParams& patch : world.childList("patches")) w.patches.push_back(parsePatch(patch, w.ground));
  for (const YamlParams& o : world.childList("obstacles")) w.obstacles.push_back(parseObstacle(o, w.ground));
  w.robot = parseRobot(world.child("robot"), w.ground);
  world.rejectUnknownKeys();
  return w;
}

}  // namespace ob::sim
