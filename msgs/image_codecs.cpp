#include <dlfcn.h>
#include <png.h>
#include <zlib.h>

#include <atomic>
#include <csetjmp>
#include <stdexcept>

#include "msgs/image_codecs_cv.hpp"

namespace ob::msgs::codecs {
namespace {

std::atomic<bool> g_loaded{false};

//! OpenCV's imgcodecs, opened on first use (OB_OPENCV_IMGCODECS_SONAME: the library the build
//! found, by its soname). Throws std::runtime_error when it cannot be loaded.
void* imgcodecsLibrary() {
  static void* const handle = [] {
    void* h = ::dlopen(OB_OPENCV_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) throw std::runtime_error(std::string("cannot load OpenCV's imgcodecs: ") + ::dlerror());
    g_loaded = true;
    return h;
  }();
  return handle;
}

//! The function `mangled` of imgcodecs as a pointer of type Fn (the type is taken from
//! OpenCV's own declaration, so a changed signature fails to compile rather than to run).
template <class Fn>
Fn symbol(const char* mangled) {
  void* f = ::dlsym(imgcodecsLibrary(), mangled);
  if (f == nullptr) throw std::runtime_error(std::string("OpenCV's imgcodecs has no ") + mangled);
  return reinterpret_cast<Fn>(f);
}

using ImencodeFn = decltype(static_cast<bool (*)(const cv::String&, cv::InputArray, std::vector<uchar>&,
                                                 const std::vector<int>&)>(&cv::imencode));
using ImdecodeFn = decltype(static_cast<cv::Mat (*)(cv::InputArray, int)>(&cv::imdecode));
using ImreadFn = decltype(static_cast<cv::Mat (*)(const cv::String&, int)>(&cv::imread));

void appendBytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void noFlush(png_structp) {}

//! A PNG into `buf` through libpng: `setUp(png, info)` sets compression, filter, the header
//! chunks and png_write_info, and any row transform, before the rows go out. False (and `buf`
//! unspecified) when libpng fails.
template <class SetUp>
bool writePng(std::vector<std::uint8_t>& buf, std::vector<png_bytep>& rows, SetUp setUp) {
  buf.clear();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &buf, appendBytes, noFlush);
  setUp(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

//! OpenCV 4's PngEncoder::write: with no level, tuned for speed (Sub filter, zlib level 1, RLE
//! strategy); with a level, that level and the default strategy; BGR(A) and host-order 16-bit
//! samples swapped to PNG's order by libpng.
bool encodePngLikeOpenCv(const cv::Mat& image, int level, std::vector<std::uint8_t>& buf) {
  const int channels = image.channels();
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr(y));
  return writePng(buf, rows, [&](png_structp png, png_infop info) {
    if (level >= 0) {
      png_set_compression_level(png, level);
      png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    } else {
      png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
      png_set_compression_level(png, Z_BEST_SPEED);
      png_set_compression_strategy(png, Z_RLE);
    }
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
                 image.depth() == CV_8U ? 8 : 16,
                 channels == 1   ? PNG_COLOR_TYPE_GRAY
                 : channels == 3 ? PNG_COLOR_TYPE_RGB
                                 : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_bgr(png);
    if (image.depth() == CV_16U) {
      const std::uint16_t probe = 1;
      if (*reinterpret_cast<const std::uint8_t*>(&probe) == 1) png_set_swap(png);  // little-endian host
    }
  });
}

}  // namespace

bool encodeIndexedPng(const std::uint8_t* indices, int cols, int rows, const std::uint8_t* palette,
                      const std::uint8_t* alpha, std::vector<std::uint8_t>& buf) {
  buf.clear();
  if (cols <= 0 || rows <= 0) return false;
  std::vector<png_bytep> row_pointers(static_cast<std::size_t>(rows));
  for (int y = 0; y < rows; ++y)
    row_pointers[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(indices + static_cast<std::size_t>(y) * static_cast<std::size_t>(cols));
  png_color entries[256];
  for (int i = 0; i < 256; ++i) entries[i] = {palette[3 * i], palette[3 * i + 1], palette[3 * i + 2]};
  int transparent = 256;  // tRNS entries: up to the last index that is not opaque
  while (transparent > 0 && alpha[transparent - 1] == 255) --transparent;
  return writePng(buf, row_pointers, [&](png_structp png, png_infop info) {
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_compression_level(png, Z_BEST_SPEED);
    png_set_compression_strategy(png, Z_RLE);
    png_set_IHDR(png, info, static_cast<png_uint_32>(cols), static_cast<png_uint_32>(rows), 8,
                 PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_PLTE(png, info, entries, 256);
    if (transparent > 0) png_set_tRNS(png, info, alpha, transparent, nullptr);
    png_write_info(png, info);
  });
}

bool imencode(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& buf,
              const std::vector<int>& params) {
  const bool png = ext == ".png" || ext == ".PNG";
  const bool plain = params.empty() || (params.size() == 2 && params[0] == cv::IMWRITE_PNG_COMPRESSION &&
                                        params[1] >= 0 && params[1] <= 9);
  const int channels = image.channels();
  if (png && plain && !image.empty() && (image.depth() == CV_8U || image.depth() == CV_16U) &&
      (channels == 1 || channels == 3 || channels == 4)) {
    return encodePngLikeOpenCv(image, params.empty() ? -1 : params[1], buf);
  }
  static const auto f = symbol<ImencodeFn>(
      "_ZN2cv8imencodeERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_"
      "InputArrayERSt6vectorIhSaIh"
      "EERKSB_IiSaIiEE");
  return f(ext, image, buf, params);
}

cv::Mat imdecode(const cv::Mat& buf, int flags) {
  static const auto f = symbol<ImdecodeFn>("_ZN2cv8imdecodeERKNS_11_InputArrayEi");
  return f(buf, flags);
}

cv::Mat imread(const std::string& path, int flags) {
  static const auto f =
      symbol<ImreadFn>("_ZN2cv6imreadERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEEi");
  return f(path, flags);
}

bool imgcodecsLoaded() { return g_loaded; }

}  // namespace ob::msgs::codecs
