#include "pipeline/perception/segmentation_dataset.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/yaml_params.hpp"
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

msgs::Image rasterisePolygons(const std::string& text, const std::string& file, std::uint32_t width,
                              std::uint32_t height, const std::map<int, msgs::SegClass>& classes) {
  msgs::Image out = msgs::Image::make(width, height, msgs::encodings::k8UC1);
  std::fill(out.data.begin(), out.data.end(), static_cast<std::uint8_t>(msgs::SegClass::kBackground));
  constexpr int kShift = 4;  // sub-pixel vertices: 1/16 px
  std::vector<std::vector<cv::Point>> traversable, obstacle;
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
    std::vector<cv::Point> poly;
    for (std::size_t k = 0; k < xy.size(); k += 2) {
      // Normalised coordinates put pixel centres at (u + 0.5) / W.
      poly.emplace_back(static_cast<int>(std::lround((xy[k] * width - 0.5) * (1 << kShift))),
                        static_cast<int>(std::lround((xy[k + 1] * height - 0.5) * (1 << kShift))));
    }
    if (it->second == msgs::SegClass::kTraversable) traversable.push_back(poly);
    if (it->second == msgs::SegClass::kObstacle) obstacle.push_back(poly);
  }
  cv::Mat mat = toCvMat(out);
  if (!traversable.empty())
    cv::fillPoly(mat, traversable, cv::Scalar(static_cast<int>(msgs::SegClass::kTraversable)), cv::LINE_8,
                 kShift);
  if (!obstacle.empty())
    cv::fillPoly(mat, obstacle, cv::Scalar(static_cast<int>(msgs::SegClass::kObstacle)), cv::LINE_8, kShift);
  return out;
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
    frame.classes = segClassesOfLabels(label_ids);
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
