#include "pipeline/perception/yolo_decode.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {

Letterbox computeLetterbox(int image_width, int image_height, int input_width, int input_height) {
  Letterbox lb;
  lb.image_width = image_width;
  lb.image_height = image_height;
  lb.input_width = input_width;
  lb.input_height = input_height;
  lb.gain = std::min(static_cast<double>(input_height) / image_height,
                     static_cast<double>(input_width) / image_width);
  // Python's round() is round-half-to-even; std::nearbyint is too, in the default rounding mode.
  lb.resized_width = static_cast<int>(std::nearbyint(image_width * lb.gain));
  lb.resized_height = static_cast<int>(std::nearbyint(image_height * lb.gain));
  const double dw = (input_width - lb.resized_width) / 2.0;
  const double dh = (input_height - lb.resized_height) / 2.0;
  lb.pad_top = static_cast<int>(std::nearbyint(dh - 0.1));
  lb.pad_bottom = static_cast<int>(std::nearbyint(dh + 0.1));
  lb.pad_left = static_cast<int>(std::nearbyint(dw - 0.1));
  lb.pad_right = static_cast<int>(std::nearbyint(dw + 0.1));
  return lb;
}

std::vector<YoloDetection> decodeYoloDetections(const float* output0, int rows, int anchors, int nm,
                                                const Letterbox& lb, const YoloDecodeParams& params) {
  const int nc = rows - 4 - nm;
  auto at = [&](int row, int a) { return output0[static_cast<std::size_t>(row) * anchors + a]; };
  std::vector<YoloDetection> candidates;
  for (int a = 0; a < anchors; ++a) {
    int best = 0;
    float score = at(4, a);
    for (int c = 1; c < nc; ++c) {
      if (at(4 + c, a) > score) {
        score = at(4 + c, a);
        best = c;
      }
    }
    if (!(score > params.confidence)) continue;
    YoloDetection d;
    d.class_id = best;
    d.score = score;
    const float cx = at(0, a), cy = at(1, a), w = at(2, a), h = at(3, a);
    d.box_input = {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
    d.coefficients.resize(static_cast<std::size_t>(nm));
    for (int k = 0; k < nm; ++k) d.coefficients[static_cast<std::size_t>(k)] = at(4 + nc + k, a);
    candidates.push_back(std::move(d));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const YoloDetection& a, const YoloDetection& b) { return a.score > b.score; });
  if (static_cast<int>(candidates.size()) > params.max_nms)
    candidates.resize(static_cast<std::size_t>(params.max_nms));

  std::vector<YoloDetection> kept;
  for (auto& d : candidates) {
    if (static_cast<int>(kept.size()) >= params.max_det) break;
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const YoloDetection& k) {
      return k.class_id == d.class_id && iou(k.box_input, d.box_input) > params.iou;
    });
    if (!suppressed) kept.push_back(std::move(d));
  }
  // scale_boxes: remove the padding, undo the gain, clip to the image.
  for (auto& d : kept) {
    auto x = [&](float v) {
      return std::clamp(static_cast<float>((v - lb.pad_left) / lb.gain), 0.0F,
                        static_cast<float>(lb.image_width));
    };
    auto y = [&](float v) {
      return std::clamp(static_cast<float>((v - lb.pad_top) / lb.gain), 0.0F,
                        static_cast<float>(lb.image_height));
    };
    d.box = {x(d.box_input.x1), y(d.box_input.y1), x(d.box_input.x2), y(d.box_input.y2)};
  }
  return kept;
}

std::vector<std::uint8_t> yoloInputMask(const YoloDetection& d, const float* protos, int nm, int mh, int mw,
                                        int input_width, int input_height) {
  const cv::Mat proto_mat(nm, mh * mw, CV_32F, const_cast<float*>(protos));
  const cv::Mat coeffs(1, nm, CV_32F, const_cast<float*>(d.coefficients.data()));
  cv::Mat logits = cv::Mat(coeffs * proto_mat).reshape(1, mh);
  // crop_mask at prototype resolution.
  const double sx = static_cast<double>(mw) / input_width, sy = static_cast<double>(mh) / input_height;
  const double x1 = d.box_input.x1 * sx, x2 = d.box_input.x2 * sx;
  const double y1 = d.box_input.y1 * sy, y2 = d.box_input.y2 * sy;
  for (int r = 0; r < mh; ++r) {
    float* row = logits.ptr<float>(r);
    const bool row_in = r >= y1 && r < y2;
    for (int c = 0; c < mw; ++c)
      if (!(row_in && c >= x1 && c < x2)) row[c] = 0.0F;
  }
  cv::Mat up;
  cv::resize(logits, up, cv::Size(input_width, input_height), 0, 0, cv::INTER_LINEAR);
  const cv::Mat binary = up > 0.0F;
  return std::vector<std::uint8_t>(binary.datastart, binary.dataend);
}

std::vector<Instance> yoloInstances(const std::vector<YoloDetection>& detections, const float* protos, int nm,
                                    int mh, int mw, const Letterbox& lb,
                                    const std::vector<msgs::SegClass>& class_of_id) {
  std::vector<Instance> out;
  // scale_image: the letterbox as the mask sees it (float padding, truncated).
  const double pad_w = (lb.input_width - lb.image_width * lb.gain) / 2.0;
  const double pad_h = (lb.input_height - lb.image_height * lb.gain) / 2.0;
  const cv::Rect unpadded(static_cast<int>(pad_w), static_cast<int>(pad_h),
                          static_cast<int>(lb.input_width - pad_w) - static_cast<int>(pad_w),
                          static_cast<int>(lb.input_height - pad_h) - static_cast<int>(pad_h));
  for (const auto& d : detections) {
    const msgs::SegClass seg_class = d.class_id < static_cast<int>(class_of_id.size())
                                         ? class_of_id[static_cast<std::size_t>(d.class_id)]
                                         : msgs::SegClass::kBackground;
    if (seg_class == msgs::SegClass::kBackground) continue;
    std::vector<std::uint8_t> input_mask =
        yoloInputMask(d, protos, nm, mh, mw, lb.input_width, lb.input_height);
    const cv::Mat binary_input(lb.input_height, lb.input_width, CV_8UC1, input_mask.data());
    cv::Mat resized;
    cv::resize(binary_input(unpadded), resized, cv::Size(lb.image_width, lb.image_height), 0, 0,
               cv::INTER_LINEAR);
    const cv::Mat mask = resized > 127;
    const cv::Rect roi = cv::boundingRect(mask);
    if (roi.empty()) continue;
    Instance inst;
    inst.seg_class = seg_class;
    inst.class_id = d.class_id;
    inst.confidence = d.score;
    inst.box = d.box;
    inst.mask_roi = {roi.x, roi.y, roi.width, roi.height};
    inst.mask = fromCvMat(mask(roi).clone(), msgs::encodings::k8UC1);
    out.push_back(std::move(inst));
  }
  return out;
}

}  // namespace ob::perception
