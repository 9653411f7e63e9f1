#include "sim/scheduler.hpp"

#include <algorithm>
#include <cmath>

namespace ob::sim {

SensorClock::SensorClock(const SensorTiming& timing, Rng rng, msgs::Time start)
    : timing_(timing),
      rng_(std::move(rng)),
      start_(start),
      period_(msgs::Duration::fromSeconds(1.0 / timing.rate)) {
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  first_slot_ = start + period_ * phase(rng_);
  draw();
}

void SensorClock::draw() {
  const msgs::Time nominal = first_slot_ + msgs::Duration{period_.ns * static_cast<std::int64_t>(slot_)};
  double jitter = 0.0;
  if (timing_.jitter > 0) {
    std::normal_distribution<double> n(0.0, timing_.jitter);
    jitter = std::clamp(n(rng_), -0.4 * period_.seconds(), 0.4 * period_.seconds());
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  next_.dropped = timing_.drop_probability > 0 && u(rng_) < timing_.drop_probability;
  // A slot drawn early in the first period can jitter to before the clock started; nothing is
  // sampled before `start`. Later slots are at least 0.6 period past it, so only slot 0 moves.
  next_.stamp = std::max(start_, nominal + msgs::Duration::fromSeconds(jitter));
  next_.delivery = next_.stamp + msgs::Duration::fromSeconds(timing_.latency);
  next_.sequence = slot_;
}

void SensorClock::advance() {
  ++slot_;
  draw();
}

}  // namespace ob::sim
