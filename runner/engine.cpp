#include "runner/engine.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_set>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/random.hpp"
#include "msgs/image_png.hpp"
#include "navigation/navigator.hpp"
#include "pipeline/costmap/costmap_export.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "pipeline/perception/perception_pipeline.hpp"
#include "pipeline/perception/segmentation_metrics.hpp"
#include "planner/planner_factory.hpp"
#include "sim/simulator.hpp"
#include "sim/top_down_map.hpp"

namespace ob::runner {
namespace fs = std::filesystem;
using costmap::CostmapStack;
using records::CollisionEvent;
using records::GoalRecord;
using records::SegmentationCounts;
using records::toJsonLine;

namespace {

constexpr const char* kLocal = "local_costmap";
constexpr const char* kGlobal = "global_costmap";

// --- Adapters between the simulator / costmaps and the navigator's small interfaces ------------

//! The simulated Husky as the navigator sees it. Localisation is perfect: the pose is the ground
//! truth, and map ≡ odom (docs/runner.md).
class SimRobot : public navigation::RobotInterface {
 public:
  explicit SimRobot(sim::Simulator& sim) : sim_(sim) {}
  msgs::Pose2D pose() const override { return sim_.robot().pose(); }
  msgs::Twist velocity() const override {
    msgs::Twist t;
    t.linear.x = sim_.robot().linearVelocity();
    t.angular.z = sim_.robot().angularVelocity();
    return t;
  }
  void command(const msgs::Twist& cmd) override { sim_.setCommand(cmd); }

 private:
  sim::Simulator& sim_;
};

class StackCostmap : public navigation::CostmapInterface {
 public:
  explicit StackCostmap(CostmapStack& stack) : stack_(stack) {}
  const costmap::Costmap2D& costmap() const override { return stack_.getCostmap(); }
  void clearEntirely() override { stack_.resetLayers(); }
  costmap::Footprint footprint() const override { return stack_.getRobotFootprint(); }
  bool isTrackingUnknown() const override { return stack_.config().track_unknown_space; }

 private:
  CostmapStack& stack_;
};

//! Hands the pipeline's output to both costmaps, as two ROS subscribers of the same topics would
//! get it; each stack keeps what its layers subscribe to. The pipeline publishes in its global
//! frame (odom); with perfect localisation map ≡ odom, so the frame is relabelled for a stack
//! whose global frame is map.
class FanOutSink : public perception::CostmapSink {
 public:
  explicit FanOutSink(std::vector<CostmapStack*> stacks) : stacks_(std::move(stacks)) {}

  void addPointCloud(const std::string& topic, const msgs::PointCloud& cloud,
                     const msgs::Point& origin) override {
    for (CostmapStack* s : stacks_) {
      if (cloud.header.frame_id == s->getGlobalFrameID()) {
        s->addPointCloud(topic, cloud, origin);
      } else {
        msgs::PointCloud relabelled = cloud;
        relabelled.header.frame_id = s->getGlobalFrameID();
        s->addPointCloud(topic, relabelled, origin);
      }
    }
  }
  void addLaserScan(const std::string& topic, const msgs::LaserScan& scan,
                    const msgs::TransformStamped& laser_in_global) override {
    for (CostmapStack* s : stacks_) {
      msgs::TransformStamped tf = laser_in_global;
      tf.header.frame_id = s->getGlobalFrameID();
      s->addLaserScan(topic, scan, tf);
    }
  }

 private:
  std::vector<CostmapStack*> stacks_;
};

// --- Helpers ----------------------------------------------------------------------------------

msgs::Pose pose3(const msgs::Pose2D& p) {
  msgs::Pose out;
  out.position = {p.x, p.y, 0.0};
  out.orientation = msgs::Quaternion::fromYaw(p.theta);
  return out;
}

std::string geometryJson(double origin_x, double origin_y, double resolution, unsigned width, unsigned height,
                         const std::string& frame) {
  nlohmann::ordered_json j;
  j["origin_x"] = origin_x;
  j["origin_y"] = origin_y;
  j["resolution"] = resolution;
  j["width"] = width;
  j["height"] = height;
  j["frame_id"] = frame;
  return j.dump(2) + "\n";
}

//! The driven path into an rgb8 top-down map (pixel centre (u, v) at x = min_x + (u + 0.5)·res,
//! y = max_y − (v + 0.5)·res), 3 px wide, in orange: a run folder shows where the robot went
//! without the report.
void drawPath(msgs::Image& img, const std::vector<sim::Vec2>& path, double min_x, double max_y, double res) {
  auto put = [&](long u, long v) {
    for (long dv = -1; dv <= 1; ++dv) {
      for (long du = -1; du <= 1; ++du) {
        const long x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= static_cast<long>(img.width) || y >= static_cast<long>(img.height))
          continue;
        std::uint8_t* px =
            &img.data[static_cast<std::size_t>(y) * img.step + static_cast<std::size_t>(x) * 3];
        px[0] = 255;
        px[1] = 140;
        px[2] = 0;
      }
    }
  };
  auto pixel = [&](const sim::Vec2& p) {
    return std::make_pair(static_cast<long>(std::floor((p.x - min_x) / res)),
                          static_cast<long>(std::floor((max_y - p.y) / res)));
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    auto [u0, v0] = pixel(path[i]);
    const auto [u1, v1] = pixel(path[i + 1]);
    // Bresenham from (u0, v0) to (u1, v1).
    const long du = std::labs(u1 - u0), dv = -std::labs(v1 - v0);
    const long su = u0 < u1 ? 1 : -1, sv = v0 < v1 ? 1 : -1;
    long err = du + dv;
    for (int guard = 0; guard < 100000; ++guard) {
      put(u0, v0);
      if (u0 == u1 && v0 == v1) break;
      const long e2 = 2 * err;
      if (e2 >= dv) {
        err += dv;
        u0 += su;
      }
      if (e2 <= du) {
        err += du;
        v0 += sv;
      }
    }
  }
}

void writeCostmapPng(const costmap::Costmap2D& map, const std::string& frame, const fs::path& png) {
  writeFileAtomic(png.string(), costmap::encodeCostmapPng(map));
  fs::path json = png;
  json.replace_extension(".json");
  writeFileAtomic(json.string(), geometryJson(map.getOriginX(), map.getOriginY(), map.getResolution(),
                                              map.getSizeInCellsX(), map.getSizeInCellsY(), frame));
}

//! An occupancy grid of the SOLID objects of the given kinds (all when `kinds` is empty).
costmap::OccupancyGrid solidGrid(const sim::GroundTruth& truth, double resolution,
                                 const std::vector<std::string>& kinds) {
  const auto& b = truth.bounds();
  const unsigned sx = static_cast<unsigned>(std::ceil((b.max.x - b.min.x) / resolution));
  const unsigned sy = static_cast<unsigned>(std::ceil((b.max.y - b.min.y) / resolution));
  const sim::SolidRaster raster = truth.rasterizeSolids(b.min.x, b.min.y, sx, sy, resolution, true);
  std::vector<bool> wanted(truth.objects().size() + 1, kinds.empty());
  if (!kinds.empty()) {
    for (const auto& o : truth.objects()) {
      wanted[o.id] = std::find(kinds.begin(), kinds.end(), sim::toString(o.kind)) != kinds.end();
    }
  }
  costmap::OccupancyGrid grid;
  grid.header.frame_id = msgs::frames::kMap;
  grid.resolution = static_cast<float>(resolution);
  grid.width = sx;
  grid.height = sy;
  grid.origin.position = {b.min.x, b.min.y, 0.0};
  grid.data.assign(static_cast<std::size_t>(sx) * sy, costmap::OCC_GRID_FREE);
  for (std::size_t i = 0; i < raster.cells.size(); ++i) {
    const std::uint32_t id = raster.cells[i];
    if (id != 0 && id < wanted.size() && wanted[id]) grid.data[i] = costmap::OCC_GRID_OCCUPIED;
  }
  return grid;
}

//! The first plugin of `node` in the params whose type is `type`; "" when there is none.
std::string pluginOfType(const YAML::Node& doc, const std::string& node, const std::string& type) {
  const YAML::Node ros = doc[node][node]["ros__parameters"];
  if (!ros || !ros["plugins"] || !ros["plugins"].IsSequence()) return "";
  for (const auto& name : ros["plugins"]) {
    if (name.IsScalar() && ros[name.Scalar()] && ros[name.Scalar()]["plugin"] &&
        ros[name.Scalar()]["plugin"].Scalar() == type) {
      return name.Scalar();
    }
  }
  return "";
}

//! The ground-truth costmap the optimal path is planned on: every SOLID object (hidden rocks
//! too), inflated as the global costmap inflates, no sensor noise, vegetation free.
CostmapStack makeTruthCostmap(const RunConfig& rc, const sim::GroundTruth& truth, double resolution) {
  const YAML::Node global = rc.params_doc[kGlobal][kGlobal]["ros__parameters"];
  YAML::Node ros(YAML::NodeType::Map);
  ros["global_frame"] = "map";
  ros["rolling_window"] = false;
  ros["resolution"] = resolution;
  ros["track_unknown_space"] = false;
  for (const char* k : {"footprint", "robot_radius", "footprint_padding"}) {
    if (global && global[k]) ros[k] = global[k];
  }
  YAML::Node plugins(YAML::NodeType::Sequence);
  plugins.push_back("static_layer");
  YAML::Node static_layer(YAML::NodeType::Map);
  static_layer["plugin"] = "nav2_costmap_2d::StaticLayer";
  ros["static_layer"] = static_layer;
  const std::string inflation = pluginOfType(rc.params_doc, kGlobal, "nav2_costmap_2d::InflationLayer");
  if (!inflation.empty()) {
    plugins.push_back("inflation_layer");
    ros["inflation_layer"] = global[inflation];
  }
  ros["plugins"] = plugins;
  YAML::Node doc(YAML::NodeType::Map);
  doc["truth_costmap"]["truth_costmap"]["ros__parameters"] = ros;
  CostmapStack stack =
      CostmapStack::fromParams(YamlParams(doc, rc.params_file, "", rc.params_sources), "truth_costmap");
  stack.setMap(solidGrid(truth, resolution, {}));
  stack.updateMap({0, 0, 0}, msgs::Time{});
  return stack;
}

//! The global planner the params name (planner_server's first plugin), smac_2d by default.
std::unique_ptr<planner::GlobalPlanner> makePlanner(const YamlParams& params) {
  const YamlParams server = params.child("planner_server").child("ros__parameters");
  if (!server.has("planner_plugins") && !server.has("GridBased")) return planner::createPlanner("smac_2d");
  const auto ids = server.getList<std::string>("planner_plugins", {"GridBased"});
  if (ids.empty()) server.fail("planner_plugins", "at least one planner id");
  return planner::createPlannerFromPlugin(server.requireChild(ids.front()));
}

sim::SimulatorOptions simOptions(const RunRequest& req) {
  sim::SimulatorOptions o;
  o.lazy_camera = !req.eager_camera;
  return o;
}

//! What the run loop measures of one goal.
struct GoalTally {
  double driven = 0.0;
  double min_clearance = std::numeric_limits<double>::infinity();
  std::vector<CollisionEvent> collisions;
  std::unordered_set<std::uint64_t> false_clear_cells;  // truth-raster cells
  std::optional<double> planned_length;
};

//! Counts the cells a stack's TraversabilityLayers lowered in its last update that hold a SOLID
//! object in the ground truth. The truth raster is at half the costmap resolution and a costmap
//! cell counts when any of its four sub-cells holds an object, so a thin post is not missed.
class FalseClearCounter {
 public:
  FalseClearCounter(const sim::GroundTruth& truth, double costmap_resolution) {
    const auto& b = truth.bounds();
    res_ = costmap_resolution / 2.0;
    ox_ = b.min.x;
    oy_ = b.min.y;
    sx_ = static_cast<unsigned>(std::ceil((b.max.x - b.min.x) / res_));
    sy_ = static_cast<unsigned>(std::ceil((b.max.y - b.min.y) / res_));
    raster_ = truth.rasterizeSolids(ox_, oy_, sx_, sy_, res_, true);
  }

  //! Adds to `cells` the costmap cells (keyed by their centre on a world-aligned grid of the
  //! costmap's resolution) that the stack's enabled TraversabilityLayers lowered in its last update
  //! and that hold a SOLID object.
  void count(const CostmapStack& stack, std::unordered_set<std::uint64_t>& cells) const {
    const auto& master = stack.getCostmap();
    const double res = master.getResolution();
    const double q = res / 4.0;
    for (const auto& plugin : stack.layered().getPlugins()) {
      const auto* layer = dynamic_cast<const costmap::TraversabilityLayer*>(plugin.get());
      if (layer == nullptr || !layer->isEnabled()) continue;
      for (const unsigned idx : layer->lastModifiedCells()) {
        unsigned mx = 0, my = 0;
        master.indexToCells(idx, mx, my);
        const auto c = master.mapToWorld(mx, my);
        bool solid = false;
        for (const double dx : {-q, q}) {
          for (const double dy : {-q, q}) {
            const double fx = (c.x + dx - ox_) / res_, fy = (c.y + dy - oy_) / res_;
            if (fx < 0 || fy < 0 || fx >= sx_ || fy >= sy_) continue;
            solid = solid || raster_.at(static_cast<unsigned>(fx), static_cast<unsigned>(fy)) != 0;
          }
        }
        if (!solid) continue;
        const auto kx = static_cast<std::uint64_t>(std::floor((c.x - ox_) / res));
        const auto ky = static_cast<std::uint64_t>(std::floor((c.y - oy_) / res));
        cells.insert(ky * 1000003ULL + kx);
      }
    }
  }

 private:
  sim::SolidRaster raster_;
  double res_ = 0.025, ox_ = 0, oy_ = 0;
  unsigned sx_ = 0, sy_ = 0;
};

//! Segmentation metrics of the frames the pipeline handed on: the predicted classes against the
//! ground-truth labels of the same RGB stamp.
class SegmentationTally {
 public:
  //! `region_closing_px`: the truth is regionSegClasses() of the labels (the oracle's truth).
  explicit SegmentationTally(int region_closing_px = 0) : closing_px_(region_closing_px) {}
  void setRegionClosing(int px) { closing_px_ = px; }
  void rememberLabels(const std::shared_ptr<const msgs::Image>& labels) {
    labels_[labels->header.stamp.ns] = labels;
    while (labels_.size() > 64) labels_.erase(labels_.begin());
  }
  //! Call after spinUntil(); measures the newest handed-on frame when one was added.
  void update(const perception::PerceptionPipeline& pipeline) {
    const auto& st = pipeline.stats();
    const std::uint64_t delivered = st.traversable_clouds + st.empty_masks;
    if (delivered == delivered_) return;
    delivered_ = delivered;
    const auto& frame = pipeline.lastFrame();
    if (!frame) return;
    const auto it = labels_.find(frame->segmentation.header.stamp.ns);
    if (it == labels_.end()) return;
    perception::ConfusionMatrix m;
    m.addFrameClasses(frame->segmentation.classes, perception::regionSegClasses(*it->second, closing_px_));
    total_ += m;
    ++frames_;
  }
  SegmentationCounts counts() const {
    SegmentationCounts c;
    c.frames = frames_;
    const msgs::SegClass cls[2] = {msgs::SegClass::kObstacle, msgs::SegClass::kTraversable};
    for (int k = 0; k < 2; ++k) {
      const auto mk = total_.metrics(cls[k]);
      c.tp[k] = mk.true_positives;
      c.fp[k] = mk.false_positives;
      c.fn[k] = mk.false_negatives;
    }
    return c;
  }
  const perception::ConfusionMatrix& total() const { return total_; }
  void resetGoal() {
    total_ = {};
    frames_ = 0;
  }

 private:
  std::map<std::int64_t, std::shared_ptr<const msgs::Image>> labels_;
  int closing_px_ = 0;
  std::uint64_t delivered_ = 0;
  std::uint64_t frames_ = 0;
  perception::ConfusionMatrix total_;
};

std::string csvRow(std::initializer_list<double> v) {
  std::ostringstream ss;
  ss.precision(9);
  bool first = true;
  for (double x : v) {
    ss << (first ? "" : ",") << x;
    first = false;
  }
  ss << "\n";
  return ss.str();
}

//! Everything a run holds, built in the order the data flows.
class Run {
 public:
  Run(const RunConfig& rc, const RunRequest& req)
      : rc_(rc),
        req_(req),
        params_(rc.params()),
        sim_(rc.sim.world, rc.sim.sensors, rc.seed, simOptions(req)),
        local_(CostmapStack::fromParams(params_, kLocal)),
        global_(CostmapStack::fromParams(params_, kGlobal)),
        sink_({&local_, &global_}),
        robot_(sim_),
        local_if_(local_),
        global_if_(global_),
        false_clears_(sim_.groundTruth(), local_.getCostmap().getResolution()) {
    // The sensors' mounting as the robot description (TF) would give it: the simulator's.
    perception::PerceptionConfig pc = perception::PerceptionConfig::fromParams(params_, rc.params_dir);
    pc.camera_mount = rc.sim.sensors.camera.mount;
    pc.laser_mount = rc.sim.sensors.lidar.mount;
    pc.segmenter.oracle.seed = deriveSeed(rc.seed, "segmenter");
    pc.validate();
    segmentation_.setRegionClosing(pc.segmenter.oracle.region_closing_px);
    pipeline_ =
        std::make_unique<perception::PerceptionPipeline>(pc, perception::makeSegmenter(pc.segmenter), &sink_);
    pipeline_->setFrameMaterializer(
        [this](perception::ImageConstPtr& rgb, perception::ImageConstPtr& depth,
               perception::ImageConstPtr& labels) { materialize(rgb, depth, labels); });

    global_.setMap(solidGrid(sim_.groundTruth(), rc.known_map.resolution, rc.known_map.kinds));
    planner_ = makePlanner(params_);
    planner_->setSeed(deriveSeed(rc.seed, "planner"));
    navigation::NavigatorConfig nc = navigation::NavigatorConfig::fromNav2Params(params_);
    nc.max_navigation_time = rc.limits.goal_timeout;
    navigator_ = std::make_unique<navigation::Navigator>(nc, *planner_, robot_, global_if_, local_if_);
    truth_costmap_ = std::make_unique<CostmapStack>(
        makeTruthCostmap(rc, sim_.groundTruth(), global_.getCostmap().getResolution()));
    optimal_planner_ = planner::createPlanner("smac_2d");
    footprint_ = sim_.robot().footprint();
    control_steps_ = static_cast<int>(std::lround(rc.limits.control_period / rc.sim.world.robot.step));
  }

  std::vector<GoalRecord> execute() {
    std::vector<GoalRecord> records;
    trajectory_ = "t,x,y,yaw,goal_index\n";
    plans_ = "goal_index,x,y\n";
    // Costmaps that are current at t = 0: the static map is in, sensors have not spoken yet.
    updateCostmaps(true);
    if (rc_.mode == Mode::kStatic) {
      records.push_back(runStatic());
    } else {
      for (std::size_t g = 0; g < rc_.goals.size(); ++g) records.push_back(runGoal(static_cast<int>(g)));
    }
    writeArtefacts(records);
    return records;
  }

 private:
  GoalRecord baseRecord(int goal_index, const msgs::Pose2D& start, const msgs::Pose2D& goal) const {
    GoalRecord r;
    r.run_id = req_.run_id;
    r.scenario = rc_.scenario_name;
    r.scenario_hash = rc_.scenario_hash;
    r.seed = rc_.seed;
    r.variant = rc_.variant.name;
    r.layer = rc_.variant.layer;
    r.clearing_policy = rc_.variant.layer ? traversabilityPolicy() : "";  // no policy acts with the layer off
    r.mode = rc_.mode == Mode::kStatic ? "static" : "closed_loop";
    r.goal_index = goal_index;
    r.goal_count = rc_.mode == Mode::kStatic ? 1 : static_cast<int>(rc_.goals.size());
    r.start_x = start.x;
    r.start_y = start.y;
    r.start_yaw = start.theta;
    r.goal_x = goal.x;
    r.goal_y = goal.y;
    r.goal_yaw = goal.theta;
    r.straight_line = std::hypot(goal.x - start.x, goal.y - start.y);
    const auto opt = optimal_planner_->plan(truth_costmap_->getCostmap(), start, goal);
    if (opt.hasPath()) r.optimal_length = opt.length;
    return r;
  }

  std::string traversabilityPolicy() const {
    const auto* layer = local_.findLayerOfType<costmap::TraversabilityLayer>();
    if (layer == nullptr) layer = global_.findLayerOfType<costmap::TraversabilityLayer>();
    return layer ? costmap::toString(layer->config().clearing_policy) : "";
  }

  //! One robot step of the simulator, with everything it delivered fed to the pipeline.
  void simStep(GoalTally& tally, int goal_index) {
    const msgs::Pose2D before = sim_.robot().pose();
    sim::SimOutput out = sim_.step(sim_.stepDuration());
    const msgs::Time now = sim_.now();
    const msgs::Pose2D after = sim_.robot().pose();
    tally.driven += std::hypot(after.x - before.x, after.y - before.y);
    // Localisation: the ground-truth pose at every step, so a message stamped between steps is
    // placed by interpolation (PoseBuffer).
    pipeline_->addPose(now, pose3(after));
    for (auto& frame : out.camera) {
      pipeline_->setCameraInfo(frame.info);
      if (!frame.rendered) {
        // Headers only: the pipeline materialises the frames it segments (materialize()).
        pipeline_->addImage(std::make_shared<const msgs::Image>(frame.rgb));
        pipeline_->addDepth(std::make_shared<const msgs::Image>(frame.depth));
        if (pipeline_->segmenter().needsLabels())
          pipeline_->addLabels(std::make_shared<const msgs::Image>(frame.labels));
        const msgs::Time rgb_stamp = frame.rgb.header.stamp, depth_stamp = frame.depth.header.stamp;
        unrendered_.push_back({std::move(frame), rgb_stamp, depth_stamp});
        while (unrendered_.size() > kUnrenderedKept) unrendered_.pop_front();
        continue;
      }
      auto labels = std::make_shared<const msgs::Image>(std::move(frame.labels));
      segmentation_.rememberLabels(labels);
      pipeline_->addImage(std::make_shared<const msgs::Image>(std::move(frame.rgb)));
      pipeline_->addDepth(std::make_shared<const msgs::Image>(std::move(frame.depth)));
      if (pipeline_->segmenter().needsLabels()) pipeline_->addLabels(labels);
    }
    for (const auto& scan : out.scans) pipeline_->addLaserScan(scan);
    pipeline_->spinUntil(now);
    segmentation_.update(*pipeline_);
    for (const auto& c : out.collisions) {
      const auto* info = sim_.groundTruth().object(c.object_id);
      CollisionEvent e;
      e.object_id = static_cast<int>(c.object_id);
      e.kind = sim::toString(c.kind);
      e.t = (c.stamp - goal_start_).seconds();
      e.hidden = info != nullptr && info->hidden;
      tally.collisions.push_back(e);
      events_ += nlohmann::ordered_json({{"t", c.stamp.seconds()},
                                         {"event", "Collision"},
                                         {"goal_index", goal_index},
                                         {"object_id", c.object_id},
                                         {"kind", e.kind},
                                         {"hidden", e.hidden}})
                     .dump() +
                 "\n";
    }
  }

  //! A frame delivered without pixels, waiting for the pipeline to ask for it. Its images are
  //! looked up by their own stamps — the sync may pair the RGB of one frame with the depth of
  //! another after a drop — and moved out once used (the sync uses each message once).
  struct UnrenderedFrame {
    sim::CameraFrame frame;
    msgs::Time rgb_stamp, depth_stamp;
  };

  UnrenderedFrame& unrenderedWith(msgs::Time stamp, bool is_depth) {
    for (auto& f : unrendered_) {
      if ((is_depth ? f.depth_stamp : f.rgb_stamp) == stamp) {
        sim_.render(f.frame);
        return f;
      }
    }
    throw std::logic_error("runner: no camera frame with stamp " + std::to_string(stamp.ns) +
                           " ns to render (kept " + std::to_string(unrendered_.size()) + ")");
  }

  void materialize(perception::ImageConstPtr& rgb, perception::ImageConstPtr& depth,
                   perception::ImageConstPtr& labels) {
    if (!rgb->data.empty()) return;  // an eager frame
    UnrenderedFrame& color = unrenderedWith(rgb->header.stamp, false);
    auto truth = std::make_shared<const msgs::Image>(std::move(color.frame.labels));
    segmentation_.rememberLabels(truth);
    if (labels) labels = truth;
    rgb = std::make_shared<const msgs::Image>(std::move(color.frame.rgb));
    UnrenderedFrame& range = unrenderedWith(depth->header.stamp, true);
    depth = std::make_shared<const msgs::Image>(std::move(range.frame.depth));
  }

  //! Costmap update cycles that are due (each stack at its update_frequency).
  void updateCostmaps(bool force, GoalTally* tally = nullptr) {
    const msgs::Time now = sim_.now();
    const msgs::Pose2D pose = sim_.robot().pose();
    if (force || now >= next_local_) {
      local_.updateMap(pose, now);
      next_local_ = now + local_.updatePeriod();
      if (const auto* t = local_.findLayerOfType<costmap::TraversabilityLayer>();
          t && spdlog::should_log(spdlog::level::trace)) {
        spdlog::trace("t={:.2f} local: traversability lowered {} cells, {} cleared", now.seconds(),
                      t->lastModifiedCells().size(), t->clearedCellCount());
      }
      if (tally) false_clears_.count(local_, tally->false_clear_cells);
    }
    if (force || now >= next_global_) {
      global_.updateMap(pose, now);
      next_global_ = now + global_.updatePeriod();
      if (tally) false_clears_.count(global_, tally->false_clear_cells);
    }
  }

  //! Costmaps and the followed path every RunRequest::snapshot_period, for debugging a run.
  void snapshot() {
    if (req_.snapshot_period <= 0.0 || sim_.now() < next_snapshot_) return;
    next_snapshot_ = sim_.now() + msgs::Duration::fromSeconds(req_.snapshot_period);
    char tag[32];
    std::snprintf(tag, sizeof tag, "%07.2f", sim_.now().seconds());
    const fs::path dir = fs::path(req_.out_dir) / "snapshots";
    writeCostmapPng(local_.getCostmap(), local_.getGlobalFrameID(),
                    dir / (std::string("local_") + tag + ".png"));
    writeCostmapPng(global_.getCostmap(), global_.getGlobalFrameID(),
                    dir / (std::string("global_") + tag + ".png"));
    std::string path = "x,y\n";
    for (const auto& p : navigator_->currentPath().poses) path += csvRow({p.x, p.y});
    const msgs::Pose2D r = sim_.robot().pose();
    path +=
        "# robot " + std::to_string(r.x) + " " + std::to_string(r.y) + " " + std::to_string(r.theta) + "\n";
    writeFileAtomic((dir / (std::string("path_") + tag + ".csv")).string(), path);
  }

  void sample(GoalTally& tally, int goal_index) {
    const msgs::Pose2D p = sim_.robot().pose();
    tally.min_clearance = std::min(tally.min_clearance, sim_.groundTruth().minClearance(p, footprint_));
    trajectory_ += csvRow({sim_.now().seconds(), p.x, p.y, p.theta, static_cast<double>(goal_index)});
    driven_.push_back({p.x, p.y});
  }

  void finish(GoalRecord& r, GoalTally& tally, double wall) {
    r.driven_length = tally.driven;
    r.collisions = tally.collisions;
    r.hidden_rock_contacts = static_cast<int>(std::count_if(
        tally.collisions.begin(), tally.collisions.end(), [](const CollisionEvent& c) { return c.hidden; }));
    r.false_clears = static_cast<int>(tally.false_clear_cells.size());
    if (std::isfinite(tally.min_clearance)) r.min_clearance = tally.min_clearance;
    r.planned_length = tally.planned_length;
    r.segmentation = segmentation_.counts();
    r.sim_time = (sim_.now() - goal_start_).seconds();
    r.time_to_goal = r.sim_time;
    r.wall_time = wall;
    r.rtf = wall > 0 ? r.sim_time / wall : 0.0;
  }

  GoalRecord runGoal(int goal_index) {
    const auto t0 = std::chrono::steady_clock::now();
    const msgs::Pose2D start = sim_.robot().pose();
    const msgs::Pose2D goal = rc_.goals[static_cast<std::size_t>(goal_index)];
    GoalRecord r = baseRecord(goal_index, start, goal);
    GoalTally tally;
    segmentation_.resetGoal();
    goal_start_ = sim_.now();
    navigator_->setGoal(goal, sim_.now());
    std::size_t events_seen = 0;
    bool first_plan_recorded = false;
    navigation::NavState state = navigation::NavState::kNavigating;
    sample(tally, goal_index);
    while (state == navigation::NavState::kNavigating) {
      for (int i = 0; i < control_steps_; ++i) simStep(tally, goal_index);
      updateCostmaps(false, &tally);
      state = navigator_->step(sim_.now());
      sample(tally, goal_index);
      snapshot();
      const auto& ev = navigator_->events();
      for (; events_seen < ev.size(); ++events_seen) {
        const auto& e = ev[events_seen];
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(navigation::navEventToJson(e));
        j["goal_index"] = goal_index;
        events_ += j.dump() + "\n";
        if (e.type == navigation::NavEventType::kPlanSucceeded && !first_plan_recorded) {
          first_plan_recorded = true;
          tally.planned_length = e.value;
          for (const auto& p : navigator_->currentPath().poses) {
            plans_ += csvRow({static_cast<double>(goal_index), p.x, p.y});
          }
        }
      }
    }
    sim_.setCommand({});
    const auto& stats = navigator_->stats();
    r.recoveries = stats.clearing_recoveries + stats.spins + stats.waits + stats.backups;
    r.replans = stats.plans;
    if (state == navigation::NavState::kSucceeded) {
      r.outcome = "succeeded";
    } else {
      r.outcome = "aborted";
      const auto reason = navigator_->abortReason();
      r.abort_reason = std::string(navigation::abortReasonName(reason));
      if (reason == navigation::AbortReason::kPlannerFailed) {
        r.abort_reason += std::string(":") + planner::planStatusName(navigator_->lastPlanStatus());
      }
    }
    finish(r, tally, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    spdlog::info("{} goal {}/{}: {}{}{} after {:.1f} s sim, driven {:.2f} m (straight {:.2f} m)", req_.run_id,
                 goal_index + 1, rc_.goals.size(), r.outcome, r.abort_reason.empty() ? "" : " ",
                 r.abort_reason, r.sim_time, r.driven_length, r.straight_line);
    return r;
  }

  GoalRecord runStatic() {
    const auto t0 = std::chrono::steady_clock::now();
    const msgs::Pose2D start = sim_.robot().pose();
    const msgs::Pose2D goal = rc_.goals.front();
    GoalRecord r = baseRecord(0, start, goal);
    GoalTally tally;
    goal_start_ = sim_.now();
    sim_.setCommand({});
    const msgs::Time end = sim_.now() + msgs::Duration::fromSeconds(rc_.static_settings.duration);
    sample(tally, 0);
    while (sim_.now() < end) {
      for (int i = 0; i < control_steps_; ++i) simStep(tally, 0);
      updateCostmaps(false, &tally);
      sample(tally, 0);
    }
    updateCostmaps(true, &tally);
    const auto plan = planner_->plan(global_.getCostmap(), start, goal);
    events_ += nlohmann::ordered_json({{"t", sim_.now().seconds()},
                                       {"event", plan.hasPath() ? "PlanSucceeded" : "PlanFailed"},
                                       {"goal_index", 0},
                                       {"plan_status", planner::planStatusName(plan.status)},
                                       {"length", plan.length}})
                   .dump() +
               "\n";
    if (plan.hasPath()) {
      r.outcome = "succeeded";
      tally.planned_length = plan.length;
      for (const auto& p : plan.path.poses) plans_ += csvRow({0.0, p.x, p.y});
    } else {
      r.outcome = "aborted";
      r.abort_reason = std::string(navigation::abortReasonName(navigation::AbortReason::kPlannerFailed)) +
                       ":" + planner::planStatusName(plan.status);
    }
    r.replans = 1;
    finish(r, tally, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return r;
  }

  void writeArtefacts(const std::vector<GoalRecord>& records) {
    const fs::path dir(req_.out_dir);
    YAML::Emitter params;
    params << rc_.params_doc;
    writeFileAtomic((dir / "nav2_params.yaml").string(), std::string(params.c_str()) + "\n");
    writeFileAtomic((dir / "events.jsonl").string(), events_);
    writeFileAtomic((dir / "trajectory.csv").string(), trajectory_);
    writeFileAtomic((dir / "plan.csv").string(), plans_);
    const double res = 0.05;
    const msgs::Pose2D pose = sim_.robot().pose();
    msgs::Image top = sim::renderTopDownMap(sim_.scene(), &pose, footprint_, res);
    const auto& b = sim_.groundTruth().bounds();
    writeFileAtomic((dir / "topdown.png").string(), msgs::encodePng(top));  // the report draws on it
    if (!driven_.empty()) {
      drawPath(top, driven_, b.min.x, b.max.y, res);
      writeFileAtomic((dir / "topdown_path.png").string(), msgs::encodePng(top));
    }
    writeFileAtomic((dir / "topdown.json").string(),
                    geometryJson(b.min.x, b.min.y, res, top.width, top.height, msgs::frames::kMap));
    writeCostmapPng(local_.getCostmap(), local_.getGlobalFrameID(), dir / "costmap_local.png");
    writeCostmapPng(global_.getCostmap(), global_.getGlobalFrameID(), dir / "costmap_global.png");
    const auto& st = pipeline_->stats();
    nlohmann::ordered_json pj;
    pj["segmenter"] = pipeline_->segmenter().name();
    pj["synced_sets"] = st.synced_sets;
    pj["skipped_by_rate"] = st.skipped_by_rate;
    pj["segmented"] = st.segmented;
    pj["dropped_no_pose"] = st.dropped_no_pose;
    pj["traversable_clouds"] = st.traversable_clouds;
    pj["empty_masks"] = st.empty_masks;
    pj["traversable_points"] = st.traversable_points;
    pj["scans"] = st.scans;
    writeFileAtomic((dir / "perception.json").string(), pj.dump(2) + "\n");
    std::string lines;
    for (const auto& r : records) lines += toJsonLine(r) + "\n";
    writeFileAtomic((dir / "records.jsonl").string(), lines);  // last: marks the run as finished
  }

  const RunConfig& rc_;
  const RunRequest& req_;
  YamlParams params_;
  sim::Simulator sim_;
  CostmapStack local_;
  CostmapStack global_;
  FanOutSink sink_;
  SimRobot robot_;
  StackCostmap local_if_;
  StackCostmap global_if_;
  FalseClearCounter false_clears_;
  std::unique_ptr<perception::PerceptionPipeline> pipeline_;
  std::unique_ptr<planner::GlobalPlanner> planner_;
  std::unique_ptr<navigation::Navigator> navigator_;
  std::unique_ptr<CostmapStack> truth_costmap_;
  std::unique_ptr<planner::GlobalPlanner> optimal_planner_;
  std::vector<sim::Vec2> footprint_;
  SegmentationTally segmentation_;
  static constexpr std::size_t kUnrenderedKept = 64;  // frames waiting for the sync (~6 s at 10 Hz)
  std::deque<UnrenderedFrame> unrendered_;
  int control_steps_ = 5;
  msgs::Time next_local_, next_global_, goal_start_, next_snapshot_;
  std::string events_, trajectory_, plans_;
  std::vector<sim::Vec2> driven_;  // the robot's positions, as in trajectory.csv
};

}  // namespace

void validateScenario(const Scenario& scenario) {
  for (const auto& variant : scenario.variants()) {
    const RunConfig rc = buildRunConfig(scenario, scenario.seeds().front(), variant);
    const YamlParams params = rc.params();
    CostmapStack::fromParams(params, kLocal);
    CostmapStack::fromParams(params, kGlobal);
    perception::PerceptionConfig pc = perception::PerceptionConfig::fromParams(params, rc.params_dir);
    pc.validate();
    perception::makeSegmenter(pc.segmenter);
    makePlanner(params);
    navigation::NavigatorConfig::fromNav2Params(params);
  }
}

std::vector<GoalRecord> executeRun(const RunRequest& request) {
  if (!request.scenario || !request.variant)
    throw std::invalid_argument("executeRun: scenario and variant required");
  RunRequest req = request;
  if (req.run_id.empty()) {
    req.run_id =
        request.scenario->name() + "/seed_" + std::to_string(request.seed) + "/" + request.variant->name;
  }
  const RunConfig rc = buildRunConfig(*req.scenario, req.seed, *req.variant);
  // Build everything (throws UserError on bad params, models, plugins) before writing anything.
  Run run(rc, req);
  createOutputFolder(req.out_dir);
  writeFileAtomic((fs::path(req.out_dir) / "scenario.yaml").string(),
                  req.scenario->resolvedYaml(req.seed, *req.variant));
  return run.execute();
}

}  // namespace ob::runner
