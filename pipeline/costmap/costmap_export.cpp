#include "pipeline/costmap/costmap_export.hpp"

#include <array>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "common/atomic_file.hpp"
#include "msgs/image_png.hpp"

namespace ob::costmap {

const std::array<std::int8_t, 256>& costTranslationTable() {
  static const std::array<std::int8_t, 256> table = [] {
    std::array<std::int8_t, 256> t{};
    t[FREE_SPACE] = 0;
    t[INSCRIBED_INFLATED_OBSTACLE] = 99;
    t[LETHAL_OBSTACLE] = 100;
    t[NO_INFORMATION] = -1;
    // Regular costs 1..252 scale to 1..98.
    for (int i = 1; i < INSCRIBED_INFLATED_OBSTACLE; ++i)
      t[i] = static_cast<std::int8_t>(1 + (97 * (i - 1)) / 251);
    return t;
  }();
  return table;
}

OccupancyGrid costmapToOccupancyGrid(const Costmap2D& costmap, const std::string& frame_id,
                                     msgs::Time stamp) {
  OccupancyGrid grid;
  grid.header.frame_id = frame_id;
  grid.header.stamp = stamp;
  grid.resolution = static_cast<float>(costmap.getResolution());
  grid.width = costmap.getSizeInCellsX();
  grid.height = costmap.getSizeInCellsY();
  // Costmap2DPublisher: centre of cell (0, 0) minus half a cell, i.e. the costmap's origin.
  double wx = 0, wy = 0;
  costmap.mapToWorld(0, 0, wx, wy);
  grid.origin.position = {wx - costmap.getResolution() / 2, wy - costmap.getResolution() / 2, 0.0};
  const auto& table = costTranslationTable();
  grid.data.resize(costmap.data().size());
  for (std::size_t i = 0; i < grid.data.size(); ++i) grid.data[i] = table[costmap.data()[i]];
  return grid;
}

const std::array<Rgb, 256>& costmapPalette() {
  static const std::array<Rgb, 256> palette = [] {
    std::array<Rgb, 256> p{};
    p[0] = {255, 255, 255};  // free: transparent in RViz, white here
    for (int i = 1; i <= 98; ++i) {
      const auto v = static_cast<std::uint8_t>((255 * i) / 100);
      p[i] = {v, 0, static_cast<std::uint8_t>(255 - v)};
    }
    p[99] = {0, 255, 255};                                // inscribed: cyan
    p[100] = {255, 0, 255};                               // lethal: purple
    for (int i = 101; i <= 127; ++i) p[i] = {0, 255, 0};  // illegal positive values: green
    for (int i = 128; i <= 254; ++i) {                    // illegal negative values: red to yellow
      p[i] = {255, static_cast<std::uint8_t>((255 * (i - 128)) / (254 - 128)), 0};
    }
    p[255] = {0x70, 0x89, 0x86};  // -1, unknown
    return p;
  }();
  return palette;
}

std::string encodeCostmapPng(const Costmap2D& costmap) {
  const int rows = static_cast<int>(costmap.getSizeInCellsY()),
            cols = static_cast<int>(costmap.getSizeInCellsX());
  if (rows == 0 || cols == 0) throw std::invalid_argument("encodeCostmapPng: empty costmap");
  const auto& table = costTranslationTable();
  // The costmap's own palette (RViz's "costmap" scheme) in a palette PNG, read as RGBA: free
  // cells (palette index 0) are transparent, as RViz draws them; their colour stays white for
  // viewers that drop the alpha channel.
  static const auto colours = [] {
    std::array<std::uint8_t, 3 * 256> rgb{};
    for (std::size_t i = 0; i < 256; ++i) {
      const Rgb c = costmapPalette()[i];
      rgb[3 * i] = c.r;
      rgb[3 * i + 1] = c.g;
      rgb[3 * i + 2] = c.b;
    }
    return rgb;
  }();
  static const auto alpha = [] {
    std::array<std::uint8_t, 256> a{};
    a.fill(255);
    a[0] = 0;
    return a;
  }();
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  const unsigned char* cells = costmap.getCharMap();
  for (int y = 0; y < rows; ++y) {  // the image's top row is the map's last
    const unsigned char* cell =
        cells + static_cast<std::size_t>(rows - 1 - y) * static_cast<std::size_t>(cols);
    std::uint8_t* out = indices.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(cols);
    for (int x = 0; x < cols; ++x) out[x] = static_cast<std::uint8_t>(table[cell[x]]);
  }
  return msgs::encodeIndexedPng(indices, static_cast<std::uint32_t>(cols), static_cast<std::uint32_t>(rows),
                                colours, alpha);
}

EncodedMap encodeCostmapAsMap(const Costmap2D& costmap, const std::string& frame_id,
                              const MapSaveParameters& save_parameters) {
  return encodeMap(costmapToOccupancyGrid(costmap, frame_id), save_parameters);
}

MapReadBack compareReadBack(const Costmap2D& costmap, const OccupancyGrid& loaded) {
  if (loaded.width != costmap.getSizeInCellsX() || loaded.height != costmap.getSizeInCellsY() ||
      loaded.data.size() != costmap.data().size()) {
    throw std::invalid_argument("compareReadBack: the map is not the costmap's size");
  }
  const auto& table = costTranslationTable();
  MapReadBack r;
  // Both are row-major from the lowest y, so index i is the same cell in each.
  for (std::size_t i = 0; i < loaded.data.size(); ++i) {
    const int value = loaded.data[i];
    const std::uint8_t cost = costmap.data()[i];
    r.free += value == OCC_GRID_FREE;
    r.occupied += value == OCC_GRID_OCCUPIED;
    r.intermediate += value > OCC_GRID_FREE && value < OCC_GRID_OCCUPIED;
    r.unknown += value == OCC_GRID_UNKNOWN;
    r.known_became_unknown += value == OCC_GRID_UNKNOWN && cost != NO_INFORMATION;
    r.changed += value != table[cost];
  }
  return r;
}

CostmapFiles writeCostmapFiles(const Costmap2D& costmap, const std::string& frame_id, const std::string& dir,
                               MapMode mode) {
  const std::filesystem::path folder(dir);
  MapSaveParameters sp;
  sp.mode = mode;
  // map_saver's default format for scale is png, which would take costmap.png's name: the scale
  // image gets its own, and the YAML (which names its image) stays costmap.yaml in every mode.
  sp.map_file_name = (folder / (mode == MapMode::Scale ? "costmap_scale" : "costmap")).string();
  const EncodedMap map = encodeCostmapAsMap(costmap, frame_id, sp);
  const std::string png = encodeCostmapPng(costmap);
  CostmapFiles files{map.image_path, (folder / "costmap.yaml").string(), (folder / "costmap.png").string()};
  ob::writeFileAtomic(files.map_image_path, map.image_bytes);
  ob::writeFileAtomic(files.map_yaml_path, map.yaml_text);
  ob::writeFileAtomic(files.png_path, png);
  return files;
}

}  // namespace ob::costmap
