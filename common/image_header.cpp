#include "common/image_header.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"

namespace ob {
namespace {

std::uint32_t be16(const std::string& b, std::size_t i) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])) << 8) |
         static_cast<unsigned char>(b[i + 1]);
}
std::uint32_t be32(const std::string& b, std::size_t i) { return (be16(b, i) << 16) | be16(b, i + 2); }
std::uint32_t le32(const std::string& b, std::size_t i) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[i + static_cast<std::size_t>(k)]);
  return v;
}

//! Skips whitespace and `#` comments from `i`.
void skipPnmSpace(const std::string& b, std::size_t& i) {
  while (i < b.size()) {
    if (b[i] == '#') {
      while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
    } else if (std::isspace(static_cast<unsigned char>(b[i]))) {
      ++i;
    } else {
      break;
    }
  }
}

//! A decimal number at `i`; false when there is none. Absurdly long numbers saturate.
bool pnmNumber(const std::string& b, std::size_t& i, std::uint64_t& out) {
  skipPnmSpace(b, i);
  if (i >= b.size() || !std::isdigit(static_cast<unsigned char>(b[i]))) return false;
  out = 0;
  std::size_t digits = 0;
  while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i]))) {
    if (++digits <= 12) out = out * 10 + static_cast<std::uint64_t>(b[i] - '0');
    ++i;
  }
  if (digits > 12) out = ~0ull >> 1;  // more pixels than any limit
  return true;
}

//! PNM: magic, then width and height (and, but for bitmaps, the largest value) as decimal numbers
//! separated by whitespace and `#` comments; binary data starts after one more whitespace byte.
std::optional<ImageSize> pnmSize(const std::string& b) {
  std::size_t i = 2;
  ImageSize s;
  if (!pnmNumber(b, i, s.width) || !pnmNumber(b, i, s.height)) return std::nullopt;
  const char kind = b[1];
  if (kind != '4' && kind != '5' && kind != '6') return s;  // ASCII formats: no fixed data size
  std::uint64_t bytes_per_sample = 1, channels = kind == '6' ? 3 : 1;
  if (kind != '4') {
    std::uint64_t maxval = 0;
    if (!pnmNumber(b, i, maxval)) return s;
    bytes_per_sample = maxval > 255 ? 2 : 1;
  }
  if (i >= b.size()) return s;
  s.data_offset = i + 1;
  if (s.width <= kMaxImagePixels && s.height <= kMaxImagePixels) {
    s.data_bytes =
        kind == '4' ? (s.width + 7) / 8 * s.height : s.width * s.height * channels * bytes_per_sample;
  }
  return s;
}

//! JPEG: the first start-of-frame marker (SOF0..SOF15 but DHT, JPG, DAC) holds height, width.
std::optional<ImageSize> jpegSize(const std::string& b) {
  std::size_t i = 2;
  while (i + 9 <= b.size()) {
    if (static_cast<unsigned char>(b[i]) != 0xFF) return std::nullopt;
    const auto marker = static_cast<unsigned char>(b[i + 1]);
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    const std::uint32_t len = be16(b, i + 2);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
      return ImageSize{be16(b, i + 7), be16(b, i + 5)};
    if (len < 2) return std::nullopt;
    i += 2 + len;
  }
  return std::nullopt;
}

}  // namespace

std::optional<ImageSize> readImageHeaderSize(const std::string& b) {
  if (b.size() >= 24 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && b.compare(12, 4, "IHDR") == 0)
    return ImageSize{be32(b, 16), be32(b, 20)};
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') return pnmSize(b);
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
    // BITMAPINFOHEADER and later: 32-bit signed width and height (negative height: top-down).
    const auto w = static_cast<std::int32_t>(le32(b, 18)), h = static_cast<std::int32_t>(le32(b, 22));
    const auto mag = [](std::int32_t v) {
      return static_cast<std::uint64_t>(v < 0 ? -static_cast<std::int64_t>(v) : v);
    };
    return ImageSize{mag(w), mag(h)};
  }
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8)
    return jpegSize(b);
  return std::nullopt;
}

namespace {

void checkSize(const std::optional<ImageSize>& size, std::uint64_t file_bytes, const std::string& path,
               const std::string& where) {
  if (!size) return;
  if (size->width == 0 || size->height == 0 || size->width > kMaxImagePixels ||
      size->height > kMaxImagePixels || size->pixels() > kMaxImagePixels) {
    throw UserError(where + ": expected an image of at most " + std::to_string(kMaxImagePixels) +
                    " pixels with no side of 0, got " + std::to_string(size->width) + " x " +
                    std::to_string(size->height) + (where == path ? std::string() : " ('" + path + "')"));
  }
  if (size->data_bytes > 0 && file_bytes < size->data_offset + size->data_bytes) {
    throw UserError(where + ": expected " + std::to_string(size->data_bytes) + " bytes of pixel data for " +
                    std::to_string(size->width) + " x " + std::to_string(size->height) + ", got " +
                    std::to_string(file_bytes > size->data_offset ? file_bytes - size->data_offset : 0) +
                    " (a file cut short)" + (where == path ? std::string() : " ('" + path + "')"));
  }
}

}  // namespace

void checkImageBytesSize(const std::string& bytes, const std::string& path, const std::string& where) {
  checkSize(readImageHeaderSize(bytes), bytes.size(), path, where);
}

void checkImageFileSize(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');  // JPEG markers before the frame header (EXIF) can be long
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  checkSize(readImageHeaderSize(head), ec ? head.size() : file_bytes, path, where);
}

}  // namespace ob
