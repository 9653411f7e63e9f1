#include "pipeline/perception/masked_depth.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/error.hpp"

namespace ob::perception {
namespace {

bool isMillimetre(const std::string& e) {
  return e == msgs::encodings::k16UC1 || e == msgs::encodings::kMono16;
}

void check(const msgs::Image& depth, const msgs::Image& mask) {
  if (mask.width != depth.width || mask.height != depth.height)
    throw UserError("depth mask: expected a mask of the depth image's size " + std::to_string(depth.width) +
                    "x" + std::to_string(depth.height) + ", got " + std::to_string(mask.width) + "x" +
                    std::to_string(mask.height));
  if (!isMillimetre(depth.encoding) && depth.encoding != msgs::encodings::k32FC1)
    throw UserError("depth mask: expected depth encoding 16UC1, mono16 or 32FC1, got '" + depth.encoding +
                    "'");
}

}  // namespace

msgs::Image maskDepth(const msgs::Image& depth, const msgs::Image& mask) {
  check(depth, mask);
  msgs::Image out = depth;
  if (isMillimetre(depth.encoding)) {
    for (std::uint32_t v = 0; v < depth.height; ++v) {
      const std::uint8_t* m = mask.row<std::uint8_t>(v);
      std::uint16_t* d = out.row<std::uint16_t>(v);
      for (std::uint32_t u = 0; u < depth.width; ++u)
        if (m[u] == 0) d[u] = 0;
    }
  } else {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::uint32_t v = 0; v < depth.height; ++v) {
      const std::uint8_t* m = mask.row<std::uint8_t>(v);
      float* d = out.row<float>(v);
      for (std::uint32_t u = 0; u < depth.width; ++u)
        if (m[u] == 0) d[u] = nan;
    }
  }
  return out;
}

std::size_t countMaskedValid(const msgs::Image& depth, const msgs::Image& mask) {
  check(depth, mask);
  std::size_t n = 0;
  const bool mm = isMillimetre(depth.encoding);
  for (std::uint32_t v = 0; v < depth.height; ++v) {
    const std::uint8_t* m = mask.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < depth.width; ++u) {
      if (m[u] == 0) continue;
      n += mm ? depth.row<std::uint16_t>(v)[u] != 0 : std::isfinite(depth.row<float>(v)[u]);
    }
  }
  return n;
}

}  // namespace ob::perception
