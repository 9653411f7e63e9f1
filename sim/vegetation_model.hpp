#pragma once
// How a LiDAR beam fares inside vegetation (perception.md, "LiDAR in vegetation"): a patch of
// stems with density n [1/m²] and width d, hit by a beam of width w, lets a path of length x
// through with probability exp(−k·n·(d + w)·x); the first return inside it is at an
// exponentially distributed depth. Foliage (bushes, canopies) has a constant extinction
// coefficient instead. Stems only block the beam where they are taller than it: a beam at height
// z above the ground sees the density n·P(h > z) of the patch's (truncated normal) heights.
//
// The model works on the scene's VegetationVolume list, not on the blade meshes: the rendered
// blades are a visual sample (~10² per m²) of swards whose real stems (10³–10⁴ per m², mm wide)
// no ray cast could resolve, and the beam (8 mm + 15 mrad) is wider than a stem.

#include <cstdint>
#include <limits>
#include <vector>

#include "common/random.hpp"
#include "sim/collision_world.hpp"
#include "sim/scene.hpp"

namespace ob::sim {

//! Beam diameter w(s) = exit_diameter + divergence·s at distance s [m] from the sensor.
struct BeamModel {
  double exit_diameter = 0.008;  // [m]
  double divergence = 0.015;     // [rad]
  double width(double s) const { return exit_diameter + divergence * s; }
};

class VegetationModel {
 public:
  explicit VegetationModel(const Scene& scene);

  struct Return {
    double distance = std::numeric_limits<double>::infinity();  // [m] along the ray
    std::uint32_t object_id = 0;
  };

  //! Indices of the volumes whose bounding box comes within `radius` [m] of `centre` (2-D):
  //! the candidates of one scan.
  std::vector<std::size_t> near(Vec2 centre, double radius) const;

  //! `candidates` split by the azimuth of a ray from `origin` (2-D): bin k (of `bins` over
  //! [−π, π)) keeps, in their order, the candidates whose bounding box a ray from `origin` at an
  //! azimuth in that bin can touch (all of them when `origin` is in the box). Every other
  //! candidate is missed by such a ray, so sampleReturn() over the bin's list gives the very
  //! return, and the very random draws, it gives over all of `candidates`. For the many beams of
  //! one scan from one origin (castBeams): each beam then tests a few volumes instead of all.
  //! `out` is resized to `bins` lists, which keep their capacity from one scan to the next.
  void candidatesByAzimuth(Vec2 origin, const std::vector<std::size_t>& candidates, int bins,
                           std::vector<std::vector<std::size_t>>& out) const;
  //! The bin of candidatesByAzimuth() a direction falls in.
  static int azimuthBin(const Eigen::Vector3d& direction, int bins);

  //! The first vegetation return along `ray` before `limit` [m] (e.g. the SOLID hit), drawn
  //! from the model with `rng`; distance +inf when the beam gets through. Only `candidates`
  //! (from near()) are considered.
  Return sampleReturn(const Ray& ray, double limit, const BeamModel& beam,
                      const std::vector<std::size_t>& candidates, Rng& rng) const;
  //! sampleReturn() taking every integration step: a rising beam is not let off the rest of a
  //! patch whose thinning stems can no longer stop it. The same returns and draws; for tests.
  Return sampleReturnEveryStep(const Ray& ray, double limit, const BeamModel& beam,
                               const std::vector<std::size_t>& candidates, Rng& rng) const;

  //! Optical depth ∫ λ(s) ds along `ray` over [0, limit] summed over all volumes: the beam gets
  //! through with probability exp(−opticalDepth). For tests and expected-value checks.
  double opticalDepth(const Ray& ray, double limit, const BeamModel& beam) const;

  //! Extinction coefficient [1/m] of a stem patch at height `z` [m] above the ground for a beam
  //! of width `w` [m].
  static double stemExtinction(const VegetationVolume& v, double z, double w);
  //! P(a stem of the patch is taller than z [m]): the truncated normal's upper tail.
  static double stemSurvival(const VegetationVolume& v, double z);

 private:
  struct Interval {
    std::size_t volume;
    double t0, t1;
  };
  void intervals(const Ray& ray, double limit, const std::vector<std::size_t>& candidates,
                 std::vector<Interval>& out) const;
  Return sampleReturn(const Ray& ray, double limit, const BeamModel& beam,
                      const std::vector<std::size_t>& candidates, Rng& rng, bool cut_thinning) const;
  //! P(stem taller than z) of volume `index`, from a table (erfc per call is the model's cost).
  double survival(std::size_t index, double z) const;
  //! Height of the ray above the ground at t = 0 and its change per metre along the ray.
  void heightAlong(const Ray& ray, double& z0, double& dz) const;
  //! ∫ λ over [a, b] when λ(t) = A·(c + div·t), and the t in [a, b] where it reaches `mass`
  //! (b when it does not).
  struct LinearPiece {
    double A, c, div;
    double integral(double a, double b) const { return A * (c * (b - a) + 0.5 * div * (b * b - a * a)); }
    double reach(double a, double b, double mass) const;
  };

  const Scene& scene_;
  std::vector<std::size_t> all_;
  struct SurvivalTable {
    double z0 = 0, z1 = 0, dz = 1;  // [m] table range and spacing
    std::vector<double> p;          // P(h > z) at z0 + i·dz
  };
  std::vector<SurvivalTable> survival_;  // per volume (empty for ellipsoids)
  //! [m] world z above which no volume reaches (stem tops over their patch's highest ground,
  //! foliage tops): a rising ray is done with the vegetation there, whatever its range.
  double top_z_ = -std::numeric_limits<double>::infinity();
};

}  // namespace ob::sim
