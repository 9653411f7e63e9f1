#pragma once
// An Ultralytics YOLO-seg dataset from the simulator (the paper's two classes: 0 obstacle,
// 1 traversable), plus the label and depth images another trainer reads:
//
//   DIR/data.yaml                    path, train/val/test, names {0: obstacle, 1: traversable}
//   DIR/images/<split>/NNNNNN.png    RGB
//   DIR/labels/<split>/NNNNNN.txt    one row per instance region: `<class> x1 y1 ... xn yn`,
//                                    normalised to [0, 1], >= 3 points
//   DIR/masks/<split>/NNNNNN.png     8-bit msgs::Label ids
//   DIR/depth/<split>/NNNNNN.png     16-bit depth [mm], 0 = invalid (the noisy sensor depth)
//   DIR/poses.jsonl                  per frame: split, file, robot pose, camera pose

#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulator.hpp"

namespace ob::sim {

struct DatasetOptions {
  int frames = 100;
  double val_fraction = 0.2;   // share of frames in val/
  double test_fraction = 0.0;  // share of frames in test/
  int min_area = 20;           // [px] smaller regions are not annotated
  double epsilon = 1.0;        // [px] polygon simplification tolerance (Douglas–Peucker)
  double min_clearance = 0.3;  // [m] camera poses keep the robot this far from SOLID objects
};

struct DatasetSummary {
  int train = 0, val = 0, test = 0;
  std::size_t rows = 0;  // polygon rows written
};

//! YOLO-seg rows of one frame. Each visible object whose label is obstacle or traversable
//! (msgs::segClassOf) is an instance; each connected region of it with >= min_area pixels is one
//! row (outer contour; traversable masks are closed with a 5×5 kernel first, so a sward reads as
//! one region, as an annotator would draw it).
std::vector<std::string> yoloRows(const std::vector<std::uint32_t>& objects,
                                  const std::vector<std::uint8_t>& labels, int width, int height,
                                  const DatasetOptions& options);

//! Renders `options.frames` frames from seeded random robot poses (uniform on the ground, yaw
//! uniform, at least min_clearance from SOLID) and writes the dataset into `out_dir`
//! (whole, or nothing on failure). The first frames go to train, then val, then test; a split of
//! less than one train or one val image is a UserError (Ultralytics needs both).
DatasetSummary writeYoloDataset(Simulator& sim, const std::string& out_dir, const DatasetOptions& options,
                                std::uint64_t seed);

}  // namespace ob::sim
