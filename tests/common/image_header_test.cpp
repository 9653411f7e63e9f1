// common/image_header: the size an image file declares, read before a decoder allocates it.
#include "common/image_header.hpp"

#include <gtest/gtest.h>

#include "tests/support/helpers.hpp"

namespace ob {
namespace {

std::string png(std::uint32_t w, std::uint32_t h) {
  std::string s = "\x89PNG\r\n\x1a\n";
  s += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {w, h}) {
    for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
  }
  return s + std::string(9, '\0');
}

TEST(ImageHeader, ReadsPngPnmBmpAndJpegSizes) {
  const auto size = [](const std::string& b) {
    const auto s = readImageHeaderSize(b);
    return s ? std::to_string(s->width) + "x" + std::to_string(s->height) : std::string("none");
  };
  EXPECT_EQ(size(png(640, 400)), "640x400");
  EXPECT_EQ(size("P5\n# a comment\n99999 99999\n255\n"), "99999x99999");
  EXPECT_EQ(size("P2 3\n4 15\n"), "3x4");
  std::string bmp(54, '\0');
  bmp[0] = 'B';
  bmp[1] = 'M';
  bmp[18] = 10;
  bmp[22] = static_cast<char>(0xF6);  // height -10: top-down
  bmp[23] = bmp[24] = bmp[25] = static_cast<char>(0xFF);
  EXPECT_EQ(size(bmp), "10x10");
  const std::string jpeg("\xFF\xD8\xFF\xE0\x00\x04xx\xFF\xC0\x00\x11\x08\x01\x90\x02\x80", 19);
  EXPECT_EQ(size(jpeg), "640x400");
  EXPECT_EQ(size("GIF89a"), "none");
  EXPECT_EQ(size("P5\n12"), "none");  // cut short: the decoder says what it thinks
}

TEST(ImageHeader, RefusesMoreThanTheLimitAndZeroSides) {
  EXPECT_EQ(test::errorOf([] { checkImageBytesSize(png(640, 400), "a.png", "a.png"); }), test::kNoError);
  EXPECT_EQ(test::errorOf([] { checkImageBytesSize("P5 99999 99999 255\n", "m.pgm", "m.yaml:2: image"); }),
            "m.yaml:2: image: expected an image of at most 100000000 pixels with no side of 0, got 99999 x "
            "99999 ('m.pgm')");
  EXPECT_NE(test::errorOf([] { checkImageBytesSize(png(0, 10), "a.png", "a.png"); }).find("got 0 x 10"),
            std::string::npos);
  EXPECT_NE(test::errorOf([] { checkImageBytesSize("P5 123456789012345 1 255\n", "a", "a"); }),
            test::kNoError);
}

}  // namespace
}  // namespace ob
