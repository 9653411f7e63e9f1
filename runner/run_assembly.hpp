#pragma once
// The parts of one run that its Nav2 params document builds — both costmap stacks, the
// perception config and its segmenter, the global planner, the navigator's config — built in
// one place, in the order the data flows. The engine builds a run from them; validation builds
// them for every variant of a scenario and throws them away, so both see the same errors.

#include <memory>
#include <string>
#include <vector>

#include "navigation/navigator.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/occupancy_grid.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "planner/global_planner.hpp"
#include "runner/run_config.hpp"

namespace ob::sim {
class GroundTruth;
}

namespace ob::runner {

struct RunParts {
  costmap::CostmapStack local;   //!< local_costmap (rolling, odom)
  costmap::CostmapStack global;  //!< global_costmap (map); its static layer gets the known map
  //! `perception:` with the sensors' mounting as the robot description (TF) would give it: the
  //! simulator's; the oracle seeded from the run's seed.
  perception::PerceptionConfig perception;
  std::unique_ptr<perception::Segmenter> segmenter;
  //! perception::segmenterIdentity(): the back-end with its model files' SHA-256.
  std::string segmenter_identity;
  std::unique_ptr<planner::GlobalPlanner> planner;  //!< planner_server's first plugin, seeded
  navigation::NavigatorConfig navigator;            //!< max_navigation_time = limits.goal_timeout
};

//! Builds the parts of `rc`. Throws UserError (file, line, key) on bad plugins, parameters,
//! models or planners; builds no simulator and writes nothing.
RunParts assembleRun(const RunConfig& rc);

//! buildRunConfig() and assembleRun() for every variant (first seed), and the sensor wiring
//! (sensor_wiring.hpp: no enabled sensor without a consumer, no source without a publisher), so a
//! suite stops on bad input before any run starts. Returns each variant's segmenter identity, in variant
//! order (the suite identity holds them: results of another model are not resumed or merged).
std::vector<std::string> validateScenario(const Scenario& scenario);

//! An occupancy grid [map frame] of the SOLID objects whose kind is in `kinds` (all when empty),
//! covering the world's bounds at `resolution` [m/cell].
costmap::OccupancyGrid solidGrid(const sim::GroundTruth& truth, double resolution,
                                 const std::vector<std::string>& kinds);

//! The ground-truth costmap the optimal path is planned on: every SOLID object (hidden rocks
//! too) at `resolution` [m/cell], inflated as `global` inflates, with its footprint; no sensor,
//! vegetation free.
costmap::CostmapStack makeTruthCostmap(const costmap::CostmapStack& global, const sim::GroundTruth& truth,
                                       double resolution);

}  // namespace ob::runner
