#include "pipeline/perception/oracle_segmenter.hpp"

#include <opencv2/imgproc.hpp>
#include <random>

#include "common/error.hpp"
#include "common/random.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {
namespace {

constexpr int kTraversable = static_cast<int>(msgs::SegClass::kTraversable);
constexpr int kObstacle = static_cast<int>(msgs::SegClass::kObstacle);
constexpr int kBackground = static_cast<int>(msgs::SegClass::kBackground);

void checkRate(double v, const char* name) {
  if (!(v >= 0.0 && v <= 1.0))
    throw UserError(std::string("oracle: ") + name + ": expected a rate in [0, 1], got " + std::to_string(v));
}

}  // namespace

void OracleParams::validate() const {
  checkRate(instance_drop_rate, "instance_drop_rate");
  checkRate(miss_rate, "miss_rate");
  checkRate(false_traversable_rate, "false_traversable_rate");
  if (tile_px < 1) throw UserError("oracle: tile_px: expected >= 1, got " + std::to_string(tile_px));
  if (!(latency >= 0.0))
    throw UserError("oracle: latency: expected >= 0 [s], got " + std::to_string(latency));
  if (region_closing_px < 0)
    throw UserError("oracle: region_closing_px: expected >= 0, got " + std::to_string(region_closing_px));
  if (min_instance_area < 1)
    throw UserError("oracle: min_instance_area: expected >= 1, got " + std::to_string(min_instance_area));
}

OracleParams OracleParams::fromYaml(const YamlParams& p) {
  OracleParams o;
  o.instance_drop_rate = p.getInRange("instance_drop_rate", o.instance_drop_rate, 0.0, 1.0);
  o.boundary_px = p.getInRange("boundary_px", o.boundary_px, -100, 100);
  o.miss_rate = p.getInRange("miss_rate", o.miss_rate, 0.0, 1.0);
  o.false_traversable_rate = p.getInRange("false_traversable_rate", o.false_traversable_rate, 0.0, 1.0);
  o.tile_px = p.getInRange("tile_px", o.tile_px, 1, 4096);
  o.latency = p.getInRange("latency", o.latency, 0.0, 60.0);
  o.seed = p.get<unsigned long long>("seed", o.seed);
  o.min_instance_area = p.getInRange("min_instance_area", o.min_instance_area, 1, 1 << 24);
  o.region_closing_px = p.getInRange("region_closing_px", o.region_closing_px, 0, 64);
  p.rejectUnknownKeys();
  return o;
}

OracleSegmenter::OracleSegmenter(const OracleParams& params) : params_(params) { params_.validate(); }

Segmentation OracleSegmenter::segment(const SegmenterInput& input) {
  checkSegmenterInput(input, "oracle segmenter");
  if (input.labels == nullptr)
    throw UserError("oracle segmenter: expected the ground-truth label image with the RGB image, got none");
  const msgs::Image& rgb = *input.rgb;
  Rng rng(deriveSeed(params_.seed ^ splitMix64(static_cast<std::uint64_t>(rgb.header.stamp.ns)),
                     "perception.oracle"));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  msgs::Image classes_img = regionSegClasses(*input.labels, params_.region_closing_px);
  cv::Mat classes = toCvMat(classes_img);

  // 1. Drop whole traversable instances.
  if (params_.instance_drop_rate > 0.0) {
    cv::Mat labels;
    const int n = cv::connectedComponents(classes == kTraversable, labels, 8, CV_32S);
    std::vector<bool> dropped(static_cast<std::size_t>(n), false);
    for (int k = 1; k < n; ++k)
      dropped[static_cast<std::size_t>(k)] = uniform(rng) < params_.instance_drop_rate;
    for (int r = 0; r < classes.rows; ++r) {
      const int* l = labels.ptr<int>(r);
      std::uint8_t* c = classes.ptr<std::uint8_t>(r);
      for (int x = 0; x < classes.cols; ++x)
        if (l[x] > 0 && dropped[static_cast<std::size_t>(l[x])]) c[x] = kBackground;
    }
  }

  // 2. Boundary: dilation grows traversable over whatever is next to it (obstacles included);
  //    erosion turns the rim into background (a segmenter unsure of an edge reports nothing
  //    there). The image border is not an edge: grass that runs out of the frame keeps its rim.
  if (params_.boundary_px != 0) {
    const int r = std::abs(params_.boundary_px);
    const cv::Mat disk = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
    const cv::Mat trav = classes == kTraversable;
    cv::Mat changed;
    if (params_.boundary_px > 0) {
      cv::dilate(trav, changed, disk);
      classes.setTo(kTraversable, changed);
    } else {
      cv::erode(trav, changed, disk, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
      classes.setTo(kBackground, trav & ~changed);
    }
  }

  // 3 + 4. Misses and false traversable regions, tile by tile on a grid with a random offset.
  if (params_.miss_rate > 0.0 || params_.false_traversable_rate > 0.0) {
    const int t = params_.tile_px;
    const int ox = std::uniform_int_distribution<int>(0, t - 1)(rng);
    const int oy = std::uniform_int_distribution<int>(0, t - 1)(rng);
    for (int ty = -oy; ty < classes.rows; ty += t) {
      for (int tx = -ox; tx < classes.cols; tx += t) {
        // Always two draws per tile, so one rate does not shift the other's tiles.
        const bool miss = uniform(rng) < params_.miss_rate;
        const bool false_trav = uniform(rng) < params_.false_traversable_rate;
        if (!miss && !false_trav) continue;
        const cv::Rect tile = cv::Rect(tx, ty, t, t) & cv::Rect(0, 0, classes.cols, classes.rows);
        for (int r = tile.y; r < tile.y + tile.height; ++r) {
          std::uint8_t* c = classes.ptr<std::uint8_t>(r);
          for (int x = tile.x; x < tile.x + tile.width; ++x) {
            if (miss && c[x] == kTraversable) {
              c[x] = kBackground;
            } else if (false_trav && c[x] == kObstacle) {
              c[x] = kTraversable;
            }
          }
        }
      }
    }
  }

  Segmentation seg;
  seg.header = rgb.header;
  seg.instances = instancesFromClassImage(
      classes_img, {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle}, params_.min_instance_area);
  // The class image is rebuilt from the instances so that the two always agree.
  seg.classes = composeClassImage(rgb.width, rgb.height, seg.instances);
  seg.classes.header = rgb.header;
  seg.latency = msgs::Duration::fromSeconds(params_.latency);
  return seg;
}

}  // namespace ob::perception
