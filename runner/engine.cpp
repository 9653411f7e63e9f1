#include "runner/engine.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/process_clock.hpp"
#include "navigation/navigator.hpp"
#include "pipeline/costmap/inflation_layer.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "planner/planner_factory.hpp"
#include "records/run_folder.hpp"
#include "runner/robot_frames.hpp"
#include "runner/run_artefacts.hpp"
#include "runner/run_assembly.hpp"
#include "runner/run_metrics.hpp"
#include "runner/sim_bridge.hpp"
#include "sim/polygon.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {
namespace fs = std::filesystem;

namespace {

sim::SimulatorOptions simOptions(const RunRequest& req) {
  sim::SimulatorOptions o;
  o.lazy_camera = !req.eager_sensors;
  o.lazy_lidar = !req.eager_sensors;
  return o;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

//! One run on one sim clock: the simulator, the pipeline, both costmaps, the planner and the
//! navigator, built in the order the data flows; the loop steps them and measures each goal.
class RunLoop {
 public:
  RunLoop(const RunConfig& rc, const RunRequest& req)
      : rc_(rc),
        req_(req),
        sim_(rc.sim.world, rc.sim.sensors, rc.seed, simOptions(req)),
        parts_(assembleRun(rc)),
        frames_(rc.sim.localisation, sim_, rc.seed),
        fan_out_({&parts_.local, &parts_.global}, &frames_),
        robot_(sim_, frames_),
        local_if_(parts_.local),
        global_if_(parts_.global),
        false_clears_(sim_.groundTruth(), parts_.local.getCostmap().getResolution()),
        pipeline_(parts_.perception, std::move(parts_.segmenter), &fan_out_),
        camera_(sim_, pipeline_, segmentation_) {
    parts_.global.setMap(solidGrid(sim_.groundTruth(), rc.known_map.resolution, rc.known_map.kinds));
    navigator_ = std::make_unique<navigation::Navigator>(parts_.navigator, *parts_.planner, robot_,
                                                         global_if_, local_if_);
    truth_costmap_ = std::make_unique<costmap::CostmapStack>(
        makeTruthCostmap(parts_.global, sim_.groundTruth(), parts_.global.getCostmap().getResolution()));
    optimal_planner_ = planner::createPlanner("smac_2d");
    footprint_ = sim_.robot().footprint();
    control_steps_ = static_cast<int>(std::lround(rc.limits.control_period / rc.sim.world.robot.step));
    lost_threshold_ = inflationRadius();
    checkGoalsAreClear();
  }

  std::vector<records::GoalRecord> execute() {
    std::vector<records::GoalRecord> records;
    // Start-up as the suite pays it once per run: shared libraries, world, grass mesh, GL
    // context and shaders, costmaps (issue 16 measures it; never in the results).
    spdlog::info("start-up: {:.3f} s wall, {:.3f} s CPU from process start to the first sim step",
                 secondsSinceProcessStart(), processCpuSeconds());
    // Costmaps that are current at t = 0: the static map is in, sensors have not spoken yet.
    updateCostmaps(true);
    observeMoment();
    if (rc_.mode == Mode::kStatic) {
      records.push_back(runStatic());
    } else {
      for (std::size_t g = 0; g < rc_.goals.size(); ++g) records.push_back(runGoal(static_cast<int>(g)));
    }
    perception::PerceptionStats stats = pipeline_.stats();
    stats.synced_sets = camera_.syncedSets();
    stats.skipped_by_rate = camera_.skippedByRate();
    RunArtefacts artefacts{rc_.nav2.yaml(),
                           &log_,
                           &sim_,
                           &footprint_,
                           &parts_.local,
                           &parts_.global,
                           pipeline_.segmenter().name(),
                           parts_.segmenter_identity,
                           std::nullopt,
                           stats,
                           &records};
    artefacts.dropped_no_map_transform = fan_out_.droppedNoTransform();
    artefacts.moments = &moments_;
    if (const auto* external = dynamic_cast<const perception::ExternalSegmenter*>(&pipeline_.segmenter())) {
      artefacts.external =
          RunArtefacts::ExternalTiming{external->childName(), external->replyForm(), external->childClasses(),
                                       external->params().latency, external->stats()};
    }
    writeRunArtefacts(req_.out_dir, artefacts);
    return records;
  }

 private:
  records::GoalRecord baseRecord(int goal_index, const msgs::Pose2D& start, const msgs::Pose2D& goal) const {
    records::GoalRecord r;
    r.run_id = req_.run_id;
    r.scenario = rc_.scenario_name;
    r.scenario_hash = rc_.scenario_hash;
    r.seed = rc_.seed;
    r.variant = rc_.variant.name;
    r.layer = rc_.variant.layer;
    if (rc_.variant.layer) r.clearing_policy = traversabilityPolicy();  // no policy acts with the layer off
    r.mode = rc_.mode;
    r.goal_index = goal_index;
    r.goal_count = rc_.mode == Mode::kStatic ? 1 : static_cast<int>(rc_.goals.size());
    r.start_x = start.x;
    r.start_y = start.y;
    r.start_yaw = start.theta;
    r.goal_x = goal.x;
    r.goal_y = goal.y;
    r.goal_yaw = goal.theta;
    r.straight_line = std::hypot(goal.x - start.x, goal.y - start.y);
    r.localisation.mode = sim::toString(frames_.mode());
    r.localisation.lost_threshold = lost_threshold_;
    const auto opt = optimal_planner_->plan(truth_costmap_->getCostmap(), start, goal);
    if (opt.hasPath()) r.optimal_length = opt.length;
    return r;
  }

  //! The clearing policy of the first TraversabilityLayer (local costmap first), as the layer
  //! names it.
  std::optional<records::ClearingPolicy> traversabilityPolicy() const {
    const auto* layer = parts_.local.findLayerOfType<costmap::TraversabilityLayer>();
    if (layer == nullptr) layer = parts_.global.findLayerOfType<costmap::TraversabilityLayer>();
    if (layer == nullptr) return std::nullopt;
    return records::parseClearingPolicy(costmap::toString(layer->config().clearing_policy));
  }

  //! A goal whose position lies inside a SOLID object's outline can never be reached (no plan
  //! ends in a lethal cell): refused before the run, as a start inside one is (the objects of a
  //! scattered region depend on the seed, so this is checked per run).
  void checkGoalsAreClear() const {
    for (std::size_t i = 0; i < rc_.goals.size(); ++i) {
      const msgs::Pose2D& g = rc_.goals[i];
      for (const sim::ObjectInfo& o : sim_.groundTruth().objects()) {
        if (o.group != sim::kGroupSolid || o.footprint.size() < 3 ||
            !sim::pointInPolygon(o.footprint, {g.x, g.y}))
          continue;
        throw UserError(rc_.goals_where + ": goals[" + std::to_string(i) +
                        "]: expected a goal clear of SOLID objects, got (" + std::to_string(g.x) + ", " +
                        std::to_string(g.y) + ") inside " + sim::toString(o.kind) + " " +
                        std::to_string(o.id) + " (seed " + std::to_string(rc_.seed) + ")");
      }
    }
  }

  //! The global costmap's inflation_radius (else the local one's) [m]: the margin a localisation
  //! error must stay within for the costmap to keep the robot off what it has seen.
  double inflationRadius() const {
    for (const costmap::CostmapStack* s : {&parts_.global, &parts_.local}) {
      if (const auto* l = s->findLayerOfType<costmap::InflationLayer>()) return l->config().inflation_radius;
    }
    return 0.0;
  }

  bool lost() const { return frames_.translationError(sim_.robot().pose()) > lost_threshold_; }

  //! One robot step of the simulator, with everything it delivered fed to the pipeline.
  void simStep(GoalTally& tally, int goal_index) {
    const msgs::Pose2D before = sim_.robot().pose();
    sim::SimOutput out = sim_.step(sim_.stepDuration());
    const msgs::Time now = sim_.now();
    const msgs::Pose2D after = sim_.robot().pose();
    tally.driven += std::hypot(after.x - before.x, after.y - before.y);
    frames_.step(now, out.odometry);
    // odom → base_link for the pipeline's pose buffer. Perfect: the ground-truth pose at every
    // step, so a message stamped between steps is placed by interpolation. Otherwise the wheel
    // odometry as it arrives (a message newer than the newest odometry waits for it, as
    // tf2_ros::MessageFilter makes it).
    // Roll and pitch come with it where the ground is not level (RobotFrames::withAttitude).
    if (frames_.perfect()) {
      pipeline_.addPose(now, frames_.withAttitude(after));
    } else {
      for (msgs::Odometry& o : out.odometry) {
        o.pose = frames_.withAttitude(msgs::toPose2D(o.pose));
        pipeline_.addOdometry(o);
      }
    }
    for (auto& frame : out.camera) camera_.add(std::move(frame));
    for (const auto& scan : out.scans) pipeline_.addLaserScan(scan);
    for (const auto& cloud : out.clouds) pipeline_.addPointCloud(cloud);  // the 3-D LiDAR's
    pipeline_.spinUntil(now);
    segmentation_.update(pipeline_);
    for (const auto& c : out.collisions) {
      const auto* info = sim_.groundTruth().object(c.object_id);
      records::CollisionEvent e;
      e.object_id = static_cast<int>(c.object_id);
      e.kind = sim::toString(c.kind);
      e.t = (c.stamp - goal_start_).seconds();
      e.hidden = info != nullptr && info->hidden;
      tally.collisions.push_back(e);
      if (lost()) ++tally.collisions_while_lost;
      log_.collision(e, c.stamp, goal_index);
    }
  }

  //! Costmap update cycles that are due (each stack at its update_frequency).
  void updateCostmaps(bool force, GoalTally* tally = nullptr) {
    const msgs::Time now = sim_.now();
    const msgs::Pose2D truth = sim_.robot().pose();
    const std::size_t cleared_before = tally ? tally->false_clear_cells.size() : 0;
    // Each costmap with the robot where its own frame says it is (Costmap2DROS::getRobotPose).
    if (force || now >= next_local_) {
      parts_.local.updateMap(frames_.odomPose(), now);
      next_local_ = now + parts_.local.updatePeriod();
      if (const auto* t = parts_.local.findLayerOfType<costmap::TraversabilityLayer>();
          t && spdlog::should_log(spdlog::level::trace)) {
        spdlog::trace("t={:.2f} local: traversability lowered {} cells, {} cleared", now.seconds(),
                      t->lastModifiedCells().size(), t->clearedCellCount());
      }
      if (tally)
        false_clears_.count(parts_.local, tally->false_clear_cells, frames_.worldFromEstimated(truth, false));
    }
    if (force || now >= next_global_) {
      parts_.global.updateMap(frames_.mapPose(), now);
      next_global_ = now + parts_.global.updatePeriod();
      if (tally)
        false_clears_.count(parts_.global, tally->false_clear_cells, frames_.worldFromEstimated(truth, true));
    }
    if (tally && lost()) {
      tally->false_clears_while_lost += static_cast<int>(tally->false_clear_cells.size() - cleared_before);
    }
  }

  //! The costmap moments the report compares variants at (records::MomentIndex).
  void observeMoment() {
    moments_.observe(sim_.now(), sim_.robot().slowdown() < 1.0, parts_.local, parts_.global);
  }

  //! Costmaps and the followed path every RunRequest::snapshot_period, for debugging a run.
  void snapshot() {
    if (req_.snapshot_period <= 0.0 || sim_.now() < next_snapshot_) return;
    next_snapshot_ = sim_.now() + msgs::Duration::fromSeconds(req_.snapshot_period);
    char tag[32];
    std::snprintf(tag, sizeof tag, "%07.2f", sim_.now().seconds());
    const fs::path dir = fs::path(req_.out_dir) / records::run_file::kSnapshots;
    writeCostmapImage(parts_.local.getCostmap(), parts_.local.getGlobalFrameID(),
                      (dir / (std::string("local_") + tag + ".png")).string());
    writeCostmapImage(parts_.global.getCostmap(), parts_.global.getGlobalFrameID(),
                      (dir / (std::string("global_") + tag + ".png")).string());
    std::string path = "x,y\n";
    for (const auto& p : navigator_->currentPath().poses) path += records::csvRow({p.x, p.y});
    const msgs::Pose2D r = sim_.robot().pose();
    path +=
        "# robot " + std::to_string(r.x) + " " + std::to_string(r.y) + " " + std::to_string(r.theta) + "\n";
    writeFileAtomic((dir / (std::string("path_") + tag + ".csv")).string(), path);
  }

  void sample(GoalTally& tally, int goal_index) {
    const msgs::Pose2D p = sim_.robot().pose();
    tally.min_clearance = std::min(tally.min_clearance, sim_.groundTruth().minClearance(p, footprint_));
    const double exy = frames_.translationError(p), eyaw = frames_.yawError(p);
    ++tally.loc_samples;
    tally.loc_sum_xy += exy;
    tally.loc_sum_yaw += eyaw;
    tally.loc_max_xy = std::max(tally.loc_max_xy, exy);
    tally.loc_max_yaw = std::max(tally.loc_max_yaw, eyaw);
    log_.sample(sim_.now(), p, frames_.mapPose(), goal_index);
  }

  records::GoalRecord runGoal(int goal_index) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = processCpuSeconds();
    const msgs::Pose2D start = sim_.robot().pose();
    const msgs::Pose2D goal = rc_.goals[static_cast<std::size_t>(goal_index)];
    records::GoalRecord r = baseRecord(goal_index, start, goal);
    GoalTally tally;
    segmentation_.resetGoal();
    goal_start_ = sim_.now();
    navigator_->setGoal(goal, sim_.now());
    std::size_t events_seen = 0;
    navigation::NavState state = navigation::NavState::kNavigating;
    sample(tally, goal_index);
    while (state == navigation::NavState::kNavigating) {
      for (int i = 0; i < control_steps_; ++i) simStep(tally, goal_index);
      updateCostmaps(false, &tally);
      state = navigator_->step(sim_.now());
      sample(tally, goal_index);
      snapshot();
      observeMoment();
      const auto& ev = navigator_->events();
      for (; events_seen < ev.size(); ++events_seen) {
        const auto& e = ev[events_seen];
        log_.event(e, goal_index);
        if (e.type == navigation::NavEventType::kPlanSucceeded && !tally.planned_length) {
          tally.planned_length = e.value;
          log_.plan(navigator_->currentPath(), goal_index);
        }
      }
    }
    sim_.setCommand({});
    const auto& stats = navigator_->stats();
    r.recoveries = stats.clearing_recoveries + stats.spins + stats.waits + stats.backups;
    r.replans = stats.plans;
    if (state == navigation::NavState::kSucceeded) {
      r.outcome = records::Outcome::kSucceeded;
    } else {
      r.outcome = records::Outcome::kAborted;
      const auto reason = navigator_->abortReason();
      r.abort_reason = std::string(navigation::abortReasonName(reason));
      if (reason == navigation::AbortReason::kPlannerFailed) {
        r.abort_reason += std::string(":") + planner::planStatusName(navigator_->lastPlanStatus());
      }
    }
    fillGoalMetrics(r, tally, segmentation_, (sim_.now() - goal_start_).seconds(), secondsSince(t0));
    spdlog::info("{} goal {}/{}: {}{}{} after {:.1f} s sim, driven {:.2f} m (straight {:.2f} m)", req_.run_id,
                 goal_index + 1, rc_.goals.size(), records::toString(r.outcome),
                 r.abort_reason.empty() ? "" : " ", r.abort_reason, r.sim_time, r.driven_length,
                 r.straight_line);
    // The closed loop's speed on one core, whatever else the machine runs (rtf is wall-based).
    const double cpu = processCpuSeconds() - cpu0;
    spdlog::info("{} goal {}/{}: {:.2f} s sim in {:.3f} s CPU ({:.1f}x real time per CPU second)",
                 req_.run_id, goal_index + 1, rc_.goals.size(), r.sim_time, cpu,
                 cpu > 0 ? r.sim_time / cpu : 0.0);
    return r;
  }

  //! The paper's Fig. 8: the robot stands still while the costmaps fill, then the global
  //! planner runs once on the global costmap.
  records::GoalRecord runStatic() {
    const auto t0 = std::chrono::steady_clock::now();
    const msgs::Pose2D start = sim_.robot().pose();
    const msgs::Pose2D goal = rc_.goals.front();
    records::GoalRecord r = baseRecord(0, start, goal);
    GoalTally tally;
    goal_start_ = sim_.now();
    sim_.setCommand({});
    const msgs::Time end = sim_.now() + msgs::Duration::fromSeconds(rc_.static_settings.duration);
    sample(tally, 0);
    while (sim_.now() < end) {
      for (int i = 0; i < control_steps_; ++i) simStep(tally, 0);
      updateCostmaps(false, &tally);
      sample(tally, 0);
      observeMoment();
    }
    updateCostmaps(true, &tally);
    // From where the robot believes it stands (the truth with perfect localisation).
    const auto plan = parts_.planner->plan(parts_.global.getCostmap(), frames_.mapPose(), goal);
    navigation::NavEvent e;
    e.stamp = sim_.now();
    e.type =
        plan.hasPath() ? navigation::NavEventType::kPlanSucceeded : navigation::NavEventType::kPlanFailed;
    e.plan_status = plan.status;
    e.value = plan.length;
    e.pose = sim_.robot().pose();
    log_.event(e, 0);
    if (plan.hasPath()) {
      r.outcome = records::Outcome::kSucceeded;
      tally.planned_length = plan.length;
      log_.plan(plan.path, 0);
    } else {
      r.outcome = records::Outcome::kAborted;
      r.abort_reason = std::string(navigation::abortReasonName(navigation::AbortReason::kPlannerFailed)) +
                       ":" + planner::planStatusName(plan.status);
    }
    r.replans = 1;
    fillGoalMetrics(r, tally, segmentation_, (sim_.now() - goal_start_).seconds(), secondsSince(t0));
    return r;
  }

  const RunConfig& rc_;
  const RunRequest& req_;
  sim::Simulator sim_;
  RunParts parts_;
  RobotFrames frames_;
  CostmapFanOut fan_out_;
  SimRobot robot_;
  NavCostmap local_if_;
  NavCostmap global_if_;
  FalseClearCounter false_clears_;
  SegmentationTally segmentation_;
  perception::PerceptionPipeline pipeline_;
  CameraFeed camera_;
  std::unique_ptr<navigation::Navigator> navigator_;
  std::unique_ptr<costmap::CostmapStack> truth_costmap_;
  std::unique_ptr<planner::GlobalPlanner> optimal_planner_;
  std::vector<sim::Vec2> footprint_;
  int control_steps_ = 5;
  double lost_threshold_ = 0.0;  // [m]
  msgs::Time next_local_, next_global_, goal_start_, next_snapshot_;
  CostmapMoments moments_;
  RunLog log_;
};

}  // namespace

std::vector<records::GoalRecord> executeRun(const RunRequest& request) {
  if (!request.scenario || !request.variant)
    throw std::invalid_argument("executeRun: scenario and variant required");
  RunRequest req = request;
  if (req.run_id.empty())
    req.run_id = records::runId(request.scenario->name(), request.seed, request.variant->name);
  const RunConfig rc = buildRunConfig(*req.scenario, req.seed, *req.variant);
  // Build everything (throws UserError on bad params, models, plugins) before writing anything.
  RunLoop run(rc, req);
  createOutputFolder(req.out_dir);
  writeFileAtomic((fs::path(req.out_dir) / records::run_file::kScenario).string(),
                  req.scenario->resolvedYaml(req.seed, *req.variant));
  return run.execute();
}

}  // namespace ob::runner
