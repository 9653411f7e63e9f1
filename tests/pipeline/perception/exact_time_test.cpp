// ExactTime against ros2/message_filters test/test_exact_time_policy.cpp (multipleTimes, queueSize,
// dropCallback; eventInEventOut tests MessageEvent receipt times, which this port does not have).
#include <gtest/gtest.h>

#include <memory>

#include "pipeline/perception/synchronizer.hpp"

namespace ob::perception {
namespace {

struct Msg {
  msgs::Header header;
};
using MsgPtr = std::shared_ptr<const Msg>;

MsgPtr msgAt(std::int64_t ns) {
  auto m = std::make_shared<Msg>();
  m->header.stamp = msgs::Time{ns};
  return m;
}

TEST(ExactTime, MultipleTimes) {
  ExactTimeParams params;
  params.queue_size = 2;
  ExactTimeSynchronizer<Msg, Msg, Msg> sync(params);
  int count = 0;
  sync.registerCallback([&](const MsgPtr&, const MsgPtr&, const MsgPtr&) { ++count; });
  sync.add<0>(msgAt(0));
  EXPECT_EQ(count, 0);
  const MsgPtr m = msgAt(100000000);
  sync.add<1>(m);
  EXPECT_EQ(count, 0);
  sync.add<0>(m);
  EXPECT_EQ(count, 0);
  sync.add<2>(m);
  EXPECT_EQ(count, 1);
}

TEST(ExactTime, QueueSize) {
  ExactTimeParams params;
  params.queue_size = 1;
  ExactTimeSynchronizer<Msg, Msg, Msg> sync(params);
  int count = 0;
  sync.registerCallback([&](const MsgPtr&, const MsgPtr&, const MsgPtr&) { ++count; });
  sync.add<0>(msgAt(0));
  EXPECT_EQ(count, 0);
  sync.add<1>(msgAt(0));
  EXPECT_EQ(count, 0);
  // A newer stamp pushes the incomplete set at 0 out of the one-set queue...
  sync.add<1>(msgAt(100000000));
  EXPECT_EQ(count, 0);
  // ...so completing stamp 0 again starts a fresh set that cannot complete either.
  sync.add<1>(msgAt(0));
  EXPECT_EQ(count, 0);
  sync.add<2>(msgAt(0));
  EXPECT_EQ(count, 0);
}

TEST(ExactTime, DropCallback) {
  ExactTimeParams params;
  params.queue_size = 1;
  ExactTimeSynchronizer<Msg, Msg> sync(params);
  int drops = 0;
  sync.policy().registerDropCallback([&](const ExactTimePolicy::Set& set) {
    ++drops;
    EXPECT_TRUE(set[0].message);
    EXPECT_FALSE(set[1].message);
  });
  sync.add<0>(msgAt(0));
  EXPECT_EQ(drops, 0);
  sync.add<0>(msgAt(100000000));
  EXPECT_EQ(drops, 1);
}

TEST(ExactTime, PublishesMatchingStampsAndDropsOlderSets) {
  ExactTimeSynchronizer<Msg, Msg> sync;
  std::vector<std::int64_t> out;
  sync.registerCallback([&](const MsgPtr& a, const MsgPtr& b) {
    EXPECT_EQ(a->header.stamp, b->header.stamp);
    out.push_back(a->header.stamp.ns);
  });
  sync.add<0>(msgAt(1));
  sync.add<0>(msgAt(2));
  sync.add<1>(msgAt(2));  // publishes 2; the incomplete set at 1 is older: dropped
  sync.add<1>(msgAt(1));  // starts a new set at 1 that is dropped again by the next publish
  sync.add<0>(msgAt(3));
  sync.add<1>(msgAt(3));
  EXPECT_EQ(out, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(sync.policy().dropped(), 2U);
}

}  // namespace
}  // namespace ob::perception
