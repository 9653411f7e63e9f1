#pragma once
// Decoding a YOLOv8-seg model's outputs the way Ultralytics does (ultralytics/utils/ops.py:
// non_max_suppression, process_mask, scale_boxes, scale_image; data/augment.py: LetterBox):
//   output0 [1, 4 + nc + nm, N]: cx, cy, w, h [input px], nc class scores (already sigmoid, no
//            objectness), nm mask coefficients;
//   output1 [1, nm, mh, mw]: mask prototypes.
// Sizes (input, nc, nm, N, mh, mw) all come from the tensors, none is assumed.

#include <cstdint>
#include <vector>

#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! Ultralytics LetterBox(auto=False, scaleup=True, center=True): scale to fit the model input,
//! pad the rest evenly with grey 114.
struct Letterbox {
  int image_width = 0, image_height = 0;  // [px] original
  int input_width = 0, input_height = 0;  // [px] model input
  double gain = 1.0;                      // input px per image px
  int resized_width = 0, resized_height = 0;
  int pad_left = 0, pad_top = 0, pad_right = 0, pad_bottom = 0;  // [px]
};
Letterbox computeLetterbox(int image_width, int image_height, int input_width, int input_height);

struct YoloDecodeParams {
  float confidence = 0.25F;  // keep a box when its best class score is > this (predict's default)
  float iou = 0.7F;          // NMS IoU threshold (Ultralytics' default)
  int max_det = 300;         // at most this many detections
  int max_nms = 30000;       // at most this many boxes go into NMS (highest scores first)
};

struct YoloDetection {
  int class_id = 0;
  float score = 0.0F;
  BoundingBox box_input;            // [px] in the model input (letterboxed) image
  BoundingBox box;                  // [px] in the original image, clipped to it
  std::vector<float> coefficients;  // nm mask coefficients
};

//! Candidates with score > confidence, best class only, class-aware NMS (a box is suppressed by a
//! higher-scoring box of the same class with IoU > iou), sorted by score, at most max_det.
//! `output0` holds rows x anchors floats (row-major), rows = 4 + nc + nm.
std::vector<YoloDetection> decodeYoloDetections(const float* output0, int rows, int anchors, int nm,
                                                const Letterbox& letterbox, const YoloDecodeParams& params);

//! One detection's mask at the model's input resolution (Ultralytics process_mask with
//! upsample=True): coefficients . prototypes, zeroed outside the box scaled to prototype
//! resolution (crop_mask: columns c with x1 <= c < x2, rows likewise), bilinearly upsampled to
//! input_width x input_height (half-pixel centres, as align_corners=False), > 0. Row-major 0/255.
std::vector<std::uint8_t> yoloInputMask(const YoloDetection& detection, const float* protos, int nm, int mh,
                                        int mw, int input_width, int input_height);

//! The instance mask of each detection in the original image (8UC1 0/255, ROI = the mask's
//! bounding rectangle): yoloInputMask, letterbox removed and resized to the image (scale_image:
//! bilinear, then >= half). Detections of classes mapped to background are left out.
//! `protos` holds nm x mh x mw floats.
std::vector<Instance> yoloInstances(const std::vector<YoloDetection>& detections, const float* protos, int nm,
                                    int mh, int mw, const Letterbox& letterbox,
                                    const std::vector<msgs::SegClass>& class_of_id);

}  // namespace ob::perception
