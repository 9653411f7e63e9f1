#pragma once
// Label and class images as ASCII art for the perception tests: one character per pixel, the
// first row the top image row (v = 0).
//   label art:  '.' ground  's' sky  'g' grass  'w' weeds  'b' bush  't' trunk  'c' canopy
//               'r' rock  'o' obstacle (msgs::Label)
//   class art:  'g' traversable  't' obstacle  '.' background (msgs::SegClass)
//   mask art:   '#' inside an instance's mask, anything else outside

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "msgs/image.hpp"
#include "msgs/labels.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::test {

inline msgs::Label labelOfChar(char c) {
  switch (c) {
    case '.':
      return msgs::Label::kGround;
    case 's':
      return msgs::Label::kSky;
    case 'g':
      return msgs::Label::kGrass;
    case 'w':
      return msgs::Label::kWeeds;
    case 'b':
      return msgs::Label::kBush;
    case 't':
      return msgs::Label::kTrunk;
    case 'c':
      return msgs::Label::kCanopy;
    case 'r':
      return msgs::Label::kRock;
    case 'o':
      return msgs::Label::kObstacle;
    default:
      throw std::invalid_argument(std::string("label art: unknown character '") + c + "'");
  }
}

//! An 8UC1 label image (msgs::Label ids) from rows of label art, all of the same length.
inline msgs::Image labelArt(const std::vector<std::string>& rows) {
  auto im = msgs::Image::make(static_cast<std::uint32_t>(rows.at(0).size()),
                              static_cast<std::uint32_t>(rows.size()), msgs::encodings::k8UC1);
  for (std::size_t v = 0; v < rows.size(); ++v) {
    if (rows[v].size() != rows[0].size()) throw std::invalid_argument("label art: rows of different length");
    for (std::size_t u = 0; u < rows[v].size(); ++u)
      im.row<std::uint8_t>(static_cast<std::uint32_t>(v))[u] =
          static_cast<std::uint8_t>(labelOfChar(rows[v][u]));
  }
  return im;
}

//! An 8UC1 image of msgs::SegClass values as class art, one line per row.
inline std::string classArt(const msgs::Image& classes) {
  std::string s;
  for (std::uint32_t v = 0; v < classes.height; ++v) {
    for (std::uint32_t u = 0; u < classes.width; ++u) {
      const auto c = static_cast<msgs::SegClass>(classes.row<std::uint8_t>(v)[u]);
      s += c == msgs::SegClass::kTraversable ? 'g' : c == msgs::SegClass::kObstacle ? 't' : '.';
    }
    s += '\n';
  }
  return s;
}

//! Rows joined with '\n' after each, as classArt() prints them.
inline std::string joinRows(const std::vector<std::string>& rows) {
  std::string s;
  for (const auto& r : rows) s += r + "\n";
  return s;
}

//! An instance of `cls` whose mask is the '#' of `rows`, its top-left pixel at (x, y).
inline perception::Instance instanceArt(msgs::SegClass cls, float confidence, int x, int y,
                                        const std::vector<std::string>& rows) {
  perception::Instance inst;
  inst.seg_class = cls;
  inst.confidence = confidence;
  inst.mask_roi = {x, y, static_cast<int>(rows[0].size()), static_cast<int>(rows.size())};
  inst.mask = msgs::Image::make(static_cast<std::uint32_t>(rows[0].size()),
                                static_cast<std::uint32_t>(rows.size()), msgs::encodings::k8UC1);
  for (std::size_t v = 0; v < rows.size(); ++v)
    for (std::size_t u = 0; u < rows[v].size(); ++u)
      inst.mask.row<std::uint8_t>(static_cast<std::uint32_t>(v))[u] = rows[v][u] == '#' ? 255 : 0;
  return inst;
}

}  // namespace ob::test
