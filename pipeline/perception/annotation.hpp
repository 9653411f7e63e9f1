#pragma once
// The one ground truth of this project: what an annotator would label in one frame. The
// dataset's polygons and masks/, the oracle, the runner's tallies, `segment` and the instance
// metrics all derive from annotateFrame() (docs/perception.md "Ground truth").

#include <cstdint>
#include <vector>

#include "msgs/image.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! [px] radius of the disk that closes the traversable class (regionSegClasses): the paper's
//! annotators drew regions, not grass blades.
inline constexpr int kAnnotationClosingPx = 4;
//! The smallest instance an annotator draws [px]: the dataset writes no smaller polygon, and the
//! instance metrics leave smaller truth out (and do not charge smaller unmatched predictions).
inline constexpr int kAnnotationMinAreaPx = 20;

//! What an annotator would label in one frame (docs/perception.md "Ground truth").
struct Annotation {
  msgs::Image classes;              // 8UC1 msgs::SegClass = regionSegClasses(labels, closing_px)
  std::vector<Instance> instances;  // confidence 1, class_id -1, mask_roi/mask/box set
};

//! `objects`: scene object id per pixel (row-major, labels' size; 0 = sky), may be null: then
//! obstacle instances are the 8-connected components of each obstacle label instead.
//! Instances smaller than `min_area` px are left out (their pixels stay in `classes`).
//! Obstacle instances: one per scene object id, its pixels that `classes` calls obstacle.
//! Traversable instances: one per 8-connected component of the traversable class of `classes`.
//! Order: raster order of each instance's first pixel. Throws UserError for a label image that is
//! not 8UC1/mono8 or an `objects` of another size.
Annotation annotateFrame(const msgs::Image& labels, const std::vector<std::uint32_t>* objects,
                         int closing_px = kAnnotationClosingPx, int min_area = 1);

//! The label image (8UC1 msgs::Label ids) of an annotation: `labels`, with every background pixel
//! that `classes` calls traversable given the vegetation label of its 8-connected traversable
//! region (grass or weeds, whichever most of the region's labelled pixels carry; grass on a tie
//! or where the region has none). segClassesOfLabels() of the result is exactly `classes`.
msgs::Image annotatedLabels(const msgs::Image& labels, const msgs::Image& classes);

}  // namespace ob::perception
