#include "pipeline/perception/segmentation.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {
namespace {

std::string sizeOf(const msgs::Image& im) {
  return std::to_string(im.width) + "x" + std::to_string(im.height);
}

void orInto(cv::Mat& full, const Instance& inst) {
  if (inst.mask.empty()) return;
  const cv::Rect roi(inst.mask_roi.x, inst.mask_roi.y, inst.mask_roi.width, inst.mask_roi.height);
  const cv::Rect clipped = roi & cv::Rect(0, 0, full.cols, full.rows);
  if (clipped.empty()) return;
  const cv::Mat mask = toCvMat(inst.mask);
  cv::Mat dst = full(clipped);
  cv::bitwise_or(dst, mask(clipped - roi.tl()), dst);
}

}  // namespace

float iou(const BoundingBox& a, const BoundingBox& b) {
  const float iw = std::min(a.x2, b.x2) - std::max(a.x1, b.x1);
  const float ih = std::min(a.y2, b.y2) - std::max(a.y1, b.y1);
  if (iw <= 0 || ih <= 0) return 0.0F;
  const float inter = iw * ih;
  const float uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0F;
}

void checkSegmenterInput(const SegmenterInput& input, const std::string& who) {
  if (input.rgb == nullptr || input.rgb->empty()) throw UserError(who + ": expected an RGB image, got none");
  const msgs::Image& rgb = *input.rgb;
  if (rgb.encoding != msgs::encodings::kRgb8 && rgb.encoding != msgs::encodings::kBgr8)
    throw UserError(who + ": expected an rgb8 or bgr8 image, got encoding '" + rgb.encoding + "'");
  if (input.depth != nullptr && (input.depth->width != rgb.width || input.depth->height != rgb.height))
    throw UserError(who + ": expected a depth image aligned with the " + sizeOf(rgb) + " RGB image, got " +
                    sizeOf(*input.depth));
  if (input.labels != nullptr) {
    if (input.labels->width != rgb.width || input.labels->height != rgb.height)
      throw UserError(who + ": expected a label image of the RGB image's size " + sizeOf(rgb) + ", got " +
                      sizeOf(*input.labels));
    if (input.labels->encoding != msgs::encodings::k8UC1 && input.labels->encoding != msgs::encodings::kMono8)
      throw UserError(who + ": expected an 8UC1 label image, got encoding '" + input.labels->encoding + "'");
  }
}

msgs::Image mergeInstanceMasks(std::uint32_t width, std::uint32_t height,
                               const std::vector<Instance>& instances, msgs::SegClass seg_class) {
  msgs::Image out = msgs::Image::make(width, height, msgs::encodings::k8UC1);
  cv::Mat full = toCvMat(out);
  for (const auto& inst : instances)
    if (inst.seg_class == seg_class) orInto(full, inst);
  return out;
}

msgs::Image composeClassImage(std::uint32_t width, std::uint32_t height,
                              const std::vector<Instance>& instances) {
  msgs::Image out = msgs::Image::make(width, height, msgs::encodings::k8UC1);
  std::fill(out.data.begin(), out.data.end(), static_cast<std::uint8_t>(msgs::SegClass::kBackground));
  cv::Mat classes = toCvMat(out);
  const msgs::Image obstacle = mergeInstanceMasks(width, height, instances, msgs::SegClass::kObstacle);
  const msgs::Image traversable = mergeInstanceMasks(width, height, instances, msgs::SegClass::kTraversable);
  classes.setTo(static_cast<int>(msgs::SegClass::kObstacle), toCvMat(obstacle));
  classes.setTo(static_cast<int>(msgs::SegClass::kTraversable), toCvMat(traversable));
  return out;
}

std::vector<Instance> instancesFromClassImage(const msgs::Image& classes,
                                              const std::vector<msgs::SegClass>& wanted, int min_area,
                                              const msgs::Image* confidence) {
  std::vector<Instance> out;
  const cv::Mat cls = toCvMat(classes);
  for (const msgs::SegClass c : wanted) {
    cv::Mat binary = cls == static_cast<int>(c);
    cv::Mat labels, stats;
    const int n = connectedComponents8(binary, labels, stats);
    for (int k = 1; k < n; ++k) {
      const int area = stats.at<int>(k, cv::CC_STAT_AREA);
      if (area < min_area) continue;
      Instance inst;
      inst.seg_class = c;
      inst.mask_roi = {stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                       stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT)};
      const cv::Rect roi(inst.mask_roi.x, inst.mask_roi.y, inst.mask_roi.width, inst.mask_roi.height);
      inst.box = {static_cast<float>(roi.x), static_cast<float>(roi.y), static_cast<float>(roi.x + roi.width),
                  static_cast<float>(roi.y + roi.height)};
      const cv::Mat component = labels(roi) == k;
      inst.mask = fromCvMat(component, msgs::encodings::k8UC1);
      inst.confidence =
          confidence ? static_cast<float>(cv::mean(toCvMat(*confidence)(roi), component)[0]) : 1.0F;
      out.push_back(std::move(inst));
    }
  }
  return out;
}

msgs::Image segClassesOfLabels(const msgs::Image& labels) {
  msgs::Image out = msgs::Image::make(labels.width, labels.height, msgs::encodings::k8UC1, labels.header);
  for (std::uint32_t v = 0; v < labels.height; ++v) {
    const std::uint8_t* in = labels.row<std::uint8_t>(v);
    std::uint8_t* o = out.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < labels.width; ++u)
      o[u] = static_cast<std::uint8_t>(msgs::segClassOf(in[u]));
  }
  return out;
}

msgs::Image regionSegClasses(const msgs::Image& labels, int closing_px) {
  // A run closes every segmented frame twice: the oracle segmenter degrades this truth, and the
  // runner scores it against the same truth (annotateFrame). The last labels and result are
  // kept (per thread), and the same label pixels with the same radius give a copy of the result.
  struct Last {
    msgs::Image labels;
    int closing_px = -1;
    msgs::Image classes;
  };
  thread_local Last last;
  if (closing_px > 0 && last.closing_px == closing_px && last.labels.width == labels.width &&
      last.labels.height == labels.height && last.labels.step == labels.step &&
      last.labels.encoding == labels.encoding && last.labels.data == labels.data) {
    msgs::Image out = last.classes;
    out.header = labels.header;
    return out;
  }
  msgs::Image out = segClassesOfLabels(labels);
  if (closing_px <= 0) return out;
  cv::Mat classes = toCvMat(out);
  const auto traversable = static_cast<std::uint8_t>(msgs::SegClass::kTraversable);
  const auto background = static_cast<std::uint8_t>(msgs::SegClass::kBackground);
  const cv::Mat disk =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * closing_px + 1, 2 * closing_px + 1));
  cv::Mat closed;
  cv::morphologyEx(classes == traversable, closed, cv::MORPH_CLOSE, disk);
  classes.setTo(traversable, closed & (classes == background));
  last.labels = labels;
  last.closing_px = closing_px;
  last.classes = out;
  return out;
}

}  // namespace ob::perception
