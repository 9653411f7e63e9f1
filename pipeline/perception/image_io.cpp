#include "pipeline/perception/image_io.hpp"

#include <opencv2/imgproc.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/image_header.hpp"
#include "msgs/image_codecs_cv.hpp"
#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {

msgs::Image readImage(const std::string& path, ImageKind kind) {
  const std::string bytes = readFile(path);
  checkImageBytesSize(bytes, path, path);  // before the decoder allocates what the header declares
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat mat;
  try {
    mat = msgs::codecs::imdecode(raw, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    mat.release();
  }
  if (mat.empty()) throw UserError(path + ": expected an image file (PNG), cannot decode it");
  switch (kind) {
    case ImageKind::kColour: {
      if (mat.depth() != CV_8U)
        throw UserError(path + ": expected an 8-bit colour image, got " +
                        std::to_string(mat.elemSize1() * 8) + "-bit");
      cv::Mat rgb;
      if (mat.channels() == 1) {
        cv::cvtColor(mat, rgb, cv::COLOR_GRAY2RGB);
      } else if (mat.channels() == 3) {
        cv::cvtColor(mat, rgb, cv::COLOR_BGR2RGB);
      } else if (mat.channels() == 4) {
        cv::cvtColor(mat, rgb, cv::COLOR_BGRA2RGB);
      } else {
        throw UserError(path + ": expected a colour image, got " + std::to_string(mat.channels()) +
                        " channels");
      }
      return fromCvMat(rgb, msgs::encodings::kRgb8);
    }
    case ImageKind::kLabels:
      if (mat.depth() != CV_8U || mat.channels() != 1)
        throw UserError(path + ": expected an 8-bit single-channel label image, got " +
                        std::to_string(mat.channels()) + " channel(s) of " +
                        std::to_string(mat.elemSize1() * 8) + " bits");
      return fromCvMat(mat, msgs::encodings::k8UC1);
    case ImageKind::kDepth:
      if (mat.depth() != CV_16U || mat.channels() != 1)
        throw UserError(path + ": expected a 16-bit single-channel depth image [mm], got " +
                        std::to_string(mat.channels()) + " channel(s) of " +
                        std::to_string(mat.elemSize1() * 8) + " bits");
      return fromCvMat(mat, msgs::encodings::k16UC1);
  }
  return {};
}

}  // namespace ob::perception
