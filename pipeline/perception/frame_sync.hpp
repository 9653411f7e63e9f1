#pragma once
// The pipeline's input stage on its own: RGB and depth (and, for the oracle, the label image)
// synchronised as message_filters' ApproximateTimeSynchronizer does, then the segmentation_rate
// gate of the paper's node (at most one set per 1/rate seconds goes on). Both look at stamps
// only, never at pixels, so a producer may run this stage on image headers and fill in the
// pixels of just the sets that come out (the runner does, with the simulator's lazy camera).
//
//   FrameSync sync(config, segmenter.needsLabels());
//   sync.setCallback([&](const ImageConstPtr& rgb, const ImageConstPtr& depth,
//                        const ImageConstPtr& labels) { pipeline.addSyncedFrame(rgb, depth, labels); });
//   sync.addImage(rgb);  sync.addDepth(depth);  sync.addLabels(labels);

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "msgs/image.hpp"
#include "msgs/time.hpp"
#include "pipeline/perception/synchronizer.hpp"

namespace ob::perception {

struct PerceptionConfig;
using ImageConstPtr = std::shared_ptr<const msgs::Image>;

class FrameSync {
 public:
  //! `labels` null when the sync has no label topic.
  using Callback =
      std::function<void(const ImageConstPtr& rgb, const ImageConstPtr& depth, const ImageConstPtr& labels)>;

  //! The sync_* and segmentation_rate parameters of `config`; `with_labels`: a third topic, the
  //! label image, is synchronised too (only the oracle reads it).
  FrameSync(const PerceptionConfig& config, bool with_labels);
  // The synchroniser's callback points at this object: neither copyable nor movable.
  FrameSync(const FrameSync&) = delete;
  FrameSync& operator=(const FrameSync&) = delete;

  //! Called for every set that passes the sync and the rate gate, from inside add*().
  void setCallback(Callback callback) { callback_ = std::move(callback); }

  void addImage(ImageConstPtr rgb);
  void addDepth(ImageConstPtr depth);
  //! Ignored without a label topic.
  void addLabels(ImageConstPtr labels);

  bool withLabels() const { return sync3_ != nullptr; }
  std::uint64_t syncedSets() const { return synced_sets_; }         //!< sets the synchroniser published
  std::uint64_t skippedByRate() const { return skipped_by_rate_; }  //!< of those, stopped by the gate

 private:
  void onSynced(const ImageConstPtr& rgb, const ImageConstPtr& depth, const ImageConstPtr& labels);

  double segmentation_rate_ = 0.0;  // [Hz]; 0 = every set
  std::unique_ptr<ApproximateTimeSynchronizer<msgs::Image, msgs::Image>> sync2_;
  std::unique_ptr<ApproximateTimeSynchronizer<msgs::Image, msgs::Image, msgs::Image>> sync3_;
  std::optional<msgs::Time> last_passed_;
  std::uint64_t synced_sets_ = 0;
  std::uint64_t skipped_by_rate_ = 0;
  Callback callback_;
};

}  // namespace ob::perception
