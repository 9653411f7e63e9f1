#include "pipeline/perception/exact_time.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace ob::perception {

ExactTimePolicy::ExactTimePolicy(std::size_t topics, const ExactTimeParams& params)
    : topics_(topics), queue_size_(params.queue_size) {
  if (topics < 2) throw std::invalid_argument("ExactTime: needs at least 2 topics");
}

void ExactTimePolicy::add(std::size_t topic, SyncEntry entry) {
  if (topic >= topics_) throw std::out_of_range("ExactTime: topic index " + std::to_string(topic));
  const msgs::Time stamp = entry.stamp;
  Set& set = sets_[stamp.ns];
  if (set.empty()) set.resize(topics_);
  set[topic] = std::move(entry);

  const bool full =
      std::all_of(set.begin(), set.end(), [](const SyncEntry& e) { return e.message != nullptr; });
  if (full) {
    const Set published = set;
    last_signal_time_ = stamp;
    sets_.erase(stamp.ns);
    // Sets at or before the published stamp can never complete in order: drop them.
    dropRange(sets_.begin(), sets_.upper_bound(last_signal_time_.ns));
    ++published_;
    if (callback_) callback_(published);
  }
  if (queue_size_ > 0 && sets_.size() > queue_size_) {
    const auto excess = sets_.size() - queue_size_;
    dropRange(sets_.begin(), std::next(sets_.begin(), static_cast<std::ptrdiff_t>(excess)));
  }
}

void ExactTimePolicy::dropRange(TimeToSet::iterator begin, TimeToSet::iterator end) {
  for (auto it = begin; it != end; ++it) {
    ++dropped_;
    if (drop_callback_) drop_callback_(it->second);
  }
  sets_.erase(begin, end);
}

}  // namespace ob::perception
