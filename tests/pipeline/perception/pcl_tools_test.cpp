// Our PCD files with the real Point Cloud Library tools (Debian pcl-tools, PCL 1.13): a rendered
// LiDAR sweep through pcl_voxel_grid and pcl_passthrough_filter (which write DATA
// binary_compressed) back into our reader and into `orchard-bench costmap --cloud`, and our own
// binary_compressed read by pcl_convert_pcd_ascii_binary. Skipped without pcl-tools unless
// OB_REQUIRE_PCL_TOOLS (CI: .ci/run), where a missing tool fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "common/atomic_file.hpp"
#include "pipeline/costmap/map_io.hpp"
#include "pipeline/perception/pcd_io.hpp"

namespace ob::perception {
namespace {
namespace fs = std::filesystem;

const std::string kVoxelGrid = OB_PCL_VOXEL_GRID;
const std::string kPassThrough = OB_PCL_PASSTHROUGH;
const std::string kConvert = OB_PCL_CONVERT;

class PclTools : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const std::string& tool : {kVoxelGrid, kPassThrough, kConvert}) {
      if (!tool.empty() && fs::exists(tool)) continue;
      if (OB_REQUIRE_PCL_TOOLS)
        FAIL() << "OB_REQUIRE_PCL_TOOLS: expected pcl_voxel_grid, pcl_passthrough_filter and "
                  "pcl_convert_pcd_ascii_binary (Debian pcl-tools; scripts/setup installs it), got '"
               << tool << "'";
      GTEST_SKIP() << "pcl-tools not installed (pcl_voxel_grid, pcl_passthrough_filter, "
                      "pcl_convert_pcd_ascii_binary): apt-get install pcl-tools to run this test";
    }
    dir_ = fs::path(OB_SCRATCH_DIR) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  //! Runs `command` (stdout and stderr to DIR/log.txt); expects exit 0.
  void sh(const std::string& command) {
    const std::string log = (dir_ / "log.txt").string();
    const int rc = std::system((command + " >" + log + " 2>&1").c_str());
    ASSERT_EQ(rc, 0) << command << "\n" << readFile(log);
    last_output_ = readFile(log);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string dataLine(const std::string& file) {
    const std::string text = readFile(file);
    const std::size_t at = text.find("\nDATA ");
    return at == std::string::npos ? "" : text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  }
  fs::path dir_;
  std::string last_output_;
};

//! "x<sep>y" of the pose's position, as the CLI prints numbers.
std::string xy(const msgs::Pose& pose, const char* sep) {
  std::ostringstream out;
  out << pose.position.x << sep << pose.position.y;
  return out.str();
}

TEST_F(PclTools, RenderedSweepThroughVoxelGridAndPassThroughBuildsACostmap) {
  // 1. One frame of the VLP-16 scenario; its sweep as binary_compressed (the default).
  sh(std::string(OB_CLI) + " render " + OB_SOURCE_DIR +
     "/scenarios/default/lidar3d_tall_grass.yaml --frames 1" + " --out " + path("render") + " --pcd " +
     path("pcd"));
  const std::string sweep = path("pcd/cloud_0000.pcd");
  EXPECT_EQ(dataLine(sweep), "DATA binary_compressed");
  const PcdCloud ours = readPcdCloud(sweep);
  EXPECT_EQ(ours.cloud.height, 16U);  // VLP-16 rings, organised as the driver's cloud
  ASSERT_EQ(ours.cloud.ring.size(), ours.cloud.size());
  std::size_t finite = 0;
  for (const auto& p : ours.cloud.points) finite += std::isfinite(p.x) ? 1 : 0;
  ASSERT_GT(finite, 1000U);
  // The points in the world frame, the VIEWPOINT the lidar3d frame's pose there (0.75 m up).
  EXPECT_EQ(ours.viewpoint.position.z, 0.75);

  // 2. PCL's voxel grid (0.25 m leaves), written binary_compressed by PCL.
  sh(kVoxelGrid + " " + sweep + " " + path("voxel.pcd") + " -leaf 0.25,0.25,0.25");
  EXPECT_EQ(dataLine(path("voxel.pcd")), "DATA binary_compressed");
  const PcdCloud voxel = readPcdCloud(path("voxel.pcd"));
  EXPECT_EQ(voxel.cloud.height, 1U);
  EXPECT_GT(voxel.cloud.size(), 100U);
  EXPECT_LT(voxel.cloud.size(), finite);
  // PCL keeps the fields, and writes an identity VIEWPOINT whatever it read (the deviation
  // docs/perception.md names: the points stay right, the sensor pose is lost).
  EXPECT_TRUE(voxel.has_viewpoint);
  EXPECT_EQ(voxel.viewpoint.position.x, 0.0);
  EXPECT_EQ(voxel.viewpoint.orientation.w, 1.0);
  EXPECT_EQ(voxel.cloud.intensity.size(), voxel.cloud.size());
  // Every centroid lies in the bounding box of the sweep's points, and its intensity in 0..255.
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& p : ours.cloud.points) {
    if (!std::isfinite(p.x)) continue;
    const float v[3] = {p.x, p.y, p.z};
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
  }
  for (std::size_t k = 0; k < voxel.cloud.size(); ++k) {
    const auto& p = voxel.cloud.points[k];
    const float v[3] = {p.x, p.y, p.z};
    for (int i = 0; i < 3; ++i)
      ASSERT_TRUE(v[i] >= lo[i] && v[i] <= hi[i]) << k << " axis " << i << ": " << v[i];
    ASSERT_TRUE(voxel.cloud.intensity[k] >= 0.0F && voxel.cloud.intensity[k] <= 255.0F) << k;
  }

  // 3. PCL's pass-through on z, the height in the world frame: 0.2 .. 2 m keeps what stands
  // above the ground (the ground returns go), unorganised (-keep 0).
  sh(kPassThrough + " " + path("voxel.pcd") + " " + path("band.pcd") + " -field z -min 0.2 -max 2.0 -keep 0");
  EXPECT_EQ(dataLine(path("band.pcd")), "DATA binary_compressed");
  const PcdCloud band = readPcdCloud(path("band.pcd"));
  ASSERT_GT(band.cloud.size(), 10U);
  EXPECT_LT(band.cloud.size(), voxel.cloud.size());
  for (const auto& p : band.cloud.points) ASSERT_TRUE(p.z >= 0.2F && p.z <= 2.0F) << p.z;

  // 4. Back into a costmap: a free 40 x 30 m map at 0.1 m, an obstacle layer that marks every
  // point of the cloud and raytraces from the sensor. Lethal exactly where the points are.
  {
    std::ofstream pgm(path("free.pgm"), std::ios::binary);
    pgm << "P5\n400 300\n255\n" << std::string(400 * 300, static_cast<char>(254));
  }
  writeFileAtomic(path("free.yaml"),
                  "image: free.pgm\nresolution: 0.1\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  writeFileAtomic(path("params.yaml"), R"(global_costmap:
  global_costmap:
    ros__parameters:
      global_frame: map
      robot_base_frame: base_link
      resolution: 0.1
      track_unknown_space: false
      robot_radius: 0.3
      plugins: ["static_layer", "obstacle_layer"]
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
      obstacle_layer:
        plugin: "nav2_costmap_2d::ObstacleLayer"
        observation_sources: cloud
        cloud:
          topic: /cloud
          data_type: "PointCloud2"
          marking: true
          clearing: true
          min_obstacle_height: -5.0
          max_obstacle_height: 5.0
          obstacle_max_range: 100.0
          raytrace_max_range: 100.0
)");
  sh(std::string(OB_CLI) + " costmap --map " + path("free.yaml") + " --params " + path("params.yaml") +
     " --cloud " + path("band.pcd") + " --cloud-topic cloud --mode raw --out " + path("costmap") +
     // the robot at the sensor (the filtered file's VIEWPOINT is the identity, so the sensor is
     // taken there); its footprint clearing touches no point (none within range_min)
     " --pose " + xy(ours.viewpoint, ",") + ",0");
  EXPECT_NE(last_output_.find("cloud " + path("band.pcd") + ": " + std::to_string(band.cloud.size()) +
                              " of " + std::to_string(band.cloud.size()) +
                              " points finite, on topic cloud, sensor origin (" + xy(ours.viewpoint, ", ") +
                              ", 0) in frame map"),
            std::string::npos)
      << last_output_;
  const costmap::OccupancyGrid grid = costmap::loadMapFromYaml(path("costmap/costmap.yaml"));
  ASSERT_EQ(grid.width, 400U);
  std::set<std::size_t> point_cells;
  for (const auto& p : band.cloud.points) {
    const msgs::Point32& w = p;
    const auto i = static_cast<long>(std::floor((w.x - grid.origin.position.x) / grid.resolution));
    const auto j = static_cast<long>(std::floor((w.y - grid.origin.position.y) / grid.resolution));
    ASSERT_TRUE(i >= 0 && j >= 0 && i < 400 && j < 300) << w.x << ", " << w.y;
    point_cells.insert(static_cast<std::size_t>(j) * grid.width + static_cast<std::size_t>(i));
  }
  std::size_t lethal = 0;
  for (std::size_t c = 0; c < grid.data.size(); ++c) {
    const bool has_point = point_cells.count(c) > 0;
    EXPECT_EQ(grid.data[c] == 100, has_point)
        << "cell " << c % grid.width << ", " << c / grid.width << ": occupancy " << int(grid.data[c])
        << (has_point ? " under a point" : " with no point");
    lethal += grid.data[c] == 100;
  }
  EXPECT_EQ(lethal, point_cells.size());

  // Our own file straight in: its VIEWPOINT is the sensor origin, NaN points are dropped.
  sh(std::string(OB_CLI) + " costmap --map " + path("free.yaml") + " --params " + path("params.yaml") +
     " --cloud " + sweep + " --cloud-topic cloud --out " + path("costmap_sweep"));
  EXPECT_NE(last_output_.find("cloud " + sweep + ": " + std::to_string(finite) +
                              " of 28800 points finite, on "
                              "topic cloud, sensor origin (" +
                              xy(ours.viewpoint, ", ") + ", 0.75) in frame map"),
            std::string::npos)
      << last_output_;
}

TEST_F(PclTools, PclReadsOurBinaryCompressedExactly) {
  PcdCloud pcd;
  pcd.cloud.width = 50;
  pcd.cloud.height = 2;
  for (int k = 0; k < 100; ++k) {
    // Values PCL's ASCII writer (8 significant digits) prints exactly, and NaN points.
    const float x = k == 7 ? NAN : static_cast<float>(k) * 0.125F - 3.0F;
    pcd.cloud.points.push_back({x, -static_cast<float>(k) * 0.25F, 100.5F + static_cast<float>(k)});
    pcd.label.push_back(static_cast<std::uint32_t>(k % 3));
  }
  pcd.viewpoint.position = {4.5, -2.25, 0.75};
  pcd.viewpoint.orientation = {0.0, 0.0, 0.6, 0.8};
  writePcd(path("ours.pcd"), pcd, PcdFormat::kBinaryCompressed);
  for (const std::string mode : {"0", "1"}) {  // PCL's ascii, PCL's binary
    SCOPED_TRACE("pcl_convert_pcd_ascii_binary mode " + mode);
    const std::string out = path("pcl_" + mode + ".pcd");
    sh(kConvert + " " + path("ours.pcd") + " " + out + " " + mode);
    EXPECT_EQ(dataLine(out), mode == "0" ? "DATA ascii" : "DATA binary");
    EXPECT_NE(readFile(out).find("FIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 50\n"
                                 "HEIGHT 2\nVIEWPOINT 4.5 -2.25 0.75 0.8 0 0 0.6\nPOINTS 100\n"),
              std::string::npos)
        << readFile(out).substr(0, 300);
    const PcdCloud back = readPcdCloud(out);
    ASSERT_EQ(back.cloud.size(), 100U);
    EXPECT_EQ(back.cloud.width, 50U);
    EXPECT_EQ(back.label, pcd.label);
    for (std::size_t k = 0; k < 100; ++k) {
      const auto& a = pcd.cloud.points[k];
      const auto& b = back.cloud.points[k];
      if (std::isnan(a.x)) {
        EXPECT_TRUE(std::isnan(b.x)) << k;
        continue;
      }
      EXPECT_EQ(a.x, b.x) << k;
      EXPECT_EQ(a.y, b.y) << k;
      EXPECT_EQ(a.z, b.z) << k;
    }
  }
}

}  // namespace
}  // namespace ob::perception
