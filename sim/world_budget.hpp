#pragma once

#include <cstdint>
#include <string>

#include "common/yaml_params.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! What Scene::build would make of a world, counted from its config before anything is built.
struct WorldBudget {
  std::uint64_t objects = 0;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  //! Estimated memory [bytes]: every mesh held three times (the scene, Bullet's collision shapes
  //! and the renderer's buffers) plus a fixed cost per object.
  std::uint64_t bytes() const;
};

//! The estimate of `world` (exact counts of objects, vertices and triangles for the mesh
//! resolutions of sim/mesh.hpp, every tree slot counted as present).
WorldBudget estimateWorld(const WorldConfig& world);

//! Most grass and weed blades in one world (checked here at load time, and again by Scene::build).
inline constexpr std::size_t kMaxBlades = 5'000'000;

//! Largest estimated world memory a scenario may ask for [bytes] (4 GiB): far above any shipped
//! scenario (the default suite's largest is under 0.2 GiB) and below what one run may hold
//! when --jobs runs several.
inline constexpr std::uint64_t kMaxWorldBytes = 4ull << 30;

//! Throws UserError `FILE:LINE: world.KEY: expected a world of at most 4 GiB estimated ..., got
//! about N GiB (...)` naming the part of `world` (its YamlParams `params`) that weighs most.
//! Also throws the message Scene::build gives for more than kMaxBlades blades, before the build.
void checkWorldBudget(const WorldConfig& world, const YamlParams& params);

}  // namespace ob::sim
