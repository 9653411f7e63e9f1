#include "tests/pipeline/perception/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "common/random.hpp"
#include "msgs/geometry.hpp"
#include "msgs/labels.hpp"

namespace ob::test {
namespace {

using msgs::Label;

//! Smooth value noise in [0, 1] on a unit lattice (bilinear between hashed corners).
double valueNoise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  auto corner = [&](std::int64_t a, std::int64_t b) {
    const std::uint64_t h =
        splitMix64(seed ^ splitMix64(static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ULL +
                                     static_cast<std::uint64_t>(b)));
    return static_cast<double>(h >> 11) / 9007199254740992.0;
  };
  const double tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = corner(ix, iy) + sx * (corner(ix + 1, iy) - corner(ix, iy));
  const double b = corner(ix, iy + 1) + sx * (corner(ix + 1, iy + 1) - corner(ix, iy + 1));
  return a + sy * (b - a);
}

enum class Kind { kTallGrass, kWeeds, kBush, kTree, kRock, kPost };

struct Object {
  Kind kind;
  double x;       // [m] lateral, camera right
  double z;       // [m] forward
  double width;   // [m]
  double height;  // [m]
  std::uint64_t texture_seed;
};

struct Rgb {
  double r, g, b;
};

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

}  // namespace

SyntheticFrame makeSyntheticFrame(const SyntheticSceneParams& params, std::uint64_t seed) {
  Rng rng = makeRng(seed, "test.synthetic_scene");
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int w = static_cast<int>(params.width), h = static_cast<int>(params.height);
  const double f = params.width / (2.0 * std::tan(params.hfov_deg * M_PI / 360.0));
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
  const double hc = params.camera_height;

  SyntheticFrame frame;
  msgs::Header header;
  header.stamp = msgs::Time::fromSeconds(0.1 * static_cast<double>(seed));
  header.frame_id = msgs::frames::kCameraOptical;
  frame.rgb = msgs::Image::make(params.width, params.height, msgs::encodings::kRgb8, header);
  frame.depth = msgs::Image::make(params.width, params.height, msgs::encodings::k16UC1, header);
  frame.labels = msgs::Image::make(params.width, params.height, msgs::encodings::k8UC1, header);
  frame.camera_info.header = header;
  frame.camera_info.width = params.width;
  frame.camera_info.height = params.height;
  const double k[9] = {f, 0, cx, 0, f, cy, 0, 0, 1};
  const double p[12] = {f, 0, cx, 0, 0, f, cy, 0, 0, 0, 1, 0};
  std::copy(k, k + 9, frame.camera_info.k);
  std::copy(p, p + 12, frame.camera_info.p);

  // Per-pixel colour before lighting, label and depth [m] (0 = none).
  std::vector<Rgb> albedo(static_cast<std::size_t>(w * h));
  std::vector<Label> label(static_cast<std::size_t>(w * h), Label::kSky);
  std::vector<double> depth(static_cast<std::size_t>(w * h), 0.0);
  const std::uint64_t ground_seed = splitMix64(seed ^ 0x6A09E667F3BCC908ULL);
  const double grass_cover = 0.35 + 0.3 * U(rng);  // share of the ground under low grass

  // Sky and ground.
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * w + u);
      if (v <= cy + 0.5) {
        albedo[i] = mix({160, 195, 235}, {120, 165, 220}, 1.0 - v / cy);
        continue;
      }
      const double z = hc * f / (v - cy);
      const double x = (u - cx) * z / f;
      const double cover = valueNoise(x * 0.7, z * 0.7, ground_seed);
      const double grain = valueNoise(u * 0.9, v * 0.9, ground_seed + 1);
      depth[i] = z < 20.0 ? z : 0.0;
      if (cover < grass_cover) {
        label[i] = Label::kGrass;
        const double dry = valueNoise(x * 1.5, z * 1.5, ground_seed + 2);
        albedo[i] = mix(mix({70, 140, 50}, {150, 145, 80}, dry * dry), {40, 90, 30}, 0.4 * grain);
      } else {
        label[i] = Label::kGround;
        const double sand = valueNoise(x * 0.5, z * 0.5, ground_seed + 3);
        albedo[i] = mix(mix({115, 92, 70}, {150, 130, 90}, sand), {90, 80, 60}, 0.5 * grain);
      }
    }
  }

  // Upright objects, drawn far to near.
  std::vector<Object> objects;
  for (int n = 0; n < params.objects; ++n) {
    Object o;
    const double pick = U(rng);
    if (pick < params.grass_share * 0.75) {
      o.kind = Kind::kTallGrass;
    } else if (pick < params.grass_share) {
      o.kind = Kind::kWeeds;
    } else {
      const double q = (pick - params.grass_share) / (1.0 - params.grass_share);
      o.kind = q < 0.35 ? Kind::kBush : q < 0.65 ? Kind::kTree : q < 0.85 ? Kind::kRock : Kind::kPost;
    }
    o.z = 1.5 + 11.0 * U(rng) * U(rng) + 0.5 * U(rng);
    o.x = (U(rng) - 0.5) * 2.0 * (0.1 + 0.8 * o.z * std::tan(params.hfov_deg * M_PI / 360.0));
    switch (o.kind) {
      case Kind::kTallGrass:
        o.width = 1.0 + 2.0 * U(rng);
        o.height = 0.3 + 0.4 * U(rng);
        break;
      case Kind::kWeeds:
        o.width = 0.6 + 1.2 * U(rng);
        o.height = 0.2 + 0.4 * U(rng);
        break;
      case Kind::kBush:
        o.width = 0.8 + 0.8 * U(rng);
        o.height = 0.6 + 0.6 * U(rng);
        break;
      case Kind::kTree:
        o.width = 0.15 + 0.15 * U(rng);
        o.height = 2.0 + 1.5 * U(rng);
        break;
      case Kind::kRock:
        o.width = 0.3 + 0.4 * U(rng);
        o.height = 0.2 + 0.2 * U(rng);
        break;
      case Kind::kPost:
        o.width = 0.08 + 0.06 * U(rng);
        o.height = 1.0 + 0.5 * U(rng);
        break;
    }
    o.texture_seed = rng();
    objects.push_back(o);
  }
  std::sort(objects.begin(), objects.end(), [](const Object& a, const Object& b) { return a.z > b.z; });

  for (const Object& o : objects) {
    const double scale = f / o.z;  // [px/m] at the object's distance
    const double uc = cx + o.x * scale;
    const double v_base = cy + hc * scale;
    const double half_w = o.width / 2.0 * scale;
    const bool tree = o.kind == Kind::kTree;
    // Trees: a trunk plus a canopy ellipse on top (up to 1.6 m across, 1.2 m tall).
    const double canopy_r =
        tree ? (0.9 + 0.4 * valueNoise(o.texture_seed % 97, 0.5, o.texture_seed)) * scale : 0.0;
    const double top = v_base - (o.height + (tree ? canopy_r / scale : 0.0)) * scale;
    const int v0 = std::max(0, static_cast<int>(std::floor(top)));
    const int v1 = std::min(h - 1, static_cast<int>(std::ceil(v_base)));
    const double reach = std::max(half_w, canopy_r * 1.3);
    const int u0 = std::max(0, static_cast<int>(std::floor(uc - reach)));
    const int u1 = std::min(w - 1, static_cast<int>(std::ceil(uc + reach)));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double dx = (u - uc) / scale;                                  // [m] from the object's axis
        const double up = (v_base - v) / scale;                              // [m] above the ground
        const double nx = dx / (o.width / 2.0);                              // -1..1 across
        const double blade = valueNoise(u * 0.8, v * 0.08, o.texture_seed);  // vertical streaks
        const double leaf = valueNoise(u * 0.6, v * 0.6, o.texture_seed + 7);
        Label l = Label::kSky;
        Rgb c{0, 0, 0};
        bool inside = false;
        switch (o.kind) {
          case Kind::kTallGrass:
          case Kind::kWeeds: {
            // A jagged top edge: blades of varying height; soft sides.
            const double edge = o.height * (0.6 + 0.4 * valueNoise(u * 0.7, 0.3, o.texture_seed + 3));
            inside = std::abs(nx) <= 1.0 - 0.2 * valueNoise(v * 0.3, 0.7, o.texture_seed + 5) &&
                     up >= -0.02 && up <= edge;
            const double tip = std::clamp(up / std::max(edge, 1e-3), 0.0, 1.0);
            if (o.kind == Kind::kTallGrass) {
              l = Label::kGrass;
              c = mix(mix({75, 150, 55}, {50, 110, 40}, blade), {165, 150, 85}, tip * tip * 0.8);
            } else {
              l = Label::kWeeds;
              c = mix(mix({150, 170, 60}, {110, 140, 45}, blade), {175, 160, 90}, tip * 0.5);
            }
            break;
          }
          case Kind::kBush: {
            const double ny = (up - o.height / 2.0) / (o.height / 2.0);
            inside = nx * nx + ny * ny <= 1.0 - 0.25 * leaf;
            l = Label::kBush;
            c = mix({45, 100, 42}, {25, 70, 30}, leaf);
            break;
          }
          case Kind::kTree: {
            const double cdy = (up - o.height) * scale, cdx = (u - uc);
            if (cdx * cdx + cdy * cdy * 1.6 <= canopy_r * canopy_r * (1.0 - 0.3 * leaf)) {
              inside = true;
              l = Label::kCanopy;
              c = mix({40, 90, 38}, {20, 60, 25}, leaf);
            } else if (std::abs(nx) <= 1.0 && up >= 0.0 && up <= o.height) {
              inside = true;
              l = Label::kTrunk;
              c = mix({100, 75, 55}, {70, 50, 35}, blade);
            }
            break;
          }
          case Kind::kRock: {
            const double ny = up / o.height;
            inside = nx * nx + ny * ny <= 1.0 - 0.15 * leaf && up >= 0.0;
            l = Label::kRock;
            c = mix({130, 128, 122}, {95, 95, 92}, leaf);
            break;
          }
          case Kind::kPost:
            inside = std::abs(nx) <= 1.0 && up >= 0.0 && up <= o.height;
            l = Label::kObstacle;
            c = (o.texture_seed & 1) ? Rgb{205, 195, 175} : Rgb{185, 50, 45};
            break;
        }
        if (!inside) continue;
        const std::size_t i = static_cast<std::size_t>(v * w + u);
        label[i] = l;
        albedo[i] = c;
        depth[i] = o.z + 0.03 * (leaf - 0.5);
      }
    }
  }

  // Lighting: frame brightness, a left-right gradient, canopy shadows on the lower half, and
  // sensor noise.
  const double brightness = 0.7 + 0.5 * U(rng);
  const double gradient = (U(rng) - 0.5) * 0.5;
  struct Shadow {
    double u, v, ru, rv;
  };
  std::vector<Shadow> shadows;
  const int n_shadows = 1 + static_cast<int>(3 * U(rng));
  for (int s = 0; s < n_shadows; ++s)
    shadows.push_back(
        {U(rng) * w, cy + U(rng) * (h - cy), (0.1 + 0.25 * U(rng)) * w, (0.05 + 0.15 * U(rng)) * h});
  std::normal_distribution<double> sensor(0.0, 4.0);
  for (int v = 0; v < h; ++v) {
    std::uint8_t* rgb = frame.rgb.row<std::uint8_t>(static_cast<std::uint32_t>(v));
    std::uint16_t* d = frame.depth.row<std::uint16_t>(static_cast<std::uint32_t>(v));
    std::uint8_t* lab = frame.labels.row<std::uint8_t>(static_cast<std::uint32_t>(v));
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * w + u);
      double light = brightness * (1.0 + gradient * (u / static_cast<double>(w) - 0.5));
      if (label[i] != Label::kSky) {
        for (const auto& s : shadows) {
          const double a = (u - s.u) / s.ru, b = (v - s.v) / s.rv;
          if (a * a + b * b < 1.0) light *= 0.55;
        }
      }
      const Rgb& c = albedo[i];
      rgb[3 * u + 0] = static_cast<std::uint8_t>(std::clamp(c.r * light + sensor(rng), 0.0, 255.0));
      rgb[3 * u + 1] = static_cast<std::uint8_t>(std::clamp(c.g * light + sensor(rng), 0.0, 255.0));
      rgb[3 * u + 2] = static_cast<std::uint8_t>(std::clamp(c.b * light + sensor(rng), 0.0, 255.0));
      d[u] = depth[i] > 0.0 ? static_cast<std::uint16_t>(std::lround(depth[i] * 1000.0)) : 0;
      lab[u] = static_cast<std::uint8_t>(label[i]);
    }
  }
  return frame;
}

void writeSyntheticDataset(const std::string& root, const std::string& split,
                           const SyntheticSceneParams& params, std::uint64_t seed0, int count,
                           bool with_masks) {
  namespace fs = std::filesystem;
  for (const char* sub : {"images", "labels", "depth", "masks"}) {
    if (std::string(sub) == "masks" && !with_masks) continue;
    fs::create_directories(fs::path(root) / sub / split);
  }
  for (int n = 0; n < count; ++n) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(n);
    const SyntheticFrame frame = makeSyntheticFrame(params, seed);
    const std::string stem = "frame_" + std::to_string(seed);
    const cv::Mat rgb(static_cast<int>(frame.rgb.height), static_cast<int>(frame.rgb.width), CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::imwrite((fs::path(root) / "images" / split / (stem + ".png")).string(), bgr);
    const cv::Mat depth(static_cast<int>(frame.depth.height), static_cast<int>(frame.depth.width), CV_16UC1,
                        const_cast<std::uint8_t*>(frame.depth.data.data()));
    cv::imwrite((fs::path(root) / "depth" / split / (stem + ".png")).string(), depth);
    const cv::Mat labels(static_cast<int>(frame.labels.height), static_cast<int>(frame.labels.width), CV_8UC1,
                         const_cast<std::uint8_t*>(frame.labels.data.data()));
    if (with_masks) cv::imwrite((fs::path(root) / "masks" / split / (stem + ".png")).string(), labels);
    // YOLO-seg polygons: one row per outer contour of each class's region, normalised.
    std::ofstream txt(fs::path(root) / "labels" / split / (stem + ".txt"));
    for (const int yolo_class : {0, 1}) {
      cv::Mat region(labels.size(), CV_8UC1, cv::Scalar(0));
      for (int v = 0; v < labels.rows; ++v)
        for (int u = 0; u < labels.cols; ++u) {
          const auto c = msgs::segClassOf(labels.at<std::uint8_t>(v, u));
          const bool want =
              yolo_class == 1 ? c == msgs::SegClass::kTraversable : c == msgs::SegClass::kObstacle;
          if (want) region.at<std::uint8_t>(v, u) = 255;
        }
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      for (const auto& contour : contours) {
        if (contour.size() < 3) continue;
        txt << yolo_class;
        for (const auto& pt : contour)
          txt << " " << (pt.x + 0.5) / labels.cols << " " << (pt.y + 0.5) / labels.rows;
        txt << "\n";
      }
    }
  }
  std::ofstream yaml(fs::path(root) / "data.yaml");
  yaml << "path: " << root << "\ntrain: images/train\nval: images/val\ntest: images/test\n"
       << "names:\n  0: obstacle\n  1: traversable\n";
}

}  // namespace ob::test
