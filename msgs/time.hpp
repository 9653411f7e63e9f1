#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace ob::msgs {

//! A span of time [ns], signed. Mirrors rclcpp::Duration: integer nanoseconds, so arithmetic on
//! stamps is exact and deterministic.
struct Duration {
  std::int64_t ns = 0;

  static constexpr Duration fromSeconds(double s) {
    return Duration{static_cast<std::int64_t>(std::llround(s * 1e9))};
  }
  static constexpr Duration fromNanoseconds(std::int64_t n) { return Duration{n}; }
  static constexpr Duration max() { return Duration{INT64_MAX}; }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }

  friend constexpr Duration operator+(Duration a, Duration b) { return {a.ns + b.ns}; }
  friend constexpr Duration operator-(Duration a, Duration b) { return {a.ns - b.ns}; }
  friend constexpr Duration operator-(Duration a) { return {-a.ns}; }
  friend constexpr Duration operator*(Duration a, double k) {
    return {static_cast<std::int64_t>(std::llround(static_cast<double>(a.ns) * k))};
  }
  friend constexpr bool operator==(Duration a, Duration b) { return a.ns == b.ns; }
  friend constexpr bool operator!=(Duration a, Duration b) { return a.ns != b.ns; }
  friend constexpr bool operator<(Duration a, Duration b) { return a.ns < b.ns; }
  friend constexpr bool operator<=(Duration a, Duration b) { return a.ns <= b.ns; }
  friend constexpr bool operator>(Duration a, Duration b) { return a.ns > b.ns; }
  friend constexpr bool operator>=(Duration a, Duration b) { return a.ns >= b.ns; }
};

//! A point in time on the sim (or robot) clock [ns since the clock's epoch]. Mirrors
//! builtin_interfaces/Time as rclcpp::Time uses it.
struct Time {
  std::int64_t ns = 0;

  static constexpr Time fromSeconds(double s) {
    return Time{static_cast<std::int64_t>(std::llround(s * 1e9))};
  }
  static constexpr Time fromNanoseconds(std::int64_t n) { return Time{n}; }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }

  friend constexpr Time operator+(Time t, Duration d) { return {t.ns + d.ns}; }
  friend constexpr Time operator-(Time t, Duration d) { return {t.ns - d.ns}; }
  friend constexpr Duration operator-(Time a, Time b) { return {a.ns - b.ns}; }
  friend constexpr bool operator==(Time a, Time b) { return a.ns == b.ns; }
  friend constexpr bool operator!=(Time a, Time b) { return a.ns != b.ns; }
  friend constexpr bool operator<(Time a, Time b) { return a.ns < b.ns; }
  friend constexpr bool operator<=(Time a, Time b) { return a.ns <= b.ns; }
  friend constexpr bool operator>(Time a, Time b) { return a.ns > b.ns; }
  friend constexpr bool operator>=(Time a, Time b) { return a.ns >= b.ns; }
};

//! std_msgs/Header: when and in which frame a message's data is expressed.
struct Header {
  Time stamp;
  std::string frame_id;
};

}  // namespace ob::msgs
