#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace ob::msgs {

//! Per-pixel semantic classes of the label image the camera renders beside RGB and depth
//! (encoding 8UC1, one id per pixel). The one table of ids, names and display colours: the
//! simulator writes these ids, the oracle segmenter and the metrics read them.
enum class Label : std::uint8_t {
  kSky = 0,
  kGround = 1,
  kGrass = 2,
  kWeeds = 3,
  kBush = 4,
  kTrunk = 5,
  kCanopy = 6,
  kRock = 7,
  kObstacle = 8,  // posts, crates, fallen branches
};
inline constexpr int kLabelCount = 9;

//! The paper's segmentation classes (its code: class 1 traversable, class 0 obstacle), plus the
//! "do not care" remainder of its annotations.
enum class SegClass : std::uint8_t {
  kObstacle = 0,
  kTraversable = 1,
  kBackground = 2,
};

struct LabelInfo {
  Label id;
  std::string_view name;
  std::array<std::uint8_t, 3> rgb;  // display colour of label PNGs and overlays
  SegClass seg_class;               // what a perfect segmenter calls this label
};

inline constexpr std::array<LabelInfo, kLabelCount> kLabelTable = {{
    {Label::kSky, "sky", {135, 206, 235}, SegClass::kBackground},
    {Label::kGround, "ground", {139, 115, 85}, SegClass::kBackground},
    {Label::kGrass, "grass", {80, 200, 60}, SegClass::kTraversable},
    {Label::kWeeds, "weeds", {180, 220, 50}, SegClass::kTraversable},
    {Label::kBush, "bush", {30, 110, 40}, SegClass::kObstacle},
    {Label::kTrunk, "trunk", {110, 60, 20}, SegClass::kObstacle},
    {Label::kCanopy, "canopy", {20, 70, 20}, SegClass::kObstacle},
    {Label::kRock, "rock", {128, 128, 128}, SegClass::kObstacle},
    {Label::kObstacle, "obstacle", {220, 40, 40}, SegClass::kObstacle},
}};

constexpr const LabelInfo& labelInfo(Label l) { return kLabelTable[static_cast<std::size_t>(l)]; }
constexpr SegClass segClassOf(std::uint8_t label_id) {
  return label_id < kLabelCount ? kLabelTable[label_id].seg_class : SegClass::kBackground;
}

}  // namespace ob::msgs
