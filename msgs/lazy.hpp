#pragma once
// A message whose header is known when it is published and whose body is made the first time a
// subscriber reads it. The simulator publishes its LiDAR scans this way: a costmap with
// observation_persistence 0 reads only the newest scan at each update (5 of the LMS111's 25 a
// second), so the scans it drops unread are never ray-cast. Each scan draws its noise from a
// stream of its own (sim/simulator.hpp), so when, or whether, a scan is made changes nothing
// in it or in any other.
//
//   msgs::Lazy<msgs::LaserScan> scan(header, [=] { return lidar.scan(pose, stamp, rng); });
//   scan.header.stamp;   // known now, nothing cast
//   scan.get().ranges;   // cast here, once; every copy of `scan` shares the result
//
// Copies share one body (as ROS shares a message's ConstSharedPtr between subscribers).
// Single-threaded, like the rest of the pipeline.

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "msgs/time.hpp"

namespace ob::msgs {

template <class Message>
class Lazy {
 public:
  //! A message that is already made (a recorded scan, a test's message).
  Lazy(Message message)  // NOLINT(google-explicit-constructor): a made message is a Lazy one
      : header(message.header), body_(std::make_shared<Body>()) {
    body_->message = std::move(message);
  }
  //! A message made by `make()` on the first get(); `make()` must return a message with this
  //! header.
  Lazy(Header header_, std::function<Message()> make)
      : header(std::move(header_)), body_(std::make_shared<Body>()) {
    body_->make = std::move(make);
  }

  //! The message, made now if no copy has been read yet.
  const Message& get() const {
    if (!body_->message) {
      if (!body_->make) throw std::logic_error("msgs::Lazy: no message and nothing to make it");
      body_->message = body_->make();
      body_->make = nullptr;  // frees what it captured
      if (body_->message->header.stamp != header.stamp)
        throw std::logic_error("msgs::Lazy: the message made has another stamp than its header");
    }
    return *body_->message;
  }
  //! True once the message exists (made, or made from the start).
  bool made() const { return body_->message.has_value(); }

  Header header;  // the message's header: known without making it

 private:
  struct Body {
    std::optional<Message> message;
    std::function<Message()> make;
  };
  std::shared_ptr<Body> body_;
};

}  // namespace ob::msgs
