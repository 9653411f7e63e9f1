#include "pipeline/perception/frame_sync.hpp"

#include "pipeline/perception/perception_pipeline.hpp"

namespace ob::perception {

FrameSync::FrameSync(const PerceptionConfig& config, bool with_labels)
    : segmentation_rate_(config.segmentation_rate) {
  ApproximateTimeParams sync;
  sync.queue_size = config.sync_queue_size;
  sync.age_penalty = config.sync_age_penalty;
  // As message_filters: 0 is a bound (identical stamps only); only an unset slop is unbounded.
  sync.max_interval =
      config.sync_slop >= 0.0 ? msgs::Duration::fromSeconds(config.sync_slop) : msgs::Duration::max();
  if (with_labels) {
    sync3_ = std::make_unique<ApproximateTimeSynchronizer<msgs::Image, msgs::Image, msgs::Image>>(sync);
    sync3_->registerCallback([this](const ImageConstPtr& rgb, const ImageConstPtr& depth,
                                    const ImageConstPtr& labels) { onSynced(rgb, depth, labels); });
  } else {
    sync2_ = std::make_unique<ApproximateTimeSynchronizer<msgs::Image, msgs::Image>>(sync);
    sync2_->registerCallback(
        [this](const ImageConstPtr& rgb, const ImageConstPtr& depth) { onSynced(rgb, depth, nullptr); });
  }
}

void FrameSync::addImage(ImageConstPtr rgb) {
  if (sync3_) {
    sync3_->add<0>(std::move(rgb));
  } else {
    sync2_->add<0>(std::move(rgb));
  }
}

void FrameSync::addDepth(ImageConstPtr depth) {
  if (sync3_) {
    sync3_->add<1>(std::move(depth));
  } else {
    sync2_->add<1>(std::move(depth));
  }
}

void FrameSync::addLabels(ImageConstPtr labels) {
  if (sync3_) sync3_->add<2>(std::move(labels));
}

void FrameSync::onSynced(const ImageConstPtr& rgb, const ImageConstPtr& depth, const ImageConstPtr& labels) {
  ++synced_sets_;
  const msgs::Time stamp = rgb->header.stamp;
  if (segmentation_rate_ > 0.0 && last_passed_ &&
      stamp - *last_passed_ < msgs::Duration::fromSeconds(1.0 / segmentation_rate_)) {
    ++skipped_by_rate_;
    return;
  }
  last_passed_ = stamp;
  if (callback_) callback_(rgb, depth, labels);
}

}  // namespace ob::perception
