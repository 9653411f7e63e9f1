#include "pipeline/perception/segmenter_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/json_text.hpp"

namespace ob::perception::protocol {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the protocol is little-endian and this code copies pixels as they lie in memory");

constexpr std::size_t kFrameFixed = 32;      // seq, stamp, width, height, rgb_len, depth_len
constexpr std::size_t kResultFixed = 16;     // seq, width, height
constexpr std::size_t kInstancesFixed = 20;  // seq, width, height, count
constexpr std::size_t kInstanceRecord = 28;  // seg_class, 3 reserved, class_id, score, x, y, w, h

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &v, sizeof(T));
}
template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

std::string messageTypeName(std::uint16_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kHello:
      return "HELLO";
    case MessageType::kReady:
      return "READY";
    case MessageType::kFrame:
      return "FRAME";
    case MessageType::kResultClasses:
      return "RESULT_CLASSES";
    case MessageType::kResultInstances:
      return "RESULT_INSTANCES";
    case MessageType::kError:
      return "ERROR";
    case MessageType::kBye:
      return "BYE";
  }
  return "type " + std::to_string(type);
}

void encodeHeader(const MessageHeader& h, std::uint8_t out[kHeaderBytes]) {
  std::memcpy(out, kMagic, 4);
  std::memcpy(out + 4, &h.version, 2);
  std::memcpy(out + 6, &h.type, 2);
  std::memcpy(out + 8, &h.length, 4);
}

MessageHeader decodeHeader(const std::uint8_t in[kHeaderBytes]) {
  if (std::memcmp(in, kMagic, 4) != 0) {
    char hex[3 * 4 + 1];
    for (int i = 0; i < 4; ++i) std::snprintf(hex + 3 * i, 4, "%02x ", in[i]);
    hex[11] = '\0';
    throw ProtocolError("expected a message starting with the magic 'OBSG', got bytes " + std::string(hex));
  }
  MessageHeader h;
  h.version = get<std::uint16_t>(in + 4);
  h.type = get<std::uint16_t>(in + 6);
  h.length = get<std::uint32_t>(in + 8);
  if (h.version != kVersion)
    throw ProtocolError("expected protocol version " + std::to_string(kVersion) + ", got " +
                        std::to_string(h.version));
  if (h.length > kMaxPayloadBytes)
    throw ProtocolError("payload of " + std::to_string(h.length) + " bytes, expected at most " +
                        std::to_string(kMaxPayloadBytes));
  return h;
}

std::string encodeHello(const Hello& hello) {
  nlohmann::ordered_json j;
  j["protocol"] = kVersion;
  j["width"] = hello.width;
  j["height"] = hello.height;
  j["rgb_encoding"] = "rgb8";
  j["depth"] = hello.depth;
  j["depth_encoding"] = hello.depth ? "32FC1" : "";
  j["fx"] = hello.fx;
  j["fy"] = hello.fy;
  j["cx"] = hello.cx;
  j["cy"] = hello.cy;
  j["seed"] = hello.seed;
  j["classes"] = {"obstacle", "traversable", "background"};
  return dumpJson(j);
}

Ready decodeReady(const std::string& json) {
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw ProtocolError("READY: expected a JSON object");
  Ready r;
  if (!j.contains("protocol") || !j["protocol"].is_number_unsigned())
    throw ProtocolError("READY: expected \"protocol\": 1");
  r.protocol = j["protocol"].get<std::uint16_t>();
  if (r.protocol != kVersion)
    throw ProtocolError("READY: expected protocol " + std::to_string(kVersion) + ", got " +
                        std::to_string(r.protocol));
  if (!j.contains("name") || !j["name"].is_string())
    throw ProtocolError("READY: expected \"name\": a string");
  r.name = j["name"].get<std::string>();
  if (!j.contains("reply") || !j["reply"].is_string() ||
      (j["reply"] != "classes" && j["reply"] != "instances"))
    throw ProtocolError("READY: expected \"reply\": \"classes\" or \"instances\"");
  r.reply = j["reply"].get<std::string>();
  if (j.contains("classes")) {
    if (!j["classes"].is_object())
      throw ProtocolError(
          "READY: expected \"classes\": an object of name -> obstacle|traversable|background");
    for (const auto& [name, to] : j["classes"].items()) {
      if (!to.is_string() || (to != "obstacle" && to != "traversable" && to != "background"))
        throw ProtocolError("READY: classes." + name + ": expected obstacle, traversable or background");
      r.classes.emplace_back(name, to.get<std::string>());
    }
  }
  return r;
}

void encodeFrame(std::uint64_t seq, const msgs::Image& rgb, const msgs::Image* depth,
                 std::vector<std::uint8_t>& out) {
  const std::size_t n = static_cast<std::size_t>(rgb.width) * rgb.height;
  const std::uint32_t rgb_len = static_cast<std::uint32_t>(n * 3);
  const std::uint32_t depth_len = depth != nullptr ? static_cast<std::uint32_t>(n * 4) : 0;
  out.clear();
  out.reserve(kFrameFixed + rgb_len + depth_len);
  put<std::uint64_t>(out, seq);
  put<std::int64_t>(out, rgb.header.stamp.ns);
  put<std::uint32_t>(out, rgb.width);
  put<std::uint32_t>(out, rgb.height);
  put<std::uint32_t>(out, rgb_len);
  put<std::uint32_t>(out, depth_len);
  std::size_t at = out.size();
  out.resize(at + rgb_len + depth_len);
  const bool bgr = rgb.encoding == msgs::encodings::kBgr8;
  const std::size_t row_bytes = static_cast<std::size_t>(rgb.width) * 3;
  for (std::uint32_t v = 0; v < rgb.height; ++v) {
    const std::uint8_t* src = rgb.row<std::uint8_t>(v);
    std::uint8_t* dst = out.data() + at + v * row_bytes;
    if (!bgr) {
      std::memcpy(dst, src, row_bytes);
    } else {
      for (std::size_t i = 0; i < row_bytes; i += 3) {
        dst[i] = src[i + 2];
        dst[i + 1] = src[i + 1];
        dst[i + 2] = src[i];
      }
    }
  }
  if (depth == nullptr) return;
  at += rgb_len;
  const bool mm = depth->encoding == msgs::encodings::k16UC1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t v = 0; v < depth->height; ++v) {
    float* dst = reinterpret_cast<float*>(out.data() + at) + static_cast<std::size_t>(v) * depth->width;
    if (mm) {
      const std::uint16_t* src = depth->row<std::uint16_t>(v);
      for (std::uint32_t u = 0; u < depth->width; ++u)
        dst[u] = src[u] == 0 ? nan : static_cast<float>(src[u]) * 1e-3F;
    } else {
      std::memcpy(dst, depth->row<float>(v), static_cast<std::size_t>(depth->width) * 4);
    }
  }
}

Result decodeResult(MessageType type, const std::vector<std::uint8_t>& payload) {
  const std::string what = messageTypeName(static_cast<std::uint16_t>(type));
  const std::size_t fixed = type == MessageType::kResultClasses ? kResultFixed : kInstancesFixed;
  if (payload.size() < fixed)
    throw ProtocolError(what + ": expected at least " + std::to_string(fixed) + " bytes, got " +
                        std::to_string(payload.size()));
  Result r;
  const std::uint8_t* p = payload.data();
  r.seq = get<std::uint64_t>(p);
  r.width = get<std::uint32_t>(p + 8);
  r.height = get<std::uint32_t>(p + 12);
  // Sizes beyond any camera's are refused before they are used (and stay within int below).
  if (r.width > kMaxImageSide || r.height > kMaxImageSide)
    throw ProtocolError(what + ": expected an image of at most " + std::to_string(kMaxImageSide) +
                        " px a side, got " + std::to_string(r.width) + "x" + std::to_string(r.height));
  const std::uint64_t pixels = std::uint64_t{r.width} * r.height;
  if (type == MessageType::kResultClasses) {
    if (payload.size() != kResultFixed + pixels)
      throw ProtocolError(what + ": expected " + std::to_string(kResultFixed + pixels) + " bytes for " +
                          std::to_string(r.width) + "x" + std::to_string(r.height) + ", got " +
                          std::to_string(payload.size()));
    r.classes = msgs::Image::make(r.width, r.height, msgs::encodings::k8UC1);
    std::memcpy(r.classes.data.data(), p + kResultFixed, pixels);
    for (std::size_t i = 0; i < pixels; ++i)
      if (r.classes.data[i] > 2)
        throw ProtocolError(what + ": pixel " + std::to_string(i) + ": expected a class 0, 1 or 2, got " +
                            std::to_string(r.classes.data[i]));
    return r;
  }
  if (type != MessageType::kResultInstances) throw ProtocolError("expected a RESULT, got " + what);
  const std::uint32_t count = get<std::uint32_t>(p + 16);
  std::size_t at = kInstancesFixed;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string who = what + ": instance " + std::to_string(k);
    if (payload.size() - at < kInstanceRecord)
      throw ProtocolError(who + ": expected a 28-byte record, got the end");
    const std::uint8_t* q = p + at;
    Instance inst;
    if (q[0] > 2) throw ProtocolError(who + ": expected a class 0, 1 or 2, got " + std::to_string(q[0]));
    inst.seg_class = static_cast<msgs::SegClass>(q[0]);
    inst.class_id = get<std::int32_t>(q + 4);
    inst.confidence = get<float>(q + 8);
    const auto x = get<std::int32_t>(q + 12), y = get<std::int32_t>(q + 16);
    const auto w = get<std::uint32_t>(q + 20), h = get<std::uint32_t>(q + 24);
    if (!(inst.confidence >= 0.0F && inst.confidence <= 1.0F))
      throw ProtocolError(who + ": expected a score in [0, 1], got " + std::to_string(inst.confidence));
    if (x < 0 || y < 0 || std::uint64_t{static_cast<std::uint32_t>(x)} + w > r.width ||
        std::uint64_t{static_cast<std::uint32_t>(y)} + h > r.height)
      throw ProtocolError(who + ": mask ROI " + std::to_string(x) + "," + std::to_string(y) + " " +
                          std::to_string(w) + "x" + std::to_string(h) + " leaves the " +
                          std::to_string(r.width) + "x" + std::to_string(r.height) + " image");
    at += kInstanceRecord;
    const std::uint64_t mask_bytes = std::uint64_t{w} * h;
    if (payload.size() - at < mask_bytes)
      throw ProtocolError(who + ": expected " + std::to_string(mask_bytes) + " mask bytes, got " +
                          std::to_string(payload.size() - at));
    inst.mask_roi = {x, y, static_cast<int>(w), static_cast<int>(h)};
    inst.mask = msgs::Image::make(w, h, msgs::encodings::k8UC1);
    // The box is the mask's tight bounds (an empty mask keeps the ROI as its box).
    int x1 = static_cast<int>(w), y1 = static_cast<int>(h), x2 = -1, y2 = -1;
    for (std::uint32_t v = 0; v < h; ++v) {
      for (std::uint32_t u = 0; u < w; ++u) {
        const bool in = p[at + v * w + u] != 0;
        inst.mask.data[v * w + u] = in ? 255 : 0;
        if (!in) continue;
        x1 = std::min(x1, static_cast<int>(u));
        x2 = std::max(x2, static_cast<int>(u));
        y1 = std::min(y1, static_cast<int>(v));
        y2 = std::max(y2, static_cast<int>(v));
      }
    }
    if (x2 < 0) {
      inst.box = {static_cast<float>(x), static_cast<float>(y), static_cast<float>(x + static_cast<int>(w)),
                  static_cast<float>(y + static_cast<int>(h))};
    } else {
      inst.box = {static_cast<float>(x + x1), static_cast<float>(y + y1), static_cast<float>(x + x2 + 1),
                  static_cast<float>(y + y2 + 1)};
    }
    at += mask_bytes;
    if (inst.seg_class != msgs::SegClass::kBackground) r.instances.push_back(std::move(inst));
  }
  if (at != payload.size())
    throw ProtocolError(what + ": " + std::to_string(payload.size() - at) + " bytes after the last of " +
                        std::to_string(count) + " instances");
  return r;
}

std::vector<std::uint8_t> encodeClassesResult(std::uint64_t seq, const msgs::Image& classes) {
  std::vector<std::uint8_t> out;
  put<std::uint64_t>(out, seq);
  put<std::uint32_t>(out, classes.width);
  put<std::uint32_t>(out, classes.height);
  for (std::uint32_t v = 0; v < classes.height; ++v) {
    const std::uint8_t* row = classes.row<std::uint8_t>(v);
    out.insert(out.end(), row, row + classes.width);
  }
  return out;
}

std::vector<std::uint8_t> encodeInstancesResult(std::uint64_t seq, std::uint32_t width, std::uint32_t height,
                                                const std::vector<Instance>& instances) {
  std::vector<std::uint8_t> out;
  put<std::uint64_t>(out, seq);
  put<std::uint32_t>(out, width);
  put<std::uint32_t>(out, height);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(instances.size()));
  for (const Instance& inst : instances) {
    put<std::uint8_t>(out, static_cast<std::uint8_t>(inst.seg_class));
    for (int i = 0; i < 3; ++i) put<std::uint8_t>(out, 0);
    put<std::int32_t>(out, inst.class_id);
    put<float>(out, inst.confidence);
    put<std::int32_t>(out, inst.mask_roi.x);
    put<std::int32_t>(out, inst.mask_roi.y);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(inst.mask_roi.width));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(inst.mask_roi.height));
    for (int v = 0; v < inst.mask_roi.height; ++v) {
      const std::uint8_t* row = inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(v));
      out.insert(out.end(), row, row + inst.mask_roi.width);
    }
  }
  return out;
}

}  // namespace ob::perception::protocol
