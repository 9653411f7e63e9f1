// ApproximateTime against the input/output vectors of ros2/message_filters
// test/test_approximate_time_policy.cpp (ExactMatch ... RateBound, same stamps, same queue sizes,
// same expected sets), and a randomized property test against a brute-force reference that
// implements the policy's specification (ROS wiki, message_filters/ApproximateTime).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "pipeline/perception/synchronizer.hpp"

namespace ob::perception {
namespace {

using msgs::Duration;
using msgs::Time;

struct Msg {
  msgs::Header header;
};
using MsgPtr = std::shared_ptr<const Msg>;

MsgPtr msgAt(Time t) {
  auto m = std::make_shared<Msg>();
  m->header.stamp = t;
  return m;
}

Time sec(double s) { return Time::fromSeconds(s); }

//! (stamp, topic) inputs in arrival order, as in message_filters' tests.
struct In {
  Time t;
  unsigned topic;
};

std::string show(const std::vector<std::vector<Time>>& sets) {
  std::ostringstream ss;
  for (const auto& s : sets) {
    ss << "(";
    for (std::size_t i = 0; i < s.size(); ++i) ss << (i ? ", " : "") << s[i].seconds();
    ss << ") ";
  }
  return ss.str();
}

std::string show(const std::vector<In>& input) {
  std::ostringstream ss;
  for (const auto& in : input) ss << "[" << in.t.seconds() << " on " << in.topic << "] ";
  return ss.str();
}

//! Runs the 2-topic synchroniser on `input` and returns the published sets' stamps.
std::vector<std::vector<Time>> run2(const std::vector<In>& input, std::uint32_t queue_size,
                                    std::vector<Duration> lower_bounds = {}) {
  ApproximateTimeParams params;
  params.queue_size = queue_size;
  params.inter_message_lower_bounds = std::move(lower_bounds);
  ApproximateTimeSynchronizer<Msg, Msg> sync(params);
  std::vector<std::vector<Time>> out;
  sync.registerCallback([&](const MsgPtr& p, const MsgPtr& q) {
    ASSERT_TRUE(p && q);
    out.push_back({p->header.stamp, q->header.stamp});
  });
  for (const auto& in : input) {
    if (in.topic == 0) sync.add<0>(msgAt(in.t));
    if (in.topic == 1) sync.add<1>(msgAt(in.t));
  }
  return out;
}

std::vector<std::vector<Time>> run4(const std::vector<In>& input, std::uint32_t queue_size) {
  ApproximateTimeParams params;
  params.queue_size = queue_size;
  ApproximateTimeSynchronizer<Msg, Msg, Msg, Msg> sync(params);
  std::vector<std::vector<Time>> out;
  sync.registerCallback([&](const MsgPtr& p, const MsgPtr& q, const MsgPtr& r, const MsgPtr& s) {
    out.push_back({p->header.stamp, q->header.stamp, r->header.stamp, s->header.stamp});
  });
  for (const auto& in : input) {
    switch (in.topic) {
      case 0:
        sync.add<0>(msgAt(in.t));
        break;
      case 1:
        sync.add<1>(msgAt(in.t));
        break;
      case 2:
        sync.add<2>(msgAt(in.t));
        break;
      default:
        sync.add<3>(msgAt(in.t));
        break;
    }
  }
  return out;
}

#define EXPECT_SETS(input, actual, expected)                                                   \
  EXPECT_EQ(actual, expected) << "input:    " << show(input) << "\noutput:   " << show(actual) \
                              << "\nexpected: " << show(expected)

TEST(ApproxTimeSync, ExactMatch) {
  // Input A:  a..b..c
  // Input B:  A..B..C
  const std::vector<In> input = {{sec(0), 0}, {sec(0), 1}, {sec(3), 0},
                                 {sec(3), 1}, {sec(6), 0}, {sec(6), 1}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(0)}, {sec(3), sec(3)}, {sec(6), sec(6)}};
  const auto out = run2(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, PerfectMatch) {
  // Input A:  a..b..c.
  // Input B:  .A..B..C
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1}, {sec(3), 0},
                                 {sec(4), 1}, {sec(6), 0}, {sec(7), 1}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(1)}, {sec(3), sec(4)}};
  const auto out = run2(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, ImperfectMatch) {
  // Input A:  a.xb..c.
  // Input B:  .A...B.C
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1}, {sec(2), 0}, {sec(3), 0},
                                 {sec(5), 1}, {sec(6), 0}, {sec(7), 1}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(1)}, {sec(6), sec(5)}};
  const auto out = run2(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, Acceleration) {
  // Time:     0123456789012345678
  // Input A:  a...........b....c.
  // Input B:  .......A.......B..C
  const std::vector<In> input = {{sec(0), 0},  {sec(7), 1},  {sec(12), 0},
                                 {sec(15), 1}, {sec(17), 0}, {sec(18), 1}};
  const std::vector<std::vector<Time>> expected = {{sec(12), sec(7)}, {sec(17), sec(18)}};
  const auto out = run2(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, DroppedMessages) {
  // Time:     012345678901234
  // Input A:  a...b...c.d..e.
  // Input B:  .A.B...C...D..E
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1},  {sec(3), 1},  {sec(4), 0},  {sec(7), 1},
                                 {sec(8), 0}, {sec(10), 0}, {sec(11), 1}, {sec(13), 0}, {sec(14), 1}};
  // Queue size 1 (too small).
  const std::vector<std::vector<Time>> expected1 = {{sec(4), sec(3)}, {sec(10), sec(11)}};
  const auto out1 = run2(input, 1);
  EXPECT_SETS(input, out1, expected1);
  // Queue size 2 (just enough).
  const std::vector<std::vector<Time>> expected2 = {
      {sec(0), sec(1)}, {sec(4), sec(3)}, {sec(8), sec(7)}, {sec(10), sec(11)}};
  const auto out2 = run2(input, 2);
  EXPECT_SETS(input, out2, expected2);
}

TEST(ApproxTimeSync, LongQueue) {
  // Queue size 5
  // Time:     012345678901234
  // Input A:  abcdefghiklmnp.
  // Input B:  ...j......o....
  std::vector<In> input;
  for (int s = 0; s <= 8; ++s) input.push_back({sec(s), 0});
  input.push_back({sec(3), 1});  // j
  for (int s = 9; s <= 12; ++s) input.push_back({sec(s), 0});
  input.push_back({sec(10), 1});  // o
  input.push_back({sec(13), 0});
  const std::vector<std::vector<Time>> expected = {{sec(10), sec(10)}};
  const auto out = run2(input, 5);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, DoublePublish) {
  // Input A:  a..b
  // Input B:  .A.B
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1}, {sec(3), 1}, {sec(3), 0}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(1)}, {sec(3), sec(3)}};
  const auto out = run2(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, FourTopics) {
  // Time:     012345678901234
  // Input A:  a....e..i.m..n.
  // Input B:  .b....g..j....o
  // Input C:  ..c...h...k....
  // Input D:  ...d.f.....l...
  const std::vector<In> input = {{sec(0), 0},  {sec(1), 1},  {sec(2), 2},  {sec(3), 3},  {sec(5), 0},
                                 {sec(5), 3},  {sec(6), 1},  {sec(6), 2},  {sec(8), 0},  {sec(9), 1},
                                 {sec(10), 2}, {sec(11), 3}, {sec(10), 0}, {sec(13), 0}, {sec(14), 1}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(1), sec(2), sec(3)},
                                                   {sec(5), sec(6), sec(6), sec(5)},
                                                   {sec(10), sec(9), sec(10), sec(11)}};
  const auto out = run4(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, EarlyPublish) {
  // Time:     012345678901234
  // Input A:  a......e
  // Input B:  .b......
  // Input C:  ..c.....
  // Input D:  ...d....
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1}, {sec(2), 2}, {sec(3), 3}, {sec(7), 0}};
  const std::vector<std::vector<Time>> expected = {{sec(0), sec(1), sec(2), sec(3)}};
  const auto out = run4(input, 10);
  EXPECT_SETS(input, out, expected);
}

TEST(ApproxTimeSync, RateBound) {
  // Input A:  a..b..c.
  // Input B:  .A..B..C
  const std::vector<In> input = {{sec(0), 0}, {sec(1), 1}, {sec(3), 0},
                                 {sec(4), 1}, {sec(6), 0}, {sec(7), 1}};
  // Rate bound A: 1.5 s — not enough to prove (c, C) before a later A could arrive.
  std::vector<std::vector<Time>> expected = {{sec(0), sec(1)}, {sec(3), sec(4)}};
  const auto out1 = run2(input, 10, {Duration::fromSeconds(1.5), Duration{0}});
  EXPECT_SETS(input, out1, expected);
  // Rate bound A: 2 s — the next A is at >= 8 s, so (c, C) is provably optimal at once.
  expected.push_back({sec(6), sec(7)});
  const auto out2 = run2(input, 10, {Duration::fromSeconds(2.0), Duration{0}});
  EXPECT_SETS(input, out2, expected);
}

TEST(ApproxTimeSync, MaxIntervalRejectsWideSets) {
  // The paper's slop: with max_interval 0.1 s, a (0.0, 0.25) pair is never published; the
  // closer (1.0, 1.05) pair is.
  ApproximateTimeParams params;
  params.max_interval = Duration::fromSeconds(0.1);
  ApproximateTimeSynchronizer<Msg, Msg> sync(params);
  std::vector<std::vector<Time>> out;
  sync.registerCallback([&](const MsgPtr& p, const MsgPtr& q) {
    out.push_back({p->header.stamp, q->header.stamp});
  });
  sync.add<0>(msgAt(sec(0.0)));
  sync.add<1>(msgAt(sec(0.25)));
  sync.add<0>(msgAt(sec(1.0)));
  sync.add<1>(msgAt(sec(1.05)));
  sync.add<0>(msgAt(sec(2.0)));
  sync.add<1>(msgAt(sec(2.05)));
  const std::vector<std::vector<Time>> expected = {{sec(1.0), sec(1.05)}};
  EXPECT_EQ(out, expected) << "output: " << show(out);
}

TEST(ApproxTimeSync, RejectsBadParameters) {
  ApproximateTimeParams params;
  params.queue_size = 0;
  EXPECT_THROW(ApproximateTimePolicy(2, params), std::invalid_argument);
  params.queue_size = 3;
  params.age_penalty = -0.5;
  EXPECT_THROW(ApproximateTimePolicy(2, params), std::invalid_argument);
  params.age_penalty = 0.1;
  params.inter_message_lower_bounds = {Duration{0}};
  EXPECT_THROW(ApproximateTimePolicy(2, params), std::invalid_argument);
  EXPECT_THROW(ApproximateTimePolicy(1, ApproximateTimeParams{}), std::invalid_argument);
}

TEST(ApproxTimeSync, WarnsOnceAboutOutOfOrderTopic) {
  ApproximateTimePolicy policy(2, ApproximateTimeParams{});
  policy.add(0, {sec(2), std::make_shared<int>(0)});
  policy.add(0, {sec(1), std::make_shared<int>(1)});
  EXPECT_TRUE(policy.warnedAboutIncorrectBound(0));
  EXPECT_FALSE(policy.warnedAboutIncorrectBound(1));
}

// ---------------------------------------------------------------------------------------------
// Property test. The reference is the specification, computed offline over all messages: after
// the last published set S (indices s_i, initially -1), the next set T is, among the sets with
// T_i > s_i on every topic (messages used once, sets do not cross) and T_i == s_i + 1 on at least
// one topic (contiguous), the one of minimal penalised size (1 + p) * max(T) - min(T). Sets of
// equal size are common with 3+ topics (the middle topics can move inside the window); the
// policy keeps the first one its sweep meets, i.e. the one that starts earliest and, for the
// same start, takes every topic's earliest message: the lexicographically smallest. Sets are
// produced until no contiguous set exists. The online policy must publish exactly these sets
// once the input is followed by one far-future "flush" message per topic (which lets it prove
// the last real sets optimal), whatever the interleaving of the topics' deliveries.

struct Reference {
  std::vector<std::vector<std::int64_t>> stamps;  // [topic][k], increasing [ns]
  double age_penalty = 0.0;

  //! The next set after `s` (indices per topic); empty when no contiguous set exists.
  std::vector<int> next(const std::vector<int>& s) const {
    const std::size_t n = stamps.size();
    std::vector<int> best;
    long double best_cost = 0.0L;
    std::int64_t best_start = 0;
    std::vector<int> t(n), lo(n), hi(n);
    for (std::size_t i = 0; i < n; ++i) {
      lo[i] = s[i] + 1;
      hi[i] = static_cast<int>(stamps[i].size());
      if (lo[i] >= hi[i]) return {};
      t[i] = lo[i];
    }
    // Every combination of later messages (the inputs are small).
    for (;;) {
      bool contiguous = false;
      std::int64_t mx = std::numeric_limits<std::int64_t>::min();
      std::int64_t mn = std::numeric_limits<std::int64_t>::max();
      for (std::size_t i = 0; i < n; ++i) {
        contiguous = contiguous || t[i] == s[i] + 1;
        mx = std::max(mx, stamps[i][t[i]]);
        mn = std::min(mn, stamps[i][t[i]]);
      }
      if (contiguous) {
        const long double cost = (1.0L + age_penalty) * mx - mn;
        const bool better = best.empty() || cost < best_cost ||
                            (cost == best_cost && (mn < best_start || (mn == best_start && t < best)));
        if (better) {
          best = t;
          best_cost = cost;
          best_start = mn;
        }
      }
      // Next combination (odometer order).
      std::size_t k = 0;
      while (k < n && ++t[k] == hi[k]) {
        t[k] = lo[k];
        ++k;
      }
      if (k == n) break;
    }
    return best;
  }

  std::vector<std::vector<std::int64_t>> allSets() const {
    std::vector<std::vector<std::int64_t>> out;
    std::vector<int> s(stamps.size(), -1);
    for (;;) {
      const auto next_set = next(s);
      if (next_set.empty()) break;
      std::vector<std::int64_t> set;
      for (std::size_t i = 0; i < stamps.size(); ++i) set.push_back(stamps[i][next_set[i]]);
      out.push_back(set);
      s = next_set;
    }
    return out;
  }
};

std::vector<std::vector<std::int64_t>> runPolicy(
    const std::vector<std::vector<std::int64_t>>& stamps,
    const std::vector<std::pair<std::size_t, std::size_t>>& order, double age_penalty,
    std::vector<Duration> lower_bounds) {
  ApproximateTimeParams params;
  params.queue_size = 1000;  // never overflows: the specification assumes no drops
  params.age_penalty = age_penalty;
  params.inter_message_lower_bounds = std::move(lower_bounds);
  ApproximateTimePolicy policy(stamps.size(), params);
  std::vector<std::vector<std::int64_t>> out;
  policy.registerCallback([&](const ApproximateTimePolicy::Set& set) {
    std::vector<std::int64_t> s;
    for (const auto& e : set) s.push_back(e.stamp.ns);
    out.push_back(s);
  });
  for (const auto& [topic, k] : order) {
    policy.add(topic, {Time{stamps[topic][k]}, std::make_shared<int>(0)});
  }
  return out;
}

std::string showNs(const std::vector<std::vector<std::int64_t>>& sets) {
  std::ostringstream ss;
  for (const auto& s : sets) {
    ss << "(";
    for (std::size_t i = 0; i < s.size(); ++i) ss << (i ? ", " : "") << s[i];
    ss << ") ";
  }
  return ss.str();
}

TEST(ApproxTimeSyncProperty, MatchesBruteForceReferenceForAnyArrivalOrder) {
  Rng rng = makeRng(20240607, "test.approximate_time");
  std::size_t total_sets = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t topics = 2 + trial % 3;  // 2, 3 and 4 topics
    const double age_penalty = (trial % 2 == 0) ? 0.0 : 0.1;
    // Half the trials on a coarse 10 ms grid, where equal stamps and equal set sizes are common;
    // half on a 1 ns grid, where they are not.
    const bool coarse = trial % 4 >= 2;
    const std::int64_t unit = coarse ? 10'000'000 : 1;  // [ns]
    std::uniform_int_distribution<int> count(2, topics == 4 ? 4 : 6);
    std::uniform_int_distribution<std::int64_t> gap(coarse ? 1 : 1'000'000, coarse ? 10 : 100'000'000);
    std::vector<std::vector<std::int64_t>> stamps(topics);
    std::vector<Duration> bounds(topics);
    std::int64_t last = 0;
    for (std::size_t i = 0; i < topics; ++i) {
      std::int64_t t = std::uniform_int_distribution<std::int64_t>(0, coarse ? 5 : 50'000'000)(rng);
      std::int64_t min_gap = std::numeric_limits<std::int64_t>::max();
      const int n = count(rng);
      for (int k = 0; k < n; ++k) {
        stamps[i].push_back(t * unit);
        const std::int64_t g = gap(rng);
        if (k + 1 < n) min_gap = std::min(min_gap, g);
        t += g;
      }
      bounds[i] = Duration{n > 1 ? min_gap * unit : 0};
      last = std::max(last, stamps[i].back());
    }
    // One flush message per topic, far in the future and at distinct stamps.
    for (std::size_t i = 0; i < topics; ++i)
      stamps[i].push_back(last + 10'000'000'000LL + static_cast<std::int64_t>(i));

    auto expected = Reference{stamps, age_penalty}.allSets();
    const std::int64_t flush_start = last + 10'000'000'000LL;
    auto real_only = [&](std::vector<std::vector<std::int64_t>> sets) {
      sets.erase(std::remove_if(sets.begin(), sets.end(),
                                [&](const std::vector<std::int64_t>& s) {
                                  return std::any_of(s.begin(), s.end(),
                                                     [&](std::int64_t t) { return t >= flush_start; });
                                }),
                 sets.end());
      return sets;
    };
    expected = real_only(expected);

    // Two random arrival orders that keep each topic in stamp order.
    for (int shuffle = 0; shuffle < 2; ++shuffle) {
      std::vector<std::size_t> slots;
      for (std::size_t i = 0; i < topics; ++i) slots.insert(slots.end(), stamps[i].size(), i);
      std::shuffle(slots.begin(), slots.end(), rng);
      std::vector<std::pair<std::size_t, std::size_t>> order;
      std::vector<std::size_t> next(topics, 0);
      for (std::size_t topic : slots) order.push_back({topic, next[topic]++});

      const auto got = real_only(runPolicy(stamps, order, age_penalty, {}));
      ASSERT_EQ(got, expected) << "trial " << trial << ", age penalty " << age_penalty
                               << "\ninput stamps per topic: " << showNs(stamps)
                               << "\noutput:   " << showNs(got) << "\nexpected: " << showNs(expected);
      // True rate bounds may only make sets come out earlier, never change them.
      const auto bounded = real_only(runPolicy(stamps, order, age_penalty, bounds));
      ASSERT_EQ(bounded, expected) << "with lower bounds, trial " << trial;
    }
    total_sets += expected.size();
  }
  EXPECT_GT(total_sets, 300U);  // the trials really exercised the policy
}

}  // namespace
}  // namespace ob::perception
