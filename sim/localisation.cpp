#include "sim/localisation.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "sim/config_read.hpp"
#include "sim/scene.hpp"

namespace ob::sim {
namespace {

bool withinPolygon(const std::vector<Vec2>& polygon, Vec2 p, double margin) {
  if (pointInPolygon(polygon, p)) return true;
  if (margin <= 0.0) return false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (segmentPointDistance(polygon[i], polygon[(i + 1) % polygon.size()], p) <= margin) return true;
  }
  return false;
}

OutageRegion readRegion(const YamlParams& p) {
  OutageRegion r;
  r.min = readVec2(p, "min", {}, /*required=*/true);
  r.max = readVec2(p, "max", {}, /*required=*/true);
  if (!(r.min.x < r.max.x && r.min.y < r.max.y))
    p.fail("max", "expected [x, y] above and right of min [" + std::to_string(r.min.x) + ", " +
                      std::to_string(r.min.y) + "]");
  p.rejectUnknownKeys();
  return r;
}

}  // namespace

const char* toString(LocalisationMode m) {
  switch (m) {
    case LocalisationMode::kPerfect:
      return "perfect";
    case LocalisationMode::kOdometry:
      return "odometry";
    case LocalisationMode::kCorrected:
      return "corrected";
  }
  return "?";
}

LocalisationConfig LocalisationConfig::fromParams(const YamlParams& p) {
  LocalisationConfig c;
  c.file = p.file();
  if (!p.node() || p.node().IsNull()) return c;
  if (!p.node().IsMap()) p.failHere("expected a mapping (mode: perfect | odometry | corrected, ...)");
  c.line = p.line("mode");
  const std::string mode = p.getChoice("mode", "perfect", {"perfect", "odometry", "corrected"});
  c.mode = mode == "odometry"    ? LocalisationMode::kOdometry
           : mode == "corrected" ? LocalisationMode::kCorrected
                                 : LocalisationMode::kPerfect;
  const bool corrected = c.mode == LocalisationMode::kCorrected;
  // The correction's keys mean nothing without corrections: say so rather than ignore them.
  for (const char* key : {"rate", "sigma_xy", "sigma_yaw", "update_min_d", "update_min_a", "outages"}) {
    if (!corrected && p.has(key)) {
      throw UserError(p.fileOf(p.keyPath(key)) + ":" + std::to_string(p.line(key)) + ": " + p.keyPath(key) +
                      ": applies only to mode: corrected (the mode here is " + mode + ")");
    }
  }
  c.rate = p.getInRange("rate", c.rate, 0.01, 1000.0);
  c.sigma_xy = p.getInRange("sigma_xy", c.sigma_xy, 0.0, 10.0);
  c.sigma_yaw = p.getInRange("sigma_yaw", c.sigma_yaw, 0.0, M_PI);
  c.update_min_d = p.getInRange("update_min_d", c.update_min_d, 0.0, 100.0);
  c.update_min_a = p.getInRange("update_min_a", c.update_min_a, 0.0, 2 * M_PI);
  if (p.has("outages")) {
    const YamlParams o = p.child("outages");
    if (!o.node().IsMap()) o.failHere("expected a mapping (under_canopy, canopy_margin, regions)");
    c.outage_under_canopy = o.get("under_canopy", c.outage_under_canopy);
    c.canopy_margin = o.getInRange("canopy_margin", c.canopy_margin, 0.0, 100.0);
    if (o.has("canopy_margin") && !c.outage_under_canopy) {
      throw UserError(o.fileOf(o.keyPath("canopy_margin")) + ":" + std::to_string(o.line("canopy_margin")) +
                      ": " + o.keyPath("canopy_margin") + ": applies only with under_canopy: true");
    }
    for (const YamlParams& r : o.childList("regions")) c.outage_regions.push_back(readRegion(r));
    o.rejectUnknownKeys();
  }
  p.rejectUnknownKeys();
  return c;
}

Localisation::Localisation(const LocalisationConfig& config, const Scene& scene, std::uint64_t seed,
                           const msgs::Pose2D& start_truth, const msgs::Pose2D& start_odom)
    : config_(config),
      rng_(makeRng(seed, "localisation.correction")),
      map_to_odom_(msgs::compose(start_truth, msgs::inverse(start_odom))),
      last_odom_(start_odom),
      period_(msgs::Duration::fromSeconds(1.0 / config.rate)) {
  if (config.mode == LocalisationMode::kPerfect)
    throw std::invalid_argument("Localisation: mode perfect needs no model (map ≡ odom ≡ ground truth)");
  if (config.outage_under_canopy) {
    for (const SceneObject& o : scene.objects()) {
      if (o.info.kind == ObjectKind::kCanopy && o.info.footprint.size() >= 3)
        canopies_.push_back(o.info.footprint);
    }
  }
  next_ = msgs::Time{} + period_;  // the start pose is the first fix
}

bool Localisation::outageAt(const msgs::Pose2D& truth) const {
  const Vec2 p{truth.x, truth.y};
  for (const OutageRegion& r : config_.outage_regions) {
    if (p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y) return true;
  }
  for (const auto& c : canopies_) {
    if (withinPolygon(c, p, config_.canopy_margin)) return true;
  }
  return false;
}

void Localisation::update(msgs::Time now, const msgs::Pose2D& truth, const msgs::Pose2D& odom) {
  if (config_.mode != LocalisationMode::kCorrected || now < next_) return;
  while (next_ <= now) next_ = next_ + period_;
  in_outage_ = outageAt(truth);
  if (in_outage_) return;
  // nav2_amcl filters only after the odometry says the robot moved update_min_d or turned
  // update_min_a since the last filter update (both 0: every slot).
  const msgs::Pose2D moved = msgs::compose(msgs::inverse(last_odom_), odom);
  const bool thresholds = config_.update_min_d > 0.0 || config_.update_min_a > 0.0;
  if (thresholds && std::hypot(moved.x, moved.y) < config_.update_min_d &&
      std::abs(moved.theta) < config_.update_min_a)
    return;
  // The measurement: the true pose with independent Gaussian errors, drawn in a fixed order.
  std::normal_distribution<double> n(0.0, 1.0);
  const double ex = n(rng_) * config_.sigma_xy, ey = n(rng_) * config_.sigma_xy;
  const double eyaw = n(rng_) * config_.sigma_yaw;
  const msgs::Pose2D measured{truth.x + ex, truth.y + ey, msgs::normalizeAngle(truth.theta + eyaw)};
  // map → odom such that map → odom → base_link is the measurement at this instant.
  map_to_odom_ = msgs::compose(measured, msgs::inverse(odom));
  last_odom_ = odom;
  ++corrections_;
}

}  // namespace ob::sim
