#include "runner/run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "msgs/pose2d.hpp"
#include "pipeline/costmap/traversability_layer.hpp"
#include "pipeline/perception/annotation.hpp"
#include "pipeline/perception/instance_metrics.hpp"

namespace ob::runner {

FalseClearCounter::FalseClearCounter(const sim::GroundTruth& truth, double costmap_resolution) {
  const auto& b = truth.bounds();
  res_ = costmap_resolution / 2.0;
  ox_ = b.min.x;
  oy_ = b.min.y;
  sx_ = static_cast<unsigned>(std::ceil((b.max.x - b.min.x) / res_));
  sy_ = static_cast<unsigned>(std::ceil((b.max.y - b.min.y) / res_));
  raster_ = truth.rasterizeSolids(ox_, oy_, sx_, sy_, res_, true);
}

void FalseClearCounter::count(const costmap::CostmapStack& stack, std::unordered_set<std::uint64_t>& cells,
                              const std::optional<msgs::Pose2D>& world_from_costmap) const {
  const auto& master = stack.getCostmap();
  const double res = master.getResolution();
  const double q = res / 4.0;
  for (const auto& plugin : stack.layered().getPlugins()) {
    const auto* layer = dynamic_cast<const costmap::TraversabilityLayer*>(plugin.get());
    if (layer == nullptr || !layer->isEnabled()) continue;
    for (const unsigned idx : layer->lastModifiedCells()) {
      unsigned mx = 0, my = 0;
      master.indexToCells(idx, mx, my);
      auto c = master.mapToWorld(mx, my);
      if (world_from_costmap) {
        const msgs::Pose2D w = msgs::compose(*world_from_costmap, {c.x, c.y, 0.0});
        c.x = w.x;
        c.y = w.y;
      }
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

void SegmentationTally::rememberFrame(const std::shared_ptr<const msgs::Image>& labels,
                                      const std::shared_ptr<const std::vector<std::uint32_t>>& objects) {
  truth_[labels->header.stamp.ns] = {labels, objects};
  while (truth_.size() > 64) truth_.erase(truth_.begin());
}

void SegmentationTally::update(const perception::PerceptionPipeline& pipeline) {
  const auto& st = pipeline.stats();
  const std::uint64_t delivered = st.traversable_clouds + st.empty_masks;
  if (delivered == delivered_) return;
  delivered_ = delivered;
  const auto& frame = pipeline.lastFrame();
  if (!frame) return;
  const auto it = truth_.find(frame->segmentation.header.stamp.ns);
  if (it == truth_.end()) return;
  const Truth& t = it->second;
  const bool have_ids = t.objects && !t.objects->empty();
  const perception::Annotation truth =
      perception::annotateFrame(*t.labels, have_ids ? t.objects.get() : nullptr);
  perception::ConfusionMatrix m;
  m.addFrameClasses(frame->segmentation.classes, truth.classes);
  total_ += m;
  perception::addInstanceFrame(instances_, frame->segmentation.instances, truth.instances,
                               perception::kInstanceMatchIou, perception::kAnnotationMinAreaPx);
  ++frames_;
  // A frame is handed on once: its truth (~1.3 MB of labels and object ids) can go. Keeping every
  // frame's until the 64th newer one pushed it out grew a run by ~80 MB of fresh pages.
  truth_.erase(it);
}

records::SegmentationCounts SegmentationTally::counts() const {
  records::SegmentationCounts c;
  c.frames = frames_;
  const msgs::SegClass cls[2] = {msgs::SegClass::kObstacle, msgs::SegClass::kTraversable};
  for (int k = 0; k < 2; ++k) {
    const auto mk = total_.metrics(cls[k]);
    c.tp[k] = mk.true_positives;
    c.fp[k] = mk.false_positives;
    c.fn[k] = mk.false_negatives;
  }
  c.instances = instances_;
  return c;
}

void SegmentationTally::resetGoal() {
  total_ = {};
  instances_ = {};
  frames_ = 0;
}

void fillGoalMetrics(records::GoalRecord& r, const GoalTally& tally, const SegmentationTally& segmentation,
                     double sim_time, double wall_time) {
  r.driven_length = tally.driven;
  r.collisions = tally.collisions;
  r.hidden_rock_contacts =
      static_cast<int>(std::count_if(tally.collisions.begin(), tally.collisions.end(),
                                     [](const records::CollisionEvent& c) { return c.hidden; }));
  r.false_clears = static_cast<int>(tally.false_clear_cells.size());
  if (std::isfinite(tally.min_clearance)) r.min_clearance = tally.min_clearance;
  r.planned_length = tally.planned_length;
  r.segmentation = segmentation.counts();
  if (tally.loc_samples > 0) {
    const auto n = static_cast<double>(tally.loc_samples);
    r.localisation.mean_xy = tally.loc_sum_xy / n;
    r.localisation.max_xy = tally.loc_max_xy;
    r.localisation.mean_yaw = tally.loc_sum_yaw / n;
    r.localisation.max_yaw = tally.loc_max_yaw;
  }
  r.localisation.collisions_while_lost = tally.collisions_while_lost;
  r.localisation.false_clears_while_lost = tally.false_clears_while_lost;
  r.sim_time = sim_time;
  r.time_to_goal = r.sim_time;
  r.wall_time = wall_time;
  r.rtf = wall_time > 0 ? r.sim_time / wall_time : 0.0;
}

}  // namespace ob::runner
