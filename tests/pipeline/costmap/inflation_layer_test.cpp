#include "pipeline/costmap/inflation_layer.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <map>
#include <random>

#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/pipeline/costmap/costmap_test_util.hpp"

namespace ob::costmap {
namespace {

using test::fromAscii;
using test::normalize;
using test::toAscii;

//! A master grid with an inflation layer; the footprint is a square of half-width `inscribed`,
//! so the inscribed radius is exactly `inscribed`.
struct InflationFixture {
  InflationFixture(unsigned size_x, unsigned size_y, double resolution, InflationLayerConfig config,
                   double inscribed)
      : layered("map", false, false) {
    layered.resizeMap(size_x, size_y, resolution, 0.0, 0.0);
    layer = &test::addLayer<InflationLayer>(layered, "inflation_layer", config);
    layered.setFootprint(
        {{inscribed, inscribed}, {inscribed, -inscribed}, {-inscribed, -inscribed}, {-inscribed, inscribed}});
  }
  //! Inflates `master` over the window [min_i, max_i) x [min_j, max_j) (default: all of it).
  void inflate(Costmap2D& master, int min_i = 0, int min_j = 0, int max_i = INT_MAX, int max_j = INT_MAX) {
    layer->updateCosts(master, min_i, min_j, std::min<int>(max_i, static_cast<int>(master.getSizeInCellsX())),
                       std::min<int>(max_j, static_cast<int>(master.getSizeInCellsY())));
  }
  LayeredCostmap layered;
  InflationLayer* layer = nullptr;
};

InflationLayerConfig config(double radius, double cost_scaling_factor, bool inflate_unknown = false,
                            bool inflate_around_unknown = false) {
  InflationLayerConfig c;
  c.inflation_radius = radius;
  c.cost_scaling_factor = cost_scaling_factor;
  c.inflate_unknown = inflate_unknown;
  c.inflate_around_unknown = inflate_around_unknown;
  return c;
}

TEST(InflationLayer, CostsAtKnownDistancesMatchTheFormula) {
  // 0.05 m cells, inscribed radius 0.345 m (the padded Husky), cost_scaling_factor 3.0, radius
  // 0.70 m = 14 cells: cost(d) = 252 exp(-3 (0.05 d - 0.345)) truncated, for 6.9 < d <= 14.
  InflationFixture f(41, 41, 0.05, config(0.70, 3.0), 0.345);
  EXPECT_EQ(f.layer->cellInflationRadius(), 14U);
  EXPECT_DOUBLE_EQ(f.layer->inscribedRadius(), 0.345);
  Costmap2D master(41, 41, 0.05, 0.0, 0.0);
  master.setCost(20, 20, LETHAL_OBSTACLE);
  f.inflate(master);
  struct Known {
    unsigned dx, dy;
    int cost;  // from the formula, by hand
  };
  for (const Known& k : {Known{0, 0, 254},   // the obstacle
                         Known{6, 0, 253},   // 0.300 m <= 0.345 m: inscribed
                         Known{6, 3, 253},   // 0.335 m
                         Known{7, 0, 248},   // 0.350 m: 252 e^-0.015 = 248.2
                         Known{5, 5, 245},   // 0.354 m: 252 e^-0.0257 = 245.6
                         Known{10, 0, 158},  // 0.500 m: 252 e^-0.465 = 158.3
                         Known{0, 14, 86},   // 0.700 m: 252 e^-1.065 = 86.9, the last cell
                         Known{14, 1, 0},    // 14.04 cells: beyond the radius
                         Known{20, 20, 0}}) {
    EXPECT_EQ(master.getCost(20 + k.dx, 20 + k.dy), k.cost) << "offset (" << k.dx << ", " << k.dy << ")";
    EXPECT_EQ(master.getCost(20 - k.dx, 20 - k.dy), k.cost) << "offset (-" << k.dx << ", -" << k.dy << ")";
  }
  EXPECT_EQ(f.layer->computeCost(0.0), LETHAL_OBSTACLE);
  EXPECT_EQ(f.layer->computeCost(6.8), INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(f.layer->computeCost(10.0), 158);
  // Every cell against the formula.
  for (unsigned y = 0; y < 41; ++y) {
    for (unsigned x = 0; x < 41; ++x) {
      const double d = std::hypot(static_cast<double>(x) - 20.0, static_cast<double>(y) - 20.0);
      const int expected = d == 0              ? 254
                           : d * 0.05 <= 0.345 ? 253
                           : d > 14            ? 0
                                    : static_cast<int>(252.0 * std::exp(-3.0 * (d * 0.05 - 0.345)));
      ASSERT_EQ(master.getCost(x, y), expected) << "cell (" << x << ", " << y << "), d " << d << " cells";
    }
  }
}

TEST(InflationLayer, KeepsTheMaximumOfOverlappingObstacles) {
  InflationFixture f(9, 1, 1.0, config(3.0, 1.0), 1.0);
  Costmap2D master = fromAscii("#.......#");
  f.inflate(master);
  // d = 1 is inscribed (253), d = 2: 252 e^-1 = 92, d = 3: 252 e^-2 = 34, d = 4: beyond.
  const std::vector<int> expected = {254, 253, 92, 34, 0, 34, 92, 253, 254};
  for (unsigned x = 0; x < 9; ++x) EXPECT_EQ(master.getCost(x, 0), expected[x]) << "x " << x;
}

TEST(InflationLayer, UnknownCellsTakeOnlyLethalOrInscribedCostsUnlessInflateUnknown) {
  // Inscribed radius 1 cell, radius 2 cells: d = 1 -> 253, d = sqrt 2 -> 166, d = 2 -> 92.
  const std::string input = R"(
    ?????
    ??#??
    ?????
  )";
  for (bool inflate_unknown : {false, true}) {
    InflationFixture f(5, 3, 1.0, config(2.0, 1.0, inflate_unknown), 1.0);
    Costmap2D master = fromAscii(input);
    f.inflate(master);
    EXPECT_EQ(master.getCost(2, 1), LETHAL_OBSTACLE);
    EXPECT_EQ(master.getCost(1, 1), INSCRIBED_INFLATED_OBSTACLE);
    EXPECT_EQ(master.getCost(1, 0), inflate_unknown ? 166 : NO_INFORMATION)
        << test::sideBySide(input, master, "");
    EXPECT_EQ(master.getCost(0, 1), inflate_unknown ? 92 : NO_INFORMATION);
  }
}

TEST(InflationLayer, InflateAroundUnknownMakesUnknownCellsSources) {
  const std::string input = R"(
    ?....
    .....
  )";
  for (bool around : {false, true}) {
    InflationFixture f(5, 2, 1.0, config(2.0, 1.0, false, around), 1.0);
    Costmap2D master = fromAscii(input);
    f.inflate(master);
    // The unknown source itself gets the cost of distance 0, as in Humble.
    EXPECT_EQ(master.getCost(0, 1), around ? LETHAL_OBSTACLE : NO_INFORMATION);
    EXPECT_EQ(master.getCost(1, 1), around ? 253 : 0);
    EXPECT_EQ(master.getCost(2, 1), around ? 92 : 0);
    EXPECT_EQ(master.getCost(1, 0), around ? 166 : 0);
  }
}

TEST(InflationLayer, WritesOnlyInsideTheWindowButSeesSourcesAroundIt) {
  InflationFixture f(10, 1, 1.0, config(3.0, 1.0), 1.0);
  Costmap2D master = fromAscii("#.........");
  f.inflate(master, 2, 0, 6, 1);  // the source at x = 0 is 2 cells left of the window
  const std::vector<int> expected = {254, 0, 92, 34, 0, 0, 0, 0, 0, 0};
  for (unsigned x = 0; x < 10; ++x) EXPECT_EQ(master.getCost(x, 0), expected[x]) << "x " << x;
}

TEST(InflationLayer, BoundsGrowByTheRadiusAndCoverThePreviousUpdate) {
  InflationFixture f(10, 10, 1.0, config(2.0, 1.0), 1.0);
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  // The footprint was just set: the first update inflates everything.
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_EQ(min_x, std::numeric_limits<double>::lowest());
  EXPECT_EQ(max_x, std::numeric_limits<double>::max());
  min_x = 4.0, min_y = 4.0, max_x = 5.0, max_y = 5.0;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  min_x = 6.0, min_y = 6.0, max_x = 7.0, max_y = 7.0;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_EQ(min_x, 4.0 - 2.0);
  EXPECT_EQ(min_y, 4.0 - 2.0);
  EXPECT_EQ(max_x, 7.0 + 2.0);
  EXPECT_EQ(max_y, 7.0 + 2.0);
}

// --- Humble's algorithm, ported the plain way, as a reference for the layer ----------------

struct ReferenceParams {
  double resolution, inscribed, cost_scaling_factor, radius;
  bool inflate_unknown, inflate_around_unknown;
};

//! Humble's InflationLayer::updateCosts written as directly as possible: a map from squared
//! distance to a FIFO of cells (each with the source it inherited), vector<bool> seen, costs from
//! the formula. Distance bins that are already behind the wave are never revisited, as in Humble.
void referenceInflate(Costmap2D& master, int min_i, int min_j, int max_i, int max_j,
                      const ReferenceParams& p) {
  const int size_x = static_cast<int>(master.getSizeInCellsX()),
            size_y = static_cast<int>(master.getSizeInCellsY());
  const int r = static_cast<int>(std::ceil(p.radius / p.resolution));
  auto cost_of = [&](double d) -> std::uint8_t {
    if (d == 0) return LETHAL_OBSTACLE;
    if (d * p.resolution <= p.inscribed) return INSCRIBED_INFLATED_OBSTACLE;
    return static_cast<std::uint8_t>(252 *
                                     std::exp(-p.cost_scaling_factor * (d * p.resolution - p.inscribed)));
  };
  struct Cell {
    int x, y, sx, sy;
  };
  std::map<int, std::vector<Cell>> bins;
  std::vector<bool> seen(master.data().size(), false);
  const int wx0 = std::max(0, min_i - r), wy0 = std::max(0, min_j - r);
  const int wx1 = std::min(size_x, max_i + r), wy1 = std::min(size_y, max_j + r);
  for (int j = wy0; j < wy1; ++j) {
    for (int i = wx0; i < wx1; ++i) {
      const auto c = master.getCost(static_cast<unsigned>(i), static_cast<unsigned>(j));
      if (c == LETHAL_OBSTACLE || (p.inflate_around_unknown && c == NO_INFORMATION))
        bins[0].push_back({i, j, i, j});
    }
  }
  for (auto it = bins.begin(); it != bins.end(); ++it) {
    for (std::size_t k = 0; k < it->second.size(); ++k) {
      const Cell cell = it->second[k];
      const auto index = static_cast<std::size_t>(cell.y) * size_x + cell.x;
      if (seen[index]) continue;
      seen[index] = true;
      const std::uint8_t cost = cost_of(std::hypot(cell.x - cell.sx, cell.y - cell.sy));
      const auto ux = static_cast<unsigned>(cell.x), uy = static_cast<unsigned>(cell.y);
      const std::uint8_t old = master.getCost(ux, uy);
      if (cell.x >= min_i && cell.y >= min_j && cell.x < max_i && cell.y < max_j) {
        if (old == NO_INFORMATION && (p.inflate_unknown ? cost > 0 : cost >= INSCRIBED_INFLATED_OBSTACLE)) {
          master.setCost(ux, uy, cost);
        } else {
          master.setCost(ux, uy, std::max(old, cost));
        }
      }
      const int nx[4] = {cell.x - 1, cell.x, cell.x + 1, cell.x};
      const int ny[4] = {cell.y, cell.y - 1, cell.y, cell.y + 1};
      for (int n = 0; n < 4; ++n) {
        if (nx[n] < 0 || ny[n] < 0 || nx[n] >= size_x || ny[n] >= size_y) continue;
        if (seen[static_cast<std::size_t>(ny[n]) * size_x + nx[n]]) continue;
        const int sq = (nx[n] - cell.sx) * (nx[n] - cell.sx) + (ny[n] - cell.sy) * (ny[n] - cell.sy);
        if (std::sqrt(static_cast<double>(sq)) > r) continue;
        bins[sq].push_back({nx[n], ny[n], cell.sx, cell.sy});
      }
    }
  }
}

//! A random map: lethal cells with probability `lethal`, unknown with `unknown`, some costs.
Costmap2D randomMap(std::uint64_t seed, unsigned w, unsigned h, double resolution, double lethal,
                    double unknown) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Costmap2D map(w, h, resolution, 0.0, 0.0);
  for (unsigned y = 0; y < h; ++y) {
    for (unsigned x = 0; x < w; ++x) {
      const double v = u(rng);
      if (v < lethal) {
        map.setCost(x, y, LETHAL_OBSTACLE);
      } else if (v < lethal + unknown) {
        map.setCost(x, y, NO_INFORMATION);
      } else if (v < lethal + unknown + 0.05) {
        map.setCost(x, y, static_cast<std::uint8_t>(u(rng) * 252));
      }
    }
  }
  return map;
}

TEST(InflationLayer, SameCostsAsAPlainPortOfHumblesAlgorithmOnRandomMaps) {
  int cases = 0;
  for (const ReferenceParams p : {ReferenceParams{0.05, 0.345, 3.0, 0.70, false, false},
                                  ReferenceParams{0.05, 0.10, 10.0, 0.55, true, false},
                                  ReferenceParams{0.10, 0.22, 1.0, 0.60, false, true},
                                  ReferenceParams{0.05, 0.345, 3.0, 0.30, true, true},
                                  ReferenceParams{0.05, 0.345, 1.0, 2.00, false, false}}) {
    for (const double lethal : {0.002, 0.01, 0.05, 0.2}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Costmap2D input = randomMap(seed * 7919 + static_cast<std::uint64_t>(lethal * 1000), 64, 48,
                                          p.resolution, lethal, 0.02);
        InflationFixture f(
            64, 48, p.resolution,
            config(p.radius, p.cost_scaling_factor, p.inflate_unknown, p.inflate_around_unknown),
            p.inscribed);
        for (const auto& window : {std::array<int, 4>{0, 0, 64, 48}, std::array<int, 4>{10, 5, 40, 30}}) {
          Costmap2D layer_out = input, reference_out = input;
          f.inflate(layer_out, window[0], window[1], window[2], window[3]);
          referenceInflate(reference_out, window[0], window[1], window[2], window[3], p);
          ASSERT_EQ(layer_out.data(), reference_out.data())
              << "seed " << seed << ", lethal " << lethal << ", radius " << p.radius << ", window "
              << window[0] << "," << window[1] << "," << window[2] << "," << window[3] << "\ninput:\n"
              << toAscii(input) << "layer:\n"
              << toAscii(layer_out) << "reference:\n"
              << toAscii(reference_out);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 5 * 4 * 3 * 2);
}

//! The benchmark's stress case at a testable size: 2 % random lethal cells (nearly every cell
//! within the radius of several sources, so the wave's bins and the duplicate-copy bookkeeping
//! are busiest), the benchmark's parameters and a radius of 30 cells; one layer reused for
//! several updates (whole map, then windows on the map's edges and corners), each compared cell
//! by cell with the plain port.
TEST(InflationLayer, SameCostsAsThePlainPortOnDenseRandomMapsWithReusedBuffers) {
  constexpr unsigned kW = 240, kH = 180;
  for (const ReferenceParams p : {ReferenceParams{0.05, 0.345, 3.0, 0.70, false, false},
                                  ReferenceParams{0.05, 0.345, 1.0, 1.50, true, true}}) {
    InflationFixture f(kW, kH, p.resolution,
                       config(p.radius, p.cost_scaling_factor, p.inflate_unknown, p.inflate_around_unknown),
                       p.inscribed);
    int compared = 0;
    for (std::uint64_t seed = 11; seed <= 12; ++seed) {
      const Costmap2D input = randomMap(seed, kW, kH, p.resolution, 0.02, 0.01);
      for (const auto& window :
           {std::array<int, 4>{0, 0, int(kW), int(kH)}, std::array<int, 4>{0, 0, 37, 29},
            std::array<int, 4>{200, 150, int(kW), int(kH)}, std::array<int, 4>{60, 0, 190, 100}}) {
        Costmap2D layer_out = input, reference_out = input;
        f.inflate(layer_out, window[0], window[1], window[2], window[3]);
        referenceInflate(reference_out, window[0], window[1], window[2], window[3], p);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < layer_out.data().size(); ++i)
          differ += layer_out.data()[i] != reference_out.data()[i];
        ASSERT_EQ(differ, 0u) << "seed " << seed << ", radius " << p.radius << ", window " << window[0] << ","
                              << window[1] << "," << window[2] << "," << window[3];
        ++compared;
      }
    }
    EXPECT_EQ(compared, 8);
  }
}

TEST(InflationLayer, HumblesWaveNeverOverestimatesTheExactCostAndRarelyDiffers) {
  // The wave inherits a source from a neighbour, so a cell's distance is never shorter than the
  // true distance to the nearest lethal cell: its cost is never higher than the exact one. Where
  // it is lower, Nav2 Humble has the same (small) error.
  const ReferenceParams p{0.05, 0.345, 3.0, 0.70, false, false};
  std::size_t cells = 0, differ = 0;
  for (const double lethal : {0.002, 0.01, 0.05}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      Costmap2D master = randomMap(seed, 80, 60, p.resolution, lethal, 0.0);
      std::vector<std::pair<int, int>> sources;
      for (unsigned y = 0; y < 60; ++y) {
        for (unsigned x = 0; x < 80; ++x) {
          if (master.getCost(x, y) == LETHAL_OBSTACLE) sources.emplace_back(x, y);
        }
      }
      const Costmap2D input = master;
      InflationFixture f(80, 60, p.resolution, config(p.radius, p.cost_scaling_factor), p.inscribed);
      f.inflate(master);
      for (unsigned y = 0; y < 60; ++y) {
        for (unsigned x = 0; x < 80; ++x) {
          double best = 1e9;
          for (const auto& [sx, sy] : sources) best = std::min(best, std::hypot(int(x) - sx, int(y) - sy));
          const int exact = std::max<int>(input.getCost(x, y), best <= 14 ? f.layer->computeCost(best) : 0);
          ASSERT_LE(master.getCost(x, y), exact) << "cell (" << x << ", " << y << ")";
          differ += master.getCost(x, y) != exact;
          ++cells;
        }
      }
    }
  }
  EXPECT_LT(static_cast<double>(differ) / static_cast<double>(cells), 0.002) << differ << " of " << cells;
}

}  // namespace
}  // namespace ob::costmap
