#include "pipeline/costmap/map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "common/error.hpp"
#include "tests/support/helpers.hpp"

namespace ob::costmap {
namespace {

namespace fs = std::filesystem;

//! The folder of this test's files.
fs::path testDirPath() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / "ob_map_io_test" /
         (std::string(info->test_suite_name()) + "." + info->name());
}

//! The same, emptied.
fs::path testDir() {
  const fs::path dir = testDirPath();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

//! A binary PGM with the given rows (top row first).
void writePgm(const fs::path& path, const std::vector<std::vector<int>>& rows) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << rows[0].size() << " " << rows.size() << "\n255\n";
  for (const auto& row : rows) {
    for (int v : row) out.put(static_cast<char>(v));
  }
}

std::string mapYaml(const std::string& image, const std::string& mode, double free_thresh = 0.196,
                    double occupied_thresh = 0.65, int negate = 0) {
  return "image: " + image + "\nmode: " + mode +
         "\nresolution: 0.05\norigin: [1.5, -2.0, 0.0]\nnegate: " + std::to_string(negate) +
         "\noccupied_thresh: " + std::to_string(occupied_thresh) +
         "\nfree_thresh: " + std::to_string(free_thresh) + "\n";
}

//! Occupancy of row `row_from_top` of the image, left to right.
std::vector<int> imageRow(const OccupancyGrid& map, unsigned row_from_top) {
  std::vector<int> out;
  for (unsigned x = 0; x < map.width; ++x) out.push_back(map.at(x, map.height - 1 - row_from_top));
  return out;
}

TEST(MapIo, TrinaryThresholdsAreInclusiveAndTheTopImageRowIsTheLastMapRow) {
  const fs::path dir = testDir();
  // occ = 1 - v / 255: 0 -> 1, 89 -> 0.651, 90 -> 0.647, 205 -> 0.19608, 206 -> 0.192, 254, 255 -> 0.
  writePgm(dir / "m.pgm", {{0, 89, 90, 205, 206, 254, 255}, {0, 0, 0, 0, 0, 0, 0}});
  writeText(dir / "m.yaml", mapYaml("m.pgm", "trinary"));
  const OccupancyGrid map = loadMapFromYaml((dir / "m.yaml").string());
  ASSERT_EQ(map.width, 7U);
  ASSERT_EQ(map.height, 2U);
  EXPECT_EQ(imageRow(map, 0), (std::vector<int>{100, 100, -1, -1, 0, 0, 0}));
  EXPECT_EQ(imageRow(map, 1), (std::vector<int>(7, 100)));
  EXPECT_EQ(map.header.frame_id, "map");
  EXPECT_FLOAT_EQ(map.resolution, 0.05F);
  EXPECT_DOUBLE_EQ(map.origin.position.x, 1.5);
  EXPECT_DOUBLE_EQ(map.origin.position.y, -2.0);
}

TEST(MapIo, NegateSwapsBlackAndWhite) {
  const fs::path dir = testDir();
  writePgm(dir / "m.pgm", {{0, 128, 255}});
  writeText(dir / "m.yaml", mapYaml("m.pgm", "trinary", 0.196, 0.65, 1));
  EXPECT_EQ(imageRow(loadMapFromYaml((dir / "m.yaml").string()), 0), (std::vector<int>{0, -1, 100}));
}

TEST(MapIo, ScaleModeScalesBetweenTheThresholds) {
  const fs::path dir = testDir();
  // 128: occ 0.498 -> (0.498 - 0.196) / (0.65 - 0.196) * 100 = 66.5 -> 67.
  writePgm(dir / "m.pgm", {{0, 128, 230, 255}});
  writeText(dir / "m.yaml", mapYaml("m.pgm", "scale"));
  EXPECT_EQ(imageRow(loadMapFromYaml((dir / "m.yaml").string()), 0), (std::vector<int>{100, 67, 0, 0}));
}

TEST(MapIo, RawModeTakesThePixelValue) {
  const fs::path dir = testDir();
  writePgm(dir / "m.pgm", {{0, 37, 100, 101, 255}});
  writeText(dir / "m.yaml", mapYaml("m.pgm", "raw", 0.196, 0.65, 1));  // negate does not apply to raw
  EXPECT_EQ(imageRow(loadMapFromYaml((dir / "m.yaml").string()), 0), (std::vector<int>{0, 37, 100, -1, -1}));
}

TEST(MapIo, ColourAndAlphaPixels) {
  const fs::path dir = testDir();
  cv::Mat img(1, 3, CV_8UC4);
  img.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};  // opaque white: free
  img.at<cv::Vec4b>(0, 1) = {255, 255, 0, 255};    // mean 170: occ 0.33, unknown
  img.at<cv::Vec4b>(0, 2) = {0, 0, 0, 254};        // black but not opaque: unknown
  ASSERT_TRUE(cv::imwrite((dir / "m.png").string(), img));
  writeText(dir / "m.yaml", mapYaml("m.png", "trinary"));
  EXPECT_EQ(imageRow(loadMapFromYaml((dir / "m.yaml").string()), 0), (std::vector<int>{0, -1, -1}));
}

//! The exact one-line error for a YAML file.
std::string loadError(const std::string& yaml) {
  const fs::path dir = testDir();
  writePgm(dir / "m.pgm", {{0}});
  writeText(dir / "m.yaml", yaml);
  std::string msg = test::errorOf([&] { loadMapFromYaml((dir / "m.yaml").string()); });
  const std::string prefix = (dir / "m.yaml").string();
  if (msg.rfind(prefix, 0) == 0) msg = "FILE" + msg.substr(prefix.size());
  return msg;
}

TEST(MapIo, BadYamlFilesNameTheLineAndKey) {
  const std::string ok_tail = "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
  EXPECT_EQ(loadError("image: m.pgm\norigin: [0, 0, 0]\n" + ok_tail),
            "FILE:1: resolution: missing key (expected a number)");
  EXPECT_EQ(loadError("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\n" + ok_tail),
            "FILE:3: origin: expected a list of 3 numbers [x, y, yaw], got a list");
  EXPECT_EQ(loadError("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + ok_tail),
            "FILE:2: resolution: expected a number > 0 [m/pixel], got \"-1\"");
  EXPECT_EQ(loadError("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n" + ok_tail),
            "FILE:4: mode: expected one of: trinary, scale, raw, got \"fancy\"");
  EXPECT_EQ(loadError("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 1.5\nfree_thresh: "
                      "0.196\nnegate: 0\n"),
            "FILE:4: occupied_thresh: expected a number in [0, 1], got \"1.5\"");
  EXPECT_EQ(
      loadError("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: "
                "0.196\nnegate: maybe\n"),
      "FILE:6: negate: expected a boolean (true/false), got \"maybe\"");
  EXPECT_EQ(
      loadError(
          "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"),
      "FILE:1: negate: missing key (expected an integer)");
  EXPECT_EQ(loadError("resolution: 0.05\nimage: nothere.pgm\norigin: [0, 0, 0]\n" + ok_tail),
            "FILE:2: image: no such image file '" + (testDirPath() / "nothere.pgm").string() + "'");
}

TEST(MapIo, NegateAcceptsABoolean) {
  const fs::path dir = testDir();
  writePgm(dir / "m.pgm", {{0}});
  writeText(
      dir / "m.yaml",
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: "
      "true\n");
  EXPECT_TRUE(loadMapYaml((dir / "m.yaml").string()).negate);
}

OccupancyGrid gridOf(const std::vector<int>& values) {
  OccupancyGrid map;
  map.width = static_cast<std::uint32_t>(values.size());
  map.height = 1;
  map.resolution = 0.05F;
  map.origin.position = {1.5, -2.0, 0.0};
  for (int v : values) map.data.push_back(static_cast<std::int8_t>(v));
  return map;
}

TEST(MapIo, SaveThenLoadRoundTripsInEachMode) {
  const fs::path dir = testDir();
  struct Case {
    MapMode mode;
    std::vector<int> saved;
    std::vector<int> loaded;
  };
  const std::vector<int> values = {-1, 0, 100, 10, 30, 70, 50};
  for (const Case& c : {
           // 254 for <= 25, 0 for >= 65, 205 otherwise; read back with 0.65 / 0.196.
           Case{MapMode::Trinary, values, {-1, 0, 100, 0, -1, 100, -1}},
           // Grey (100 - v) / 100, unknown transparent; read back with the saved 0.25 / 0.65.
           Case{MapMode::Scale, values, {-1, 0, 100, 0, 12, 100, 62}},
           // The value itself.
           Case{MapMode::Raw, values, values},
       }) {
    MapSaveParameters sp;
    sp.map_file_name = (dir / (std::string("map_") + toString(c.mode))).string();
    sp.mode = c.mode;
    saveMapToFile(gridOf(c.saved), sp);
    const std::string ext = c.mode == MapMode::Scale ? ".png" : ".pgm";
    ASSERT_TRUE(fs::exists(sp.map_file_name + ext)) << toString(c.mode);
    const OccupancyGrid back = loadMapFromYaml(sp.map_file_name + ".yaml");
    EXPECT_EQ(imageRow(back, 0), c.loaded) << toString(c.mode);
    EXPECT_DOUBLE_EQ(back.origin.position.x, 1.5);
    EXPECT_DOUBLE_EQ(back.origin.position.y, -2.0);
    EXPECT_FLOAT_EQ(back.resolution, 0.05F);
  }
}

TEST(MapIo, RawRoundTripsEveryOccupancyValue) {
  const fs::path dir = testDir();
  std::vector<int> values;
  for (int v = -1; v <= 100; ++v) values.push_back(v);
  values.push_back(101);  // out of range: saved as 255, read back as unknown, like -1
  values.push_back(127);
  MapSaveParameters sp;
  sp.map_file_name = (dir / "raw").string();
  sp.mode = MapMode::Raw;
  saveMapToFile(gridOf(values), sp);
  std::vector<int> expected(values.begin(), values.end() - 2);
  expected.push_back(-1);
  expected.push_back(-1);
  EXPECT_EQ(imageRow(loadMapFromYaml(sp.map_file_name + ".yaml"), 0), expected);
}

TEST(MapIo, ModeNamesRoundTrip) {
  for (MapMode mode : {MapMode::Trinary, MapMode::Scale, MapMode::Raw}) {
    EXPECT_EQ(mapModeFromString(toString(mode)), mode) << toString(mode);
  }
  EXPECT_EQ(mapModeFromString("Trinary"), std::nullopt);
  EXPECT_EQ(mapModeFromString(""), std::nullopt);
}

TEST(MapIo, SavedYamlIsMapSaversAndBytesAreDeterministic) {
  MapSaveParameters sp;
  sp.map_file_name = "/tmp/somewhere/costmap";
  const EncodedMap a = encodeMap(gridOf({-1, 0, 100}), sp);
  const EncodedMap b = encodeMap(gridOf({-1, 0, 100}), sp);
  EXPECT_EQ(a.image_path, "/tmp/somewhere/costmap.pgm");
  EXPECT_EQ(a.yaml_text,
            "image: costmap.pgm\nmode: trinary\nresolution: 0.05\norigin: [1.5, -2, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(a.image_bytes, b.image_bytes);
  // PGM: header, then 205 (unknown), 254 (free), 0 (occupied).
  EXPECT_EQ(a.image_bytes.substr(0, 2), "P5");
  EXPECT_EQ(a.image_bytes.substr(a.image_bytes.size() - 3), std::string("\xCD\xFE\x00", 3));
  sp.free_thresh = 0.7;
  EXPECT_THROW(encodeMap(gridOf({0}), sp), ob::UserError);
}

}  // namespace
}  // namespace ob::costmap
