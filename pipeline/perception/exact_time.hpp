#pragma once
// message_filters' ExactTime policy (sync_policies/exact_time.hpp) without ROS: a set is published
// when every topic has delivered a message with the same stamp. Sets older than the last published
// one are dropped, and so are the oldest incomplete sets beyond queue_size.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "msgs/time.hpp"
#include "pipeline/perception/sync_entry.hpp"

namespace ob::perception {

struct ExactTimeParams {
  std::uint32_t queue_size = 10;  // incomplete sets kept; 0 = unbounded
};

class ExactTimePolicy {
 public:
  using Params = ExactTimeParams;
  //! One entry per topic; a dropped incomplete set has null messages for the topics it lacked.
  using Set = std::vector<SyncEntry>;
  using Callback = std::function<void(const Set&)>;

  //! Throws std::invalid_argument for topics < 2.
  ExactTimePolicy(std::size_t topics, const ExactTimeParams& params);

  void registerCallback(Callback callback) { callback_ = std::move(callback); }
  //! Called for every incomplete set that is discarded (registerDropCallback).
  void registerDropCallback(Callback callback) { drop_callback_ = std::move(callback); }

  void add(std::size_t topic, SyncEntry entry);

  std::size_t topics() const { return topics_; }
  std::uint64_t published() const { return published_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  using TimeToSet = std::map<std::int64_t, Set>;  // [ns] stamp -> messages so far
  void dropRange(TimeToSet::iterator begin, TimeToSet::iterator end);

  std::size_t topics_;
  std::uint32_t queue_size_;
  TimeToSet sets_;
  msgs::Time last_signal_time_;
  std::uint64_t published_ = 0;
  std::uint64_t dropped_ = 0;
  Callback callback_;
  Callback drop_callback_;
};

}  // namespace ob::perception
