// DenoiseLayer (nav2_costmap_2d::DenoiseLayer): the cases of Nav2's test/unit/denoise_layer_test.cpp
// on ASCII grids, the update window, costs that are not LETHAL_OBSTACLE, the parameters, and the
// layer in a CostmapStack between the TraversabilityLayer and inflation.
#include "pipeline/costmap/denoise_layer.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"
#include "tests/support/helpers.hpp"

namespace ob::costmap {
namespace {

using test::fromAscii;
using test::normalize;
using test::sideBySide;
using test::toAscii;

DenoiseLayerConfig config(int minimal_group_size, int connectivity) {
  DenoiseLayerConfig c;
  c.minimal_group_size = minimal_group_size;
  c.group_connectivity_type = connectivity;
  return c;
}

//! An update window in cells, [min_i, max_i) x [min_j, max_j); j = 0 is the art's bottom row.
struct Window {
  int min_i, min_j, max_i, max_j;
};

//! A DenoiseLayer initialised in a LayeredCostmap, as the stack does it.
struct Fixture {
  explicit Fixture(const DenoiseLayerConfig& c) : layered("map", false, false) {
    layer = &test::addLayer<DenoiseLayer>(layered, "denoise_layer", c);
  }
  LayeredCostmap layered;
  DenoiseLayer* layer = nullptr;
};

//! `art` after one updateCosts of a layer with `c` over `window` (the whole grid if absent)
//! equals `expected`; the failure message shows input, output and expected.
::testing::AssertionResult denoisesTo(const std::string& art, const DenoiseLayerConfig& c,
                                      const std::string& expected, const Window* window = nullptr) {
  Fixture f(c);
  Costmap2D master = fromAscii(art);
  const Window whole{0, 0, static_cast<int>(master.getSizeInCellsX()),
                     static_cast<int>(master.getSizeInCellsY())};
  const Window w = window ? *window : whole;
  f.layer->updateCosts(master, w.min_i, w.min_j, w.max_i, w.max_j);
  if (toAscii(master) == normalize(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "minimal_group_size " << c.minimal_group_size << ", group_connectivity_type "
         << c.group_connectivity_type << ", window [" << w.min_i << ", " << w.max_i << ") x [" << w.min_j
         << ", " << w.max_j << ")" << sideBySide(art, master, expected);
}

// ---- Nav2's cases ------------------------------------------------------------------------------

// removeSinglePixels4way / removeSinglePixels8way.
const std::string kSingles = R"(
  #.#.
  #..#
  .#..
  ##.#
)";

TEST(DenoiseLayer, SinglesGo4Connected) {
  EXPECT_TRUE(denoisesTo(kSingles, config(2, 4), R"(
    #...
    #...
    .#..
    ##..
  )"));
}

TEST(DenoiseLayer, SinglesGo8ConnectedAndDiagonalNeighboursKeepEachOther) {
  EXPECT_TRUE(denoisesTo(kSingles, config(2, 8), R"(
    #.#.
    #..#
    .#..
    ##..
  )"));
}

// removeSinglePixelsFromExtremelySmallImage / removePixelsGroupFromExtremelySmallImage.
TEST(DenoiseLayer, ExtremelySmallGrids) {
  EXPECT_TRUE(denoisesTo("#", config(2, 8), "."));
  EXPECT_TRUE(denoisesTo("#", config(3, 8), "."));
  EXPECT_TRUE(denoisesTo("#.\n.#", config(2, 8), "#.\n.#"));
  EXPECT_TRUE(denoisesTo("#.\n.#", config(2, 4), "..\n.."));
  EXPECT_TRUE(denoisesTo("#.\n.#", config(3, 8), "..\n.."));
  EXPECT_TRUE(denoisesTo("##\n##", config(5, 8), "..\n..")) << "a whole 2x2 grid is a group of 4";
  EXPECT_TRUE(denoisesTo("##\n##", config(4, 4), "##\n##"));
}

// removePixelsGroup4way / removePixelsGroup8way, minimal_group_size 3.
const std::string kGroups = R"(
  .##..##
  ..#.#..
  #..#..#
  #......
  ...#.##
  ###..##
  ....##.
)";

TEST(DenoiseLayer, GroupsSmallerThanThreeGo4Connected) {
  EXPECT_TRUE(denoisesTo(kGroups, config(3, 4), R"(
    .##....
    ..#....
    .......
    .......
    .....##
    ###..##
    ....##.
  )"));
}

TEST(DenoiseLayer, GroupsSmallerThanThreeGo8Connected) {
  EXPECT_TRUE(denoisesTo(kGroups, config(3, 8), R"(
    .##..##
    ..#.#..
    ...#...
    .......
    ...#.##
    ###..##
    ....##.
  )"));
}

TEST(DenoiseLayer, LargerMinimalGroupSizes) {
  // The 8-connected groups of kGroups: 7 (the top chain, through the middle cell of row 3), 2
  // (left), 1 (right), 4 (the bottom-left row of three and the cell diagonal above it), 6 (bottom
  // right).
  EXPECT_TRUE(denoisesTo(kGroups, config(5, 8), R"(
    .##..##
    ..#.#..
    ...#...
    .......
    .....##
    .....##
    ....##.
  )"));
  EXPECT_TRUE(denoisesTo(kGroups, config(7, 8), R"(
    .##..##
    ..#.#..
    ...#...
    .......
    .......
    .......
    .......
  )"));
  EXPECT_TRUE(denoisesTo(kGroups, config(8, 8), R"(
    .......
    .......
    .......
    .......
    .......
    .......
    .......
  )"));
}

// denoiseSingles / denoiseGroups: minimal_group_size 2 and 3 through the same entry point.
TEST(DenoiseLayer, DenoiseSinglesAndGroups) {
  EXPECT_TRUE(denoisesTo("##.\n...\n..#", config(2, 4), "##.\n...\n..."));
  EXPECT_TRUE(denoisesTo("##.\n#.#\n..#", config(3, 4), "##.\n#..\n..."));
}

TEST(DenoiseLayer, ADiagonalChainIsOneGroupOnlyWith8Connectivity) {
  const std::string chain = R"(
    #....
    .#...
    ..#..
    .....
    ....#
  )";
  EXPECT_TRUE(denoisesTo(chain, config(3, 8), R"(
    #....
    .#...
    ..#..
    .....
    .....
  )"));
  EXPECT_TRUE(denoisesTo(chain, config(2, 4), R"(
    .....
    .....
    .....
    .....
    .....
  )"));
}

// removeSinglePixelsFromNonBinary / removePixelsGroupFromNonBinary, and what differs from Nav2:
// only LETHAL_OBSTACLE is an obstacle here. Nav2 also counts INSCRIBED_INFLATED_OBSTACLE, and
// NO_INFORMATION when the master's default value is not NO_INFORMATION.
TEST(DenoiseLayer, CostsOtherThanLethalAreNeitherRemovedNorGroupMembers) {
  // A lethal cell among high costs is still alone; the costs around it stay.
  EXPECT_TRUE(denoisesTo("999\n9#9\n999", config(2, 4), "999\n9.9\n999"));
  EXPECT_TRUE(denoisesTo("999\n9#9\n999", config(3, 8), "999\n9.9\n999"));
  const std::string art = R"(
    I.?.4.
    ......
    #I#?#.
    ......
    ?I4?I.
  )";
  const std::string expected = R"(
    I.?.4.
    ......
    .I.?..
    ......
    ?I4?I.
  )";
  for (const int min_group : {2, 3}) {
    for (const int connectivity : {4, 8}) {
      EXPECT_TRUE(denoisesTo(art, config(min_group, connectivity), expected));
    }
  }
  // Whatever the master's default value is (Nav2 reads it to decide about NO_INFORMATION).
  for (const std::uint8_t default_value : {FREE_SPACE, NO_INFORMATION}) {
    Fixture f(config(2, 8));
    Costmap2D master = fromAscii(art);
    master.setDefaultValue(default_value);
    f.layer->updateCosts(master, 0, 0, 6, 5);
    EXPECT_EQ(toAscii(master), normalize(expected))
        << "default value " << int{default_value} << sideBySide(art, master, expected);
  }
  // Nav2's updateCosts case: a 1x1 NO_INFORMATION master on a FREE_SPACE default, which Nav2
  // clears; here it stays unknown.
  Fixture f(config(2, 4));
  Costmap2D one(1, 1, 1.0, 0.0, 0.0, FREE_SPACE);
  one.setCost(0, 0, NO_INFORMATION);
  f.layer->updateCosts(one, 0, 0, 1, 1);
  EXPECT_EQ(one.getCost(0, 0), NO_INFORMATION);
}

// denoiseNothing: minimal_group_size <= 1 keeps every cell.
TEST(DenoiseLayer, MinimalGroupSizeOneKeepsEveryCell) {
  EXPECT_TRUE(denoisesTo(kSingles, config(1, 8), kSingles));
  EXPECT_TRUE(denoisesTo(kSingles, config(1, 4), kSingles));
}

// reset, isClearable, updateBounds.
TEST(DenoiseLayer, IsCurrentAfterInitializeNotAfterResetNeverClearableAndLeavesTheBounds) {
  Fixture f(config(2, 8));
  EXPECT_TRUE(f.layer->isCurrent());
  EXPECT_TRUE(f.layer->isEnabled());
  f.layer->reset();
  EXPECT_FALSE(f.layer->isCurrent());
  Costmap2D master = fromAscii("..");
  f.layer->updateCosts(master, 0, 0, 2, 1);
  EXPECT_TRUE(f.layer->isCurrent()) << "an update makes it current again";
  EXPECT_FALSE(f.layer->isClearable());
  const std::array<double, 4> region = {1.0, 2.0, 3.0, 4.0};
  auto r = region;
  f.layer->updateBounds(0.0, 0.0, 0.0, &r[0], &r[1], &r[2], &r[3]);
  EXPECT_EQ(r, region);
}

// updateCostsIfDisabled: not initialised, `enabled: false`, or disabled at run time.
TEST(DenoiseLayer, ADisabledLayerLeavesTheMasterAlone) {
  DenoiseLayer uninitialised(config(2, 8));
  Costmap2D master = fromAscii(kSingles);
  uninitialised.updateCosts(master, 0, 0, 4, 4);
  EXPECT_EQ(toAscii(master), normalize(kSingles)) << "not initialised";

  DenoiseLayerConfig off = config(2, 8);
  off.enabled = false;
  EXPECT_TRUE(denoisesTo(kSingles, off, kSingles)) << "enabled: false";

  Fixture f(config(2, 8));
  f.layer->setEnabled(false);
  master = fromAscii(kSingles);
  f.layer->updateCosts(master, 0, 0, 4, 4);
  EXPECT_EQ(toAscii(master), normalize(kSingles)) << "setEnabled(false)";
  f.layer->setEnabled(true);
  f.layer->updateCosts(master, 0, 0, 4, 4);
  EXPECT_EQ(toAscii(master), normalize("#.#.\n#..#\n.#..\n##..\n")) << "enabled again";
}

// ---- The update window ---------------------------------------------------------------------------

TEST(DenoiseLayer, CellsOutsideTheWindowAreUntouchedAndTheWindowHasItsOffsets) {
  // Singles two cells apart; the window [2, 6) x [2, 5) holds four of them (rows j = 2..4, the
  // middle three of the art; columns 2..5). A window placed without its row (or column) offset
  // would take other singles.
  const std::string art = R"(
    #.#.#.#.
    ........
    #.#.#.#.
    ........
    #.#.#.#.
    ........
    #.#.#.#.
  )";
  const Window w{2, 2, 6, 5};
  EXPECT_TRUE(denoisesTo(art, config(2, 8), R"(
    #.#.#.#.
    ........
    #.....#.
    ........
    #.....#.
    ........
    #.#.#.#.
  )",
                         &w));
}

TEST(DenoiseLayer, AGroupCutByTheWindowEdgeCountsOnlyItsPartInside) {
  // A horizontal pair across the window's left edge (i = 2), a vertical triple across its top
  // edge (j = 4), and a pair wholly inside.
  const std::string art = R"(
    ......
    ....#.
    ....#.
    .##.#.
    ......
    ...##.
  )";
  const Window w{2, 0, 6, 4};  // rows j = 0..3: the bottom four
  EXPECT_TRUE(denoisesTo(art, config(2, 8), R"(
    ......
    ....#.
    ....#.
    .#..#.
    ......
    ...##.
  )",
                         &w))
      << "the pair's inner cell is alone in the window; the triple keeps two cells inside";
  EXPECT_TRUE(denoisesTo(art, config(3, 8), R"(
    ......
    ....#.
    ......
    .#....
    ......
    ......
  )",
                         &w))
      << "minimal_group_size 3: the pairs and the triple's two cells inside go";
  // The same grid with the whole window: nothing is cut.
  EXPECT_TRUE(denoisesTo(art, config(3, 8), R"(
    ......
    ....#.
    ....#.
    ....#.
    ......
    ......
  )"));
}

TEST(DenoiseLayer, AWindowBeyondTheGridIsClippedAndAnEmptyOneChangesNothing) {
  const Window beyond{-3, -2, 40, 30};
  EXPECT_TRUE(denoisesTo(kSingles, config(2, 4), "#...\n#...\n.#..\n##..\n", &beyond));
  for (const Window& empty :
       {Window{2, 0, 2, 4}, Window{0, 3, 4, 3}, Window{3, 0, 1, 4}, Window{5, 5, 9, 9}}) {
    EXPECT_TRUE(denoisesTo(kSingles, config(2, 4), kSingles, &empty));
  }
}

// ---- Parameters ----------------------------------------------------------------------------------

//! Captures what spdlog's default logger writes while alive.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    spdlog::set_default_logger(
        std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(log_)));
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  std::string text() const { return log_.str(); }

 private:
  std::ostringstream log_;
  std::shared_ptr<spdlog::logger> previous_;
};

//! The layer section `denoise_layer:` of a params file whose lines from 2 on are `body`.
DenoiseLayerConfig fromBody(const std::string& body) {
  std::string text = "denoise_layer:\n  plugin: nav2_costmap_2d::DenoiseLayer\n";
  std::istringstream lines(body);
  std::string line;
  while (std::getline(lines, line)) text += "  " + line + "\n";
  return DenoiseLayerConfig::fromParams(ob::YamlParams::fromString(text, "p.yaml").child("denoise_layer"));
}

TEST(DenoiseLayerConfig, Nav2DefaultsAndCustomValues) {
  const DenoiseLayerConfig d = fromBody("");
  EXPECT_TRUE(d.enabled);
  EXPECT_EQ(d.minimal_group_size, 2);
  EXPECT_EQ(d.group_connectivity_type, 8);
  const DenoiseLayerConfig c = fromBody("enabled: false\nminimal_group_size: 5\ngroup_connectivity_type: 4");
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.minimal_group_size, 5);
  EXPECT_EQ(c.group_connectivity_type, 4);
}

TEST(DenoiseLayerConfig, OutOfRangeValuesWarnWithFileLineAndKeyAndFallBackAsNav2) {
  for (const int bad : {1, 0, -1}) {
    LogCapture log;
    const DenoiseLayerConfig c = fromBody("minimal_group_size: " + std::to_string(bad));
    EXPECT_EQ(c.minimal_group_size, 1) << bad;
    const std::string expected = "p.yaml:3: denoise_layer.minimal_group_size: " + std::to_string(bad) +
                                 ": a value of 1 or less leaves every cell as it is";
    EXPECT_NE(log.text().find(expected), std::string::npos) << "expected " << expected << "\nlog:\n"
                                                            << log.text();
  }
  for (const int bad : {3, 0, 6, -4}) {
    LogCapture log;
    const DenoiseLayerConfig c = fromBody("group_connectivity_type: " + std::to_string(bad));
    EXPECT_EQ(c.group_connectivity_type, 8) << bad;
    const std::string expected = "p.yaml:3: denoise_layer.group_connectivity_type: " + std::to_string(bad) +
                                 ": expected 4 or 8; using 8";
    EXPECT_NE(log.text().find(expected), std::string::npos) << "expected " << expected << "\nlog:\n"
                                                            << log.text();
  }
  {
    LogCapture log;
    fromBody("minimal_group_size: 2\ngroup_connectivity_type: 4\nenabled: true");
    EXPECT_EQ(log.text(), "") << "good values warn about nothing";
  }
  {
    // A misspelling of a key the layer reads is an error (Nav2's own keys would only warn).
    const std::string e = ob::test::errorOf([] { fromBody("minimal_group_sise: 3"); });
    EXPECT_EQ(
        e.rfind("p.yaml:3: denoise_layer.minimal_group_sise: unknown key, did you mean `minimal_group_size`?",
                0),
        0U)
        << e;
  }
}

TEST(DenoiseLayerConfig, AValueOfTheWrongTypeIsAUserErrorWithFileLineAndKey) {
  struct Case {
    std::string body, error;
  };
  const std::vector<Case> cases = {
      {"minimal_group_size: two",
       "p.yaml:3: denoise_layer.minimal_group_size: expected an integer, got \"two\""},
      {"minimal_group_size: 2.5",
       "p.yaml:3: denoise_layer.minimal_group_size: expected an integer, got \"2.5\""},
      {"group_connectivity_type: [4]",
       "p.yaml:3: denoise_layer.group_connectivity_type: expected an integer, got a list"},
      {"enabled: maybe", "p.yaml:3: denoise_layer.enabled: expected a boolean (true/false), got \"maybe\""},
  };
  for (const Case& c : cases) {
    try {
      fromBody(c.body);
      ADD_FAILURE() << "no error for " << c.body;
    } catch (const ob::UserError& e) {
      EXPECT_EQ(std::string(e.what()), c.error) << c.body;
    }
  }
}

// ---- In a CostmapStack ---------------------------------------------------------------------------

// A 3 m x 2 m costmap of 0.1 m cells (inscribed radius 0.16 m with the padding: a cell next to a
// lethal one is INSCRIBED_INFLATED_OBSTACLE) and the order of the project's params: the LiDAR marks in
// the obstacle layer, the camera's traversable points clear in the traversability layer, the
// denoise layer drops what is left alone, inflation inflates the rest.
const std::string kStackParams = R"(c:
  c:
    ros__parameters:
      global_frame: odom
      width: 3
      height: 2
      resolution: 0.1
      footprint: "[[0.15, 0.15], [0.15, -0.15], [-0.15, -0.15], [-0.15, 0.15]]"
      plugins: [obstacle, traversability, denoise, inflation]
      obstacle:
        plugin: nav2_costmap_2d::ObstacleLayer
        observation_sources: scan
        scan:
          data_type: LaserScan
          max_obstacle_height: 2.0
          obstacle_max_range: 2.5
      traversability:
        plugin: orchard_bench::TraversabilityLayer
        observation_sources: traversable_cloud
      denoise:
        plugin: nav2_costmap_2d::DenoiseLayer
        minimal_group_size: 2
        group_connectivity_type: 8
      inflation:
        plugin: nav2_costmap_2d::InflationLayer
        inflation_radius: 0.3
        cost_scaling_factor: 3.0
)";

// The laser sits at the centre of cell (2, 10) and its beams end in these cells: an isolated
// mark (a grass blade), a 2 x 2 post, and a pair of grass cells of which the camera sees one.
const std::array<std::pair<unsigned, unsigned>, 1> kIsolated = {{{20, 14}}};
const std::array<std::pair<unsigned, unsigned>, 4> kPost = {{{20, 5}, {21, 5}, {20, 6}, {21, 6}}};
const std::array<std::pair<unsigned, unsigned>, 2> kGrassPair = {{{15, 10}, {15, 11}}};
constexpr double kLaserX = 0.25, kLaserY = 1.05;  // [m], odom

//! A scan from the laser with a beam ending at the centre of each cell in `cells` (to within
//! 0.5 cm: each beam is the one nearest in angle) and no return on every other beam.
msgs::LaserScan scanEndingIn(const std::vector<std::pair<unsigned, unsigned>>& cells) {
  constexpr float kIncrement = 0.005F;  // [rad]
  constexpr int kBeams = 201;           // -0.5 .. 0.5 rad
  std::vector<float> ranges(kBeams, std::numeric_limits<float>::infinity());
  for (const auto& [i, j] : cells) {
    const double dx = (i + 0.5) * 0.1 - kLaserX, dy = (j + 0.5) * 0.1 - kLaserY;
    const int k = static_cast<int>(std::lround((std::atan2(dy, dx) + 0.5) / kIncrement));
    ranges.at(static_cast<std::size_t>(k)) = static_cast<float>(std::hypot(dx, dy));
  }
  return test::makeScan(ranges, -0.5F, kIncrement, 10.0F, 0.0F, 1.0);
}

//! The LETHAL cells of `grid`.
std::set<std::pair<unsigned, unsigned>> lethalCells(const Costmap2D& grid) {
  std::set<std::pair<unsigned, unsigned>> out;
  for (unsigned j = 0; j < grid.getSizeInCellsY(); ++j)
    for (unsigned i = 0; i < grid.getSizeInCellsX(); ++i)
      if (grid.getCost(i, j) == LETHAL_OBSTACLE) out.insert({i, j});
  return out;
}

struct StackRun {
  std::set<std::pair<unsigned, unsigned>> lethal;
  std::string ascii;
  std::uint8_t next_to_isolated = 0;  // cost one cell left of the isolated mark
  std::uint8_t next_to_post = 0;      // cost one cell left of the post
};

//! One update of the stack with the scan and the camera's traversable point in (15, 11), with the
//! named layers disabled.
StackRun runStack(const std::vector<std::string>& disabled = {}) {
  CostmapStack stack = CostmapStack::fromParams(ob::YamlParams::fromString(kStackParams, "stack.yaml"), "c");
  for (const auto& name : disabled) EXPECT_TRUE(stack.setLayerEnabled(name, false)) << name;
  std::vector<std::pair<unsigned, unsigned>> cells(kIsolated.begin(), kIsolated.end());
  cells.insert(cells.end(), kPost.begin(), kPost.end());
  cells.insert(cells.end(), kGrassPair.begin(), kGrassPair.end());
  stack.addLaserScan("/scan", scanEndingIn(cells), test::laserAt(kLaserX, kLaserY, 0.4, 0.0, 1.0));
  stack.addPointCloud("/traversable_cloud", test::makeCloud({{1.55F, 1.15F, 0.2F}}, 1.0), {0.35, 1.05, 0.8});
  stack.updateMap({kLaserX, kLaserY, 0.0}, msgs::Time::fromSeconds(1.0));
  const Costmap2D& grid = stack.getCostmap();
  return {lethalCells(grid), toAscii(grid), grid.getCost(19, 14), grid.getCost(19, 5)};
}

std::set<std::pair<unsigned, unsigned>> cellsOf(
    std::initializer_list<std::vector<std::pair<unsigned, unsigned>>> groups) {
  std::set<std::pair<unsigned, unsigned>> out;
  for (const auto& g : groups) out.insert(g.begin(), g.end());
  return out;
}

TEST(DenoiseLayerInAStack, AnIsolatedLidarMarkIsRemovedBeforeInflationAndA2x2PostStays) {
  const std::vector<std::pair<unsigned, unsigned>> isolated(kIsolated.begin(), kIsolated.end());
  const std::vector<std::pair<unsigned, unsigned>> post(kPost.begin(), kPost.end());
  const std::vector<std::pair<unsigned, unsigned>> grass(kGrassPair.begin(), kGrassPair.end());

  // Without the denoise layer: every LiDAR mark but the grass cell the camera cleared.
  const StackRun raw = runStack({"denoise"});
  ASSERT_EQ(raw.lethal, cellsOf({isolated, post, {{15, 10}}})) << raw.ascii;
  EXPECT_EQ(raw.next_to_isolated, INSCRIBED_INFLATED_OBSTACLE) << "inflated\n" << raw.ascii;

  // With it: the isolated mark and the grass cell the camera left alone are gone, and inflation
  // never saw them; the post stays and is inflated.
  const StackRun denoised = runStack();
  EXPECT_EQ(denoised.lethal, cellsOf({post})) << denoised.ascii;
  EXPECT_EQ(denoised.next_to_isolated, FREE_SPACE) << denoised.ascii;
  EXPECT_EQ(denoised.next_to_post, INSCRIBED_INFLATED_OBSTACLE) << denoised.ascii;
  for (unsigned j = 9; j <= 12; ++j)
    for (unsigned i = 14; i <= 16; ++i)
      EXPECT_EQ(denoised.ascii[(19 - j) * 31 + i], '.') << "cell (" << i << ", " << j << ")\n"
                                                        << denoised.ascii;

  // Without the traversability layer (the paired run) the grass pair is a group of two: it stays.
  const StackRun without_layer = runStack({"traversability"});
  EXPECT_EQ(without_layer.lethal, cellsOf({post, grass})) << without_layer.ascii;
}

TEST(DenoiseLayerInAStack, TheFactoryBuildsItFromItsParams) {
  CostmapStack stack = CostmapStack::fromParams(ob::YamlParams::fromString(kStackParams, "stack.yaml"), "c");
  const auto* layer = stack.findLayer<DenoiseLayer>("denoise");
  ASSERT_NE(layer, nullptr);
  EXPECT_EQ(layer->config().minimal_group_size, 2);
  EXPECT_EQ(layer->config().group_connectivity_type, 8);
  EXPECT_EQ(stack.layered().getPlugins()[2].get(), layer) << "in plugin order";
  std::string bad = kStackParams;
  const std::size_t at = bad.find("minimal_group_size: 2");
  bad.replace(at, 21, "minimal_group_size: x");
  const auto line = 1 + std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  try {
    CostmapStack::fromParams(ob::YamlParams::fromString(bad, "stack.yaml"), "c");
    ADD_FAILURE() << "no error";
  } catch (const ob::UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              "stack.yaml:" + std::to_string(line) +
                  ": c.c.ros__parameters.denoise.minimal_group_size: expected an integer, "
                  "got \"x\"");
  }
}

}  // namespace
}  // namespace ob::costmap
