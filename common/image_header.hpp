#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ob {

//! Width and height an image file declares in its header [pixels], read before any decoder
//! allocates them: a 60-byte PGM can declare 99999 × 99999.
struct ImageSize {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  //! Binary PNM (P4, P5, P6) only: where the pixel data starts and how many bytes it must have
  //! (OpenCV prints its own lines to stderr for a file cut short); 0 for other formats.
  std::uint64_t data_offset = 0;
  std::uint64_t data_bytes = 0;
  std::uint64_t pixels() const { return width * height; }
};

//! The largest image a user file may hand the program [pixels] (10000 × 10000; a map that large
//! is 500 m × 500 m at 5 cm).
inline constexpr std::uint64_t kMaxImagePixels = 100'000'000;

//! The size declared by the first bytes of a PNG, PNM (PBM/PGM/PPM, P1..P6), BMP or JPEG file;
//! nullopt for another format or a header cut short (the decoder then says what it thinks).
std::optional<ImageSize> readImageHeaderSize(const std::string& bytes);

//! Reads the header of the image file `path` and throws UserError
//! `WHERE: expected an image of at most N pixels, got W × H ('PATH')` when it declares more than
//! kMaxImagePixels (or a side of 0), or `WHERE: expected N bytes of pixel data ...` when a binary
//! PNM is shorter than its header says. Formats readImageHeaderSize does not know pass.
void checkImageFileSize(const std::string& path, const std::string& where);
//! The same for an image held in memory.
void checkImageBytesSize(const std::string& bytes, const std::string& path, const std::string& where);

}  // namespace ob
