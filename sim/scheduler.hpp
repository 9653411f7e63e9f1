#pragma once
// When each sensor samples, on the sim clock: nominal slots at the sensor's rate (with a random
// phase, so sensors do not all fire at t = 0), Gaussian jitter on each capture stamp (clipped to
// ±0.4 period, so stamps stay ordered, and never before the clock's start), a fixed latency to delivery, and
// random drops. All of it drawn from one seeded stream per sensor; no threads.

#include <cstdint>

#include "common/random.hpp"
#include "msgs/time.hpp"
#include "sim/sensor_config.hpp"

namespace ob::sim {

class SensorClock {
 public:
  struct Capture {
    msgs::Time stamp;     // when the sensor samples: the message's header stamp
    msgs::Time delivery;  // stamp + latency: when the message reaches its consumer
    bool dropped = false;
    std::uint64_t sequence = 0;  // 0, 1, 2... over all slots, dropped ones included
  };

  SensorClock(const SensorTiming& timing, Rng rng, msgs::Time start);

  //! The next capture (not yet consumed).
  const Capture& next() const { return next_; }
  //! Consumes next() and draws the one after it.
  void advance();
  msgs::Duration period() const { return period_; }

 private:
  void draw();

  SensorTiming timing_;
  Rng rng_;
  msgs::Time start_;  // no capture is stamped before it
  msgs::Time first_slot_;
  msgs::Duration period_;
  std::uint64_t slot_ = 0;
  Capture next_;
};

}  // namespace ob::sim
