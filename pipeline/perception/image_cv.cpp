#include "pipeline/perception/image_cv.hpp"

#include <cstring>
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

}  // namespace ob::perception
