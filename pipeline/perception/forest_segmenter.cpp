#include "pipeline/perception/forest_segmenter.hpp"

#include "common/error.hpp"

namespace ob::perception {

ForestSegmenter::ForestSegmenter(ForestModel model, int min_instance_area)
    : model_(std::move(model)), min_instance_area_(min_instance_area) {
  if (min_instance_area_ < 1)
    throw UserError("forest segmenter: min_instance_area: expected >= 1, got " +
                    std::to_string(min_instance_area));
}

std::unique_ptr<ForestSegmenter> ForestSegmenter::fromFile(const std::string& path, int min_instance_area) {
  return std::make_unique<ForestSegmenter>(ForestModel::load(path), min_instance_area);
}

Segmentation ForestSegmenter::segment(const SegmenterInput& input) {
  checkSegmenterInput(input, "forest segmenter");
  if (model_.usesDepth() && input.depth == nullptr)
    throw UserError(
        "forest segmenter: the model was trained with depth features; expected a depth image, got none");
  const msgs::Image& rgb = *input.rgb;
  msgs::Image classes, confidence;
  model_.segment(rgb, model_.usesDepth() ? input.depth : nullptr, classes, confidence);
  Segmentation seg;
  seg.header = rgb.header;
  seg.instances = instancesFromClassImage(classes, {msgs::SegClass::kTraversable, msgs::SegClass::kObstacle},
                                          min_instance_area_, &confidence);
  seg.classes = composeClassImage(rgb.width, rgb.height, seg.instances);
  seg.classes.header = rgb.header;
  return seg;
}

}  // namespace ob::perception
