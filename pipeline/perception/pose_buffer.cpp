#include "pipeline/perception/pose_buffer.hpp"

#include <algorithm>
#include <cstdio>

#include "pipeline/perception/rigid_transform.hpp"

namespace ob::perception {

PoseBuffer::PoseBuffer(double cache_time, std::string parent_frame, std::string child_frame)
    : cache_time_(msgs::Duration::fromSeconds(cache_time)),
      parent_frame_(std::move(parent_frame)),
      child_frame_(std::move(child_frame)) {
  if (!(cache_time > 0.0)) throw std::invalid_argument("PoseBuffer: cache_time must be > 0");
}

bool PoseBuffer::insert(msgs::Time stamp, const msgs::Pose& pose) {
  if (!entries_.empty() && stamp < entries_.back().stamp - cache_time_) return false;
  const Entry e{stamp, {pose.position, normalized(pose.orientation)}};
  auto it = std::lower_bound(entries_.begin(), entries_.end(), stamp,
                             [](const Entry& a, msgs::Time t) { return a.stamp < t; });
  if (it != entries_.end() && it->stamp == stamp) {
    *it = e;
  } else {
    entries_.insert(it, e);
  }
  const msgs::Time horizon = entries_.back().stamp - cache_time_;
  while (!entries_.empty() && entries_.front().stamp < horizon) entries_.pop_front();
  return true;
}

msgs::Time PoseBuffer::oldest() const { return entries_.empty() ? msgs::Time{} : entries_.front().stamp; }
msgs::Time PoseBuffer::newest() const { return entries_.empty() ? msgs::Time{} : entries_.back().stamp; }

std::string PoseBuffer::describe(msgs::Time stamp) const {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9f", stamp.seconds());
  return buf;
}

bool PoseBuffer::canLookup(msgs::Time stamp) const {
  if (entries_.empty()) return false;
  if (stamp == msgs::Time{}) return true;
  return stamp >= entries_.front().stamp && stamp <= entries_.back().stamp;
}

msgs::Pose PoseBuffer::lookup(msgs::Time stamp) const {
  const std::string pair = parent_frame_ + " -> " + child_frame_;
  if (entries_.empty()) throw ExtrapolationError("no " + pair + " pose in the buffer yet");
  if (stamp == msgs::Time{}) return entries_.back().pose;
  if (stamp > entries_.back().stamp) {
    throw ExtrapolationError(
        "lookup of " + pair + " would require extrapolation into the future: requested time " +
        describe(stamp) + " but the latest data is at time " + describe(entries_.back().stamp));
  }
  if (stamp < entries_.front().stamp) {
    throw ExtrapolationError("lookup of " + pair +
                             " would require extrapolation into the past: requested time " + describe(stamp) +
                             " but the earliest data is at time " + describe(entries_.front().stamp) +
                             " (buffer length " + std::to_string(cache_time_.seconds()) + " s)");
  }
  auto after = std::lower_bound(entries_.begin(), entries_.end(), stamp,
                                [](const Entry& a, msgs::Time t) { return a.stamp < t; });
  if (after->stamp == stamp) return after->pose;
  const Entry& b = *after;
  const Entry& a = *(after - 1);
  const double t = static_cast<double>((stamp - a.stamp).ns) / static_cast<double>((b.stamp - a.stamp).ns);
  msgs::Pose out;
  out.position = {a.pose.position.x + t * (b.pose.position.x - a.pose.position.x),
                  a.pose.position.y + t * (b.pose.position.y - a.pose.position.y),
                  a.pose.position.z + t * (b.pose.position.z - a.pose.position.z)};
  out.orientation = slerp(a.pose.orientation, b.pose.orientation, t);
  return out;
}

}  // namespace ob::perception
