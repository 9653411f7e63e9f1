#pragma once
// An Ultralytics YOLO-seg dataset from the simulator (the paper's two classes: 0 obstacle,
// 1 traversable), plus the label and depth images another trainer reads:
//
//   DIR/data.yaml                    train/val/test, names {0: obstacle, 1: traversable}; no
//                                    `path:`, so Ultralytics takes this file's folder as the
//                                    dataset root and the folder can be moved
//   DIR/images/<split>/NNNNNN.png    RGB
//   DIR/labels/<split>/NNNNNN.txt    one row per instance: `<class> x1 y1 ... xn yn`,
//                                    normalised to [0, 1], >= 3 points
//   DIR/masks/<split>/NNNNNN.png     8-bit msgs::Label ids, region-level (see below)
//   DIR/depth/<split>/NNNNNN.png     16-bit depth [mm], 0 = invalid (the noisy sensor depth)
//   DIR/poses.jsonl                  per frame: split, file, robot pose, camera pose
//
// One ground truth (docs/perception.md "Ground truth"): every frame is annotated by
// perception::annotateFrame(labels, objects, kAnnotationClosingPx, min_area), and both files
// derive from that annotation. The polygons are the contours of its instances (an obstacle per
// scene object, a vegetation region per connected component), one row each: the outer contour,
// with the contours of its holes and of its other parts (an object the grass splits in two)
// joined to it by bridges, as Ultralytics joins COCO objects of several parts; rasterised with
// cv2.fillPoly (even-odd) the holes stay holes. masks/ is
// perception::annotatedLabels(): the rendered label ids with the ground and sky pixels that the
// annotation calls traversable given their region's vegetation label, so that
// segClassesOfLabels(masks) is the annotation's class image exactly, and closing it again
// (regionSegClasses(masks, 4)) changes nothing. This is why the writer lives in the runner: the
// simulator renders, perception annotates, and sim/ may not use perception/.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/perception/annotation.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {

struct DatasetOptions {
  int frames = 100;
  double val_fraction = 0.2;                        // share of frames in val/
  double test_fraction = 0.0;                       // share of frames in test/
  int min_area = perception::kAnnotationMinAreaPx;  // [px] smaller instances get no polygon (their pixels
                                                    // stay in masks/)
  //! [px] polygon simplification tolerance (Douglas–Peucker). 1 px lost up to 12 % of the IoU
  //! of a small vegetation patch against masks/; 0.5 keeps every rendered frame >= 0.97.
  double epsilon = 0.5;
  double min_clearance = 0.3;      // [m] camera poses keep the robot this far from SOLID objects
  std::function<void()> on_frame;  // called after each frame is written (progress); no part of the data
};

struct DatasetSummary {
  int train = 0, val = 0, test = 0;
  std::size_t rows = 0;  // polygon rows written
};

//! YOLO-seg rows of one annotated frame: one per instance, in the annotation's order — its
//! contours (outer ones and holes) simplified by `epsilon` [px] and bridged into one polygon;
//! contours that simplify to fewer than 3 points are left out, and an instance with none left
//! gets no row. Class 0 obstacle, 1 traversable (msgs::SegClass).
std::vector<std::string> yoloRows(const perception::Annotation& annotation, double epsilon);

//! Renders `options.frames` frames from seeded random robot poses (uniform on the ground, yaw
//! uniform, at least min_clearance from SOLID) and writes the dataset into `out_dir`
//! (whole, or nothing on failure). The first frames go to train, then val, then test; a split of
//! less than one train or one val image is a UserError (Ultralytics needs both).
DatasetSummary writeYoloDataset(sim::Simulator& sim, const std::string& out_dir,
                                const DatasetOptions& options, std::uint64_t seed);

}  // namespace ob::runner
