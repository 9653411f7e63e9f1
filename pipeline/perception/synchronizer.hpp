#pragma once
// The typed front-end of the synchronisation policies (message_filters::Synchronizer): topic I
// carries messages of type Ms[I]; a complete set is handed to the callback as shared pointers,
// in topic order. Messages are shared, never copied.
//
//   ApproximateTimeParams params;
//   params.max_interval = msgs::Duration::fromSeconds(0.1);  // the paper's slop
//   ApproximateTimeSynchronizer<msgs::Image, msgs::Image> sync(params);
//   sync.registerCallback([](const ImageConstPtr& rgb, const ImageConstPtr& depth) { ... });
//   sync.add<0>(rgb);  sync.add<1>(depth);

#include <cstddef>
#include <functional>
#include <memory>
#include <tuple>
#include <utility>

#include "pipeline/perception/approximate_time.hpp"
#include "pipeline/perception/exact_time.hpp"
#include "pipeline/perception/sync_entry.hpp"

namespace ob::perception {

template <class Policy, class... Ms>
class Synchronizer {
 public:
  static constexpr std::size_t kTopics = sizeof...(Ms);
  static_assert(kTopics >= 2, "a synchroniser needs at least two topics");
  template <std::size_t I>
  using MessageType = std::tuple_element_t<I, std::tuple<Ms...>>;
  using Callback = std::function<void(const std::shared_ptr<const Ms>&...)>;

  explicit Synchronizer(const typename Policy::Params& params = {}) : policy_(kTopics, params) {
    policy_.registerCallback([this](const typename Policy::Set& set) {
      if (callback_) emit(set, std::index_sequence_for<Ms...>{});
    });
  }
  // The policy's callback captures `this`.
  Synchronizer(const Synchronizer&) = delete;
  Synchronizer& operator=(const Synchronizer&) = delete;

  void registerCallback(Callback callback) { callback_ = std::move(callback); }

  //! Adds a message of topic I; the callback runs from here for every set this completes.
  template <std::size_t I>
  void add(std::shared_ptr<const MessageType<I>> message) {
    const msgs::Time stamp = stampOf(*message);
    policy_.add(I, SyncEntry{stamp, std::move(message)});
  }

  Policy& policy() { return policy_; }
  const Policy& policy() const { return policy_; }

 private:
  template <std::size_t... Is>
  void emit(const typename Policy::Set& set, std::index_sequence<Is...>) {
    callback_(std::static_pointer_cast<const Ms>(set[Is].message)...);
  }

  Policy policy_;
  Callback callback_;
};

template <class... Ms>
using ApproximateTimeSynchronizer = Synchronizer<ApproximateTimePolicy, Ms...>;
template <class... Ms>
using ExactTimeSynchronizer = Synchronizer<ExactTimePolicy, Ms...>;

}  // namespace ob::perception
