#pragma once

#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"

namespace ob::perception {

//! A stamp lies outside the buffered interval (tf2::ExtrapolationException), or the buffer is
//! empty (tf2::LookupException). The pipeline drops the frame and counts it.
class ExtrapolationError : public std::runtime_error {
 public:
  explicit ExtrapolationError(const std::string& what) : std::runtime_error(what) {}
};

//! The odom -> base_link poses of the last `cache_time` seconds, looked up at any stamp inside
//! that interval by interpolation (linear in position, slerp in rotation), as tf2's TimeCache
//! does for one frame pair. Clouds are then placed where the camera was at the image stamp.
class PoseBuffer {
 public:
  //! `cache_time` [s] of history kept (tf2's default buffer length is 10 s); > 0.
  explicit PoseBuffer(double cache_time = 10.0, std::string parent_frame = "odom",
                      std::string child_frame = "base_link");

  //! Inserts the pose of the child frame in the parent frame at `stamp`. Poses may arrive out of
  //! order; one at an already buffered stamp replaces it. Entries older than
  //! (newest - cache_time) are dropped; a stamp older than that is ignored (returns false).
  bool insert(msgs::Time stamp, const msgs::Pose& pose);
  //! Same, from an odometry message (header.stamp, pose.pose).
  bool insert(const msgs::Odometry& odom) { return insert(odom.header.stamp, odom.pose); }

  //! The pose at `stamp`; Time{0} means "the latest" (tf2's convention). Throws
  //! ExtrapolationError when the buffer is empty or `stamp` lies before the oldest or after the
  //! newest entry, naming the requested and the available stamps.
  msgs::Pose lookup(msgs::Time stamp) const;
  //! False where lookup() would throw.
  bool canLookup(msgs::Time stamp) const;

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  msgs::Time oldest() const;
  msgs::Time newest() const;
  double cacheTime() const { return cache_time_.seconds(); }
  const std::string& parentFrame() const { return parent_frame_; }
  const std::string& childFrame() const { return child_frame_; }
  void clear() { entries_.clear(); }

 private:
  struct Entry {
    msgs::Time stamp;
    msgs::Pose pose;
  };
  std::string describe(msgs::Time stamp) const;

  msgs::Duration cache_time_;
  std::string parent_frame_;
  std::string child_frame_;
  std::deque<Entry> entries_;  // increasing stamps
};

}  // namespace ob::perception
