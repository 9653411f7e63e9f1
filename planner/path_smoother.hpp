#pragma once

#include <vector>

#include "msgs/geometry.hpp"
#include "pipeline/costmap/costmap_2d.hpp"

namespace ob::planner {

//! Parameters of Smac's simple smoother, under `<planner>.smoother` in Nav2 (types.hpp).
struct SmootherParams {
  double tolerance = 1e-10;   // stop when the summed change of one sweep is below this [m]
  int max_iterations = 1000;  // sweeps per pass; 0 disables smoothing
  double w_data = 0.2;        // pull towards the original points
  double w_smooth = 0.3;      // pull towards the neighbours' midpoint
  bool do_refinement = true;  // up to 4 more passes on the smoothed path
};

//! nav2_smac_planner's Smoother for a holonomic (grid) path: gradient steps that pull every
//! interior point towards its original position and towards its neighbours, endpoints fixed.
//! A step that moves a point onto a cell with cost > MAX_NON_OBSTACLE (unknown excepted) or off
//! the map ends the pass and keeps the path from before that sweep. Paths of 11 poses or fewer
//! are left alone. Unlike Smac, no wall-clock limit: the sweep count bounds the work, so the
//! result is the same on any machine.
class PathSmoother {
 public:
  explicit PathSmoother(SmootherParams params = {}) : params_(params) {}

  //! Smooths x, y of `poses` in place (headings are not touched). True when every pass converged.
  bool smooth(std::vector<msgs::Pose2D>& poses, const costmap::Costmap2D* costmap) const;

  const SmootherParams& params() const { return params_; }

 private:
  bool smoothPass(std::vector<msgs::Pose2D>& poses, const costmap::Costmap2D* costmap, int refinement) const;

  SmootherParams params_;
};

}  // namespace ob::planner
