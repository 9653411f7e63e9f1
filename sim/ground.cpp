#include "sim/ground.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "common/random.hpp"

namespace ob::sim {
namespace {

//! Normalised Gaussian kernel of std dev `sigma` [cells], truncated at 3 sigma.
std::vector<double> gaussianKernel(double sigma) {
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
  double sum = 0.0;
  for (int i = -r; i <= r; ++i)
    sum += k[static_cast<std::size_t>(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  return k;
}

}  // namespace

double roughnessResolution(const RoughnessConfig& r) {
  if (r.resolution > 0) return r.resolution;
  return std::clamp(0.25, r.correlation_length / 64, r.correlation_length / 4);
}

GroundGrid groundGrid(const GroundConfig& config) {
  GroundGrid g;
  const double res = roughnessResolution(config.roughness);
  g.cells_x = std::max(1, static_cast<int>(std::ceil(config.size.x / res - 1e-9)));
  g.cells_y = std::max(1, static_cast<int>(std::ceil(config.size.y / res - 1e-9)));
  g.cell_x = config.size.x / g.cells_x;
  g.cell_y = config.size.y / g.cells_y;
  return g;
}

Ground Ground::build(const GroundConfig& config, std::uint64_t seed) {
  Ground g;
  g.min = config.origin;
  g.max = {config.origin.x + config.size.x, config.origin.y + config.size.y};
  g.slope_x = config.slope_x;
  g.slope_y = config.slope_y;
  const auto corners = [&g] {
    return std::array<double, 4>{g.planeHeight(g.min.x, g.min.y), g.planeHeight(g.max.x, g.min.y),
                                 g.planeHeight(g.min.x, g.max.y), g.planeHeight(g.max.x, g.max.y)};
  };
  const std::array<double, 4> c = corners();
  g.min_height_ = *std::min_element(c.begin(), c.end());
  g.max_height_ = *std::max_element(c.begin(), c.end());
  const RoughnessConfig& rc = config.roughness;
  if (rc.std <= 0) return g;

  // White noise on a grid padded by the kernel's radius, smoothed by a separable Gaussian kernel
  // and rescaled to the std: white noise ⊛ N(0, s²) per axis has the covariance exp(−r²/(4s²)),
  // so s = ℓ/2 gives exp(−r²/ℓ²).
  const GroundGrid grid = groundGrid(config);
  g.nodes_x_ = grid.cells_x + 1;
  g.nodes_y_ = grid.cells_y + 1;
  g.cell_x_ = grid.cell_x;
  g.cell_y_ = grid.cell_y;
  const std::vector<double> kx = gaussianKernel(rc.correlation_length / 2 / g.cell_x_);
  const std::vector<double> ky = gaussianKernel(rc.correlation_length / 2 / g.cell_y_);
  const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
  const int px = g.nodes_x_ + 2 * rx, py = g.nodes_y_ + 2 * ry;
  std::vector<double> noise(static_cast<std::size_t>(px) * py);
  Rng rng = makeRng(seed, "world.ground.roughness");
  std::normal_distribution<double> n01(0.0, 1.0);
  for (double& v : noise) v = n01(rng);
  // Along x (padded rows, unpadded columns), then along y.
  std::vector<double> along_x(static_cast<std::size_t>(g.nodes_x_) * py, 0.0);
  for (int j = 0; j < py; ++j) {
    const double* row = &noise[static_cast<std::size_t>(j) * px];
    for (int i = 0; i < g.nodes_x_; ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < kx.size(); ++k) s += kx[k] * row[i + k];
      along_x[static_cast<std::size_t>(j) * g.nodes_x_ + i] = s;
    }
  }
  g.field_.assign(static_cast<std::size_t>(g.nodes_x_) * g.nodes_y_, 0.0);
  for (int j = 0; j < g.nodes_y_; ++j) {
    for (int i = 0; i < g.nodes_x_; ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < ky.size(); ++k)
        s += ky[k] * along_x[(static_cast<std::size_t>(j) + k) * g.nodes_x_ + i];
      g.field_[static_cast<std::size_t>(j) * g.nodes_x_ + i] = s;
    }
  }
  double mean = 0.0;
  for (double v : g.field_) mean += v;
  mean /= static_cast<double>(g.field_.size());
  double var = 0.0;
  for (double v : g.field_) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(g.field_.size()));
  const double scale = sd > 0 ? rc.std / sd : 0.0;
  for (double& v : g.field_) v = (v - mean) * scale;

  g.min_height_ = INFINITY;
  g.max_height_ = -INFINITY;
  for (int j = 0; j < g.nodes_y_; ++j) {
    for (int i = 0; i < g.nodes_x_; ++i) {
      const double h = g.nodeHeight(i, j);
      g.min_height_ = std::min(g.min_height_, h);
      g.max_height_ = std::max(g.max_height_, h);
    }
  }
  return g;
}

double Ground::nodeHeight(int i, int j) const {
  return planeHeight(min.x + i * cell_x_, min.y + j * cell_y_) + field(i, j);
}

void Ground::locate(double x, double y, int& i, int& j, double& fx, double& fy) const {
  const double u = std::clamp((x - min.x) / cell_x_, 0.0, static_cast<double>(nodes_x_ - 1));
  const double v = std::clamp((y - min.y) / cell_y_, 0.0, static_cast<double>(nodes_y_ - 1));
  i = std::min(static_cast<int>(u), nodes_x_ - 2);
  j = std::min(static_cast<int>(v), nodes_y_ - 2);
  fx = u - i;
  fy = v - j;
}

double Ground::height(double x, double y) const {
  if (field_.empty()) return slope_x * x + slope_y * y;
  int i = 0, j = 0;
  double fx = 0.0, fy = 0.0;
  locate(x, y, i, j, fx, fy);
  const double h00 = field(i, j), h10 = field(i + 1, j), h01 = field(i, j + 1), h11 = field(i + 1, j + 1);
  // Bullet's split of a cell: triangle (i,j)-(i,j+1)-(i+1,j) below the diagonal, the other above.
  const double r = fx + fy <= 1.0 ? h00 + fx * (h10 - h00) + fy * (h01 - h00)
                                  : h11 + (1.0 - fx) * (h01 - h11) + (1.0 - fy) * (h10 - h11);
  return planeHeight(x, y) + r;
}

Eigen::Vector3d Ground::normal(double x, double y) const {
  if (field_.empty()) return planeNormal();
  int i = 0, j = 0;
  double fx = 0.0, fy = 0.0;
  locate(x, y, i, j, fx, fy);
  const double h00 = field(i, j), h10 = field(i + 1, j), h01 = field(i, j + 1), h11 = field(i + 1, j + 1);
  double gx = 0.0, gy = 0.0;  // [m/m] of the random part on this facet
  if (fx + fy <= 1.0) {
    gx = (h10 - h00) / cell_x_;
    gy = (h01 - h00) / cell_y_;
  } else {
    gx = (h11 - h01) / cell_x_;
    gy = (h11 - h10) / cell_y_;
  }
  return Eigen::Vector3d(-(slope_x + gx), -(slope_y + gy), 1.0).normalized();
}

Eigen::Vector3d Ground::nodeNormal(int i, int j) const {
  if (field_.empty()) return planeNormal();
  const int i0 = std::max(0, i - 1), i1 = std::min(nodes_x_ - 1, i + 1);
  const int j0 = std::max(0, j - 1), j1 = std::min(nodes_y_ - 1, j + 1);
  const double gx = (field(i1, j) - field(i0, j)) / ((i1 - i0) * cell_x_);
  const double gy = (field(i, j1) - field(i, j0)) / ((j1 - j0) * cell_y_);
  return Eigen::Vector3d(-(slope_x + gx), -(slope_y + gy), 1.0).normalized();
}

}  // namespace ob::sim
