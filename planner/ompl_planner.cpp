// OMPL over a costmap. All OMPL headers stay in this file (tests/arch): the shared header is
// ompl_planner.hpp, which names no OMPL type.
#include "planner/ompl_planner.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>

#include "common/error.hpp"
#include "common/random.hpp"
#include "planner/footprint_cost.hpp"

namespace ob::planner {
namespace ob_ = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

//! Position of a state of either space [m].
void positionOf(const ob_::State* s, bool se2, double& x, double& y) {
  if (se2) {
    const auto* st = s->as<ob_::SE2StateSpace::StateType>();
    x = st->getX();
    y = st->getY();
  } else {
    const auto* st = s->as<ob_::RealVectorStateSpace::StateType>();
    x = st->values[0];
    y = st->values[1];
  }
}

double yawOf(const ob_::State* s, bool se2) {
  return se2 ? s->as<ob_::SE2StateSpace::StateType>()->getYaw() : 0.0;
}

//! States valid on the costmap: inside it, and by `collision_model` either the centre cell below
//! INSCRIBED (circle: the inflation layer accounts for the radius), or the centre cell not LETHAL
//! and the footprint's outline below LETHAL (nav2_costmap_2d::FootprintCollisionChecker).
class CostmapValidityChecker : public ob_::StateValidityChecker {
 public:
  CostmapValidityChecker(const ob_::SpaceInformationPtr& si, const costmap::Costmap2D& costmap,
                         const OmplPlannerConfig& config, bool se2)
      : ob_::StateValidityChecker(si), costmap_(costmap), config_(config), se2_(se2) {}

  bool isValid(const ob_::State* s) const override {
    double x = 0, y = 0;
    positionOf(s, se2_, x, y);
    unsigned int mx = 0, my = 0;
    if (!costmap_.worldToMap(x, y, mx, my)) return false;
    const std::uint8_t c = costmap_.getCost(mx, my);
    if (c == costmap::NO_INFORMATION) {
      if (!config_.allow_unknown) return false;
    } else if (config_.collision_model == "circle") {
      return c < costmap::INSCRIBED_INFLATED_OBSTACLE;
    } else if (c == costmap::LETHAL_OBSTACLE) {
      return false;
    }
    if (config_.collision_model == "circle") return true;
    const double cost = footprintCostAtPose(costmap_, x, y, yawOf(s, se2_), config_.footprint);
    if (cost == costmap::NO_INFORMATION) return config_.allow_unknown;
    return cost < costmap::LETHAL_OBSTACLE;
  }

 private:
  const costmap::Costmap2D& costmap_;
  const OmplPlannerConfig& config_;
  bool se2_;
};

//! Path length plus the cost integral: the integral of 1 + k * cost / 252 over the distance
//! travelled in the plane (rotation in place is free), sampled once per costmap cell with the
//! trapezoid rule. Every state costs at least 1, so the Euclidean distance is an admissible
//! motion heuristic, and the path-length informed set (the prolate hyperspheroid) contains every
//! state of a cheaper path: InformedRRT* and BIT* may use OMPL's direct path-length sampler.
class CostmapObjective : public ob_::StateCostIntegralObjective {
 public:
  CostmapObjective(const ob_::SpaceInformationPtr& si, const costmap::Costmap2D& costmap, double multiplier,
                   bool se2, double goal_x, double goal_y, double goal_tolerance)
      : ob_::StateCostIntegralObjective(si, true), costmap_(costmap), multiplier_(multiplier), se2_(se2) {
    description_ = "Length + cost integral";
    setCostToGoHeuristic([this, goal_x, goal_y, goal_tolerance](const ob_::State* s, const ob_::Goal*) {
      double x = 0, y = 0;
      positionOf(s, se2_, x, y);
      return ob_::Cost(std::max(0.0, std::hypot(goal_x - x, goal_y - y) - goal_tolerance));
    });
  }

  ob_::Cost stateCost(const ob_::State* s) const override {
    double x = 0, y = 0;
    positionOf(s, se2_, x, y);
    return ob_::Cost(costAt(x, y));
  }
  ob_::Cost motionCost(const ob_::State* s1, const ob_::State* s2) const override {
    double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    positionOf(s1, se2_, x1, y1);
    positionOf(s2, se2_, x2, y2);
    const double length = std::hypot(x2 - x1, y2 - y1);
    if (multiplier_ == 0.0 || length == 0.0) return ob_::Cost(length);
    const int n = std::max(1, static_cast<int>(std::ceil(length / costmap_.getResolution())));
    double sum = 0.5 * (costAt(x1, y1) + costAt(x2, y2));
    for (int i = 1; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      sum += costAt(x1 + t * (x2 - x1), y1 + t * (y2 - y1));
    }
    return ob_::Cost(sum * length / n);
  }
  ob_::Cost motionCostHeuristic(const ob_::State* s1, const ob_::State* s2) const override {
    double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    positionOf(s1, se2_, x1, y1);
    positionOf(s2, se2_, x2, y2);
    return ob_::Cost(std::hypot(x2 - x1, y2 - y1));
  }
  ob_::InformedSamplerPtr allocInformedStateSampler(const ob_::ProblemDefinitionPtr& pdef,
                                                    unsigned int max_calls) const override {
    return std::make_shared<ob_::PathLengthDirectInfSampler>(pdef, max_calls);
  }

 private:
  //! 1 + k * cost / 252 at a point [per m]; off the map counts as lethal.
  double costAt(double x, double y) const {
    unsigned int mx = 0, my = 0;
    const double c = costmap_.worldToMap(x, y, mx, my) ? costmap_.getCost(mx, my) : costmap::LETHAL_OBSTACLE;
    return 1.0 + multiplier_ * c / 252.0;
  }

  const costmap::Costmap2D& costmap_;
  double multiplier_;
  bool se2_;
};

class SpdlogOmplHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override {
    (void)filename;
    (void)line;
    // OMPL complains when the seed is set after its first random numbers were drawn; the seed
    // generator is still reseeded (RandomNumbers.cpp) and every request creates its OMPL objects
    // after setSeed, so the requests stay reproducible: not worth a warning.
    if (text.find("Random number generation already started") != std::string::npos) {
      spdlog::debug("ompl: {}", text);
    } else if (level >= ompl::msg::LOG_WARN) {
      spdlog::warn("ompl: {}", text);
    } else {
      spdlog::debug("ompl: {}", text);
    }
  }
};

PlanStatus toPlanStatus(ob_::PlannerStatus status) {
  switch (ob_::PlannerStatus::StatusType(status)) {
    case ob_::PlannerStatus::EXACT_SOLUTION:
      return PlanStatus::kSuccess;
    case ob_::PlannerStatus::APPROXIMATE_SOLUTION:
      return PlanStatus::kApproximate;
    case ob_::PlannerStatus::INVALID_START:
      return PlanStatus::kStartOccupied;
    case ob_::PlannerStatus::INVALID_GOAL:
      return PlanStatus::kGoalOccupied;
    case ob_::PlannerStatus::TIMEOUT:
      return PlanStatus::kTimeout;
    default:
      return PlanStatus::kNoValidPath;
  }
}

std::uint32_t omplSeed(std::uint64_t seed) {
  // OMPL's seed is 32 bits and must not be 0.
  const std::uint64_t mixed = deriveSeed(seed, "ompl");
  const auto s = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return s == 0 ? 1u : s;
}

}  // namespace

std::vector<std::string> omplPlannerNames() {
  return {"rrtstar", "informed_rrtstar", "bitstar", "prmstar", "lazyprmstar"};
}

void routeOmplMessagesToSpdlog() {
  static std::once_flag once;
  std::call_once(once, [] {
    static SpdlogOmplHandler handler;
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
  });
}

OmplPlannerConfig OmplPlannerConfig::fromParams(const YamlParams& p, const std::string& planner) {
  OmplPlannerConfig c;
  c.planner = planner;
  p.markUsed("plugin");
  c.state_space = p.getChoice("state_space", c.state_space, {"r2", "se2"});
  c.collision_model = p.getChoice("collision_model", c.collision_model, {"circle", "footprint"});
  if (p.has("footprint")) {
    const std::string text = p.require<std::string>("footprint");
    if (!costmap::makeFootprintFromString(text, c.footprint))
      p.fail("footprint", "a polygon \"[[x, y], ...]\"");
  } else if (p.has("robot_radius")) {
    c.footprint = costmap::makeFootprintFromRadius(p.getInRange("robot_radius", 0.1, 0.0, 100.0));
  }
  c.allow_unknown = p.get("allow_unknown", c.allow_unknown);
  c.cost_travel_multiplier = p.getInRange("cost_travel_multiplier", c.cost_travel_multiplier, 0.0, 1e6);
  const std::string default_termination = planner == "prmstar" ? "time" : "iterations";
  const std::string termination = p.getChoice("termination", default_termination, {"iterations", "time"});
  c.termination = termination == "time" ? OmplTermination::kTime : OmplTermination::kIterations;
  if (planner == "prmstar" && c.termination != OmplTermination::kTime) {
    p.fail("termination",
           "time (OMPL's PRM* builds its roadmap in time slices; use lazyprmstar for iterations)");
  }
  c.max_iterations = p.getInRange("max_iterations", c.max_iterations, 1L, 1000000000L);
  c.max_planning_time = p.getInRange("max_planning_time", c.max_planning_time, 1e-6, 1e6);
  c.stop_on_first_solution = p.get("stop_on_first_solution", c.stop_on_first_solution);
  c.goal_tolerance = p.getInRange("goal_tolerance", c.goal_tolerance, 1e-6, 1e6);
  c.range = p.getInRange("range", c.range, 0.0, 1e6);
  c.simplify = p.get("simplify", c.simplify);
  c.seed = p.get("seed", c.seed);
  p.rejectUnknownKeys();
  c.validate();
  return c;
}

void OmplPlannerConfig::validate() const {
  const auto names = omplPlannerNames();
  if (std::find(names.begin(), names.end(), planner) == names.end()) {
    throw UserError(
        "ompl: planner: expected one of rrtstar, informed_rrtstar, bitstar, prmstar, lazyprmstar, got " +
        planner);
  }
  if (state_space != "r2" && state_space != "se2") {
    throw UserError("ompl: state_space: expected r2 or se2, got " + state_space);
  }
  if (collision_model == "footprint") {
    if (state_space != "se2") throw UserError("ompl: collision_model: footprint needs state_space se2");
    if (footprint.size() < 3)
      throw UserError("ompl: footprint: expected a polygon of >= 3 points for collision_model footprint");
  } else if (collision_model != "circle") {
    throw UserError("ompl: collision_model: expected circle or footprint, got " + collision_model);
  }
  if (planner == "prmstar" && termination == OmplTermination::kIterations) {
    throw UserError(
        "ompl: termination: expected time for prmstar (OMPL's PRM* builds its roadmap in time slices)");
  }
  if (max_iterations < 1) throw UserError("ompl: max_iterations: expected >= 1");
  if (!(max_planning_time > 0.0)) throw UserError("ompl: max_planning_time: expected > 0");
}

OmplPlanner::OmplPlanner(OmplPlannerConfig config, std::string name)
    : config_(std::move(config)), name_(name.empty() ? config_.planner : std::move(name)) {
  config_.validate();
  routeOmplMessagesToSpdlog();
}

OmplPlanner::~OmplPlanner() = default;

void OmplPlanner::validateBudget(const PlanBudget& budget) const {
  if (budget.max_iterations && *budget.max_iterations <= 0) {
    throw UserError(name_ +
                    ": max_iterations: expected >= 1 (an OMPL planner optimises until stopped), got " +
                    std::to_string(*budget.max_iterations));
  }
  if (budget.max_planning_time && !(*budget.max_planning_time > 0.0)) {
    std::ostringstream got;
    got << *budget.max_planning_time;
    throw UserError(name_ +
                    ": max_planning_time: expected > 0 s (an OMPL planner optimises until stopped), got " +
                    got.str());
  }
  if (config_.planner == "prmstar" && budget.max_iterations) {
    throw UserError(
        name_ +
        ": max_iterations: prmstar takes a time budget only (OMPL's PRM* grows its roadmap in time "
        "slices); use lazyprmstar for an iteration budget");
  }
}

namespace {

//! The state space (R² or SE(2)) over the costmap's extent, with the costmap as validity checker,
//! motions checked every costmap cell.
ob_::SpaceInformationPtr makeSpaceInformation(const costmap::Costmap2D& costmap,
                                              const OmplPlannerConfig& config, bool se2) {
  ob_::StateSpacePtr space;
  ob_::RealVectorBounds bounds(2);
  bounds.setLow(0, costmap.getOriginX());
  bounds.setLow(1, costmap.getOriginY());
  bounds.setHigh(0, costmap.getOriginX() + costmap.getSizeInCellsX() * costmap.getResolution());
  bounds.setHigh(1, costmap.getOriginY() + costmap.getSizeInCellsY() * costmap.getResolution());
  if (se2) {
    auto s = std::make_shared<ob_::SE2StateSpace>();
    s->setBounds(bounds);
    space = s;
  } else {
    auto s = std::make_shared<ob_::RealVectorStateSpace>(2);
    s->setBounds(bounds);
    space = s;
  }
  auto si = std::make_shared<ob_::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CostmapValidityChecker>(si, costmap, config, se2));
  // Motions are checked every costmap cell: the resolution as a fraction of the space's extent.
  si->setStateValidityCheckingResolution(std::min(1.0, costmap.getResolution() / space->getMaximumExtent()));
  si->setup();
  return si;
}

//! The configured OMPL planner, and in `iterations` how to read its iteration count (tree
//! iterations for RRT*/BIT*, roadmap milestones for the PRMs).
ob_::PlannerPtr makeOmplPlanner(const ob_::SpaceInformationPtr& si, const OmplPlannerConfig& config,
                                std::function<long()>& iterations) {
  if (config.planner == "rrtstar" || config.planner == "informed_rrtstar") {
    std::shared_ptr<og::RRTstar> p;
    if (config.planner == "rrtstar") {
      p = std::make_shared<og::RRTstar>(si);
    } else {
      p = std::make_shared<og::InformedRRTstar>(si);
    }
    if (config.range > 0.0) p->setRange(config.range);
    iterations = [raw = p.get()] { return static_cast<long>(raw->numIterations()); };
    return p;
  }
  if (config.planner == "bitstar") {
    auto p = std::make_shared<og::BITstar>(si, "kBITstar");  // 1.5.2 default: k-nearest BIT*
    iterations = [raw = p.get()] { return static_cast<long>(raw->numIterations()); };
    return p;
  }
  if (config.planner == "lazyprmstar") {
    auto p = std::make_shared<og::LazyPRMstar>(si);
    iterations = [raw = p.get()] { return static_cast<long>(raw->milestoneCount()); };
    return p;
  }
  auto p = std::make_shared<og::PRMstar>(si);
  // Only read after solve() returned: PRM's second thread is gone by then.
  iterations = [raw = p.get()] { return static_cast<long>(raw->milestoneCount()); };
  return p;
}

//! When solve() ends: the request's budget where given, else the configured mode; with
//! stop_on_first_solution also at the first solution (`found_solution`, set by the callback).
ob_::PlannerTerminationCondition terminationOf(const PlanBudget& budget, const OmplPlannerConfig& config,
                                               const std::function<long()>& iterations,
                                               const ob_::ProblemDefinitionPtr& pdef,
                                               const std::shared_ptr<bool>& found_solution) {
  std::optional<long> max_iterations = budget.max_iterations;
  std::optional<double> max_time = budget.max_planning_time;
  if (!max_iterations && !max_time) {
    if (config.termination == OmplTermination::kIterations) {
      max_iterations = config.max_iterations;
    } else {
      max_time = config.max_planning_time;
    }
  }
  // validateBudget() and validate() leave at least one limit, each > 0: the request ends.
  ob_::PlannerTerminationCondition ptc = ob_::plannerNonTerminatingCondition();
  if (max_iterations) {
    const long n = *max_iterations;
    ptc = ob_::PlannerTerminationCondition([iterations, n] { return iterations() >= n; });
  }
  if (max_time) {
    ptc = ob_::plannerOrTerminationCondition(ptc, ob_::timedPlannerTerminationCondition(*max_time));
  }
  if (config.stop_on_first_solution) {
    ptc = ob_::plannerOrTerminationCondition(ptc, ob_::PlannerTerminationCondition([pdef, found_solution] {
                                               return *found_solution || pdef->hasExactSolution();
                                             }));
  }
  return ptc;
}

//! `pose` as an OMPL state: (x, y, yaw) in SE(2), (x, y) in R^2 [m, rad].
void setState(ob_::ScopedState<>& state, const msgs::Pose2D& pose, bool se2) {
  if (se2) {
    auto* s = state->as<ob_::SE2StateSpace::StateType>();
    s->setXY(pose.x, pose.y);
    s->setYaw(pose.theta);
  } else {
    state[0] = pose.x;
    state[1] = pose.y;
  }
}

//! The solution, interpolated (at the motion-validation resolution), as poses: in R^2 headed along the path
//! and ending at goal_theta [rad], in SE(2) with their own yaw except the last, which takes goal_theta.
void appendPoses(og::PathGeometric& solution, bool se2, double goal_theta, std::vector<msgs::Pose2D>& poses) {
  solution.interpolate();
  for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
    msgs::Pose2D p;
    positionOf(solution.getState(i), se2, p.x, p.y);
    p.theta = yawOf(solution.getState(i), se2);
    poses.push_back(p);
  }
  if (!se2) setHeadingsAlongPath(poses, goal_theta);
  if (se2 && !poses.empty()) poses.back().theta = goal_theta;
}

//! What ompl::tools::Benchmark records of a planner (its "common properties"): the planner's and
//! the space information's ParamSet after setup(), prefixed "ompl.".
void recordOmplParams(const ob_::Planner& planner, const ob_::SpaceInformation& si, PlannerSettings& out) {
  std::map<std::string, std::string> params;
  planner.params().getParams(params);
  si.params().getParams(params);
  out.clear();
  for (const auto& [name, value] : params) out.emplace_back("ompl." + name, value);
}

}  // namespace

PlanResult OmplPlanner::plan(const costmap::Costmap2D& costmap, const msgs::Pose2D& start,
                             const msgs::Pose2D& goal, const PlanBudget& budget) {
  validateBudget(budget);
  const Clock::time_point t0 = Clock::now();
  time_to_first_solution_ = -1.0;
  PlanResult result;
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = name_ + ": " + std::move(message);
    result.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  unsigned int mx = 0, my = 0;
  if (!costmap.worldToMap(start.x, start.y, mx, my))
    return finish(PlanStatus::kStartOutsideMapBounds, "start is off the costmap");
  if (!costmap.worldToMap(goal.x, goal.y, mx, my))
    return finish(PlanStatus::kGoalOutsideMapBounds, "goal is off the costmap");

  // Seed first: every OMPL object below draws its RNG seed from the generator reseeded here.
  ompl::RNG::setSeed(omplSeed(config_.seed));

  const bool se2 = config_.state_space == "se2";
  const ob_::SpaceInformationPtr si = makeSpaceInformation(costmap, config_, se2);
  const ob_::StateSpacePtr& space = si->getStateSpace();

  ob_::ScopedState<> s_start(space), s_goal(space);
  setState(s_start, start, se2);
  setState(s_goal, goal, se2);
  if (!si->isValid(s_start.get())) return finish(PlanStatus::kStartOccupied, "start state is in collision");
  if (!si->isValid(s_goal.get())) return finish(PlanStatus::kGoalOccupied, "goal state is in collision");

  auto pdef = std::make_shared<ob_::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s_start, s_goal, config_.goal_tolerance);
  auto objective = std::make_shared<CostmapObjective>(si, costmap, config_.cost_travel_multiplier, se2,
                                                      goal.x, goal.y, config_.goal_tolerance);
  if (config_.stop_on_first_solution) {
    // Any solution satisfies the objective: every planner (RRT*, BIT*, PRM*, LazyPRM*) then stops
    // at its first one, the OMPL way of asking for a feasible rather than an optimised path.
    objective->setCostThreshold(objective->infiniteCost());
  }
  pdef->setOptimizationObjective(objective);
  // RRT* and BIT* report each better solution here, but add it to the problem definition only
  // when solve() returns: this flag is what "stop on the first solution" can watch.
  auto found_solution = std::make_shared<bool>(false);
  pdef->setIntermediateSolutionCallback([this, t0, found_solution](const ob_::Planner*,
                                                                   const std::vector<const ob_::State*>&,
                                                                   const ob_::Cost&) {
    *found_solution = true;
    if (time_to_first_solution_ < 0.0) {
      time_to_first_solution_ = std::chrono::duration<double>(Clock::now() - t0).count();
    }
  });

  std::function<long()> iterations = [] { return 0L; };
  const ob_::PlannerPtr planner = makeOmplPlanner(si, config_, iterations);
  planner->setProblemDefinition(pdef);
  planner->setup();
  recordOmplParams(*planner, *si, ompl_params_);

  const ob_::PlannerTerminationCondition ptc =
      terminationOf(budget, config_, iterations, pdef, found_solution);

  const ob_::PlannerStatus status = planner->solve(ptc);
  // OMPL 1.5.2's LazyPRM frees its roadmap's states in clear(), not in its destructor: clear every
  // planner on the way out (the solution below is a deep copy).
  struct ClearOnExit {
    ob_::Planner& planner;
    ~ClearOnExit() { planner.clear(); }
  } clear_on_exit{*planner};
  if (time_to_first_solution_ < 0.0 && status == ob_::PlannerStatus::EXACT_SOLUTION) {
    time_to_first_solution_ = std::chrono::duration<double>(Clock::now() - t0).count();  // PRM*: no callback
  }
  result.iterations = iterations();
  result.status = toPlanStatus(status);
  if (!pdef->hasSolution() ||
      !(status == ob_::PlannerStatus::EXACT_SOLUTION || status == ob_::PlannerStatus::APPROXIMATE_SOLUTION)) {
    return finish(result.status == PlanStatus::kSuccess ? PlanStatus::kNoValidPath : result.status,
                  std::string("no solution (") + status.asString() + ") after " +
                      std::to_string(result.iterations) + " iterations");
  }
  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathGeometric solution(*path);
  if (status == ob_::PlannerStatus::APPROXIMATE_SOLUTION) {
    // OMPL's approximate solution is the tree's state nearest the goal, at any distance: a path
    // to somewhere else. Like a Nav2 planner, hand it on only when it ends within goal_tolerance
    // of the goal position (in SE(2) the goal region also weighs the yaw, which the last pose
    // takes from the goal below); otherwise the budget ran out before the goal was reached.
    double end_x = 0.0, end_y = 0.0;
    positionOf(solution.getState(solution.getStateCount() - 1), se2, end_x, end_y);
    const double miss = std::hypot(end_x - goal.x, end_y - goal.y);
    if (miss > config_.goal_tolerance) {
      char why[160];
      std::snprintf(
          why, sizeof why,
          "goal not reached after %ld iterations: the approximate solution ends %.2f m from the goal "
          "(goal_tolerance %.3f m)",
          result.iterations, miss, config_.goal_tolerance);
      return finish(PlanStatus::kTimeout, why);
    }
  }
  if (config_.simplify) {
    og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
    simplifier.simplifyMax(solution);
  }
  result.cost = solution.cost(objective).value();
  appendPoses(solution, se2, goal.theta, result.path.poses);
  result.length = pathLength(result.path);
  return finish(result.status, std::string(status.asString()));
}

PlannerSettings OmplPlanner::settings() const {
  const auto& c = config_;
  PlannerSettings s = {
      {"planner", c.planner},
      {"state_space", c.state_space},
      {"collision_model", c.collision_model},
      {"allow_unknown", settingText(c.allow_unknown)},
      {"cost_travel_multiplier", settingText(c.cost_travel_multiplier)},
      {"termination", c.termination == OmplTermination::kTime ? "time" : "iterations"},
      {"max_iterations", std::to_string(c.max_iterations)},
      {"max_planning_time", settingText(c.max_planning_time)},
      {"stop_on_first_solution", settingText(c.stop_on_first_solution)},
      {"goal_tolerance", settingText(c.goal_tolerance)},
      {"range", settingText(c.range)},
      {"simplify", settingText(c.simplify)},
  };
  s.insert(s.end(), ompl_params_.begin(), ompl_params_.end());
  return s;
}

std::optional<double> OmplPlanner::timeLimit(const PlanBudget& budget) const {
  // As terminationOf(): a budget replaces the configured termination.
  if (budget.max_planning_time) return budget.max_planning_time;
  if (budget.max_iterations) return std::nullopt;
  if (config_.termination == OmplTermination::kTime) return config_.max_planning_time;
  return std::nullopt;
}

}  // namespace ob::planner
