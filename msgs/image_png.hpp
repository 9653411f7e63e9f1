#pragma once
// msgs::Image <-> PNG bytes, the one PNG codec of the project's images (through
// msgs/image_codecs_cv.hpp: libpng writes, OpenCV's imgcodecs, opened on first use, reads).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "msgs/image.hpp"

namespace ob::msgs {

//! The zlib settings of a PNG. Both give the same bytes for the same pixels, but not the same
//! bytes as each other; each writer keeps the one its files have always been written with.
enum class PngCompression {
  kLevel3,         // zlib level 3, default strategy: the simulator's images and the run's top-down maps
  kOpenCvDefault,  // cv::imencode without parameters (level 1, Sub filter, RLE): segment's outputs
};

//! PNG bytes of an rgb8, bgr8, mono8/8UC1 or mono16/16UC1 image (16-bit PNGs are big-endian, as
//! the format says; the image is host order). Throws std::invalid_argument for other encodings.
std::string encodePng(const Image& image, PngCompression compression = PngCompression::kLevel3);
//! An 8-bit palette PNG (colour type 3) of `width` × `height` palette indices, row-major from the
//! top: `palette` the 256 entries' RGB triples, `alpha` their opacities (tRNS up to the last one
//! below 255; OpenCV's IMREAD_UNCHANGED and RViz-like viewers read the image as RGBA). No filter,
//! zlib level 1 with the RLE strategy. Throws std::invalid_argument for an empty image or a size
//! that is not width × height.
std::string encodeIndexedPng(const std::vector<std::uint8_t>& indices, std::uint32_t width,
                             std::uint32_t height, const std::array<std::uint8_t, 3 * 256>& palette,
                             const std::array<std::uint8_t, 256>& alpha);
//! Decodes a PNG into rgb8, mono8 or mono16 (tests, tools).
Image decodePng(const std::string& bytes);
//! encodePng() written atomically to `path`.
void writePng(const std::string& path, const Image& image,
              PngCompression compression = PngCompression::kLevel3);

}  // namespace ob::msgs
