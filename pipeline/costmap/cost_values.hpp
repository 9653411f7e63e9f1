#pragma once

#include <cstdint>

namespace ob::costmap {

// Cost values of a costmap cell, as nav2_costmap_2d/cost_values.hpp defines them.
inline constexpr std::uint8_t NO_INFORMATION = 255;
inline constexpr std::uint8_t LETHAL_OBSTACLE = 254;
inline constexpr std::uint8_t INSCRIBED_INFLATED_OBSTACLE = 253;
inline constexpr std::uint8_t MAX_NON_OBSTACLE = 252;
inline constexpr std::uint8_t FREE_SPACE = 0;

}  // namespace ob::costmap
