#include "tests/pipeline/perception/ground_frame.hpp"

#include <cmath>

#include "msgs/labels.hpp"
#include "pipeline/perception/rigid_transform.hpp"

namespace ob::test {

GroundFrame renderGroundFrame(const msgs::Pose& cam, double gx0, double gy0, double gx1, double gy1,
                              double res) {
  GroundFrame g;
  const std::uint32_t w = 160, h = 100;
  g.frame = makeSyntheticFrame({w, h}, 7);  // for its camera info and image buffers
  auto& f = g.frame;
  const double fx = f.camera_info.fx(), fy = f.camera_info.fy(), cx = f.camera_info.cx(),
               cy = f.camera_info.cy();
  for (std::uint32_t v = 0; v < h; ++v) {
    for (std::uint32_t u = 0; u < w; ++u) {
      // The pixel's ray with optical z = 1, in odom.
      const msgs::Vector3 dir = perception::rotate(cam.orientation, {(u - cx) / fx, (v - cy) / fy, 1.0});
      std::uint16_t depth_mm = 0;
      auto label = msgs::Label::kSky;
      if (dir.z < -1e-6) {
        const double z_optical = -cam.position.z / dir.z;  // ray parameter to the ground = optical depth
        const double px = cam.position.x + z_optical * dir.x, py = cam.position.y + z_optical * dir.y;
        if (z_optical < 30.0) {
          depth_mm = static_cast<std::uint16_t>(std::lround(z_optical * 1000.0));
          const double margin = 0.01;
          const bool grass = px > gx0 + margin && px < gx1 - margin && py > gy0 + margin && py < gy1 - margin;
          label = grass ? msgs::Label::kGrass : msgs::Label::kGround;
          if (grass)
            g.grass_cells.insert(
                {static_cast<int>(std::floor(px / res)), static_cast<int>(std::floor(py / res))});
        }
      }
      f.depth.row<std::uint16_t>(v)[u] = depth_mm;
      f.labels.row<std::uint8_t>(v)[u] = static_cast<std::uint8_t>(label);
    }
  }
  return g;
}

}  // namespace ob::test
