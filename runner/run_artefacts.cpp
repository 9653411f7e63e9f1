#include "runner/run_artefacts.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/json_text.hpp"
#include "msgs/image_png.hpp"
#include "pipeline/costmap/costmap_export.hpp"
#include "records/run_folder.hpp"
#include "sim/simulator.hpp"
#include "sim/top_down_map.hpp"

namespace ob::runner {
namespace fs = std::filesystem;
namespace run_file = records::run_file;

namespace {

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

std::string perceptionJson(const RunArtefacts& a) {
  const perception::PerceptionStats& st = a.perception;
  nlohmann::ordered_json pj;
  pj["segmenter"] = a.segmenter;
  pj["segmenter_identity"] = a.segmenter_identity;
  pj["synced_sets"] = st.synced_sets;
  pj["skipped_by_rate"] = st.skipped_by_rate;
  pj["segmented"] = st.segmented;
  pj["dropped_no_pose"] = st.dropped_no_pose;
  pj["dropped_transform_queue"] = st.dropped_transform_queue;
  pj["dropped_transform_timeout"] = st.dropped_transform_timeout;
  pj["dropped_no_map_transform"] = a.dropped_no_map_transform;
  pj["traversable_clouds"] = st.traversable_clouds;
  pj["empty_masks"] = st.empty_masks;
  pj["traversable_points"] = st.traversable_points;
  pj["scans"] = st.scans;
  pj["lidar3d_clouds"] = st.lidar3d_clouds;
  pj["lidar3d_points"] = st.lidar3d_points;
  if (a.external) {
    const auto& x = a.external->stats;
    pj["external"] = {
        {"child_name", a.external->child_name},
        {"reply_form", a.external->reply_form},
        {"latency_s", a.external->latency},
        {"frames", x.frames},
        {"wall_mean_ms", x.mean_s() * 1e3},
        {"wall_max_ms", x.max_s * 1e3},
        {"convert_mean_ms", x.frames > 0 ? x.convert_s / static_cast<double>(x.frames) * 1e3 : 0.0},
        {"startup_s", x.startup_s}};
  }
  return dumpJson(pj, 2) + "\n";
}

}  // namespace

void RunLog::event(const navigation::NavEvent& e, int goal_index) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(navigation::navEventToJson(e));
  j["goal_index"] = goal_index;
  events_ += dumpJson(j) + "\n";
}

void RunLog::collision(const records::CollisionEvent& c, msgs::Time stamp, int goal_index) {
  events_ += dumpJson(nlohmann::ordered_json({{"t", stamp.seconds()},
                                              {"event", "collision"},
                                              {"goal_index", goal_index},
                                              {"object_id", c.object_id},
                                              {"kind", c.kind},
                                              {"hidden", c.hidden}})) +
             "\n";
}

void RunLog::sample(msgs::Time t, const msgs::Pose2D& p, const msgs::Pose2D& e, int goal_index) {
  trajectory_ += records::csvRow({t.seconds(), p.x, p.y, p.theta, static_cast<double>(goal_index), e.x, e.y,
                                  e.theta, std::hypot(e.x - p.x, e.y - p.y)});
  driven_.push_back({p.x, p.y});
}

void RunLog::plan(const planner::Path& path, int goal_index) {
  for (const auto& p : path.poses) plans_ += records::csvRow({static_cast<double>(goal_index), p.x, p.y});
}

namespace {

records::GridGeometry geometryOf(const costmap::Costmap2D& map, const std::string& frame) {
  records::GridGeometry g;
  g.origin_x = map.getOriginX();
  g.origin_y = map.getOriginY();
  g.resolution = map.getResolution();
  g.width = map.getSizeInCellsX();
  g.height = map.getSizeInCellsY();
  g.frame_id = frame;
  return g;
}

}  // namespace

void writeCostmapImage(const costmap::Costmap2D& map, const std::string& frame, const std::string& png_path) {
  writeFileAtomic(png_path, costmap::encodeCostmapPng(map));
  writeFileAtomic(records::geometryPathOf(png_path), records::geometryJson(geometryOf(map, frame)));
}

void CostmapMoments::observe(msgs::Time now, bool on_vegetation, const costmap::CostmapStack& local,
                             const costmap::CostmapStack& global) {
  if (on_vegetation && !first_vegetation_) first_vegetation_ = now.seconds();
  const double due = static_cast<double>(next_) * records::kMomentPeriod;
  if (now.seconds() + 1e-9 < due) return;
  // One moment per call at most: a control period is far shorter than kMomentPeriod.
  auto image = [](const costmap::CostmapStack& s) {
    const auto& map = s.getCostmap();
    return Image{costmap::encodeCostmapPng(map),
                 records::geometryJson(geometryOf(map, s.getGlobalFrameID()))};
  };
  moments_.push_back({due, image(local), image(global)});
  next_ = static_cast<long>(std::floor(now.seconds() / records::kMomentPeriod + 1e-9)) + 1;
}

void CostmapMoments::write(const std::string& dir) const {
  const fs::path d(dir);
  records::MomentIndex index;
  index.first_vegetation = first_vegetation_;
  for (const auto& m : moments_) {
    for (const auto& [which, img] :
         {std::make_pair("local", &m.local), std::make_pair("global", &m.global)}) {
      const std::string png = (d / records::momentPngPath(which, m.t)).string();
      writeFileAtomic(png, img->png);
      writeFileAtomic(records::geometryPathOf(png), img->geometry);
    }
    index.times.push_back(m.t);
  }
  writeFileAtomic((d / records::kMomentIndex).string(), records::momentsJson(index));
}

void writeRunArtefacts(const std::string& dir, const RunArtefacts& a) {
  const fs::path d(dir);
  auto at = [&](const char* name) { return (d / name).string(); };
  writeFileAtomic(at(run_file::kNav2Params), a.nav2_params_yaml);
  writeFileAtomic(at(run_file::kEvents), a.log->events());
  writeFileAtomic(at(run_file::kTrajectory), a.log->trajectory());
  writeFileAtomic(at(run_file::kPlan), a.log->plans());

  const double res = 0.05;  // [m/px] of the top-down map
  const msgs::Pose2D pose = a.sim->robot().pose();
  msgs::Image top = sim::renderTopDownMap(a.sim->scene(), &pose, *a.footprint, res);
  const auto& b = a.sim->groundTruth().bounds();
  writeFileAtomic(at(run_file::kTopDown), msgs::encodePng(top));  // the report draws on it
  if (!a.log->driven().empty()) {
    drawPath(top, a.log->driven(), b.min.x, b.max.y, res);
    writeFileAtomic(at(run_file::kTopDownPath), msgs::encodePng(top));
  }
  records::GridGeometry g;
  g.origin_x = b.min.x;
  g.origin_y = b.min.y;
  g.resolution = res;
  g.width = top.width;
  g.height = top.height;
  g.frame_id = msgs::frames::kMap;
  writeFileAtomic(records::geometryPathOf(at(run_file::kTopDown)), records::geometryJson(g));
  writeCostmapImage(a.local->getCostmap(), a.local->getGlobalFrameID(), at(run_file::kLocalCostmap));
  writeCostmapImage(a.global->getCostmap(), a.global->getGlobalFrameID(), at(run_file::kGlobalCostmap));
  writeFileAtomic(at(run_file::kPerception), perceptionJson(a));
  if (a.moments) a.moments->write(dir);
  std::string lines;
  for (const auto& r : *a.records) lines += records::toJsonLine(r) + "\n";
  writeFileAtomic(at(run_file::kRecords), lines);  // last: marks the run as finished
}

}  // namespace ob::runner
