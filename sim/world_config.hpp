#pragma once
// The `world:` section of a scenario: what the orchard looks like, before any random draw.
// Plain structs with inline defaults (units in the comments); parseWorldConfig() reads them from
// a YamlParams and rejects every bad value with `FILE:LINE: KEY: expected WHAT, got VALUE`.
// The seeded draws (jitter, missing trees, blades) happen in Scene, not here.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "sim/polygon.hpp"

namespace ob::sim {

//! An sRGB colour, 0..255 per channel.
using Rgb = std::array<double, 3>;

//! A colour drawn uniformly per channel between `min` and `max`.
struct ColourRange {
  Rgb min{0, 0, 0};
  Rgb max{0, 0, 0};
};

//! The ground: a plane z = slope_x·x + slope_y·y over a rectangle.
struct GroundConfig {
  Vec2 origin{0.0, 0.0};  // [m] lower-left corner of the ground rectangle, world frame
  Vec2 size{40.0, 30.0};  // [m] extent along x and y
  double slope_x = 0.0;   // [m/m] dz/dx; |slope| <= 0.3
  double slope_y = 0.0;   // [m/m] dz/dy
  ColourRange colour{{95, 80, 55}, {150, 140, 90}};  // soil to dry grass, mixed by noise
};

//! Rows of trees, parallel to the x axis of the row frame (rows rotated by `heading`).
struct RowsConfig {
  int count = 0;              // number of rows; 0 = no trees
  Vec2 origin{4.0, 4.0};      // [m] nominal position of the first tree of the first row
  double heading = 0.0;       // [rad] direction of the rows in the world frame
  double row_spacing = 5.0;   // [m] between row centre lines
  double tree_spacing = 4.0;  // [m] between trees of one row
  int trees_per_row = 8;
  double trunk_radius = 0.12;      // [m]
  double trunk_height = 1.0;       // [m] from the ground to the canopy's lower edge
  double canopy_radius = 1.4;      // [m] horizontal semi-axis of the canopy ellipsoid
  double canopy_height = 1.8;      // [m] vertical extent of the canopy ellipsoid
  double canopy_extinction = 3.0;  // [1/m] LiDAR extinction coefficient inside the canopy
  double jitter = 0.1;             // [m] std dev of each tree's position around its nominal one
  double missing = 0.0;            // probability that a tree is missing, [0, 1)
  ColourRange trunk_colour{{70, 50, 35}, {110, 85, 60}};
  ColourRange canopy_colour{{30, 70, 25}, {70, 120, 50}};
};

enum class PatchKind { kGrass, kWeeds, kBush };
const char* toString(PatchKind k);

//! A vegetation patch: a polygon of grass or weed blades, or of bush plants.
struct PatchConfig {
  PatchKind kind = PatchKind::kGrass;
  std::vector<Vec2> polygon;     // [m] world frame, >= 3 vertices, simple (a rectangle is 4)
  double height_mean = 0.4;      // [m] blade (or bush) height
  double height_std = 0.1;       // [m]
  double density = 100.0;        // [1/m²] blades (grass, weeds) or plants (bush) per square metre
  double blade_width = 0.01;     // [m] blade width at its base (grass, weeds); LiDAR stem width d
  double lean = 0.25;            // [-] max horizontal tip offset of a blade as a fraction of its height
  double extinction_k = 1.0;     // [-] Beer–Lambert factor k of p = 1 − exp(−k·n·(d+w)·x)
  double bush_radius = 0.5;      // [m] mean horizontal semi-axis of a bush's foliage
  double bush_extinction = 4.0;  // [1/m] LiDAR extinction coefficient inside bush foliage
  double stem_radius = 0.03;     // [m] woody core of a bush (SOLID)
  double slowdown = 1.0;         // [-] speed factor for the robot inside (1 = none); set per kind
  ColourRange colour;            // default per kind, see defaultColour()
  int line = 0;                  // line of the patch in the scenario file (for messages)
  std::string file;              // the file that set the patch (a scenario's include:), for messages
};

enum class ObstacleKind { kRock, kPost, kCrate, kBranch };
const char* toString(ObstacleKind k);

//! An obstacle at `position`, or `count` of them scattered uniformly in `region`.
struct ObstacleConfig {
  ObstacleKind kind = ObstacleKind::kRock;
  Vec2 position;                // [m] world frame (when count == 0)
  int count = 0;                // > 0: scatter this many in `region` instead
  Vec2 region_min, region_max;  // [m] scatter rectangle
  double yaw = 0.0;             // [rad]; scattered obstacles draw their yaw uniformly
  // Size: rock and crate use `size` (x, y extents and height); post and branch use radius and
  // length/height.
  std::array<double, 3> size{0.4, 0.3, 0.2};  // [m]
  double size_jitter = 0.0;                   // [-] relative std dev of the size of scattered ones
  double radius = 0.05;                       // [m] post or branch radius
  double length = 1.0;                        // [m] post height or branch length
  ColourRange colour;
  int line = 0;
};

//! Robot body, drive limits and start pose. Defaults: Clearpath Husky A200 (perception.md;
//! velocity and acceleration limits as husky_control's control.yaml).
struct RobotConfig {
  Vec2 start{2.0, 2.0};            // [m] world frame
  double start_yaw = 0.0;          // [rad]
  double length = 0.99;            // [m] footprint along x of base_link
  double width = 0.67;             // [m] footprint along y
  double height = 0.39;            // [m] body height; SOLID below it is a collision
  double max_linear_vel = 1.0;     // [m/s]
  double max_angular_vel = 2.0;    // [rad/s]
  double max_linear_accel = 3.0;   // [m/s²]
  double max_angular_accel = 6.0;  // [rad/s²]
  double step = 0.01;              // [s] fixed integration step of the sim clock
  // Wheel-odometry drift (off by default): scale errors drawn once per run, white noise per step.
  bool odometry_drift = false;
  double odom_linear_scale_std = 0.02;   // [-]
  double odom_angular_scale_std = 0.03;  // [-]
  double odom_linear_noise = 0.01;       // [m/s] std dev per step
  double odom_angular_noise = 0.02;      // [rad/s] std dev per step
  // Wheel slip (deterministic, on whether or not odometry_drift is): skid-steer wheels turn
  // faster than the body moves, so the odometry over-reads. In vegetation by
  // odom_drag_slip × (1 − slowdown) in translation and rotation (drag makes the wheels slip);
  // in rotation also by odom_turn_slip (skidding in turns: yaw is the dominant drift term).
  // Husky-class on grass: 2–5 % of distance (shared/reference/realism.md).
  double odom_drag_slip = 0.0;  // [-] e.g. 0.4: grass (slow-down 0.9) over-reads by 4 %
  double odom_turn_slip = 0.0;  // [-] e.g. 0.05: 5 % more rotation than the body turned
  int line = 0;                 // line of `start` in the scenario file (for messages)
};

struct WorldConfig {
  std::string file;  // the scenario file, for messages
  GroundConfig ground;
  RowsConfig rows;
  std::vector<PatchConfig> patches;
  std::vector<ObstacleConfig> obstacles;
  RobotConfig robot;
};

//! Default colour range and slow-down factor of a patch kind.
ColourRange defaultColour(PatchKind k);
double defaultSlowdown(PatchKind k);
ColourRange defaultColour(ObstacleKind k);

//! Reads the `world:` mapping. Throws UserError on the first bad key (unknown keys included).
WorldConfig parseWorldConfig(const YamlParams& world);

}  // namespace ob::sim
