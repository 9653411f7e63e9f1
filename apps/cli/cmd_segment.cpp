// orchard-bench segment: runs a segmenter over a folder of images, writes mask overlays (like the
// paper's figures) and, when ground-truth labels are there, a metrics JSON.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "apps/cli/commands.hpp"
#include "apps/cli/segmentation_report.hpp"
#include "common/atomic_file.hpp"
#include "common/detection_metrics.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/yaml_params.hpp"
#include "msgs/image_png.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/depth_cloud.hpp"
#include "pipeline/perception/image_io.hpp"
#include "pipeline/perception/instance_metrics.hpp"
#include "pipeline/perception/masked_depth.hpp"
#include "pipeline/perception/overlay.hpp"
#include "pipeline/perception/pcd_io.hpp"
#include "pipeline/perception/segmentation_dataset.hpp"
#include "pipeline/perception/segmenter_factory.hpp"

namespace ob::cli {
namespace {
namespace fs = std::filesystem;
using namespace ob::perception;

struct SegmentOptions {
  std::string backend;
  std::string model;
  std::string images;
  std::string labels;
  std::string depth;
  std::string out;
  std::string params;
  std::uint64_t seed = 0;
  std::optional<float> confidence;
  std::optional<float> iou;
  std::string pcd;  // folder for the per-frame clouds; empty: none
  std::string pcd_format = "binary_compressed";
  std::string camera_info;
};

//! render's camera_info_NNNN.json (sensor_msgs/CameraInfo as JSON: width, height, k, p).
msgs::CameraInfo readCameraInfoJson(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw UserError(
        path + ": expected sensor_msgs/CameraInfo as JSON (render's camera_info_NNNN.json), got " + e.what());
  }
  msgs::CameraInfo info;
  const auto numbers = [&](const char* key, double* dst, std::size_t n) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != n)
      throw UserError(path + ": " + key + ": expected " + std::to_string(n) + " numbers");
    for (std::size_t i = 0; i < n; ++i) {
      if (!j[key][i].is_number())
        throw UserError(path + ": " + key + ": expected " + std::to_string(n) + " numbers");
      dst[i] = j[key][i].get<double>();
    }
  };
  for (const char* key : {"width", "height"})
    if (!j.contains(key) || !j[key].is_number_unsigned())
      throw UserError(path + ": " + key + ": expected an image size [px]");
  info.width = j["width"].get<std::uint32_t>();
  info.height = j["height"].get<std::uint32_t>();
  numbers("k", info.k, 9);
  if (j.contains("p")) numbers("p", info.p, 12);
  if (j.contains("header") && j["header"].contains("frame_id") && j["header"]["frame_id"].is_string())
    info.header.frame_id = j["header"]["frame_id"].get<std::string>();
  return info;
}

//! A dataset's poses.jsonl: the camera (optical frame) pose in the world frame per image stem.
std::map<std::string, msgs::Pose> readCameraPoses(const fs::path& file) {
  std::map<std::string, msgs::Pose> poses;
  std::istringstream in(readFile(file.string()));
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      const auto& c = j.at("camera");
      msgs::Pose p;
      p.position = {c.at("x").get<double>(), c.at("y").get<double>(), c.at("z").get<double>()};
      p.orientation = {c.at("qx").get<double>(), c.at("qy").get<double>(), c.at("qz").get<double>(),
                       c.at("qw").get<double>()};
      poses[fs::path(j.at("file").get<std::string>()).stem().string()] = p;
    } catch (const nlohmann::json::exception& e) {
      throw UserError(file.string() + ":" + std::to_string(line_no) +
                      ": camera: expected {\"file\", \"camera\": {x, y, z, qx, qy, qz, qw}}, got " +
                      e.what());
    }
  }
  return poses;
}

//! Where a dataset keeps the other files of images/<split>: (root, split), or nothing when
//! `images` is not laid out that way.
std::optional<std::pair<fs::path, std::string>> datasetLayout(const fs::path& images) {
  const fs::path dir = fs::absolute(images).lexically_normal();
  const fs::path split = dir.filename().empty() ? dir.parent_path().filename() : dir.filename();
  const fs::path parent = dir.filename().empty() ? dir.parent_path().parent_path() : dir.parent_path();
  if (parent.filename() != "images") return std::nullopt;
  return std::make_pair(parent.parent_path(), split.string());
}

std::vector<std::string> imageStems(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw UserError(dir.string() + ": expected a folder of images, found none");
  std::vector<std::string> stems;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".png" || ext == ".jpg" || ext == ".jpeg"))
      stems.push_back(e.path().stem().string());
  }
  std::sort(stems.begin(), stems.end());
  if (stems.empty()) throw UserError(dir.string() + ": expected PNG or JPEG images, found none");
  return stems;
}

fs::path imagePath(const fs::path& dir, const std::string& stem) {
  for (const char* ext : {".png", ".jpg", ".jpeg"})
    if (fs::exists(dir / (stem + ext))) return dir / (stem + ext);
  return dir / (stem + ".png");
}

//! A label or depth image must have the RGB image's size; the error names the file.
void expectSizeOf(const msgs::Image& rgb, const msgs::Image& other, const fs::path& file) {
  if (other.width == rgb.width && other.height == rgb.height) return;
  throw UserError(file.string() + ": expected the image's size " + std::to_string(rgb.width) + "x" +
                  std::to_string(rgb.height) + ", got " + std::to_string(other.width) + "x" +
                  std::to_string(other.height));
}

//! A hidden folder beside `out` that collects the outputs; commit() moves them into `out`
//! (created then), and a destructor without commit() removes the folder and all in it.
class StagedOutput {
 public:
  explicit StagedOutput(const std::string& out) {
    fs::path target = fs::absolute(out).lexically_normal();
    if (target.filename().empty()) target = target.parent_path();  // "dir/"
    out_ = target;
    dir_ =
        target.parent_path() / ("." + target.filename().string() + ".segment-" + std::to_string(::getpid()));
  }
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  ~StagedOutput() {
    std::error_code ec;
    fs::remove_all(dir_, ec);  // empty after commit(); everything when a frame failed
  }
  //! Where to write; writeFileAtomic/writePng create it with the first file.
  const fs::path& dir() const { return dir_; }
  void commit() {
    try {
      fs::create_directories(out_);
      if (!fs::exists(dir_)) return;
      for (const auto& e : fs::directory_iterator(dir_)) fs::rename(e.path(), out_ / e.path().filename());
    } catch (const fs::filesystem_error& e) {
      throw UserError("--out: cannot write " + out_.string() + ": " + e.code().message());
    }
  }

 private:
  fs::path out_;
  fs::path dir_;
};

int runSegment(const SegmentOptions& o) {
  const fs::path images(o.images);
  const std::vector<std::string> stems = imageStems(images);

  // Ground truth and depth: the given folders, else the dataset's own (masks/, labels/, depth/).
  fs::path labels_dir = o.labels, depth_dir = o.depth;
  std::optional<DatasetInfo> dataset;
  std::string split;
  fs::path dataset_root;
  if (const auto layout = datasetLayout(images)) {
    const auto& [root, s] = *layout;
    split = s;
    dataset_root = root;
    if (labels_dir.empty() && fs::is_directory(root / "masks" / split)) labels_dir = root / "masks" / split;
    if (depth_dir.empty() && fs::is_directory(root / "depth" / split)) depth_dir = root / "depth" / split;
    if (fs::exists(root / "data.yaml")) dataset = readDatasetInfo(root.string());
  }

  SegmenterConfig config;
  if (!o.params.empty()) {
    const YamlParams root = YamlParams::loadFile(o.params);
    config = SegmenterConfig::fromParams(root.child("perception").child("ros__parameters"),
                                         fs::path(o.params).parent_path().string(), o.backend);
  } else if (o.backend == "external") {
    throw UserError(
        "segment: --backend external: expected --params FILE whose perception.ros__parameters.external "
        "names the command (docs/perception.md)");
  }
  config.backend = o.backend;
  if (!o.model.empty()) config.model = o.model;
  config.oracle.seed = o.seed;
  config.external.seed = o.seed;
  if (o.confidence) config.yolo.decode.confidence = *o.confidence;
  if (o.iou) config.yolo.decode.iou = *o.iou;
  std::unique_ptr<Segmenter> segmenter = makeSegmenter(config);
  if (auto* external = dynamic_cast<ExternalSegmenter*>(segmenter.get()))
    external->setStderrCallback([](const std::string& line) { spdlog::info("segmenter: {}", line); });
  const bool have_truth = !labels_dir.empty() || (dataset && !split.empty());
  if (segmenter->needsLabels() && labels_dir.empty())
    throw UserError(
        "segment: the oracle segmenter degrades ground-truth labels; expected --labels DIR (8-bit "
        "label-id PNGs) or a dataset's masks/ folder, got none");
  if (segmenter->usesDepth() && depth_dir.empty())
    throw UserError(
        "segment: the " + segmenter->name() +
        " model uses depth; expected --depth DIR (16-bit PNGs [mm]) or a dataset's depth/ folder");

  // --pcd: the masked clouds need depth and the intrinsics; the pose is the dataset's, if any.
  const PcdFormat pcd_format = pcdFormatFromString(o.pcd_format, "--pcd-format");
  std::optional<msgs::CameraInfo> camera_info;
  std::map<std::string, msgs::Pose> camera_poses;
  if (!o.pcd.empty()) {
    if (depth_dir.empty())
      throw UserError("segment: --pcd: expected --depth DIR (16-bit PNGs [mm]) or a dataset's depth/ folder");
    if (o.camera_info.empty())
      throw UserError(
          "segment: --pcd: expected --camera-info FILE (render's camera_info_NNNN.json), got none");
    if (fs::absolute(o.pcd).lexically_normal() == fs::absolute(o.out).lexically_normal())
      throw UserError("segment: --pcd: expected a folder other than --out, got " + o.pcd);
    camera_info = readCameraInfoJson(o.camera_info);
    if (!dataset_root.empty() && fs::exists(dataset_root / "poses.jsonl"))
      camera_poses = readCameraPoses(dataset_root / "poses.jsonl");
    expectNewOutputFolder(o.pcd);
  }
  // Everything goes to a hidden folder beside --out first and is moved in only when every frame
  // has been segmented: a frame that fails half-way leaves --out as it was (not even created).
  StagedOutput staged(o.out);
  std::optional<StagedOutput> staged_pcd;
  if (!o.pcd.empty()) staged_pcd.emplace(o.pcd);
  std::size_t pcd_points = 0;
  ConfusionMatrix total;
  DetectionCounts instances;
  nlohmann::json frames = nlohmann::json::array();
  double total_ms = 0.0;
  for (std::size_t k = 0; k < stems.size(); ++k) {
    const std::string& stem = stems[k];
    msgs::Image rgb = readImage(imagePath(images, stem).string(), ImageKind::kColour);
    // Files carry no stamps: frame k is at k * 0.1 s (the oracle draws per stamp).
    rgb.header.stamp = msgs::Time::fromNanoseconds(static_cast<std::int64_t>(k) * 100'000'000);
    std::optional<msgs::Image> label_ids, depth;
    msgs::Image truth_classes;
    if (!labels_dir.empty()) {
      const fs::path label_path = labels_dir / (stem + ".png");
      label_ids = readImage(label_path.string(), ImageKind::kLabels);
      expectSizeOf(rgb, *label_ids, label_path);
      // The one ground truth (annotation.hpp), as the runner's SegmentationTally scores, so
      // `segment` and `run`/`report` give the same segmenter the same numbers.
      truth_classes = annotateFrame(*label_ids, nullptr).classes;
    } else if (dataset) {
      // Polygon labels (labels/*.txt) are drawn as regions already: no closing.
      truth_classes = loadDatasetFrame(*dataset, split, stem).classes;
    }
    if (const fs::path depth_path = depth_dir / (stem + ".png");
        !depth_dir.empty() && fs::exists(depth_path)) {
      depth = readImage(depth_path.string(), ImageKind::kDepth);
      expectSizeOf(rgb, *depth, depth_path);
    }
    SegmenterInput input;
    input.rgb = &rgb;
    input.depth = depth ? &*depth : nullptr;
    input.labels = label_ids ? &*label_ids : nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    const Segmentation seg = segmenter->segment(input);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    total_ms += ms;
    // OpenCV's default PNG settings, as segment has always written them.
    msgs::writePng((staged.dir() / (stem + "_overlay.png")).string(), renderOverlay(rgb, seg),
                   msgs::PngCompression::kOpenCvDefault);
    msgs::writePng((staged.dir() / (stem + "_classes.png")).string(), seg.classes,
                   msgs::PngCompression::kOpenCvDefault);
    if (staged_pcd) {
      if (!depth)
        throw UserError((depth_dir / (stem + ".png")).string() + ": expected the depth image for --pcd");
      // The pipeline's two clouds (perception_pipeline.cpp): the depth AND-masked with the OR of
      // the traversable instances, and with the OR of the obstacle instances; every valid masked
      // pixel (no range cap). In the world frame with the camera pose as VIEWPOINT where the
      // dataset has the pose, else in the camera optical frame with an identity VIEWPOINT.
      const auto it = camera_poses.find(stem);
      for (const auto seg_class : {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle}) {
        PcdCloud pcd;
        const msgs::Image mask = mergeInstanceMasks(rgb.width, rgb.height, seg.instances, seg_class);
        pcd.cloud = depthToCloudInRange(maskDepth(*depth, mask), *camera_info, 0.0, 0.0);
        pcd.label.assign(pcd.cloud.size(), static_cast<std::uint32_t>(seg_class));
        if (it != camera_poses.end()) {
          pcd.viewpoint = it->second;
          pcd.cloud = transformCloud(std::move(pcd.cloud), pcd.viewpoint, "map");
        }
        pcd_points += pcd.cloud.size();
        const char* name = seg_class == msgs::SegClass::kTraversable ? "_traversable.pcd" : "_obstacle.pcd";
        writePcd((staged_pcd->dir() / (stem + name)).string(), pcd, pcd_format);
      }
    }
    nlohmann::json f = {{"image", stem}, {"segment_ms", ms}, {"instances", seg.instances.size()}};
    if (have_truth) {
      ConfusionMatrix cm;
      cm.addFrameClasses(seg.classes, truth_classes);
      total += cm;
      f["metrics"] = metricsJson(cm);
      // Instance truth: the dataset's polygons (one row, one instance) when it has them, else the
      // annotation of the label image (no object ids in a file: obstacles by label components).
      const fs::path polygons = dataset_root / "labels" / split / (stem + ".txt");
      const std::vector<Instance> truth =
          dataset && fs::exists(polygons) ? polygonInstances(readFile(polygons.string()), polygons.string(),
                                                             rgb.width, rgb.height, dataset->classes)
                                          : annotateFrame(*label_ids, nullptr).instances;
      const std::vector<Instance>& predicted = seg.instances;
      DetectionCounts frame_counts;
      addInstanceFrame(frame_counts, predicted, truth, kInstanceMatchIou, kAnnotationMinAreaPx);
      instances += frame_counts;
      std::uint64_t matched = 0;
      for (const auto& c : frame_counts.classes)
        for (const auto& [bin, b] : c.bins) matched += b.tp;
      f["instance_level"] = {{"truth", truth.size()}, {"predicted", predicted.size()}, {"matched", matched}};
    }
    frames.push_back(f);
  }
  nlohmann::json report;
  if (have_truth) {
    report = {{"backend", segmenter->name()},
              {"model", config.model},
              {"images", o.images},
              {"seed", o.seed},
              {"frames", frames},
              {"accumulated", metricsJson(total)},
              {"instance_level", instanceMetricsJson(instances)}};
    writeFileAtomic((staged.dir() / "metrics.json").string(), dumpJson(report, 1) + "\n");
  }
  staged.commit();
  if (staged_pcd) staged_pcd->commit();
  std::cout << "segment: " << stems.size() << " images with '" << segmenter->name() << "', mean "
            << total_ms / static_cast<double>(stems.size()) << " ms per image; overlays in " << o.out << "\n";
  if (staged_pcd)
    std::cout << "segment: " << 2 * stems.size() << " clouds (" << pcd_points << " points, DATA "
              << toString(pcd_format) << ") in " << o.pcd << "\n";
  if (have_truth) {
    const std::string path = (fs::path(o.out) / "metrics.json").string();
    std::cout << instanceMetricsTable(instances) << metricsTable(total) << "metrics: " << path << "\n";
  }
  return 0;
}

}  // namespace

void addSegmentCommand(CommandRegistry& registry) {
  auto o = std::make_shared<SegmentOptions>();
  CLI::App* app =
      registry.add("segment", "Segment a folder of images: mask overlays, and metrics when labels exist",
                   [o] { return runSegment(*o); });
  app->add_option(
         "--backend", o->backend,
         "oracle, forest, yolov8-onnx or external (its command from --params: docs/segmenter-protocol.md)")
      ->required()
      ->check(CLI::IsMember(segmenterBackends()));
  app->add_option("--model", o->model, "model file: forest .yml (train-segmenter) or YOLOv8-seg .onnx");
  app->add_option("--images", o->images,
                  "folder of RGB images (a dataset's images/<split> finds its masks/ and depth/)")
      ->required();
  app->add_option("--out", o->out, "output folder for <image>_overlay.png, <image>_classes.png, metrics.json")
      ->required();
  app->add_option("--labels", o->labels, "folder of 8-bit label-id PNGs (ground truth; the oracle's input)");
  app->add_option("--depth", o->depth, "folder of 16-bit depth PNGs [mm], for models that use depth");
  app->add_option("--params", o->params,
                  "params file whose perception section sets the back-end's parameters");
  app->add_option("--seed", o->seed, "seed of the oracle's degradations (and the external segmenter's HELLO)")
      ->capture_default_str();
  app->add_option("--pcd", o->pcd,
                  "also write per image DIR/<image>_traversable.pcd and <image>_obstacle.pcd, the masked "
                  "depth clouds (new or empty folder; needs depth and --camera-info)");
  app->add_option("--pcd-format", o->pcd_format,
                  "DATA of the PCD files: ascii, binary or binary_compressed (default, as PCL's tools)")
      ->check(CLI::IsMember({"ascii", "binary", "binary_compressed"}));
  app->add_option("--camera-info", o->camera_info,
                  "camera intrinsics for --pcd: render's camera_info_NNNN.json (sensor_msgs/CameraInfo)");
  app->add_option("--confidence", o->confidence, "yolov8-onnx confidence threshold (default 0.25)")
      ->check(CLI::Range(0.0, 1.0));
  app->add_option("--iou", o->iou, "yolov8-onnx NMS IoU threshold (default 0.7)")
      ->check(CLI::Range(0.0, 1.0));
}

}  // namespace ob::cli
