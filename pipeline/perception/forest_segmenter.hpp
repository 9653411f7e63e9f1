#pragma once

#include <memory>
#include <string>

#include "pipeline/perception/forest_model.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! The `forest` back-end: a random forest over per-cell colour, texture, position and (when the
//! model was trained with them) depth features; see forest_features.hpp and forest_model.hpp.
//! Instances are the 8-connected regions of each class of at least `min_instance_area` px, with
//! the mean vote share as confidence; the traversable ones are what the pipeline OR-merges.
class ForestSegmenter : public Segmenter {
 public:
  ForestSegmenter(ForestModel model, int min_instance_area = 20);
  //! Loads the model file (UserError when it is not a forest model).
  static std::unique_ptr<ForestSegmenter> fromFile(const std::string& path, int min_instance_area = 20);

  std::string name() const override { return "forest"; }
  bool usesDepth() const override { return model_.usesDepth(); }
  //! Throws UserError when the model needs depth and none is given.
  Segmentation segment(const SegmenterInput& input) override;
  const ForestModel& model() const { return model_; }

 private:
  ForestModel model_;
  int min_instance_area_;
};

}  // namespace ob::perception
