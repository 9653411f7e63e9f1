#pragma once
// The segmenter interface: RGB (optionally depth, and for the oracle the ground-truth labels) in;
// a per-pixel class image (the paper's traversable / obstacle, plus background) and instances
// with confidence out. Back-ends: oracle_segmenter.hpp, forest_segmenter.hpp,
// yolo_segmenter.hpp, external_segmenter.hpp; makeSegmenter() (segmenter_factory.hpp) picks one by name.

#include <cstdint>
#include <string>
#include <vector>

#include "msgs/image.hpp"
#include "msgs/labels.hpp"
#include "msgs/time.hpp"

namespace ob::perception {

//! An axis-aligned box in image pixels: [x1, x2) x [y1, y2), (0, 0) the top-left pixel's corner.
struct BoundingBox {
  float x1 = 0.0F;
  float y1 = 0.0F;
  float x2 = 0.0F;
  float y2 = 0.0F;
  float width() const { return x2 - x1; }
  float height() const { return y2 - y1; }
  float area() const { return width() > 0 && height() > 0 ? width() * height() : 0.0F; }
};
//! Intersection over union of two boxes (0 when either is empty).
float iou(const BoundingBox& a, const BoundingBox& b);

//! An integer pixel rectangle [x, x + width) x [y, y + height).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

//! One detected region of one class.
struct Instance {
  msgs::SegClass seg_class = msgs::SegClass::kBackground;
  int class_id = -1;        // the back-end's own class index (YOLO class), -1 if none
  float confidence = 0.0F;  // [0, 1]
  BoundingBox box;          // [px] in the input image
  PixelRect mask_roi;       // where `mask` lies in the input image [px]
  msgs::Image mask;         // 8UC1, mask_roi.width x mask_roi.height, 255 inside, 0 outside
};

//! What a segmenter returns for one image.
struct Segmentation {
  msgs::Header header;  // the RGB image's
  //! 8UC1 image of msgs::SegClass values, the RGB image's size. Traversable where any traversable
  //! instance covers the pixel (the paper's OR-merge), else obstacle where an obstacle instance
  //! does, else background.
  msgs::Image classes;
  std::vector<Instance> instances;
  //! Simulated processing delay [ns] (the oracle's `latency`): the pipeline hands the result on
  //! at header.stamp + latency. Real back-ends report 0 here; their wall time is measured apart.
  msgs::Duration latency;
};

//! The images one segmentation call sees. RGB is required; depth (aligned with RGB) and the
//! ground-truth label image (8UC1 msgs::Label ids, the simulator renders it) are optional.
struct SegmenterInput {
  const msgs::Image* rgb = nullptr;
  const msgs::Image* depth = nullptr;
  const msgs::Image* labels = nullptr;
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  //! Back-end name as makeSegmenter() takes it ("oracle", "forest", "yolov8-onnx", "external").
  virtual std::string name() const = 0;
  //! True when segment() needs SegmenterInput::labels (the oracle).
  virtual bool needsLabels() const { return false; }
  //! True when the back-end uses depth when it is given.
  virtual bool usesDepth() const { return false; }
  //! The RGB camera's intrinsics, when the caller knows them (PerceptionPipeline::setCameraInfo
  //! forwards them). Back-ends that hand them on (external) keep them; the others ignore them.
  virtual void setCameraInfo(const msgs::CameraInfo& /*info*/) {}
  //! Segments one frame. Throws UserError for input it cannot work with (encoding, a size that
  //! does not match, labels missing for the oracle), naming what was expected.
  virtual Segmentation segment(const SegmenterInput& input) = 0;
};

//! Checks that `rgb` is an rgb8 or bgr8 image and that depth/labels, when given, have its size;
//! throws UserError naming `who` and the sizes otherwise.
void checkSegmenterInput(const SegmenterInput& input, const std::string& who);

//! The class image of a set of instances over a width x height image (see Segmentation::classes).
msgs::Image composeClassImage(std::uint32_t width, std::uint32_t height,
                              const std::vector<Instance>& instances);

//! OR of the masks of every instance of `seg_class`: 8UC1, 255 inside, the image's size.
msgs::Image mergeInstanceMasks(std::uint32_t width, std::uint32_t height,
                               const std::vector<Instance>& instances, msgs::SegClass seg_class);

//! Instances from a class image: one per 8-connected component of each class in `wanted` of at least
//! `min_area` px; confidence = mean of `confidence` (a 32FC1 image, or 1 when null) over it.
std::vector<Instance> instancesFromClassImage(const msgs::Image& classes,
                                              const std::vector<msgs::SegClass>& wanted, int min_area,
                                              const msgs::Image* confidence = nullptr);

//! The paper's classes of a ground-truth label image (segClassOf per pixel), 8UC1.
msgs::Image segClassesOfLabels(const msgs::Image& labels);

//! Region-level truth: segClassesOfLabels(), then background pixels enclosed by traversable ones
//! (ground seen between grass blades) become traversable — a morphological closing of the
//! traversable class with a disk of radius `closing_px` that never overwrites an obstacle pixel.
//! The simulator labels every pixel exactly; annotators (the paper's Fig. 6) draw regions, and
//! YOLOv8-seg's masks come from prototypes at stride 4, so a segmenter's masks are regions too.
//! `closing_px` 0 returns the pixel-exact classes.
msgs::Image regionSegClasses(const msgs::Image& labels, int closing_px);

}  // namespace ob::perception
