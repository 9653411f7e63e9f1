#pragma once
// msgs::Image <-> PNG bytes, the one PNG codec of the project's images (through
// msgs/image_codecs_cv.hpp: libpng writes, OpenCV's imgcodecs, opened on first use, reads).

#include <string>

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
//! Decodes a PNG into rgb8, mono8 or mono16 (tests, tools).
Image decodePng(const std::string& bytes);
//! encodePng() written atomically to `path`.
void writePng(const std::string& path, const Image& image,
              PngCompression compression = PngCompression::kLevel3);

}  // namespace ob::msgs
