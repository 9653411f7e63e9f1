#pragma once

#include <memory>

#include "msgs/time.hpp"

namespace ob::perception {

//! The stamp a synchroniser orders a message by: `header.stamp` (message_filters'
//! message_traits::TimeStamp). Overload stampOf for a message type without a header.
template <class M>
msgs::Time stampOf(const M& m) {
  return m.header.stamp;
}

//! One queued message of a topic: its stamp and the message, type-erased (the typed
//! Synchronizer front-end casts it back).
struct SyncEntry {
  msgs::Time stamp;
  std::shared_ptr<const void> message;
};

}  // namespace ob::perception
