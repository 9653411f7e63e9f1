#include "sim/top_down_map.hpp"

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "msgs/labels.hpp"

namespace ob::sim {

msgs::Image renderTopDownMap(const Scene& scene, const msgs::Pose2D* robot,
                             const std::vector<Vec2>& robot_footprint, double res) {
  const Ground& g = scene.ground();
  const int w = std::max(1, static_cast<int>(std::ceil((g.max.x - g.min.x) / res)));
  const int h = std::max(1, static_cast<int>(std::ceil((g.max.y - g.min.y) / res)));
  const auto colour = [](msgs::Label l, double k = 1.0) {
    const auto& c = msgs::labelInfo(l).rgb;
    return cv::Scalar(c[0] * k, c[1] * k, c[2] * k);
  };
  cv::Mat img(h, w, CV_8UC3, colour(msgs::Label::kGround));
  // Sub-pixel precision for polygon vertices (shift 4 bits).
  constexpr int kShift = 4;
  const auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((x - g.min.x) / res * (1 << kShift))),
                     static_cast<int>(std::lround((g.max.y - y) / res * (1 << kShift))));
  };
  const auto polygon = [&](const std::vector<Vec2>& poly) {
    std::vector<cv::Point> pts;
    for (const Vec2& p : poly) pts.push_back(px(p.x, p.y));
    return pts;
  };
  // Patches first, then canopies (outline only), then SOLID objects on top.
  for (const SceneObject& o : scene.objects()) {
    if (o.info.kind == ObjectKind::kGrass || o.info.kind == ObjectKind::kWeeds ||
        o.info.kind == ObjectKind::kBushFoliage) {
      const std::vector<std::vector<cv::Point>> polys{polygon(o.info.footprint)};
      cv::fillPoly(img, polys, colour(o.info.label), cv::LINE_AA, kShift);
    }
  }
  for (const SceneObject& o : scene.objects()) {
    if (o.info.kind != ObjectKind::kCanopy) continue;
    const std::vector<std::vector<cv::Point>> polys{polygon(o.info.footprint)};
    cv::polylines(img, polys, true, colour(o.info.label), 1, cv::LINE_AA, kShift);
  }
  for (const SceneObject& o : scene.objects()) {
    if (o.info.group != kGroupSolid || o.info.footprint.size() < 3) continue;
    const std::vector<cv::Point> poly = polygon(o.info.footprint);
    cv::fillConvexPoly(img, poly, colour(o.info.label, o.info.hidden ? 0.6 : 1.0), cv::LINE_AA, kShift);
  }
  if (robot) {
    const double c = std::cos(robot->theta), s = std::sin(robot->theta);
    std::vector<Vec2> fp;
    for (const Vec2& p : robot_footprint)
      fp.push_back({robot->x + c * p.x - s * p.y, robot->y + s * p.x + c * p.y});
    const std::vector<std::vector<cv::Point>> polys{polygon(fp)};
    cv::polylines(img, polys, true, cv::Scalar(30, 60, 230), 2, cv::LINE_AA, kShift);
    cv::line(img, px(robot->x, robot->y), px(robot->x + 0.6 * c, robot->y + 0.6 * s), cv::Scalar(30, 60, 230),
             2, cv::LINE_AA, kShift);
  }
  msgs::Image out =
      msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), msgs::encodings::kRgb8);
  for (int v = 0; v < h; ++v)
    std::memcpy(out.row<std::uint8_t>(static_cast<std::uint32_t>(v)), img.ptr(v), out.step);
  return out;
}

}  // namespace ob::sim
