#include "msgs/image_png.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "msgs/image_codecs_cv.hpp"

namespace ob::msgs {

std::string encodeIndexedPng(const std::vector<std::uint8_t>& indices, std::uint32_t width,
                             std::uint32_t height, const std::array<std::uint8_t, 3 * 256>& palette,
                             const std::array<std::uint8_t, 256>& alpha) {
  if (width == 0 || height == 0 || indices.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("encodeIndexedPng: expected " + std::to_string(width) + " x " +
                                std::to_string(height) + " indices, got " + std::to_string(indices.size()));
  std::vector<std::uint8_t> bytes;
  if (!codecs::encodeIndexedPng(indices.data(), static_cast<int>(width), static_cast<int>(height),
                                palette.data(), alpha.data(), bytes))
    throw std::runtime_error("encodeIndexedPng: libpng cannot encode the png");
  return std::string(bytes.begin(), bytes.end());
}

std::string encodePng(const Image& im, PngCompression compression) {
  const int w = static_cast<int>(im.width), h = static_cast<int>(im.height);
  cv::Mat mat;
  if (im.encoding == encodings::kRgb8 || im.encoding == encodings::kBgr8) {
    const cv::Mat src(h, w, CV_8UC3, const_cast<std::uint8_t*>(im.data.data()), im.step);
    if (im.encoding == encodings::kRgb8) {
      mat.create(h, w, CV_8UC3);
      for (int v = 0; v < h; ++v) {
        const auto* s = src.ptr<std::uint8_t>(v);
        auto* d = mat.ptr<std::uint8_t>(v);
        for (int u = 0; u < w; ++u) {
          d[3 * u] = s[3 * u + 2];
          d[3 * u + 1] = s[3 * u + 1];
          d[3 * u + 2] = s[3 * u];
        }
      }
    } else {
      mat = src;
    }
  } else if (im.encoding == encodings::kMono8 || im.encoding == encodings::k8UC1) {
    mat = cv::Mat(h, w, CV_8UC1, const_cast<std::uint8_t*>(im.data.data()), im.step);
  } else if (im.encoding == encodings::kMono16 || im.encoding == encodings::k16UC1) {
    mat = cv::Mat(h, w, CV_16UC1, const_cast<std::uint8_t*>(im.data.data()), im.step);
  } else {
    throw std::invalid_argument("encodePng: unsupported encoding " + im.encoding);
  }
  std::vector<std::uint8_t> buf;
  // Fixed settings: same pixels give the same bytes.
  std::vector<int> params;
  if (compression == PngCompression::kLevel3) params = {cv::IMWRITE_PNG_COMPRESSION, 3};
  if (!codecs::imencode(".png", mat, buf, params))
    throw std::runtime_error("encodePng: OpenCV could not encode the image");
  return std::string(buf.begin(), buf.end());
}

Image decodePng(const std::string& bytes) {
  const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  const cv::Mat m = codecs::imdecode(buf, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw std::runtime_error("decodePng: not a PNG");
  Image im;
  if (m.type() == CV_8UC3) {
    im =
        Image::make(static_cast<std::uint32_t>(m.cols), static_cast<std::uint32_t>(m.rows), encodings::kRgb8);
    for (int v = 0; v < m.rows; ++v) {
      const auto* s = m.ptr<std::uint8_t>(v);
      auto* d = im.row<std::uint8_t>(static_cast<std::uint32_t>(v));
      for (int u = 0; u < m.cols; ++u) {
        d[3 * u] = s[3 * u + 2];
        d[3 * u + 1] = s[3 * u + 1];
        d[3 * u + 2] = s[3 * u];
      }
    }
  } else if (m.type() == CV_8UC1 || m.type() == CV_16UC1) {
    im = Image::make(static_cast<std::uint32_t>(m.cols), static_cast<std::uint32_t>(m.rows),
                     m.type() == CV_8UC1 ? encodings::kMono8 : encodings::kMono16);
    for (int v = 0; v < m.rows; ++v)
      std::memcpy(im.row<std::uint8_t>(static_cast<std::uint32_t>(v)), m.ptr(v), im.step);
  } else {
    throw std::runtime_error("decodePng: unsupported PNG type");
  }
  return im;
}

void writePng(const std::string& path, const Image& image, PngCompression compression) {
  writeFileAtomic(path, encodePng(image, compression));
}

}  // namespace ob::msgs
