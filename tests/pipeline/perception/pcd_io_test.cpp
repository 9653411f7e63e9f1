#include "pipeline/perception/pcd_io.hpp"

#include <gtest/gtest.h>
#include <lzf.h>

#include <cmath>
#include <cstring>

#include "common/error.hpp"

namespace ob::perception {
namespace {

msgs::PointCloud organised() {
  msgs::PointCloud c;
  c.width = 3;
  c.height = 2;
  c.is_dense = false;
  c.points = {{1.5F, -2.25F, 3.0F},        {NAN, NAN, NAN}, {0.1F, 0.2F, 0.3F},
              {1e-7F, 123456.789F, -0.0F}, {4, 5, 6},       {7, 8, 9}};
  return c;
}

void expectSame(const msgs::PointCloud& a, const msgs::PointCloud& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (std::isnan(a.points[i].x)) {
      EXPECT_TRUE(std::isnan(b.points[i].x) && std::isnan(b.points[i].y) && std::isnan(b.points[i].z));
      continue;
    }
    EXPECT_EQ(a.points[i].x, b.points[i].x) << i;  // exact: 9 significant digits round-trip a float
    EXPECT_EQ(a.points[i].y, b.points[i].y) << i;
    EXPECT_EQ(a.points[i].z, b.points[i].z) << i;
  }
}

TEST(Pcd, AsciiHeaderIsPclV07) {
  const std::string pcd = encodePcd(organised(), PcdFormat::kAscii);
  EXPECT_NE(pcd.find("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 2\n"),
            std::string::npos)
      << pcd;
  EXPECT_NE(pcd.find("POINTS 6\nDATA ascii\n1.5 -2.25 3\nnan nan nan\n"), std::string::npos) << pcd;
}

TEST(Pcd, AsciiAndBinaryRoundTrip) {
  for (const auto format : {PcdFormat::kAscii, PcdFormat::kBinary}) {
    const auto back = decodePcd(encodePcd(organised(), format));
    expectSame(organised(), back);
    EXPECT_FALSE(back.is_dense);
  }
  // Binary is exactly 12 bytes a point after the header.
  const std::string bin = encodePcd(organised(), PcdFormat::kBinary);
  EXPECT_EQ(bin.size() - (bin.find("DATA binary\n") + 12), 6U * 12U);
}

TEST(Pcd, MalformedFilesAreUserErrors) {
  EXPECT_THROW(
      decodePcd("VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n", "a.pcd"),
      UserError);
  EXPECT_THROW(
      decodePcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n", "b.pcd"),
      UserError);
  try {
    decodePcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary_zipped\n", "c.pcd");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("c.pcd:6: DATA: expected ascii, binary or binary_compressed"),
              std::string::npos)
        << e.what();
  }
}

//! The message of the UserError decoding `content` throws ("" when none).
std::string errorOf(const std::string& content) {
  try {
    decodePcdCloud(content, "f.pcd");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

PcdCloud labelled() {
  PcdCloud pcd;
  pcd.cloud = organised();
  pcd.cloud.intensity = {0.0F, 0.0F, 17.5F, 255.0F, 1.0F, 2.0F};
  pcd.cloud.ring = {0, 0, 1, 1, 15, 65535};
  pcd.cloud.time = {0.0F, 0.001F, 0.002F, 0.003F, 0.004F, 0.1F};
  pcd.label = {1, 0, 1, 4294967295U, 2, 7};
  pcd.viewpoint.position = {12.5, -3.25, 0.75};
  pcd.viewpoint.orientation = {0.5, -0.5, 0.5, -0.5};
  return pcd;
}

TEST(Pcd, EveryFormatRoundTripsChannelsLabelsAndViewpoint) {
  for (const auto format : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed}) {
    SCOPED_TRACE(toString(format));
    const std::string text = encodePcd(labelled(), format);
    EXPECT_NE(
        text.find("FIELDS x y z intensity ring time label\nSIZE 4 4 4 4 2 4 4\nTYPE F F F F U F U\n"
                  "COUNT 1 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 2\nVIEWPOINT 12.5 -3.25 0.75 -0.5 0.5 -0.5 0.5\n"
                  "POINTS 6\nDATA " +
                  std::string(toString(format)) + "\n"),
        std::string::npos)
        << text.substr(0, 300);
    const PcdCloud back = decodePcdCloud(text);
    expectSame(labelled().cloud, back.cloud);
    EXPECT_EQ(back.cloud.intensity, labelled().cloud.intensity);
    EXPECT_EQ(back.cloud.ring, labelled().cloud.ring);
    EXPECT_EQ(back.cloud.time, labelled().cloud.time);
    EXPECT_EQ(back.label, labelled().label);
    EXPECT_TRUE(back.has_viewpoint);
    EXPECT_EQ(back.viewpoint.position.x, 12.5);
    EXPECT_EQ(back.viewpoint.orientation.w, -0.5);
    EXPECT_EQ(back.viewpoint.orientation.x, 0.5);
  }
}

TEST(Pcd, BinaryCompressedIsPclsLayout) {
  // Header, uint32 compressed size, uint32 uncompressed size, then LZF of the planes x..x y..y
  // z..z label..label (PCL's writeBinaryCompressed), nothing after.
  PcdCloud pcd;
  pcd.cloud.width = 2;
  pcd.cloud.points = {{1, 2, 3}, {4, 5, 6}};
  pcd.label = {7, 8};
  const std::string text = encodePcd(pcd, PcdFormat::kBinaryCompressed);
  const std::size_t data = text.find("DATA binary_compressed\n") + 23;
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, &text[data], 4);
  std::memcpy(&uncompressed, &text[data + 4], 4);
  EXPECT_EQ(uncompressed, 2U * 16U);
  EXPECT_EQ(text.size(), data + 8 + compressed);
  std::vector<char> planes(uncompressed);
  ASSERT_EQ(lzf_decompress(&text[data + 8], compressed, planes.data(), uncompressed), uncompressed);
  float f[6];
  std::uint32_t l[2];
  std::memcpy(f, planes.data(), 24);
  std::memcpy(l, planes.data() + 24, 8);
  EXPECT_EQ(f[0], 1);  // x x
  EXPECT_EQ(f[1], 4);
  EXPECT_EQ(f[2], 2);  // y y
  EXPECT_EQ(f[3], 5);
  EXPECT_EQ(f[5], 6);
  EXPECT_EQ(l[0], 7U);
  EXPECT_EQ(l[1], 8U);
  // An empty cloud: two zero sizes (as PCL writes it).
  PcdCloud none;
  const std::string empty = encodePcd(none, PcdFormat::kBinaryCompressed);
  EXPECT_EQ(empty.substr(empty.size() - 8), std::string(8, '\0'));
  EXPECT_TRUE(decodePcdCloud(empty).cloud.empty());
}

TEST(Pcd, CompressedSizesAreCheckedAgainstTheHeader) {
  PcdCloud pcd;
  pcd.cloud.width = 1;
  pcd.cloud.points = {{1, 2, 3}};
  const std::string good = encodePcd(pcd, PcdFormat::kBinaryCompressed);
  const std::size_t data = good.find("DATA binary_compressed\n") + 23;
  EXPECT_EQ(errorOf(good), "");
  // PCL 1.13's writer pads the file with zeros to a multiple of 4096 bytes after the LZF block.
  EXPECT_EQ(errorOf(good + std::string(4096 - good.size() % 4096, '\0')), "");
  std::string wrong = good;
  const std::uint32_t lie = 24;  // two points' worth, the header says one
  std::memcpy(&wrong[data + 4], &lie, 4);
  EXPECT_NE(
      errorOf(wrong).find("f.pcd:11: DATA: expected an uncompressed size of 12 bytes (POINTS x point size), "
                          "got 24"),
      std::string::npos)
      << errorOf(wrong);
  std::string cut = good.substr(0, good.size() - 2);
  EXPECT_NE(errorOf(cut).find("bytes of LZF data, got"), std::string::npos) << errorOf(cut);
  std::string corrupt = good;
  corrupt[data + 8] = static_cast<char>(0xff);  // a back reference before the start
  EXPECT_NE(errorOf(corrupt).find("expected LZF data that decompresses to 12 bytes"), std::string::npos)
      << errorOf(corrupt);
  EXPECT_NE(errorOf(good.substr(0, data + 3)).find("expected the compressed and uncompressed sizes"),
            std::string::npos);
  // A declared size beyond the limit is refused before anything is allocated.
  const std::string huge =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA binary\n";
  EXPECT_NE(
      errorOf(huge).find("f.pcd:7: POINTS: expected at most 1073741824 bytes of data, got 100000000 points"),
      std::string::npos)
      << errorOf(huge);
}

TEST(Pcd, ReadsWhatPclWritesAroundTheFieldsItKeeps) {
  // COUNT > 1 and padding fields are skipped; no VIEWPOINT = identity, has_viewpoint false;
  // a signed label as well as PCL's unsigned one.
  const std::string text =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS normal x y z _ label\nSIZE 4 4 4 4 1 4\nTYPE F F F F U I\n"
      "COUNT 3 1 1 1 2 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
      "0 0 1 1.5 2.5 3.5 0 0 9\n0 1 0 -1 -2 -3 0 0 -1\n";
  const PcdCloud pcd = decodePcdCloud(text);
  ASSERT_EQ(pcd.cloud.points.size(), 2U);
  EXPECT_EQ(pcd.cloud.points[0].x, 1.5F);
  EXPECT_EQ(pcd.cloud.points[1].z, -3.0F);
  EXPECT_EQ(pcd.label, (std::vector<std::uint32_t>{9, 4294967295U}));
  EXPECT_FALSE(pcd.has_viewpoint);
  EXPECT_EQ(pcd.viewpoint.orientation.w, 1.0);
}

}  // namespace
}  // namespace ob::perception
