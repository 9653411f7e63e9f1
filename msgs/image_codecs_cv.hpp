#pragma once
// Image files for the project's OpenCV code: the one place that reads and writes them. PNG is
// written here with libpng, in exactly the calls cv::imencode makes (same bytes, tested), and
// everything else (reading any format, writing another) goes to OpenCV's imgcodecs, loaded the
// first time it is needed. Linked, imgcodecs brings some 120 shared libraries (GDAL, GDCM,
// poppler, ...) that every process loads and relocates before main(): 0.15 s of CPU at each run's
// start-up, for a run that only ever writes PNGs (issue 16).
// OpenCV's header: include this only from .cpp files that already use OpenCV.

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* and cv::IMWRITE_* constants only
#include <string>
#include <vector>

namespace ob::msgs::codecs {

//! cv::imencode: `ext` ".png" with no parameter or cv::IMWRITE_PNG_COMPRESSION alone, for an
//! 8- or 16-bit image of 1, 3 or 4 channels (BGR order, as OpenCV's), is encoded by libpng here;
//! anything else by imgcodecs.
bool imencode(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& buf,
              const std::vector<int>& params = {});
//! An 8-bit palette PNG (colour type 3) of `rows` × `cols` palette indices, row-major from the
//! top: `palette` the 256 entries' RGB triples (768 bytes), `alpha` their opacities (written as
//! tRNS up to the last one below 255; OpenCV's IMREAD_UNCHANGED and RViz-like viewers expand it
//! to RGBA). A quarter of an RGBA image's bytes to filter and compress: no filter (the PNG
//! specification's advice for palette images), zlib level 1 with the RLE strategy.
bool encodeIndexedPng(const std::uint8_t* indices, int cols, int rows, const std::uint8_t* palette,
                      const std::uint8_t* alpha, std::vector<std::uint8_t>& buf);
//! cv::imdecode, through imgcodecs.
cv::Mat imdecode(const cv::Mat& buf, int flags);
//! cv::imread, through imgcodecs.
cv::Mat imread(const std::string& path, int flags);

//! True once imgcodecs has been loaded into this process (tests: a run never loads it).
bool imgcodecsLoaded();

}  // namespace ob::msgs::codecs
