#pragma once
// ASCII maps with a path drawn in, and world poses of cells, for the planner and navigation tests
// (on top of ascii_costmap.hpp).

#include <string>
#include <vector>

#include "pipeline/costmap/costmap_2d.hpp"
#include "planner/path.hpp"
#include "tests/support/ascii_costmap.hpp"

namespace ob::test {

//! The map as ASCII art with the cells of `path` drawn as '*' (start 'S', end 'E').
inline std::string drawPath(const costmap::Costmap2D& map, const std::vector<msgs::Pose2D>& path) {
  std::string art = toAscii(map);
  const unsigned w = map.getSizeInCellsX() + 1;  // + '\n'
  const unsigned h = map.getSizeInCellsY();
  for (std::size_t i = 0; i < path.size(); ++i) {
    unsigned mx = 0, my = 0;
    if (!map.worldToMap(path[i].x, path[i].y, mx, my)) continue;
    const char c = i == 0 ? 'S' : (i + 1 == path.size() ? 'E' : '*');
    art[(h - 1 - my) * w + mx] = c;
  }
  return art;
}

inline std::string drawCells(const costmap::Costmap2D& map, const std::vector<costmap::MapLocation>& cells) {
  std::vector<msgs::Pose2D> poses;
  for (const auto& c : cells) {
    const auto w = map.mapToWorld(c.x, c.y);
    poses.push_back({w.x, w.y, 0.0});
  }
  return drawPath(map, poses);
}

//! World pose of the centre of the first `c` in the art.
inline msgs::Pose2D poseOfChar(const costmap::Costmap2D& map, const std::string& art, char c,
                               double theta = 0.0) {
  const auto cell = findChar(art, c);
  const auto w = map.mapToWorld(cell.x, cell.y);
  return {w.x, w.y, theta};
}

}  // namespace ob::test
