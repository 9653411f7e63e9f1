#include "pipeline/perception/segmentation_dataset.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/yaml_params.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/image_cv.hpp"
#include "pipeline/perception/image_io.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {
namespace fs = std::filesystem;

namespace {

msgs::SegClass classOfName(const std::string& name) {
  if (name == "traversable") return msgs::SegClass::kTraversable;
  if (name == "obstacle") return msgs::SegClass::kObstacle;
  return msgs::SegClass::kBackground;
}

}  // namespace

DatasetInfo readDatasetInfo(const std::string& root) {
  const std::string yaml = (fs::path(root) / "data.yaml").string();
  if (!fs::exists(yaml))
    throw UserError(yaml + ": expected a YOLO dataset description (data.yaml), found none");
  const YamlParams p = YamlParams::loadFile(yaml);
  DatasetInfo info;
  info.root = root;
  if (!p.has("names")) p.fail("names", "the class names, e.g. {0: obstacle, 1: traversable}");
  const YAML::Node names = p.node()["names"];
  if (names.IsMap()) {
    for (const auto& kv : names) info.classes[kv.first.as<int>()] = classOfName(kv.second.as<std::string>());
  } else if (names.IsSequence()) {
    for (std::size_t i = 0; i < names.size(); ++i)
      info.classes[static_cast<int>(i)] = classOfName(names[i].as<std::string>());
  } else {
    p.fail("names", "a mapping {id: name} or a list of names");
  }
  const bool any = std::any_of(info.classes.begin(), info.classes.end(),
                               [](const auto& kv) { return kv.second != msgs::SegClass::kBackground; });
  if (!any) p.fail("names", "classes named 'obstacle' and 'traversable'");
  return info;
}

std::vector<std::string> datasetStems(const DatasetInfo& info, const std::string& split) {
  std::vector<std::string> stems;
  const fs::path dir = fs::path(info.root) / "images" / split;
  if (!fs::is_directory(dir)) return stems;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg"))
      stems.push_back(entry.path().stem().string());
  }
  std::sort(stems.begin(), stems.end());
  return stems;
}

namespace {

constexpr int kShift = 4;  // sub-pixel polygon vertices: 1/16 px

//! One row of a labels/*.txt file: its class and its polygon in 1/16 px.
struct PolygonRow {
  msgs::SegClass seg_class = msgs::SegClass::kBackground;
  std::vector<cv::Point> polygon;
};

std::vector<PolygonRow> parsePolygonRows(const std::string& text, const std::string& file,
                                         std::uint32_t width, std::uint32_t height,
                                         const std::map<int, msgs::SegClass>& classes) {
  std::vector<PolygonRow> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ls(line);
    int cls = -1;
    std::vector<double> xy;
    ls >> cls;
    for (double v; ls >> v;) xy.push_back(v);
    const bool coords_ok = std::all_of(xy.begin(), xy.end(), [](double v) { return v >= 0.0 && v <= 1.0; });
    if (ls.fail() && !ls.eof()) xy.clear();
    if (cls < 0 || xy.size() < 6 || xy.size() % 2 != 0 || !coords_ok)
      throw UserError(
          file + ":" + std::to_string(line_no) +
          ": expected '<class> x1 y1 x2 y2 x3 y3 ...' with at least 3 points normalised to [0, 1], got '" +
          line + "'");
    const auto it = classes.find(cls);
    if (it == classes.end())
      throw UserError(file + ":" + std::to_string(line_no) + ": class " + std::to_string(cls) +
                      " is not in data.yaml's names");
    PolygonRow row;
    row.seg_class = it->second;
    for (std::size_t k = 0; k < xy.size(); k += 2) {
      // Normalised coordinates put pixel centres at (u + 0.5) / W.
      row.polygon.emplace_back(static_cast<int>(std::lround((xy[k] * width - 0.5) * (1 << kShift))),
                               static_cast<int>(std::lround((xy[k + 1] * height - 0.5) * (1 << kShift))));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

msgs::Image rasterisePolygons(const std::string& text, const std::string& file, std::uint32_t width,
                              std::uint32_t height, const std::map<int, msgs::SegClass>& classes) {
  // The class image of the instances as Ultralytics rasterises them (the smaller on top), so a
  // trainer reading polygons learns what a YOLO model trained on them learns. Their masks are
  // disjoint: the order of painting does not matter.
  msgs::Image out = msgs::Image::make(width, height, msgs::encodings::k8UC1);
  std::fill(out.data.begin(), out.data.end(), static_cast<std::uint8_t>(msgs::SegClass::kBackground));
  for (const Instance& inst : polygonInstances(text, file, width, height, classes)) {
    if (inst.mask.data.empty()) continue;
    for (int v = 0; v < inst.mask_roi.height; ++v) {
      const std::uint8_t* m = inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(v));
      std::uint8_t* o =
          out.row<std::uint8_t>(static_cast<std::uint32_t>(inst.mask_roi.y + v)) + inst.mask_roi.x;
      for (int u = 0; u < inst.mask_roi.width; ++u)
        if (m[u] != 0) o[u] = static_cast<std::uint8_t>(inst.seg_class);
    }
  }
  return out;
}

std::vector<Instance> polygonInstances(const std::string& text, const std::string& file, std::uint32_t width,
                                       std::uint32_t height, const std::map<int, msgs::SegClass>& classes) {
  std::vector<PolygonRow> rows = parsePolygonRows(text, file, width, height, classes);
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const PolygonRow& r) { return r.seg_class == msgs::SegClass::kBackground; }),
             rows.end());
  const cv::Size size(static_cast<int>(width), static_cast<int>(height));
  std::vector<cv::Mat> masks;
  std::vector<int> area;
  for (const auto& row : rows) {
    cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{row.polygon}, cv::Scalar(255), cv::LINE_8, kShift);
    area.push_back(cv::countNonZero(m));
    masks.push_back(std::move(m));
  }
  // Ultralytics' polygons2masks_overlap: drawn largest first, so a smaller instance lies on top.
  std::vector<std::size_t> order(rows.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  cv::Mat owner(size, CV_32SC1, cv::Scalar(-1));
  for (const std::size_t k : order) owner.setTo(static_cast<int>(k), masks[k]);
  std::vector<Instance> out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Instance inst;
    inst.seg_class = rows[k].seg_class;
    inst.confidence = 1.0F;
    const cv::Mat mine = owner == static_cast<int>(k);
    const cv::Rect roi = cv::boundingRect(mine);
    inst.mask_roi = {roi.x, roi.y, roi.width, roi.height};
    inst.box = {static_cast<float>(roi.x), static_cast<float>(roi.y), static_cast<float>(roi.x + roi.width),
                static_cast<float>(roi.y + roi.height)};
    // An instance hidden under smaller ones keeps an empty mask: it still counts as truth.
    if (!roi.empty()) inst.mask = fromCvMat(mine(roi).clone(), msgs::encodings::k8UC1);
    out.push_back(std::move(inst));
  }
  return out;
}

std::vector<Instance> loadDatasetInstances(const DatasetInfo& info, const std::string& split,
                                           const std::string& stem, std::uint32_t width,
                                           std::uint32_t height) {
  const fs::path root(info.root);
  const fs::path labels = root / "labels" / split / (stem + ".txt");
  if (fs::exists(labels))
    return polygonInstances(readFile(labels.string()), labels.string(), width, height, info.classes);
  const fs::path mask = root / "masks" / split / (stem + ".png");
  if (!fs::exists(mask))
    throw UserError(mask.string() + ": expected the instance truth in " + labels.string() +
                    " or here, found neither");
  const msgs::Image label_ids = readImage(mask.string(), ImageKind::kLabels);
  if (label_ids.width != width || label_ids.height != height)
    throw UserError(mask.string() + ": expected the image's size " + std::to_string(width) + "x" +
                    std::to_string(height) + ", got " + std::to_string(label_ids.width) + "x" +
                    std::to_string(label_ids.height));
  return annotateFrame(label_ids, nullptr).instances;
}

LabelledFrame loadDatasetFrame(const DatasetInfo& info, const std::string& split, const std::string& stem) {
  const fs::path root(info.root);
  LabelledFrame frame;
  frame.name = split + "/" + stem;
  fs::path image = root / "images" / split / (stem + ".png");
  if (!fs::exists(image)) image.replace_extension(".jpg");
  frame.rgb = readImage(image.string(), ImageKind::kColour);
  const fs::path mask = root / "masks" / split / (stem + ".png");
  const fs::path labels = root / "labels" / split / (stem + ".txt");
  if (fs::exists(mask)) {
    const msgs::Image label_ids = readImage(mask.string(), ImageKind::kLabels);
    if (label_ids.width != frame.rgb.width || label_ids.height != frame.rgb.height)
      throw UserError(mask.string() + ": expected the image's size " + std::to_string(frame.rgb.width) + "x" +
                      std::to_string(frame.rgb.height) + ", got " + std::to_string(label_ids.width) + "x" +
                      std::to_string(label_ids.height));
    // The one ground truth's classes (annotation.hpp): the same as segClassesOfLabels() for
    // masks this project writes (region-level already), the annotator's regions for pixel-exact ones.
    frame.classes = regionSegClasses(label_ids, kAnnotationClosingPx);
  } else if (fs::exists(labels)) {
    frame.classes = rasterisePolygons(readFile(labels.string()), labels.string(), frame.rgb.width,
                                      frame.rgb.height, info.classes);
  } else {
    throw UserError(image.string() + ": expected its labels in " + labels.string() + " or " + mask.string() +
                    ", found neither");
  }
  const fs::path depth = root / "depth" / split / (stem + ".png");
  if (fs::exists(depth)) {
    frame.depth = readImage(depth.string(), ImageKind::kDepth);
    if (frame.depth.width != frame.rgb.width || frame.depth.height != frame.rgb.height)
      throw UserError(depth.string() + ": expected the image's size " + std::to_string(frame.rgb.width) +
                      "x" + std::to_string(frame.rgb.height) + ", got " + std::to_string(frame.depth.width) +
                      "x" + std::to_string(frame.depth.height));
  }
  return frame;
}

}  // namespace ob::perception
