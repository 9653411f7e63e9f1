#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "msgs/time.hpp"

namespace ob::msgs {

//! Encodings, spelled as sensor_msgs/image_encodings.hpp spells them.
namespace encodings {
inline constexpr const char* kRgb8 = "rgb8";
inline constexpr const char* kBgr8 = "bgr8";
inline constexpr const char* kMono8 = "mono8";
inline constexpr const char* kMono16 = "mono16";
inline constexpr const char* k16UC1 = "16UC1";  // depth [mm], 0 = invalid
inline constexpr const char* k32FC1 = "32FC1";  // depth [m], NaN/inf = invalid
inline constexpr const char* k8UC1 = "8UC1";    // class labels
}  // namespace encodings

//! Bytes per pixel of an encoding above; 0 for an unknown encoding.
inline int bytesPerPixel(const std::string& encoding) {
  if (encoding == encodings::kRgb8 || encoding == encodings::kBgr8) return 3;
  if (encoding == encodings::kMono8 || encoding == encodings::k8UC1) return 1;
  if (encoding == encodings::kMono16 || encoding == encodings::k16UC1) return 2;
  if (encoding == encodings::k32FC1) return 4;
  return 0;
}

//! sensor_msgs/Image: a row-major image, `step` bytes per row, host byte order.
struct Image {
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;
  std::uint32_t step = 0;  // [bytes] per row
  std::vector<std::uint8_t> data;

  //! An image of the given size and encoding, zero-filled, tightly packed.
  static Image make(std::uint32_t width, std::uint32_t height, const std::string& encoding,
                    Header header = {}) {
    Image im;
    im.header = std::move(header);
    im.width = width;
    im.height = height;
    im.encoding = encoding;
    im.step = width * static_cast<std::uint32_t>(bytesPerPixel(encoding));
    im.data.assign(static_cast<std::size_t>(im.step) * height, 0);
    return im;
  }
  bool empty() const { return width == 0 || height == 0; }
  //! Pointer to row `v` reinterpreted as T (uint8_t, uint16_t, float).
  template <class T>
  T* row(std::uint32_t v) {
    return reinterpret_cast<T*>(data.data() + static_cast<std::size_t>(v) * step);
  }
  template <class T>
  const T* row(std::uint32_t v) const {
    return reinterpret_cast<const T*>(data.data() + static_cast<std::size_t>(v) * step);
  }
};

//! sensor_msgs/CameraInfo (plumb_bob). K, R, P row-major. Pixel coordinates: (0,0) is the
//! centre of the top-left pixel, as in ROS.
struct CameraInfo {
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string distortion_model = "plumb_bob";
  std::vector<double> d;                                // distortion coefficients, empty = none
  double k[9] = {0, 0, 0, 0, 0, 0, 0, 0, 1};            // [fx 0 cx; 0 fy cy; 0 0 1] [px]
  double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};            // rectification
  double p[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0};  // [fx' 0 cx' Tx; 0 fy' cy' Ty; 0 0 1 0]

  double fx() const { return k[0]; }
  double fy() const { return k[4]; }
  double cx() const { return k[2]; }
  double cy() const { return k[5]; }
};

}  // namespace ob::msgs
