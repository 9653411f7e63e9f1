#include "pipeline/costmap/costmap_export.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/costmap/map_io.hpp"
#include "tests/support/ascii_costmap.hpp"

namespace ob::costmap {
namespace {

namespace fs = std::filesystem;

TEST(CostmapExport, TranslationTableIsNav2s) {
  const auto& t = costTranslationTable();
  EXPECT_EQ(t[0], 0);
  EXPECT_EQ(t[1], 1);
  EXPECT_EQ(t[127], 49);  // 1 + 97 * 126 / 251 = 49.7 -> 49
  EXPECT_EQ(t[252], 98);
  EXPECT_EQ(t[253], 99);
  EXPECT_EQ(t[254], 100);
  EXPECT_EQ(t[255], -1);
  for (int c = 2; c < 253; ++c) EXPECT_GE(t[c], t[c - 1]) << "monotone at " << c;
}

TEST(CostmapExport, OccupancyGridKeepsTheGeometry) {
  Costmap2D costmap = test::fromAscii("#?\n.I\n", 0.25, -1.0, 2.0);
  const OccupancyGrid grid = costmapToOccupancyGrid(costmap, "odom", msgs::Time::fromSeconds(3.0));
  EXPECT_EQ(grid.header.frame_id, "odom");
  EXPECT_EQ(grid.width, 2U);
  EXPECT_FLOAT_EQ(grid.resolution, 0.25F);
  EXPECT_DOUBLE_EQ(grid.origin.position.x, -1.0);
  EXPECT_DOUBLE_EQ(grid.origin.position.y, 2.0);
  EXPECT_EQ(grid.at(0, 0), 0);    // bottom-left '.'
  EXPECT_EQ(grid.at(1, 0), 99);   // 'I'
  EXPECT_EQ(grid.at(0, 1), 100);  // '#'
  EXPECT_EQ(grid.at(1, 1), -1);   // '?'
}

TEST(CostmapExport, PaletteIsRvizsCostmapScheme) {
  const auto& p = costmapPalette();
  EXPECT_EQ(p[0], (Rgb{255, 255, 255}));  // transparent in RViz: white here
  EXPECT_EQ(p[1], (Rgb{2, 0, 253}));      // 255 * 1 / 100 = 2
  EXPECT_EQ(p[50], (Rgb{127, 0, 128}));
  EXPECT_EQ(p[98], (Rgb{249, 0, 6}));
  EXPECT_EQ(p[99], (Rgb{0, 255, 255}));        // inscribed: cyan
  EXPECT_EQ(p[100], (Rgb{255, 0, 255}));       // lethal: purple
  EXPECT_EQ(p[255], (Rgb{0x70, 0x89, 0x86}));  // unknown
  EXPECT_EQ(p[110], (Rgb{0, 255, 0}));         // illegal positive
  EXPECT_EQ(p[128], (Rgb{255, 0, 0}));         // illegal negative, red to yellow
}

TEST(CostmapExport, WritesPgmYamlAndPngThatReadBack) {
  const fs::path dir = fs::temp_directory_path() / "ob_costmap_export_test";
  fs::remove_all(dir);
  // Top row: lethal, inscribed, 200 (occupancy 77 >= 65: occupied), 100 (39: unknown grey),
  // 20 (8 <= 25: free), unknown.
  const std::string art = "#I84.?\n......\n";
  Costmap2D costmap = test::fromAscii(art, 0.05, 1.0, 2.0);
  costmap.setCost(4, 1, 20);
  writeCostmapFiles(costmap, "map", dir.string());
  for (const char* f : {"costmap.pgm", "costmap.yaml", "costmap.png"}) ASSERT_TRUE(fs::exists(dir / f)) << f;

  const OccupancyGrid back = loadMapFromYaml((dir / "costmap.yaml").string());
  EXPECT_EQ(back.width, 6U);
  EXPECT_DOUBLE_EQ(back.origin.position.x, 1.0);
  EXPECT_DOUBLE_EQ(back.origin.position.y, 2.0);
  const std::vector<int> top = {back.at(0, 1), back.at(1, 1), back.at(2, 1),
                                back.at(3, 1), back.at(4, 1), back.at(5, 1)};
  EXPECT_EQ(top, (std::vector<int>{100, 100, 100, -1, 0, -1}));

  const cv::Mat png = cv::imread((dir / "costmap.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.rows, 2);
  ASSERT_EQ(png.cols, 6);
  ASSERT_EQ(png.channels(), 4) << "RGBA, free cells transparent as in RViz";
  auto rgb = [&](int row, int col) {
    const cv::Vec4b bgra = png.at<cv::Vec4b>(row, col);
    return Rgb{bgra[2], bgra[1], bgra[0]};
  };
  auto alpha = [&](int row, int col) { return png.at<cv::Vec4b>(row, col)[3]; };
  EXPECT_EQ(alpha(1, 0), 0) << "free";
  EXPECT_EQ(alpha(0, 0), 255) << "lethal";
  EXPECT_EQ(alpha(0, 5), 255) << "unknown";
  EXPECT_EQ(rgb(0, 0), (Rgb{255, 0, 255}));
  EXPECT_EQ(rgb(0, 1), (Rgb{0, 255, 255}));
  EXPECT_EQ(rgb(0, 2), costmapPalette()[costTranslationTable()[200]]);
  EXPECT_EQ(rgb(0, 5), (Rgb{0x70, 0x89, 0x86}));
  EXPECT_EQ(rgb(1, 0), (Rgb{255, 255, 255}));
  EXPECT_EQ(encodeCostmapPng(costmap), encodeCostmapPng(costmap)) << "same costmap, same bytes";
}

}  // namespace
}  // namespace ob::costmap
