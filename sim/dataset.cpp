#include "sim/dataset.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "msgs/image_png.hpp"
#include "msgs/labels.hpp"
#include "sim/sensor_io.hpp"

namespace ob::sim {

std::vector<std::string> yoloRows(const std::vector<std::uint32_t>& objects,
                                  const std::vector<std::uint8_t>& labels, int width, int height,
                                  const DatasetOptions& options) {
  // Object ids in first-seen order (raster order): deterministic row order.
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> seen_label;
  {
    std::vector<std::pair<std::uint32_t, std::uint8_t>> first;
    std::vector<bool> seen;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const std::uint32_t id = objects[i];
      if (id == 0) continue;
      if (id >= seen.size()) seen.resize(id + 1, false);
      if (seen[id]) continue;
      seen[id] = true;
      ids.push_back(id);
      seen_label.push_back(labels[i]);
    }
  }
  std::vector<std::string> rows;
  cv::Mat mask(height, width, CV_8UC1);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {5, 5});
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const msgs::SegClass cls = msgs::segClassOf(seen_label[k]);
    if (cls == msgs::SegClass::kBackground) continue;
    for (int v = 0; v < height; ++v) {
      auto* m = mask.ptr<std::uint8_t>(v);
      const std::uint32_t* o = objects.data() + static_cast<std::size_t>(v) * width;
      for (int u = 0; u < width; ++u) m[u] = o[u] == ids[k] ? 255 : 0;
    }
    std::vector<std::vector<cv::Point>> contours;
    if (cls == msgs::SegClass::kTraversable) {
      // Close inside a zero border, so the closing neither grows a region toward the image edge
      // nor erodes one that touches it.
      cv::Mat padded;
      cv::copyMakeBorder(mask, padded, 2, 2, 2, 2, cv::BORDER_CONSTANT, 0);
      cv::morphologyEx(padded, padded, cv::MORPH_CLOSE, kernel);
      padded(cv::Rect(2, 2, width, height)).copyTo(mask);
    }
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    for (const auto& c : contours) {
      if (cv::contourArea(c) < options.min_area) continue;
      std::vector<cv::Point> poly;
      cv::approxPolyDP(c, poly, options.epsilon, /*closed=*/true);
      if (poly.size() < 3) continue;
      std::ostringstream row;
      row << static_cast<int>(cls);
      char buf[32];
      for (const cv::Point& p : poly) {
        // Contours run through boundary pixel centres; (x + 0.5) / width puts them on [0, 1].
        std::snprintf(buf, sizeof(buf), " %.6f %.6f", std::min(1.0, (p.x + 0.5) / width),
                      std::min(1.0, (p.y + 0.5) / height));
        row << buf;
      }
      rows.push_back(row.str());
    }
  }
  return rows;
}

DatasetSummary writeYoloDataset(Simulator& sim, const std::string& out_dir, const DatasetOptions& opt,
                                std::uint64_t seed) {
  if (!sim.camera()) throw UserError("dataset: the scenario's camera is disabled (sensors.camera.enabled)");
  if (opt.frames < 1) throw UserError("dataset: --frames: expected at least 1 frame");
  const int n_val = static_cast<int>(std::lround(opt.frames * opt.val_fraction));
  const int n_test = static_cast<int>(std::lround(opt.frames * opt.test_fraction));
  const int n_train = opt.frames - n_val - n_test;
  if (n_train < 0) throw UserError("dataset: --val + --test: expected fractions that sum to at most 1");
  // Ultralytics needs both `train:` and `val:` to name folders with images (it stops at train time
  // otherwise). Pointing val at the training images would pass that check and report metrics on
  // the training set, so an empty split is refused instead.
  if (n_train < 1 || n_val < 1) {
    std::ostringstream msg;
    msg << "dataset: --frames " << opt.frames << " with --val " << opt.val_fraction << " and --test "
        << opt.test_fraction << " gives " << n_train << " train and " << n_val
        << " val images: expected at least one of each (an Ultralytics data.yaml needs both)";
    throw UserError(msg.str());
  }
  StagedDirectory dir(out_dir);

  const GroundTruth& truth = sim.groundTruth();
  const auto& b = truth.bounds();
  const std::vector<Vec2> footprint = sim.robot().footprint();
  Rng rng = makeRng(seed, "dataset.poses");
  std::uniform_real_distribution<double> ux(b.min.x + 0.5, b.max.x - 0.5), uy(b.min.y + 0.5, b.max.y - 0.5),
      uyaw(-M_PI, M_PI);

  DatasetSummary summary;
  std::string poses;
  for (int i = 0; i < opt.frames; ++i) {
    msgs::Pose2D pose;
    for (int attempt = 0;; ++attempt) {
      pose = {ux(rng), uy(rng), uyaw(rng)};
      if (truth.minClearance(pose, footprint) >= opt.min_clearance) break;
      if (attempt > 10000)
        throw UserError("dataset: found no robot pose clear of SOLID objects in the world");
    }
    const std::string split = i < n_train ? "train" : i < n_train + n_val ? "val" : "test";
    (split == "train" ? summary.train : split == "val" ? summary.val : summary.test)++;
    const msgs::Time stamp = msgs::Time::fromSeconds(i * 0.1);
    CameraFrame f = sim.captureCamera(pose, stamp, deriveSeed(seed, "dataset.frame." + std::to_string(i)));
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", i);
    msgs::writePng(dir.file("images/" + split + "/" + name + ".png"), f.rgb);
    msgs::writePng(dir.file("masks/" + split + "/" + name + ".png"), f.labels);
    msgs::writePng(dir.file("depth/" + split + "/" + name + ".png"), depthInMillimetres(f.depth));
    const auto rows =
        yoloRows(f.objects, std::vector<std::uint8_t>(f.labels.data.begin(), f.labels.data.end()),
                 static_cast<int>(f.rgb.width), static_cast<int>(f.rgb.height), opt);
    std::string txt;
    for (const auto& r : rows) txt += r + "\n";
    writeFileAtomic(dir.file("labels/" + split + "/" + name + ".txt"), txt);
    summary.rows += rows.size();
    char line[512];
    std::snprintf(
        line, sizeof(line),
        "{\"file\": \"%s.png\", \"split\": \"%s\", \"robot\": {\"x\": %.6f, \"y\": %.6f, \"theta\": %.6f}, "
        "\"camera\": {\"x\": %.6f, \"y\": %.6f, \"z\": %.6f, \"qx\": %.9f, \"qy\": %.9f, \"qz\": %.9f, "
        "\"qw\": %.9f}}\n",
        name, split.c_str(), pose.x, pose.y, pose.theta, f.camera_pose.position.x, f.camera_pose.position.y,
        f.camera_pose.position.z, f.camera_pose.orientation.x, f.camera_pose.orientation.y,
        f.camera_pose.orientation.z, f.camera_pose.orientation.w);
    poses += line;
  }
  writeFileAtomic(dir.file("poses.jsonl"), poses);
  std::string yaml = "# Ultralytics YOLO-seg dataset written by orchard-bench (classes as in the paper)\n";
  yaml += "path: " + std::filesystem::absolute(out_dir).lexically_normal().string() + "\n";
  yaml += "train: images/train\nval: images/val\n";
  if (n_test > 0) yaml += "test: images/test\n";
  yaml += "names:\n  0: obstacle\n  1: traversable\n";
  writeFileAtomic(dir.file("data.yaml"), yaml);
  dir.commit();
  return summary;
}

}  // namespace ob::sim
