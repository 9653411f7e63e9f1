#pragma once
// The external segmenter protocol, version 1 (docs/segmenter-protocol.md is the specification):
// messages over the child's stdin/stdout, each a 12-byte header (magic "OBSG", u16 version, u16
// type, u32 payload length, little-endian) and its payload. HELLO and READY carry a small JSON
// object; FRAME and RESULT are binary. This file encodes and decodes payloads; the process and
// its deadlines are external_segmenter.hpp's.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "msgs/image.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception::protocol {

inline constexpr char kMagic[4] = {'O', 'B', 'S', 'G'};
inline constexpr std::uint16_t kVersion = 1;
inline constexpr std::size_t kHeaderBytes = 12;
//! Largest payload the harness reads [bytes]: a 4096x4096 class image is 16 MiB; anything above
//! this is taken for garbage rather than allocated.
inline constexpr std::uint32_t kMaxPayloadBytes = 256u << 20;
//! Largest width or height a RESULT may declare [px].
inline constexpr std::uint32_t kMaxImageSide = 16384;
//! Largest READY / ERROR payload [bytes].
inline constexpr std::uint32_t kMaxTextBytes = 1u << 20;

enum class MessageType : std::uint16_t {
  kHello = 1,            // harness -> child, JSON
  kReady = 2,            // child -> harness, JSON
  kFrame = 3,            // harness -> child, binary
  kResultClasses = 4,    // child -> harness: a per-pixel class image
  kResultInstances = 5,  // child -> harness: instance masks with scores
  kError = 6,            // child -> harness: UTF-8 text, the child gives up
  kBye = 7,              // harness -> child, empty: exit 0
};
//! "HELLO", "READY", ... or "type 42".
std::string messageTypeName(std::uint16_t type);

//! A malformed message; the text says what was expected.
class ProtocolError : public std::runtime_error {
 public:
  explicit ProtocolError(const std::string& message) : std::runtime_error(message) {}
};

struct MessageHeader {
  std::uint16_t version = kVersion;
  std::uint16_t type = 0;
  std::uint32_t length = 0;  // [bytes] of the payload
};
void encodeHeader(const MessageHeader& h, std::uint8_t out[kHeaderBytes]);
//! ProtocolError for a wrong magic, version or a length above kMaxPayloadBytes.
MessageHeader decodeHeader(const std::uint8_t in[kHeaderBytes]);

//! What the harness says in HELLO.
struct Hello {
  std::uint32_t width = 0, height = 0;    // [px]
  bool depth = false;                     // FRAMEs carry 32FC1 depth [m] (NaN = no return)
  double fx = 0, fy = 0, cx = 0, cy = 0;  // [px] of the RGB camera; all 0 when unknown
  std::uint64_t seed = 0;
};
std::string encodeHello(const Hello& hello);

//! What the child says in READY.
struct Ready {
  std::uint16_t protocol = 0;
  std::string name;
  std::string reply;  // "classes" or "instances"
  //! The child's class names and the harness class each maps to, sorted by name.
  std::vector<std::pair<std::string, std::string>> classes;
};
//! ProtocolError when the JSON is not an object with protocol, name, reply ("classes" |
//! "instances") and classes (an object of name -> "obstacle" | "traversable" | "background").
Ready decodeReady(const std::string& json);

//! FRAME's payload: seq, stamp, size, then the RGB (rgb8, tightly packed; bgr8 is swapped) and
//! the depth when given (32FC1 [m]; 16UC1 [mm] converted, 0 -> NaN), appended to `out` (cleared).
void encodeFrame(std::uint64_t seq, const msgs::Image& rgb, const msgs::Image* depth,
                 std::vector<std::uint8_t>& out);

//! A decoded RESULT: sequence number, size, and either form.
struct Result {
  std::uint64_t seq = 0;
  std::uint32_t width = 0, height = 0;
  msgs::Image classes;              // kResultClasses: 8UC1 SegClass values
  std::vector<Instance> instances;  // kResultInstances
};
//! ProtocolError for a payload whose length does not match its content, a class value above 2,
//! an instance whose ROI leaves the image or whose score is not in [0, 1].
Result decodeResult(MessageType type, const std::vector<std::uint8_t>& payload);

//! Encoders of the child's side, for tests and in-process peers.
std::vector<std::uint8_t> encodeClassesResult(std::uint64_t seq, const msgs::Image& classes);
std::vector<std::uint8_t> encodeInstancesResult(std::uint64_t seq, std::uint32_t width, std::uint32_t height,
                                                const std::vector<Instance>& instances);

}  // namespace ob::perception::protocol
