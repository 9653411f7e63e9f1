#pragma once
// Headless OpenGL rendering of the scene with OSMesa (Mesa's llvmpipe, no X display, no GPU):
// colour, metric depth and per-pixel object id + label in ONE pass into three render targets of
// a framebuffer object (GL 3.3 core context). GL stays inside renderer.cpp.
//
// Threads: llvmpipe rasterises with LP_NUM_THREADS worker threads (0 = everything on the calling
// thread). The variable is read once per process, when the first context is created; the
// Renderer sets it from RenderSettings::threads unless the environment already defines it.
// Output does not depend on the thread count.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/camera_model.hpp"
#include "sim/scene.hpp"
#include "sim/sensor_config.hpp"

namespace ob::sim {

struct RenderSettings {
  PinholeIntrinsics intrinsics;
  double near_clip = 0.05;  // [m]
  double far_clip = 120.0;  // [m]
  SunConfig sun;
  int shadow_map_size = 2048;  // [texels]
  int threads = 0;             // LP_NUM_THREADS when the environment does not set it
};

//! One rendered frame. Row 0 is the top row of the image (as sensor_msgs/Image).
struct RenderOutput {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;       // 3 bytes per pixel, sRGB
  std::vector<float> depth;            // [m] optical-frame z of the surface; 0 = nothing (sky)
  std::vector<std::uint8_t> labels;    // msgs::Label per pixel (0 = sky)
  std::vector<std::uint32_t> objects;  // Scene object id per pixel (0 = sky)
};

class Renderer {
 public:
  //! Builds the GL meshes from the scene (the same triangles the collision world holds), and
  //! renders the sun's shadow map and the ground's light map once (the scene is static). Throws
  //! std::runtime_error when no suitable GL context can be created.
  Renderer(const Scene& scene, const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  //! Renders from the camera optical frame `camera_in_world` (z forward, x right, y down). The
  //! image is noise-free; sensor noise is the camera's business (sim/camera.hpp).
  void render(const Eigen::Isometry3d& camera_in_world, RenderOutput& out);

  const RenderSettings& settings() const { return settings_; }
  //! GL_VENDOR, GL_RENDERER and GL_VERSION of the context, e.g.
  //! "Mesa/X.org | llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6".
  std::string glInfo() const;
  //! Triangles submitted in the last render() after frustum culling.
  std::size_t lastTriangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderSettings settings_;
};

}  // namespace ob::sim
