#pragma once
// OpenCV adapters for msgs::Image (an adapter header: only .cpp files include it).

#include <opencv2/core.hpp>
#include <string>

#include "msgs/image.hpp"

namespace ob::perception {

//! The OpenCV type of an encoding (CV_8UC3, CV_16UC1, CV_32FC1, CV_8UC1); throws
//! std::invalid_argument for an unknown encoding.
int cvTypeOf(const std::string& encoding);

//! A cv::Mat header over the image's bytes (no copy; the image must outlive it).
inline cv::Mat toCvMat(msgs::Image& image) {
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), cvTypeOf(image.encoding),
                 image.data.data(), image.step);
}
inline cv::Mat toCvMat(const msgs::Image& image) {
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), cvTypeOf(image.encoding),
                 const_cast<std::uint8_t*>(image.data.data()), image.step);
}

//! A copy of `mat` as an image of `encoding` (whose type must match the mat's).
msgs::Image fromCvMat(const cv::Mat& mat, const std::string& encoding, const msgs::Header& header = {});

//! cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S), centroids left
//! out; returns the number of labels. A run labels each segmented frame's traversable mask twice
//! (the oracle segmenter's instances, and the truth's annotation it is scored against), so the
//! last two inputs (per thread) and their results are kept: the same pixels give the same labels
//! and stats, shared with the cache (never written after they are handed out). Callers only
//! read `labels` and `stats`.
int connectedComponents8(const cv::Mat& binary, cv::Mat& labels, cv::Mat& stats);

}  // namespace ob::perception
