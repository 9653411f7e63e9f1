#pragma once
// ASCII-art costmaps for tests (STYLE.md rule 6). The first text row is the TOP of the map
// (largest y), as a map is drawn; each character is one cell:
//   '.' FREE_SPACE (0)   '#' LETHAL_OBSTACLE (254)   'I' INSCRIBED (253)   '?' NO_INFORMATION (255)
//   '0'..'9' a cost of 25 * digit (so '4' = 100)      'S', 'G' free cells, found with findChar()
// toAscii() prints a costmap back the same way (other costs as 'o' when < 253), so a failing test
// shows input, output and expected side by side.

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/costmap/costmap_2d.hpp"

namespace ob::test {

inline std::vector<std::string> splitRows(const std::string& art) {
  std::vector<std::string> rows;
  std::istringstream in(art);
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    const auto e = line.find_last_not_of(" \t");
    rows.push_back(line.substr(b, e - b + 1));
  }
  return rows;
}

inline std::uint8_t costOfChar(char c) {
  switch (c) {
    case '.':
    case 'S':
    case 'G':
      return costmap::FREE_SPACE;
    case '#':
      return costmap::LETHAL_OBSTACLE;
    case 'I':
      return costmap::INSCRIBED_INFLATED_OBSTACLE;
    case '?':
      return costmap::NO_INFORMATION;
    default:
      if (c >= '0' && c <= '9') return static_cast<std::uint8_t>(25 * (c - '0'));
      throw std::invalid_argument(std::string("ascii costmap: unknown cell character '") + c + "'");
  }
}

inline char charOfCost(std::uint8_t cost) {
  switch (cost) {
    case costmap::FREE_SPACE:
      return '.';
    case costmap::LETHAL_OBSTACLE:
      return '#';
    case costmap::INSCRIBED_INFLATED_OBSTACLE:
      return 'I';
    case costmap::NO_INFORMATION:
      return '?';
    default:
      if (cost % 25 == 0 && cost / 25 <= 9) return static_cast<char>('0' + cost / 25);
      return 'o';
  }
}

//! A costmap from ASCII art; origin and resolution as given.
inline costmap::Costmap2D fromAscii(const std::string& art, double resolution = 1.0, double origin_x = 0.0,
                                    double origin_y = 0.0) {
  const auto rows = splitRows(art);
  if (rows.empty()) throw std::invalid_argument("ascii costmap: empty art");
  const unsigned w = static_cast<unsigned>(rows.front().size());
  const unsigned h = static_cast<unsigned>(rows.size());
  costmap::Costmap2D map(w, h, resolution, origin_x, origin_y);
  for (unsigned r = 0; r < h; ++r) {
    if (rows[r].size() != w) throw std::invalid_argument("ascii costmap: rows of different length");
    for (unsigned x = 0; x < w; ++x) map.setCost(x, h - 1 - r, costOfChar(rows[r][x]));
  }
  return map;
}

//! The map as ASCII art (top row first), one row per line.
inline std::string toAscii(const costmap::Costmap2D& map) {
  std::string out;
  for (unsigned r = 0; r < map.getSizeInCellsY(); ++r) {
    const unsigned y = map.getSizeInCellsY() - 1 - r;
    for (unsigned x = 0; x < map.getSizeInCellsX(); ++x) out += charOfCost(map.getCost(x, y));
    out += '\n';
  }
  return out;
}

//! Normalises art (trims indentation) so it compares equal to toAscii().
inline std::string normalize(const std::string& art) {
  std::string out;
  for (const auto& r : splitRows(art)) out += r + "\n";
  return out;
}

//! Cell of the first occurrence of `c` in the art (e.g. 'S', 'G').
inline costmap::MapLocation findChar(const std::string& art, char c) {
  const auto rows = splitRows(art);
  for (unsigned r = 0; r < rows.size(); ++r) {
    const auto x = rows[r].find(c);
    if (x != std::string::npos) return {static_cast<unsigned>(x), static_cast<unsigned>(rows.size() - 1 - r)};
  }
  throw std::invalid_argument(std::string("ascii costmap: no '") + c + "' in art");
}

}  // namespace ob::test
