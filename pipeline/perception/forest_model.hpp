#pragma once
// The `forest` segmenter's model: an OpenCV random forest (cv::ml::RTrees) trained on the
// per-cell features of forest_features.hpp, saved with the feature settings in one YAML file
// (cv::FileStorage). For inference the trained trees are copied into flat arrays and evaluated
// here: the same splits and the same majority vote as RTrees::predict (a test checks they agree
// on every sample), without its per-sample overhead, which keeps a 640x400 frame within a few ms.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "msgs/image.hpp"
#include "pipeline/perception/forest_features.hpp"

namespace ob::perception {

//! How the forest is trained (train-segmenter's options).
struct ForestTrainingParams {
  int cell_px = 4;                    // cell edge [px]; features and decisions are per cell
  bool use_depth = true;              // use the depth features (needs depth for every frame)
  int trees = 16;                     // number of trees
  int max_depth = 12;                 // deepest split
  int min_sample_count = 4;           // smallest node that is split
  int max_samples_per_class = 40000;  // cells kept per class (random subset), for balance
  double min_cell_purity = 0.6;       // a cell is a training sample when one class covers this share
  std::uint64_t seed = 0;             // sample selection and the forest's own randomness
  void validate() const;              // throws UserError naming the field
};

//! One labelled training or evaluation frame.
struct LabelledFrame {
  std::string name;     // for messages (file stem)
  msgs::Image rgb;      // rgb8 or bgr8
  msgs::Image depth;    // 16UC1 [mm] or 32FC1 [m], aligned; empty when the dataset has none
  msgs::Image classes;  // 8UC1 msgs::SegClass per pixel (the truth)
};

class ForestModel {
 public:
  ForestModel();
  ~ForestModel();
  ForestModel(ForestModel&&) noexcept;
  ForestModel& operator=(ForestModel&&) noexcept;

  //! Trains a forest; throws UserError when frames lack depth but use_depth is set, or when a
  //! class has no training cells.
  static ForestModel train(const std::vector<LabelledFrame>& frames, const ForestTrainingParams& params);
  //! Loads a model file written by save(); a missing, unreadable or foreign file is a UserError
  //! naming the file and what was expected.
  static ForestModel load(const std::string& path);
  //! Writes the model (atomically).
  void save(const std::string& path) const;

  int cellPx() const { return cell_px_; }
  bool usesDepth() const { return use_depth_; }
  int trees() const { return static_cast<int>(roots_.size()); }

  //! Vote shares of each msgs::SegClass (obstacle, traversable, background) for one feature vector.
  std::array<float, 3> classShares(const float* features) const;
  //! The class RTrees::predict would return: most votes, ties to the lowest class.
  int predictClass(const float* features) const;
  //! Same, through OpenCV's own RTrees::predict (for tests and for checking a loaded model).
  int predictClassWithOpenCv(const float* features) const;

  //! Per-pixel class image (8UC1 SegClass) and confidence (32FC1, the winning vote share of the
  //! pixel's cell) of a frame: the arg-max of the cell vote shares interpolated bilinearly.
  void segment(const msgs::Image& rgb, const msgs::Image* depth, msgs::Image& classes,
               msgs::Image& confidence) const;

 private:
  struct FlatNode {
    std::int32_t feature;  // -1 for a leaf
    float threshold;       // go left when value <= threshold (OpenCV's ordered split)
    std::int32_t left;
    std::int32_t right;
    std::int32_t seg_class;  // leaf: the msgs::SegClass it votes for
  };
  void flatten();

  struct OpenCvForest;  // the cv::ml::RTrees, kept out of this header
  std::unique_ptr<OpenCvForest> cv_;
  int cell_px_ = 4;
  bool use_depth_ = false;
  std::vector<FlatNode> nodes_;
  std::vector<std::int32_t> roots_;
};

}  // namespace ob::perception
