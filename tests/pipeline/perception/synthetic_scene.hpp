#pragma once
// Procedural labelled orchard frames for the perception tests and benchmarks, until the simulator's
// `dataset` output can replace them: a level pinhole camera (the OAK-D's 72 deg HFOV) 0.5 m above
// flat ground, soil with low grass cover, and upright objects at random places — tall-grass and
// weed patches (traversable), bushes, trunks with canopy, rocks, posts (obstacles) — drawn far to
// near. Depth is the true geometry [mm]; labels are msgs::Label ids. Textures, a per-frame
// brightness, an illumination gradient and canopy shadows make a plain colour threshold
// imperfect: bushes and canopy are green, dry grass tips are brown, shadowed grass is dark.

#include <cstdint>
#include <string>

#include "msgs/image.hpp"

namespace ob::test {

struct SyntheticFrame {
  msgs::Image rgb;     // rgb8
  msgs::Image depth;   // 16UC1 [mm], 0 = no return (sky, beyond 20 m)
  msgs::Image labels;  // 8UC1 msgs::Label
  msgs::CameraInfo camera_info;
};

struct SyntheticSceneParams {
  std::uint32_t width = 160;   // [px]
  std::uint32_t height = 100;  // [px]
  double camera_height = 0.5;  // [m] above the ground
  double hfov_deg = 72.0;      // [deg]
  int objects = 14;            // upright objects per frame
  double grass_share = 0.45;   // fraction of the objects that are tall grass or weeds
};

//! One frame; the same (params, seed) always gives the same bytes. Stamp = seed * 0.1 s.
SyntheticFrame makeSyntheticFrame(const SyntheticSceneParams& params, std::uint64_t seed);

//! Writes frames seed0 .. seed0 + count - 1 as an Ultralytics YOLO-seg dataset split under
//! `root` (images/<split>/*.png, labels/<split>/*.txt polygons of the traversable (1) and
//! obstacle (0) instances, depth/<split>/*.png; masks/<split>/*.png only when `with_masks`)
//! and (re)writes data.yaml with names {0: obstacle, 1: traversable}.
void writeSyntheticDataset(const std::string& root, const std::string& split,
                           const SyntheticSceneParams& params, std::uint64_t seed0, int count,
                           bool with_masks);

}  // namespace ob::test
