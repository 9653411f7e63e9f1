#pragma once
// message_filters' ApproximateTime synchronisation policy (ros2/message_filters,
// include/message_filters/sync_policies/approximate_time.hpp), ported without ROS.
//
// The algorithm is the one of the ROS wiki page "message_filters/ApproximateTime": messages are
// used once, sets do not cross, sets are contiguous (no set can be formed from the dropped
// messages) and of minimal size among the sets contiguous to the last published one, where a
// later set's size is penalised by (1 + age_penalty). The output depends only on the stamps, not
// on the order in which topics deliver (each topic must deliver in stamp order).
//
// ApproximateTimePolicy is the algorithm on stamps and opaque message handles, with the number of
// topics chosen at run time; ApproximateTimeSynchronizer<Ms...> (synchronizer.hpp) is the typed
// front-end the pipeline uses (e.g. <msgs::Image, msgs::Image> for RGB + depth).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "msgs/time.hpp"
#include "pipeline/perception/sync_entry.hpp"

namespace ob::perception {

//! Parameters of ApproximateTime, as message_filters names them.
struct ApproximateTimeParams {
  std::uint32_t queue_size = 10;  // messages per topic kept while looking for a set; > 0
  //! Largest span of a set (latest - earliest stamp) [ns]; message_filters'
  //! max_interval_duration, the "slop" of ApproximateTimeSynchronizer. Default: unbounded.
  msgs::Duration max_interval = msgs::Duration::max();
  //! Later sets' sizes are multiplied by (1 + age_penalty) when compared; >= 0. 0.1 as in ROS 2.
  double age_penalty = 0.1;
  //! Per topic: the smallest gap between two consecutive messages [ns] (0 = unknown). A true bound
  //! lets a set be published earlier; it never changes which sets are published.
  std::vector<msgs::Duration> inter_message_lower_bounds;
};

//! The ApproximateTime algorithm over `topics` queues. Not thread-safe (the pipeline is
//! single-threaded; message_filters holds a mutex around the same code).
class ApproximateTimePolicy {
 public:
  using Params = ApproximateTimeParams;
  //! One message per topic, in topic order.
  using Set = std::vector<SyncEntry>;
  using Callback = std::function<void(const Set&)>;

  //! Throws std::invalid_argument for topics < 2, queue_size == 0, a negative age penalty or
  //! bound, or a bounds vector that is neither empty nor one per topic.
  ApproximateTimePolicy(std::size_t topics, const ApproximateTimeParams& params);

  void registerCallback(Callback callback) { callback_ = std::move(callback); }

  //! Queues a message of `topic` and publishes every set that is now proven optimal.
  void add(std::size_t topic, SyncEntry entry);

  void setAgePenalty(double age_penalty);
  void setMaxIntervalDuration(msgs::Duration max_interval);
  void setInterMessageLowerBound(std::size_t topic, msgs::Duration lower_bound);

  std::size_t topics() const { return deques_.size(); }
  //! Sets published so far.
  std::uint64_t published() const { return published_; }
  //! Messages dropped because a queue overflowed (queue_size), per topic.
  std::uint64_t overflowDrops(std::size_t topic) const { return overflow_drops_[topic]; }
  //! True once a topic delivered out of order or closer than its lower bound (warned once).
  bool warnedAboutIncorrectBound(std::size_t topic) const { return warned_about_incorrect_bound_[topic]; }

 private:
  static constexpr std::size_t kNoPivot = static_cast<std::size_t>(-1);

  void checkInterMessageBound(std::size_t i);
  void dequeDeleteFront(std::size_t i);
  void dequeMoveFrontToPast(std::size_t i);
  void makeCandidate();
  void recover(std::size_t i, std::size_t num_messages);
  void recoverAll();
  void recoverAndDeleteAll();
  void publishCandidate();
  //! Index and stamp of the latest (end) or earliest (start) head; ties go to the higher index
  //! for the end and to the lower index for the start, as in message_filters.
  std::pair<std::size_t, msgs::Time> candidateBoundary(bool end) const;
  msgs::Time virtualTime(std::size_t i) const;
  std::pair<std::size_t, msgs::Time> virtualCandidateBoundary(bool end) const;
  //! (d * (1 + age_penalty)) truncated to whole ns, as rclcpp::Duration::operator*(double).
  msgs::Duration penalised(msgs::Duration d) const;
  void process();

  std::uint32_t queue_size_;
  msgs::Duration max_interval_;
  double age_penalty_;
  std::vector<msgs::Duration> inter_message_lower_bounds_;

  std::vector<std::deque<SyncEntry>> deques_;  // messages not yet looked at, per topic
  std::vector<std::vector<SyncEntry>> past_;   // heads moved aside while searching, per topic
  std::size_t num_non_empty_deques_ = 0;
  Set candidate_;
  msgs::Time candidate_start_;
  msgs::Time candidate_end_;
  msgs::Time pivot_time_;
  std::size_t pivot_ = kNoPivot;
  std::vector<bool> has_dropped_messages_;
  std::vector<bool> warned_about_incorrect_bound_;
  std::vector<std::uint64_t> overflow_drops_;
  std::uint64_t published_ = 0;
  Callback callback_;
};

}  // namespace ob::perception
