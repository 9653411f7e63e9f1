#include "pipeline/perception/overlay.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {

msgs::Image renderOverlay(const msgs::Image& rgb, const Segmentation& segmentation) {
  cv::Mat image = toCvMat(rgb).clone();
  if (rgb.encoding == msgs::encodings::kBgr8) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  const cv::Mat classes = toCvMat(segmentation.classes);
  const cv::Vec3b green(40, 220, 40), red(230, 40, 40);  // RGB
  for (int v = 0; v < image.rows; ++v) {
    auto* px = image.ptr<cv::Vec3b>(v);
    const auto* c = classes.ptr<std::uint8_t>(v);
    for (int u = 0; u < image.cols; ++u) {
      if (c[u] == static_cast<std::uint8_t>(msgs::SegClass::kTraversable)) {
        px[u] = px[u] / 2 + green / 2;
      } else if (c[u] == static_cast<std::uint8_t>(msgs::SegClass::kObstacle)) {
        px[u] = px[u] / 2 + red / 2;
      }
    }
  }
  for (const auto& inst : segmentation.instances) {
    const bool trav = inst.seg_class == msgs::SegClass::kTraversable;
    const cv::Scalar colour = trav ? cv::Scalar(40, 255, 40) : cv::Scalar(255, 60, 60);
    const cv::Point p1(static_cast<int>(inst.box.x1), static_cast<int>(inst.box.y1));
    const cv::Point p2(static_cast<int>(inst.box.x2) - 1, static_cast<int>(inst.box.y2) - 1);
    cv::rectangle(image, p1, p2, colour, 1);
    if (inst.box.width() < 48) continue;  // too small for a readable label
    char label[48];
    std::snprintf(label, sizeof(label), "%s %.2f", trav ? "traversable" : "obstacle", inst.confidence);
    cv::putText(image, label, p1 + cv::Point(2, 11), cv::FONT_HERSHEY_PLAIN, 0.8, colour, 1, cv::LINE_AA);
  }
  return fromCvMat(image, msgs::encodings::kRgb8, rgb.header);
}

}  // namespace ob::perception
