#include "pipeline/perception/approximate_time.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>

namespace ob::perception {

ApproximateTimePolicy::ApproximateTimePolicy(std::size_t topics, const ApproximateTimeParams& params)
    : queue_size_(params.queue_size),
      max_interval_(msgs::Duration::max()),
      age_penalty_(0.1),
      inter_message_lower_bounds_(topics, msgs::Duration{0}),
      deques_(topics),
      past_(topics),
      candidate_(topics),
      has_dropped_messages_(topics, false),
      warned_about_incorrect_bound_(topics, false),
      overflow_drops_(topics, 0) {
  if (topics < 2) throw std::invalid_argument("ApproximateTime: needs at least 2 topics");
  // message_filters asserts this: with queue_size 0 no set could ever be formed.
  if (queue_size_ == 0) throw std::invalid_argument("ApproximateTime: queue_size must be > 0");
  setAgePenalty(params.age_penalty);
  setMaxIntervalDuration(params.max_interval);
  if (!params.inter_message_lower_bounds.empty()) {
    if (params.inter_message_lower_bounds.size() != topics)
      throw std::invalid_argument("ApproximateTime: one inter-message lower bound per topic");
    for (std::size_t i = 0; i < topics; ++i)
      setInterMessageLowerBound(i, params.inter_message_lower_bounds[i]);
  }
}

void ApproximateTimePolicy::setAgePenalty(double age_penalty) {
  // Correctness only needs > -1; a negative penalty is almost surely a mistake (message_filters).
  if (!(age_penalty >= 0.0)) throw std::invalid_argument("ApproximateTime: age_penalty must be >= 0");
  age_penalty_ = age_penalty;
}

void ApproximateTimePolicy::setMaxIntervalDuration(msgs::Duration max_interval) {
  if (max_interval < msgs::Duration{0})
    throw std::invalid_argument("ApproximateTime: max_interval must be >= 0");
  max_interval_ = max_interval;
}

void ApproximateTimePolicy::setInterMessageLowerBound(std::size_t topic, msgs::Duration lower_bound) {
  if (lower_bound < msgs::Duration{0})
    throw std::invalid_argument("ApproximateTime: inter-message lower bound must be >= 0");
  inter_message_lower_bounds_.at(topic) = lower_bound;
}

msgs::Duration ApproximateTimePolicy::penalised(msgs::Duration d) const {
  const long double scaled = static_cast<long double>(d.ns) * static_cast<long double>(1.0 + age_penalty_);
  return msgs::Duration{static_cast<std::int64_t>(scaled)};
}

void ApproximateTimePolicy::checkInterMessageBound(std::size_t i) {
  if (warned_about_incorrect_bound_[i]) return;
  const auto& deque = deques_[i];
  const auto& past = past_[i];
  const msgs::Time msg_time = deque.back().stamp;
  msgs::Time previous_msg_time;
  if (deque.size() == 1) {
    // The previous message was published (or never received): nothing to check against.
    if (past.empty()) return;
    previous_msg_time = past.back().stamp;
  } else {
    previous_msg_time = deque[deque.size() - 2].stamp;
  }
  if (msg_time < previous_msg_time) {
    spdlog::warn("ApproximateTime: messages of topic {} arrived out of order (printed once)", i);
    warned_about_incorrect_bound_[i] = true;
  } else if (msg_time - previous_msg_time < inter_message_lower_bounds_[i]) {
    spdlog::warn(
        "ApproximateTime: messages of topic {} arrived closer ({} ns) than the lower bound you "
        "provided ({} ns) (printed once)",
        i, (msg_time - previous_msg_time).ns, inter_message_lower_bounds_[i].ns);
    warned_about_incorrect_bound_[i] = true;
  }
}

void ApproximateTimePolicy::add(std::size_t i, SyncEntry entry) {
  if (i >= topics()) throw std::out_of_range("ApproximateTime: topic index " + std::to_string(i));
  auto& deque = deques_[i];
  deque.push_back(std::move(entry));
  if (deque.size() == 1) {
    // This topic was empty before.
    ++num_non_empty_deques_;
    if (num_non_empty_deques_ == topics()) process();
  } else {
    checkInterMessageBound(i);
  }
  // Too many messages of this topic? (During process() above the deque may hold queue_size + 1.)
  if (deque.size() + past_[i].size() > queue_size_) {
    // Cancel the ongoing candidate search, if any; num_non_empty_deques_ is recomputed.
    num_non_empty_deques_ = 0;
    recoverAll();
    // Drop the oldest message of the offending topic.
    deque.pop_front();
    has_dropped_messages_[i] = true;
    ++overflow_drops_[i];
    if (pivot_ != kNoPivot) {
      // The candidate is no longer valid. There may still be enough messages for a new one.
      candidate_.assign(topics(), SyncEntry{});
      pivot_ = kNoPivot;
      process();
    }
  }
}

void ApproximateTimePolicy::dequeDeleteFront(std::size_t i) {
  deques_[i].pop_front();
  if (deques_[i].empty()) --num_non_empty_deques_;
}

void ApproximateTimePolicy::dequeMoveFrontToPast(std::size_t i) {
  past_[i].push_back(deques_[i].front());
  dequeDeleteFront(i);
}

void ApproximateTimePolicy::makeCandidate() {
  for (std::size_t i = 0; i < topics(); ++i) candidate_[i] = deques_[i].front();
  // Every past message is now older than a better candidate: forget them.
  for (auto& p : past_) p.clear();
}

void ApproximateTimePolicy::recover(std::size_t i, std::size_t num_messages) {
  auto& past = past_[i];
  auto& deque = deques_[i];
  for (; num_messages > 0; --num_messages) {
    deque.push_front(past.back());
    past.pop_back();
  }
  if (!deque.empty()) ++num_non_empty_deques_;
}

void ApproximateTimePolicy::recoverAll() {
  for (std::size_t i = 0; i < topics(); ++i) recover(i, past_[i].size());
}

void ApproximateTimePolicy::recoverAndDeleteAll() {
  for (std::size_t i = 0; i < topics(); ++i) {
    auto& past = past_[i];
    auto& deque = deques_[i];
    while (!past.empty()) {
      deque.push_front(past.back());
      past.pop_back();
    }
    // The front is now this topic's message of the published candidate.
    deque.pop_front();
    if (!deque.empty()) ++num_non_empty_deques_;
  }
}

void ApproximateTimePolicy::publishCandidate() {
  const Set published = candidate_;
  candidate_.assign(topics(), SyncEntry{});
  pivot_ = kNoPivot;
  // Recover the hidden messages and delete the published ones; recount the non-empty deques.
  num_non_empty_deques_ = 0;
  recoverAndDeleteAll();
  ++published_;
  // The callback runs once the queues are consistent again. It must not call add() (in
  // message_filters the policy's mutex is held at this point).
  if (callback_) callback_(published);
}

std::pair<std::size_t, msgs::Time> ApproximateTimePolicy::candidateBoundary(bool end) const {
  std::size_t index = 0;
  msgs::Time time = deques_[0].front().stamp;
  for (std::size_t i = 1; i < topics(); ++i) {
    const msgs::Time t = deques_[i].front().stamp;
    if ((t < time) != end) {
      time = t;
      index = i;
    }
  }
  return {index, time};
}

msgs::Time ApproximateTimePolicy::virtualTime(std::size_t i) const {
  if (deques_[i].empty()) {
    // An empty topic's next message cannot be earlier than its last one plus the lower bound,
    // nor (being after the pivot's arrival, messages arriving in order) earlier than the pivot.
    const msgs::Time lower_bound = past_[i].back().stamp + inter_message_lower_bounds_[i];
    return lower_bound > pivot_time_ ? lower_bound : pivot_time_;
  }
  return deques_[i].front().stamp;
}

std::pair<std::size_t, msgs::Time> ApproximateTimePolicy::virtualCandidateBoundary(bool end) const {
  std::size_t index = 0;
  msgs::Time time = virtualTime(0);
  for (std::size_t i = 1; i < topics(); ++i) {
    const msgs::Time t = virtualTime(i);
    if ((t < time) != end) {
      time = t;
      index = i;
    }
  }
  return {index, time};
}

void ApproximateTimePolicy::process() {
  while (num_non_empty_deques_ == topics()) {
    const auto [end_index, end_time] = candidateBoundary(true);
    const auto [start_index, start_time] = candidateBoundary(false);
    for (std::size_t i = 0; i < topics(); ++i) {
      // No dropped message could have been better than the ones we have, so these topics may
      // become the pivot again.
      if (i != end_index) has_dropped_messages_[i] = false;
    }
    if (pivot_ == kNoPivot) {
      // No candidate yet; past_ is empty.
      if (end_time - start_time > max_interval_) {
        // Too wide to ever be a valid set: move on.
        dequeDeleteFront(start_index);
        continue;
      }
      if (has_dropped_messages_[end_index]) {
        // The topic that would become the pivot dropped messages: not a good pivot.
        dequeDeleteFront(start_index);
        continue;
      }
      makeCandidate();
      candidate_start_ = start_time;
      candidate_end_ = end_time;
      pivot_ = end_index;
      pivot_time_ = end_time;
      dequeMoveFrontToPast(start_index);
    } else {
      // Is the set of current heads better than the candidate?
      if (penalised(end_time - candidate_end_) >= start_time - candidate_start_) {
        dequeMoveFrontToPast(start_index);
      } else {
        makeCandidate();
        candidate_start_ = start_time;
        candidate_end_ = end_time;
        dequeMoveFrontToPast(start_index);
        // Same pivot and pivot time.
      }
    }
    // We have a candidate and a pivot.
    const msgs::Duration age_check = penalised(end_time - candidate_end_);
    if (start_index == pivot_) {
      // Every candidate for this pivot was looked at: the best one is published.
      publishCandidate();
    } else if (age_check >= pivot_time_ - candidate_start_) {
      // Provably optimal already: any later candidate contains [pivot_time_, end_time], which is
      // too big. (The virtual search below would find this too; this is cheaper.)
      publishCandidate();
    } else if (num_non_empty_deques_ < topics()) {
      // Before waiting for more messages, use the rate bounds to try to prove optimality.
      std::vector<std::size_t> num_virtual_moves(topics(), 0);
      for (;;) {
        const auto [v_end_index, v_end_time] = virtualCandidateBoundary(true);
        const auto [v_start_index, v_start_time] = virtualCandidateBoundary(false);
        (void)v_end_index;
        if (penalised(v_end_time - candidate_end_) >= pivot_time_ - candidate_start_) {
          // Proven optimal (publishing also undoes the virtual moves).
          publishCandidate();
          break;
        }
        if (penalised(v_end_time - candidate_end_) < v_start_time - candidate_start_) {
          // An optimistic future candidate would be better: undo the virtual moves and wait.
          num_non_empty_deques_ = 0;
          for (std::size_t i = 0; i < topics(); ++i) recover(i, num_virtual_moves[i]);
          break;
        }
        // v_start_index cannot be the pivot here (then v_start_time == pivot_time_ and one of the
        // tests above holds), so its deque is non-empty and the loop terminates.
        dequeMoveFrontToPast(v_start_index);
        ++num_virtual_moves[v_start_index];
      }
    }
  }
}

}  // namespace ob::perception
