#include "pipeline/perception/pcd_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
    decodePcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary_compressed\n", "c.pcd");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("c.pcd:6: DATA: expected ascii or binary"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ob::perception
