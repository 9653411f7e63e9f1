#include "pipeline/perception/annotation.hpp"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <unordered_map>

#include "common/error.hpp"
#include "msgs/labels.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {
namespace {

constexpr auto kObstacle = static_cast<std::uint8_t>(msgs::SegClass::kObstacle);
constexpr auto kTraversable = static_cast<std::uint8_t>(msgs::SegClass::kTraversable);

//! An object's obstacle pixels being collected: count, bounding rectangle, first pixel.
struct Pending {
  int area = 0;
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
  std::size_t first = 0;  // v * width + u of its first pixel in raster order
  void add(int u, int v) {
    ++area;
    x0 = std::min(x0, u);
    y0 = std::min(y0, v);
    x1 = std::max(x1, u);
    y1 = std::max(y1, v);
  }
  PixelRect rect() const { return {x0, y0, x1 - x0 + 1, y1 - y0 + 1}; }
};

Instance makeInstance(msgs::SegClass seg_class, const PixelRect& r, const cv::Mat& mask) {
  Instance inst;
  inst.seg_class = seg_class;
  inst.class_id = -1;
  inst.confidence = 1.0F;
  inst.mask_roi = r;
  inst.box = {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.x + r.width),
              static_cast<float>(r.y + r.height)};
  inst.mask = fromCvMat(mask, msgs::encodings::k8UC1);
  return inst;
}

//! Raster index (in an image `width` wide) of the first pixel of component `k` of `components`
//! (CV_32S, whose top-left pixel is the image's pixel (x0, y0)), within its rectangle `r`.
std::size_t firstPixel(const cv::Mat& components, int k, const PixelRect& r, int x0, int y0, int width) {
  const int* row = components.ptr<int>(r.y);
  int u = r.x;
  while (u < r.x + r.width - 1 && row[u] != k) ++u;  // row r.y holds k: the loop stops on it
  return static_cast<std::size_t>(y0 + r.y) * width + x0 + u;
}

//! One instance per 8-connected component of `binary` with at least `min_area` px; `binary` is the
//! part of an image `width` wide whose top-left pixel is (x0, y0).
void componentInstances(const cv::Mat& binary, msgs::SegClass seg_class, int min_area, int x0, int y0,
                        int width, std::vector<std::pair<std::size_t, Instance>>& out) {
  cv::Mat components, stats;
  const int n = connectedComponents8(binary, components, stats);
  for (int k = 1; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < min_area) continue;
    const PixelRect r{stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                      stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT)};
    const cv::Mat mask = components(cv::Rect(r.x, r.y, r.width, r.height)) == k;
    out.emplace_back(firstPixel(components, k, r, x0, y0, width),
                     makeInstance(seg_class, {x0 + r.x, y0 + r.y, r.width, r.height}, mask));
  }
}

//! One instance per 8-connected component of each obstacle label of `ids` (msgs::Label ids). One
//! labelling of the obstacle pixels finds the components of all labels at once; only those where
//! two labels touch (a trunk under its canopy) are split by label, inside their rectangle.
void labelComponentInstances(const cv::Mat& ids, const cv::Mat& classes, int min_area,
                             std::vector<std::pair<std::size_t, Instance>>& out) {
  cv::Mat components, stats, centroids;
  const int n =
      cv::connectedComponentsWithStats(classes == kObstacle, components, stats, centroids, 8, CV_32S);
  for (int k = 1; k < n; ++k) {
    const cv::Rect r(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                     stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    unsigned seen = 0;  // bit per label id found in component k
    for (int v = r.y; v < r.y + r.height; ++v) {
      const int* c = components.ptr<int>(v);
      const std::uint8_t* l = ids.ptr<std::uint8_t>(v);
      for (int u = r.x; u < r.x + r.width; ++u)
        if (c[u] == k) seen |= 1U << l[u];
    }
    const cv::Mat in_k = components(r) == k;
    for (int label = 0; label < msgs::kLabelCount; ++label) {
      if ((seen & (1U << label)) == 0) continue;
      if (seen == (1U << label)) {
        // The whole component is one label: it is the instance.
        if (stats.at<int>(k, cv::CC_STAT_AREA) < min_area) continue;
        out.emplace_back(firstPixel(components, k, {r.x, r.y, r.width, r.height}, 0, 0, ids.cols),
                         makeInstance(msgs::SegClass::kObstacle, {r.x, r.y, r.width, r.height}, in_k));
      } else {
        componentInstances(in_k & (ids(r) == label), msgs::SegClass::kObstacle, min_area, r.x, r.y, ids.cols,
                           out);
      }
    }
  }
}

//! One instance per scene object id over the obstacle pixels of `classes`.
void objectInstances(const cv::Mat& classes, const std::vector<std::uint32_t>& objects, int min_area,
                     std::vector<std::pair<std::size_t, Instance>>& out) {
  const int width = classes.cols;
  std::unordered_map<std::uint32_t, Pending> pending;
  std::vector<std::uint32_t> order;  // ids in raster order of their first obstacle pixel
  std::uint32_t last_id = 0;
  Pending* last = nullptr;
  for (int v = 0; v < classes.rows; ++v) {
    const std::uint8_t* c = classes.ptr<std::uint8_t>(v);
    const std::uint32_t* o = objects.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      if (c[u] != kObstacle) continue;
      if (last == nullptr || o[u] != last_id) {
        auto [it, inserted] = pending.try_emplace(o[u]);
        if (inserted) {
          it->second.first = static_cast<std::size_t>(v) * width + u;
          order.push_back(o[u]);
        }
        last_id = o[u];
        last = &it->second;
      }
      last->add(u, v);
    }
  }
  for (const std::uint32_t id : order) {
    const Pending& p = pending.at(id);
    if (p.area < min_area) continue;
    const PixelRect r = p.rect();
    cv::Mat mask(r.height, r.width, CV_8UC1);
    for (int v = 0; v < r.height; ++v) {
      const std::uint8_t* c = classes.ptr<std::uint8_t>(r.y + v) + r.x;
      const std::uint32_t* o = objects.data() + static_cast<std::size_t>(r.y + v) * width + r.x;
      std::uint8_t* m = mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < r.width; ++u) m[u] = c[u] == kObstacle && o[u] == id ? 255 : 0;
    }
    out.emplace_back(p.first, makeInstance(msgs::SegClass::kObstacle, r, mask));
  }
}

void checkLabels(const msgs::Image& labels, const char* who) {
  if (labels.encoding != msgs::encodings::k8UC1 && labels.encoding != msgs::encodings::kMono8)
    throw UserError(std::string(who) + ": expected an 8UC1 label image, got encoding '" + labels.encoding +
                    "'");
}

}  // namespace

Annotation annotateFrame(const msgs::Image& labels, const std::vector<std::uint32_t>* objects, int closing_px,
                         int min_area) {
  checkLabels(labels, "annotateFrame");
  const std::size_t pixels = static_cast<std::size_t>(labels.width) * labels.height;
  if (objects != nullptr && objects->size() != pixels)
    throw UserError("annotateFrame: expected one object id per pixel of the " + std::to_string(labels.width) +
                    "x" + std::to_string(labels.height) + " label image, got " +
                    std::to_string(objects->size()));
  Annotation a;
  a.classes = regionSegClasses(labels, closing_px);
  const cv::Mat classes = toCvMat(a.classes);

  std::vector<std::pair<std::size_t, Instance>> found;
  if (objects != nullptr) {
    objectInstances(classes, *objects, min_area, found);
  } else {
    labelComponentInstances(toCvMat(labels), classes, min_area, found);
  }
  componentInstances(classes == kTraversable, msgs::SegClass::kTraversable, min_area, 0, 0, classes.cols,
                     found);

  // Distinct instances never share a pixel, so their first pixels order them totally.
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  a.instances.reserve(found.size());
  for (auto& f : found) a.instances.push_back(std::move(f.second));
  return a;
}

msgs::Image annotatedLabels(const msgs::Image& labels, const msgs::Image& classes) {
  checkLabels(labels, "annotatedLabels");
  if (classes.width != labels.width || classes.height != labels.height)
    throw UserError("annotatedLabels: expected a class image of the label image's size");
  msgs::Image out = labels;
  cv::Mat components;
  const int n = cv::connectedComponents(toCvMat(classes) == kTraversable, components, 8, CV_32S);
  // Per region: how many of its pixels are grass and how many weeds.
  std::vector<int> grass(static_cast<std::size_t>(n), 0), weeds(static_cast<std::size_t>(n), 0);
  const auto g = static_cast<std::uint8_t>(msgs::Label::kGrass);
  const auto w = static_cast<std::uint8_t>(msgs::Label::kWeeds);
  for (std::uint32_t v = 0; v < labels.height; ++v) {
    const std::uint8_t* l = labels.row<std::uint8_t>(v);
    const int* k = components.ptr<int>(static_cast<int>(v));
    for (std::uint32_t u = 0; u < labels.width; ++u) {
      if (l[u] == g) ++grass[static_cast<std::size_t>(k[u])];
      if (l[u] == w) ++weeds[static_cast<std::size_t>(k[u])];
    }
  }
  for (std::uint32_t v = 0; v < labels.height; ++v) {
    std::uint8_t* l = out.row<std::uint8_t>(v);
    const std::uint8_t* c = classes.row<std::uint8_t>(v);
    const int* k = components.ptr<int>(static_cast<int>(v));
    for (std::uint32_t u = 0; u < labels.width; ++u) {
      if (c[u] != kTraversable || msgs::segClassOf(l[u]) == msgs::SegClass::kTraversable) continue;
      const auto r = static_cast<std::size_t>(k[u]);
      l[u] = weeds[r] > grass[r] ? w : g;
    }
  }
  return out;
}

}  // namespace ob::perception
