#pragma once

#include <cstdint>
#include <string>

#include "common/yaml_params.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! How the oracle degrades the ground truth. All defaults give the perfect segmenter.
struct OracleParams {
  //! Each traversable instance (8-connected component of the true traversable pixels) is
  //! dropped whole with this probability [0, 1].
  double instance_drop_rate = 0.0;
  //! Grows (> 0) or shrinks (< 0) the traversable regions by this many pixels (a disk) [px].
  int boundary_px = 0;
  //! Fraction of the (remaining) traversable pixels reported as background: the image is cut
  //! into tile_px tiles and each tile's traversable pixels are missed with this probability [0, 1].
  double miss_rate = 0.0;
  //! Fraction of the obstacle pixels reported as traversable, by tiles likewise [0, 1]: the
  //! false clears that make a traversability layer dangerous.
  double false_traversable_rate = 0.0;
  //! Edge of the square tiles misses and false regions come in [px]; >= 1.
  int tile_px = 16;
  //! Processing delay before the result is available [s]; >= 0.
  double latency = 0.0;
  //! Seed of the degradations; each frame draws from a stream derived from (seed, stamp), so a
  //! frame is degraded the same way whichever frames were processed before it.
  std::uint64_t seed = 0;
  //! Smallest instance reported [px].
  int min_instance_area = 1;
  //! The truth the degradations start from: regionSegClasses() with this closing radius [px].
  //! The default is the project's one ground truth (annotateFrame, kAnnotationClosingPx), which
  //! the runner and `segment` score every segmenter against; other values (0: the pixel-exact
  //! labels) make an oracle that degrades from another truth, for experiments.
  int region_closing_px = kAnnotationClosingPx;

  //! Throws UserError (naming the field) when a value is out of range.
  void validate() const;
  //! Reads the fields above from `p` (keys as the field names), defaults where absent.
  static OracleParams fromYaml(const YamlParams& p);
};

//! The `oracle` back-end: the ground-truth label image (SegmenterInput::labels, which the
//! runner hands over from the simulator's label camera), degraded in controlled, seeded ways,
//! so that a user can sweep "how good must the segmenter be". Order: instance drop, boundary
//! erosion/dilation, misses, false traversable regions.
class OracleSegmenter : public Segmenter {
 public:
  explicit OracleSegmenter(const OracleParams& params);
  std::string name() const override { return "oracle"; }
  bool needsLabels() const override { return true; }
  Segmentation segment(const SegmenterInput& input) override;
  const OracleParams& params() const { return params_; }

 private:
  OracleParams params_;
};

}  // namespace ob::perception
