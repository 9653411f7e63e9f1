#include "pipeline/perception/image_cv.hpp"

#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace ob::perception {

int cvTypeOf(const std::string& encoding) {
  namespace enc = msgs::encodings;
  if (encoding == enc::kRgb8 || encoding == enc::kBgr8) return CV_8UC3;
  if (encoding == enc::kMono8 || encoding == enc::k8UC1) return CV_8UC1;
  if (encoding == enc::kMono16 || encoding == enc::k16UC1) return CV_16UC1;
  if (encoding == enc::k32FC1) return CV_32FC1;
  throw std::invalid_argument("no OpenCV type for image encoding '" + encoding + "'");
}

msgs::Image fromCvMat(const cv::Mat& mat, const std::string& encoding, const msgs::Header& header) {
  if (mat.type() != cvTypeOf(encoding))
    throw std::invalid_argument("fromCvMat: mat type does not match encoding '" + encoding + "'");
  msgs::Image image = msgs::Image::make(static_cast<std::uint32_t>(mat.cols),
                                        static_cast<std::uint32_t>(mat.rows), encoding, header);
  const std::size_t row_bytes = image.step;
  for (int r = 0; r < mat.rows; ++r) std::memcpy(image.data.data() + r * row_bytes, mat.ptr(r), row_bytes);
  return image;
}

namespace {

bool samePixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.rows != b.rows || a.cols != b.cols || a.type() != b.type()) return false;
  const std::size_t row_bytes = static_cast<std::size_t>(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r)
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;
  return true;
}

}  // namespace

int connectedComponents8(const cv::Mat& binary, cv::Mat& labels, cv::Mat& stats) {
  struct Entry {
    cv::Mat binary, labels, stats;
    int count = 0;
  };
  thread_local Entry cache[2];
  thread_local int next = 0;
  for (const Entry& e : cache) {
    if (!e.binary.empty() && samePixels(e.binary, binary)) {
      labels = e.labels;
      stats = e.stats;
      return e.count;
    }
  }
  Entry& e = cache[next];
  next = 1 - next;
  // New buffers: a caller may still hold this entry's labels and stats, which must not change.
  e = Entry{};
  cv::Mat centroids;
  e.count = cv::connectedComponentsWithStats(binary, e.labels, e.stats, centroids, 8, CV_32S);
  binary.copyTo(e.binary);
  labels = e.labels;
  stats = e.stats;
  return e.count;
}

}  // namespace ob::perception
