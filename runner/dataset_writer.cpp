#include "runner/dataset_writer.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/random.hpp"
#include "msgs/image_png.hpp"
#include "msgs/labels.hpp"
#include "pipeline/perception/image_cv.hpp"
#include "sim/sensor_io.hpp"

namespace ob::runner {

namespace {

//! Splices `ring` into `polygon` through the closest pair of their vertices: polygon[..i],
//! ring[j..], ring[..j], back to polygon[i..]. The bridge is travelled once each way, so an
//! even-odd fill (cv2.fillPoly, which Ultralytics rasterises with) is unchanged by it except for
//! the 1-px line it draws; a hole ring stays a hole and a separate part stays filled. The same
//! trick as Ultralytics' merge_multi_segment for COCO objects of several parts.
void splice(std::vector<cv::Point>& polygon, const std::vector<cv::Point>& ring) {
  std::size_t bi = 0, bj = 0;
  long best = -1;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    for (std::size_t j = 0; j < ring.size(); ++j) {
      const long dx = polygon[i].x - ring[j].x, dy = polygon[i].y - ring[j].y;
      if (best < 0 || dx * dx + dy * dy < best) {
        best = dx * dx + dy * dy;
        bi = i;
        bj = j;
      }
    }
  std::vector<cv::Point> out(polygon.begin(), polygon.begin() + static_cast<std::ptrdiff_t>(bi) + 1);
  for (std::size_t k = 0; k <= ring.size(); ++k) out.push_back(ring[(bj + k) % ring.size()]);
  out.insert(out.end(), polygon.begin() + static_cast<std::ptrdiff_t>(bi), polygon.end());
  polygon = std::move(out);
}

//! One polygon per instance: its outer contours and holes, simplified by `epsilon` [px], spliced
//! into the first outer contour; empty when nothing of at least 3 points is left.
std::vector<cv::Point> instancePolygon(const perception::Instance& inst, double epsilon) {
  // A zero rim around the mask, so contours of a region that touches its rectangle's edge (or
  // the image's) are traced like any other; the offset puts them in image pixels.
  cv::Mat padded;
  cv::copyMakeBorder(perception::toCvMat(inst.mask), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  // Outer contours and the contours of their holes (two levels).
  cv::findContours(padded, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE,
                   cv::Point(inst.mask_roi.x - 1, inst.mask_roi.y - 1));
  std::vector<cv::Point> polygon;
  for (const auto& c : contours) {
    std::vector<cv::Point> ring;
    cv::approxPolyDP(c, ring, epsilon, /*closed=*/true);
    if (ring.size() < 3) continue;  // a sliver: no area to fill
    if (polygon.empty())
      polygon = std::move(ring);
    else
      splice(polygon, ring);
  }
  return polygon;
}

}  // namespace

std::vector<std::string> yoloRows(const perception::Annotation& annotation, double epsilon) {
  const int width = static_cast<int>(annotation.classes.width);
  const int height = static_cast<int>(annotation.classes.height);
  std::vector<std::string> rows;
  for (const perception::Instance& inst : annotation.instances) {
    const std::vector<cv::Point> polygon = instancePolygon(inst, epsilon);
    if (polygon.empty()) continue;
    std::ostringstream row;
    row << static_cast<int>(inst.seg_class);
    char buf[32];
    for (const cv::Point& p : polygon) {
      // Contours run through boundary pixel centres; (x + 0.5) / width puts them on [0, 1], and
      // Ultralytics' int32 cast of x * width gives back the pixel.
      std::snprintf(buf, sizeof(buf), " %.6f %.6f", std::min(1.0, (p.x + 0.5) / width),
                    std::min(1.0, (p.y + 0.5) / height));
      row << buf;
    }
    rows.push_back(row.str());
  }
  return rows;
}

DatasetSummary writeYoloDataset(sim::Simulator& sim, const std::string& out_dir, const DatasetOptions& opt,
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
  sim::StagedDirectory dir(out_dir);

  const sim::GroundTruth& truth = sim.groundTruth();
  const auto& b = truth.bounds();
  const std::vector<sim::Vec2> footprint = sim.robot().footprint();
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
    sim::CameraFrame f =
        sim.captureCamera(pose, stamp, deriveSeed(seed, "dataset.frame." + std::to_string(i)));
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", i);
    msgs::writePng(dir.file("images/" + split + "/" + name + ".png"), f.rgb);
    const perception::Annotation annotation =
        perception::annotateFrame(f.labels, &f.objects, perception::kAnnotationClosingPx, opt.min_area);
    msgs::writePng(dir.file("masks/" + split + "/" + name + ".png"),
                   perception::annotatedLabels(f.labels, annotation.classes));
    msgs::writePng(dir.file("depth/" + split + "/" + name + ".png"), sim::depthInMillimetres(f.depth));
    const auto rows = yoloRows(annotation, opt.epsilon);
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
    if (opt.on_frame) opt.on_frame();
  }
  writeFileAtomic(dir.file("poses.jsonl"), poses);
  std::string yaml = "# Ultralytics YOLO-seg dataset written by orchard-bench (classes as in the paper)\n";
  // No `path:`. Ultralytics' check_det_dataset takes a relative `path:` as relative to its
  // datasets_dir setting, not to this file; without one, the dataset root is this file's folder,
  // which is what lets the folder be moved (docs/sim.md).
  yaml += "# no path: key: the dataset root is this file's folder\n";
  yaml += "train: images/train\nval: images/val\n";
  if (n_test > 0) yaml += "test: images/test\n";
  yaml += "names:\n  0: obstacle\n  1: traversable\n";
  writeFileAtomic(dir.file("data.yaml"), yaml);
  dir.commit();
  return summary;
}

}  // namespace ob::runner
