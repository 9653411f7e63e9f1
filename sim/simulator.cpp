#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

#include "common/error.hpp"
#include "msgs/pose2d.hpp"
#include "sim/transforms.hpp"

namespace ob::sim {
namespace {

enum Sensor { kCamera = 0, kLidar = 1, kLidar3d = 2, kOdometry = 3 };

msgs::Pose2D interpolate(const msgs::Pose2D& a, const msgs::Pose2D& b, double s) {
  const double dth = std::atan2(std::sin(b.theta - a.theta), std::cos(b.theta - a.theta));
  const double th = a.theta + s * dth;
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), std::atan2(std::sin(th), std::cos(th))};
}

}  // namespace

struct Simulator::Pending {
  msgs::Time delivery;
  std::uint64_t order;
  std::variant<CameraFrame, msgs::Lazy<msgs::LaserScan>, msgs::Lazy<msgs::PointCloud>, msgs::Odometry>
      message;
};

Simulator::Simulator(const WorldConfig& world, const SensorsConfig& sensors, std::uint64_t seed,
                     const SimulatorOptions& options)
    : world_config_(world),
      sensors_(sensors),
      seed_(seed),
      options_(options),
      step_(msgs::Duration::fromSeconds(world.robot.step)) {
  scene_ = std::make_unique<Scene>(Scene::build(world, seed));
  // Bullet answers the LiDARs (SOLID and ground; vegetation is VegetationModel's) and the
  // robot's contacts (SOLID): grass blades and foliage meshes would only cost a BVH build and
  // every ray's broadphase walk.
  world_ = std::make_unique<CollisionWorld>(*scene_, kGroupGround | kGroupSolid);
  truth_ = std::make_unique<GroundTruth>(*scene_);
  vegetation_ = std::make_unique<VegetationModel>(*scene_);
  robot_ = std::make_unique<Robot>(world.robot, *scene_, *world_, seed);
  const std::vector<std::uint32_t> blocked = robot_->solidContactsAt(robot_->pose());
  if (!blocked.empty()) {
    const SceneObject* o = scene_->object(blocked.front());
    throw UserError(world.file + ":" + std::to_string(world.robot.line) +
                    ": world.robot.start: expected a pose clear of SOLID objects, got one inside " +
                    toString(o->info.kind) + " " + std::to_string(o->info.id) + " (seed " +
                    std::to_string(seed) + ")");
  }
  lidar_ = std::make_unique<Lidar2d>(sensors.lidar, *world_, *vegetation_);
  lidar3d_ = std::make_unique<Lidar3d>(sensors.lidar3d, *world_, *vegetation_);
  if (sensors.camera.enabled)
    camera_ = std::make_unique<Camera>(sensors.camera, *scene_, options.render_threads);
  auto addClock = [&](bool enabled, const SensorTiming& t, const char* name, int sensor) {
    if (!enabled) return;
    clocks_.emplace_back(t, makeRng(seed, std::string("schedule.") + name), now_);
    clock_sensor_.push_back(sensor);
  };
  addClock(sensors.camera.enabled, sensors.camera.timing, "camera", kCamera);
  addClock(sensors.lidar.enabled, sensors.lidar.timing, "lidar", kLidar);
  addClock(sensors.lidar3d.enabled, sensors.lidar3d.timing, "lidar3d", kLidar3d);
  addClock(sensors.odometry.enabled, sensors.odometry.timing, "odometry", kOdometry);
}

Simulator::~Simulator() = default;

Eigen::Isometry3d Simulator::cameraPoseAt(const msgs::Pose2D& pose) const {
  return Robot::pose3dAt(pose, scene_->ground(), scene_->config().robot) *
         mountTransform(sensors_.camera.mount) * opticalInLink();
}

Eigen::Isometry3d Simulator::lidarPoseAt(const msgs::Pose2D& pose) const {
  return Robot::pose3dAt(pose, scene_->ground(), scene_->config().robot) *
         mountTransform(sensors_.lidar.mount);
}

Eigen::Isometry3d Simulator::lidar3dPoseAt(const msgs::Pose2D& pose) const {
  return Robot::pose3dAt(pose, scene_->ground(), scene_->config().robot) *
         mountTransform(sensors_.lidar3d.mount);
}

std::vector<msgs::TransformStamped> Simulator::staticTransforms() const {
  std::vector<msgs::TransformStamped> out;
  out.push_back(
      toTransform(mountTransform(sensors_.lidar.mount), msgs::frames::kBaseLink, msgs::frames::kLaser));
  out.push_back(toTransform(mountTransform(sensors_.camera.mount) * opticalInLink(), msgs::frames::kBaseLink,
                            msgs::frames::kCameraOptical));
  if (sensors_.lidar3d.enabled)
    out.push_back(
        toTransform(mountTransform(sensors_.lidar3d.mount), msgs::frames::kBaseLink, kLidar3dFrame));
  return out;
}

msgs::Time Simulator::depthStamp(msgs::Time stamp, std::uint64_t frame_seed) const {
  const double offset = sensors_.camera.depth_stamp_offset;
  std::normal_distribution<double> jitter(0.0, std::max(sensors_.camera.depth_stamp_jitter, 1e-12));
  Rng rng(deriveSeed(frame_seed, "camera.depth_stamp"));
  const double dt = offset + (sensors_.camera.depth_stamp_jitter > 0 ? jitter(rng) : 0.0);
  return stamp + msgs::Duration::fromSeconds(dt);
}

CameraFrame Simulator::captureCamera(const msgs::Pose2D& robot_pose, msgs::Time stamp,
                                     std::uint64_t frame_seed) {
  if (!camera_) throw std::logic_error("Simulator::captureCamera: the camera is disabled");
  CameraFrame f =
      camera_->capture(cameraPoseAt(robot_pose), stamp, depthStamp(stamp, frame_seed), frame_seed);
  f.robot_pose = robot_pose;
  f.render_seed = frame_seed;
  return f;
}

CameraFrame Simulator::cameraStub(const msgs::Pose2D& robot_pose, msgs::Time stamp,
                                  std::uint64_t frame_seed) const {
  if (!camera_) throw std::logic_error("Simulator::cameraStub: the camera is disabled");
  const auto& c = sensors_.camera;
  const auto w = static_cast<std::uint32_t>(c.width), h = static_cast<std::uint32_t>(c.height);
  auto header = [](msgs::Time t) { return msgs::Header{t, msgs::frames::kCameraOptical}; };
  auto shell = [&](const std::string& encoding, msgs::Time t) {
    msgs::Image im;
    im.header = header(t);
    im.width = w;
    im.height = h;
    im.encoding = encoding;
    im.step = w * static_cast<std::uint32_t>(msgs::bytesPerPixel(encoding));
    return im;  // no data: render() fills it
  };
  CameraFrame f;
  f.rgb = shell(msgs::encodings::kRgb8, stamp);
  f.labels = shell(msgs::encodings::k8UC1, stamp);
  f.depth = shell(c.depth_encoding, depthStamp(stamp, frame_seed));
  f.info = camera_->intrinsics().cameraInfo(f.rgb.header);
  f.camera_pose = toPose(cameraPoseAt(robot_pose));
  f.robot_pose = robot_pose;
  f.rendered = false;
  f.render_seed = frame_seed;
  return f;
}

void Simulator::render(CameraFrame& frame) {
  if (frame.rendered) return;
  frame = captureCamera(frame.robot_pose, frame.rgb.header.stamp, frame.render_seed);
}

std::uint64_t Simulator::captureSeed(const char* stream, std::uint64_t k) const {
  return deriveSeed(seed_, stream) ^ splitMix64(k);
}

std::uint64_t Simulator::lidarScanSeed(std::uint64_t k) const { return captureSeed("lidar.scan", k); }

std::uint64_t Simulator::lidar3dSweepSeed(std::uint64_t k) const { return captureSeed("lidar3d.sweep", k); }

msgs::LaserScan Simulator::captureScan(const msgs::Pose2D& robot_pose, msgs::Time stamp,
                                       std::uint64_t scan_seed) {
  Rng rng(scan_seed);
  return lidar_->scan(lidarPoseAt(robot_pose), stamp, rng);
}

msgs::PointCloud Simulator::captureCloud(const msgs::Pose2D& robot_pose, msgs::Time stamp,
                                         std::uint64_t sweep_seed, std::vector<std::uint32_t>* object_ids) {
  Rng rng(sweep_seed);
  return lidar3d_->scan(lidar3dPoseAt(robot_pose), stamp, rng, object_ids);
}

template <class Message, class Capture>
msgs::Lazy<Message> Simulator::lidarMessage(msgs::Time stamp, const char* frame, Capture capture) {
  if (!options_.lazy_lidar) return capture();
  return msgs::Lazy<Message>(
      msgs::Header{stamp, frame}, [alive = std::weak_ptr<const bool>(alive_), capture]() -> Message {
        if (alive.expired())
          throw std::logic_error("a lazy LiDAR message read after its Simulator was destroyed");
        return capture();
      });
}

void Simulator::captureDue(msgs::Time t0, const msgs::Pose2D& p0, const msgs::Pose2D& o0, msgs::Time t1) {
  const msgs::Pose2D& p1 = robot_->pose();
  const msgs::Odometry odom1 = robot_->odometry(t1);
  const msgs::Pose2D o1 = msgs::toPose2D(odom1.pose);
  for (std::size_t c = 0; c < clocks_.size(); ++c) {
    SensorClock& clock = clocks_[c];
    while (clock.next().stamp <= t1) {
      const SensorClock::Capture cap = clock.next();
      clock.advance();
      if (cap.dropped) continue;
      const double s =
          t1 == t0 ? 1.0 : std::clamp((cap.stamp - t0).seconds() / (t1 - t0).seconds(), 0.0, 1.0);
      const msgs::Pose2D pose = interpolate(p0, p1, s);
      Pending p{cap.delivery, order_++, {}};
      switch (clock_sensor_[c]) {
        case kCamera: {
          const std::uint64_t frame_seed = captureSeed("camera.frame", cap.sequence);
          p.message = options_.lazy_camera ? cameraStub(pose, cap.stamp, frame_seed)
                                           : captureCamera(pose, cap.stamp, frame_seed);
        } break;
        case kLidar: {
          const std::uint64_t scan_seed = lidarScanSeed(cap.sequence);
          p.message = lidarMessage<msgs::LaserScan>(
              cap.stamp, msgs::frames::kLaser,
              [this, pose, cap, scan_seed] { return captureScan(pose, cap.stamp, scan_seed); });
        } break;
        case kLidar3d: {
          const std::uint64_t sweep_seed = lidar3dSweepSeed(cap.sequence);
          p.message = lidarMessage<msgs::PointCloud>(cap.stamp, kLidar3dFrame, [this, pose, cap, sweep_seed] {
            return captureCloud(pose, cap.stamp, sweep_seed);
          });
        } break;
        default: {
          msgs::Odometry o = odom1;
          const msgs::Pose2D op = interpolate(o0, o1, s);
          o.header.stamp = cap.stamp;
          o.pose.position = {op.x, op.y, 0.0};
          o.pose.orientation = msgs::Quaternion::fromYaw(op.theta);
          p.message = std::move(o);
        }
      }
      pending_.push_back(std::move(p));
    }
  }
}

SimOutput Simulator::step(msgs::Duration dt) {
  if (dt.ns <= 0 || dt.ns % step_.ns != 0) {
    throw std::invalid_argument("Simulator::step: dt must be a positive multiple of the robot step (" +
                                std::to_string(step_.ns) + " ns), got " + std::to_string(dt.ns) + " ns");
  }
  SimOutput out;
  const std::int64_t n = dt.ns / step_.ns;
  for (std::int64_t k = 0; k < n; ++k) {
    const msgs::Time t0 = now_;
    const msgs::Pose2D p0 = robot_->pose();
    const msgs::Odometry odom0 = robot_->odometry(t0);
    const msgs::Pose2D o0 = msgs::toPose2D(odom0.pose);
    now_ = now_ + step_;
    robot_->step(now_);
    for (CollisionEvent& e : robot_->takeCollisionEvents()) out.collisions.push_back(e);
    captureDue(t0, p0, o0, now_);
  }
  // Deliver in (delivery time, capture order); keep the rest for later steps.
  std::stable_sort(pending_.begin(), pending_.end(), [](const Pending& a, const Pending& b) {
    return a.delivery < b.delivery || (a.delivery == b.delivery && a.order < b.order);
  });
  std::size_t delivered = 0;
  for (; delivered < pending_.size() && pending_[delivered].delivery <= now_; ++delivered) {
    auto& m = pending_[delivered].message;
    if (auto* f = std::get_if<CameraFrame>(&m)) {
      out.camera.push_back(std::move(*f));
    } else if (auto* s = std::get_if<msgs::Lazy<msgs::LaserScan>>(&m)) {
      out.scans.push_back(std::move(*s));
    } else if (auto* c = std::get_if<msgs::Lazy<msgs::PointCloud>>(&m)) {
      out.clouds.push_back(std::move(*c));
    } else {
      out.odometry.push_back(std::move(std::get<msgs::Odometry>(m)));
    }
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(delivered));
  return out;
}

}  // namespace ob::sim
