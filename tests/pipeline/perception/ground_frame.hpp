#pragma once
// A camera frame of flat ground (z = 0 in odom) with a rectangle of grass, rendered from the
// exact geometry, for the end-to-end tests: "a frame of grass in front of the robot clears
// exactly those costmap cells".

#include <set>
#include <utility>

#include "msgs/geometry.hpp"
#include "tests/pipeline/perception/synthetic_scene.hpp"

namespace ob::test {

struct GroundFrame {
  SyntheticFrame frame;  // 160 x 100: rgb (unused by the oracle), depth [mm], labels
  //! Costmap cells (floor(x / res), floor(y / res)) [cells, odom] the grass pixels' ground points
  //! fall in.
  std::set<std::pair<int, int>> grass_cells;
};

//! The camera's optical frame at `optical_in_odom`; grass where the ground point lies inside
//! [gx0, gx1] x [gy0, gy1] [m, odom] shrunk by 1 cm, so no point sits on a cell edge and the
//! 1-mm depth rounding cannot move one into a neighbouring cell. Ground elsewhere, sky above the
//! horizon and beyond 30 m (depth 0).
GroundFrame renderGroundFrame(const msgs::Pose& optical_in_odom, double gx0, double gy0, double gx1,
                              double gy1, double res);

}  // namespace ob::test
