#include "pipeline/costmap/costmap_export.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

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

//! A 16 x 16 costmap holding every cost 0..255 once, at (c % 16, c / 16).
Costmap2D everyCost() {
  Costmap2D costmap(16, 16, 0.05, 1.0, 2.0);
  for (unsigned c = 0; c < 256; ++c) costmap.setCost(c % 16, c / 16, static_cast<std::uint8_t>(c));
  return costmap;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CostmapExport, PngIsAPaletteImageThatReadsAsTheRgbaOfEveryCost) {
  const Costmap2D costmap = everyCost();
  const std::string bytes = encodeCostmapPng(costmap);
  ASSERT_GT(bytes.size(), 26U);
  EXPECT_EQ(static_cast<unsigned char>(bytes[25]), 3U) << "IHDR colour type 3: palette";
  const cv::Mat png =
      cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
                   cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.rows, 16);
  ASSERT_EQ(png.cols, 16);
  ASSERT_EQ(png.type(), CV_8UC4) << "read as RGBA (BGRA in OpenCV)";
  for (unsigned c = 0; c < 256; ++c) {
    const int row = 15 - static_cast<int>(c / 16),
              col = static_cast<int>(c % 16);  // the top row is the map's last
    const cv::Vec4b bgra = png.at<cv::Vec4b>(row, col);
    const auto index = static_cast<std::uint8_t>(costTranslationTable()[c]);
    const Rgb want = costmapPalette()[index];
    EXPECT_EQ((Rgb{bgra[2], bgra[1], bgra[0]}), want) << "cost " << c;
    EXPECT_EQ(bgra[3], index == 0 ? 0 : 255) << "cost " << c << ": only free cells are transparent";
  }
}

TEST(CostmapExport, RawModeReadsBackThePublishedOccupancyExactly) {
  const fs::path dir = fs::temp_directory_path() / "ob_costmap_export_test_raw";
  fs::remove_all(dir);
  const Costmap2D costmap = everyCost();
  const CostmapFiles files = writeCostmapFiles(costmap, "map", dir.string(), MapMode::Raw);
  EXPECT_EQ(files.map_image_path, (dir / "costmap.pgm").string());
  EXPECT_EQ(files.map_yaml_path, (dir / "costmap.yaml").string());
  EXPECT_EQ(files.png_path, (dir / "costmap.png").string());
  const OccupancyGrid back = loadMapFromYaml(files.map_yaml_path);
  const OccupancyGrid published = costmapToOccupancyGrid(costmap, "map");
  EXPECT_EQ(std::vector<int>(back.data.begin(), back.data.end()),
            std::vector<int>(published.data.begin(), published.data.end()));
  const MapReadBack r = compareReadBack(costmap, back);
  EXPECT_EQ(r.changed, 0U);
  EXPECT_EQ(r.known_became_unknown, 0U);
  EXPECT_EQ(r.free, 1U) << "cost 0";
  EXPECT_EQ(r.occupied, 1U) << "cost 254";
  EXPECT_EQ(r.unknown, 1U) << "cost 255";
  EXPECT_EQ(r.intermediate, 253U) << "costs 1..253 (253 -> 99)";
  EXPECT_NE(readText(files.map_yaml_path).find("mode: raw\n"), std::string::npos);
}

TEST(CostmapExport, TrinaryTurnsTheMidCostsUnknownAndSaysHowMany) {
  const fs::path dir = fs::temp_directory_path() / "ob_costmap_export_test_trinary";
  fs::remove_all(dir);
  const Costmap2D costmap = everyCost();
  const CostmapFiles files = writeCostmapFiles(costmap, "map", dir.string());  // the default
  EXPECT_EQ(files.map_image_path, (dir / "costmap.pgm").string());
  const OccupancyGrid back = loadMapFromYaml(files.map_yaml_path);
  // Occupancy 1 + 97 (c - 1) / 251 <= 25 for costs 1..65 (free), >= 65 for 167..254 (occupied).
  for (unsigned c = 0; c < 256; ++c) {
    const int expected = c <= 65 ? 0 : (c <= 166 ? -1 : (c <= 254 ? 100 : -1));
    EXPECT_EQ(back.at(c % 16, c / 16), expected) << "cost " << c;
  }
  const MapReadBack r = compareReadBack(costmap, back);
  EXPECT_EQ(r.free, 66U);
  EXPECT_EQ(r.occupied, 88U);
  EXPECT_EQ(r.unknown, 102U);
  EXPECT_EQ(r.intermediate, 0U);
  EXPECT_EQ(r.known_became_unknown, 101U) << "costs 66..166";
  // Every cost but 0, 254 and 255 is published as something other than 0 / 100 / -1.
  EXPECT_EQ(r.changed, 253U);
}

TEST(CostmapExport, ScaleWritesItsOwnPngAndKeepsUnknownTransparent) {
  const fs::path dir = fs::temp_directory_path() / "ob_costmap_export_test_scale";
  fs::remove_all(dir);
  const Costmap2D costmap = everyCost();
  const CostmapFiles files = writeCostmapFiles(costmap, "map", dir.string(), MapMode::Scale);
  EXPECT_EQ(files.map_image_path, (dir / "costmap_scale.png").string());
  EXPECT_EQ(files.map_yaml_path, (dir / "costmap.yaml").string());
  const std::string yaml = readText(files.map_yaml_path);
  EXPECT_NE(yaml.find("image: costmap_scale.png\nmode: scale\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("occupied_thresh: 0.65\nfree_thresh: 0.25\n"), std::string::npos) << yaml;
  ASSERT_EQ(cv::imread(files.png_path, cv::IMREAD_UNCHANGED).channels(), 4) << "the coloured picture";
  const OccupancyGrid back = loadMapFromYaml(files.map_yaml_path);
  const MapReadBack r = compareReadBack(costmap, back);
  EXPECT_EQ(r.unknown, 1U) << "only cost 255";
  EXPECT_EQ(r.known_became_unknown, 0U);
  // Occupancy v is saved as grey (100 - v) / 100 and read back as (v/100 - 0.25) / 0.4 · 100
  // between the thresholds: v = 40 (cost 102) -> 38.
  EXPECT_EQ(costTranslationTable()[102], 40);
  EXPECT_EQ(back.at(102 % 16, 102 / 16), 38);
  EXPECT_EQ(back.at(0, 0), 0);
  EXPECT_EQ(back.at(254 % 16, 254 / 16), 100);
}

TEST(CostmapExport, CompareReadBackRefusesAnotherSize) {
  const Costmap2D costmap = everyCost();
  OccupancyGrid small;
  small.width = 2;
  small.height = 2;
  small.data.assign(4, 0);
  EXPECT_THROW(compareReadBack(costmap, small), std::invalid_argument);
}

}  // namespace
}  // namespace ob::costmap
