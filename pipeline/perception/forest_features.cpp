#include "pipeline/perception/forest_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace ob::perception {
namespace {

const std::vector<std::string> kColourFeatures = {
    "chroma_r",     "chroma_g",     "excess_green",     "brightness",      // cell colour
    "luma_std",     "grad_x",       "grad_y",                              // texture
    "ctx_chroma_r", "ctx_chroma_g", "ctx_excess_green", "ctx_brightness",  // 5x5-cell context
    "row"};                                                                // v / H
const std::vector<std::string> kDepthFeatures = {"depth_m", "depth_valid", "depth_height"};

// Per-cell sums of one pass over the pixels.
enum Sum { kR, kG, kB, kL, kL2, kGx, kGy, kValid, kPixels, kSums };

}  // namespace

int forestFeatureCount(bool use_depth) {
  return static_cast<int>(kColourFeatures.size() + (use_depth ? kDepthFeatures.size() : 0));
}

std::vector<std::string> forestFeatureNames(bool use_depth) {
  std::vector<std::string> names = kColourFeatures;
  if (use_depth) names.insert(names.end(), kDepthFeatures.begin(), kDepthFeatures.end());
  return names;
}

ForestFeatureGrid computeForestFeatures(const msgs::Image& rgb, const msgs::Image* depth, int cell_px,
                                        bool use_depth) {
  if (cell_px < 1) throw std::invalid_argument("forest features: cell_px must be >= 1");
  if (use_depth && depth == nullptr) throw std::invalid_argument("forest features: the model needs depth");
  const int w = static_cast<int>(rgb.width), h = static_cast<int>(rgb.height);
  const int cols = (w + cell_px - 1) / cell_px, rows = (h + cell_px - 1) / cell_px;
  const bool bgr = rgb.encoding == msgs::encodings::kBgr8;
  const bool metres = use_depth && depth->encoding == msgs::encodings::k32FC1;

  // Luminance (ITU-R 601 weights, 8-bit fixed point), for the texture features.
  std::vector<std::uint8_t> luma(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* p = rgb.row<std::uint8_t>(static_cast<std::uint32_t>(v));
    std::uint8_t* l = &luma[static_cast<std::size_t>(v) * w];
    for (int u = 0; u < w; ++u, p += 3) {
      const int r = bgr ? p[2] : p[0], b = bgr ? p[0] : p[2];
      l[u] = static_cast<std::uint8_t>((77 * r + 150 * p[1] + 29 * b) >> 8);
    }
  }
  // One pass: colour, luminance and its square, central-difference gradients, depth. Integer
  // sums (a cell of up to 64 x 64 px cannot overflow them); depth in mm (or metres for 32FC1).
  std::vector<std::int64_t> sums(static_cast<std::size_t>(cols) * rows * kSums, 0);
  std::vector<double> depth_sums(use_depth ? static_cast<std::size_t>(cols) * rows : 0, 0.0);
  std::vector<int> cell_of_column(static_cast<std::size_t>(w));
  for (int u = 0; u < w; ++u) cell_of_column[static_cast<std::size_t>(u)] = u / cell_px;
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* p = rgb.row<std::uint8_t>(static_cast<std::uint32_t>(v));
    const std::uint8_t* l = &luma[static_cast<std::size_t>(v) * w];
    const std::uint8_t* up = &luma[static_cast<std::size_t>(std::max(v - 1, 0)) * w];
    const std::uint8_t* down = &luma[static_cast<std::size_t>(std::min(v + 1, h - 1)) * w];
    const std::size_t row_cells = static_cast<std::size_t>(v / cell_px) * cols;
    std::int64_t* cell_row = &sums[row_cells * kSums];
    for (int u = 0; u < w; ++u, p += 3) {
      const int c = cell_of_column[static_cast<std::size_t>(u)];
      std::int64_t* s = cell_row + static_cast<std::size_t>(c) * kSums;
      s[kR] += bgr ? p[2] : p[0];
      s[kG] += p[1];
      s[kB] += bgr ? p[0] : p[2];
      s[kL] += l[u];
      s[kL2] += l[u] * l[u];
      s[kGx] +=
          std::abs(static_cast<int>(l[std::min(u + 1, w - 1)]) - static_cast<int>(l[std::max(u - 1, 0)]));
      s[kGy] += std::abs(static_cast<int>(down[u]) - static_cast<int>(up[u]));
      s[kPixels] += 1;
    }
    if (!use_depth) continue;
    double* d_row = &depth_sums[row_cells];
    if (metres) {
      const float* d = depth->row<float>(static_cast<std::uint32_t>(v));
      for (int u = 0; u < w; ++u) {
        if (!(d[u] > 0.0F && d[u] < 1e6F)) continue;  // NaN, inf and 0 are no return
        const int c = cell_of_column[static_cast<std::size_t>(u)];
        d_row[c] += d[u];
        cell_row[static_cast<std::size_t>(c) * kSums + kValid] += 1;
      }
    } else {
      const std::uint16_t* d = depth->row<std::uint16_t>(static_cast<std::uint32_t>(v));
      for (int u = 0; u < w; ++u) {
        if (d[u] == 0) continue;
        const int c = cell_of_column[static_cast<std::size_t>(u)];
        d_row[c] += 0.001 * d[u];
        cell_row[static_cast<std::size_t>(c) * kSums + kValid] += 1;
      }
    }
  }
  // Context: the mean colour of the 5 x 5 cells around each cell (clamped at the border).
  cv::Mat mean_rgb(rows, cols, CV_32FC3);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::int64_t* s = &sums[(static_cast<std::size_t>(r) * cols + c) * kSums];
      const double n = static_cast<double>(s[kPixels]);
      mean_rgb.at<cv::Vec3f>(r, c) = cv::Vec3f(static_cast<float>(s[kR] / n), static_cast<float>(s[kG] / n),
                                               static_cast<float>(s[kB] / n));
    }
  cv::Mat ctx_rgb;
  cv::boxFilter(mean_rgb, ctx_rgb, -1, cv::Size(5, 5), cv::Point(-1, -1), true, cv::BORDER_REPLICATE);

  ForestFeatureGrid grid;
  grid.cols = cols;
  grid.rows = rows;
  grid.dims = forestFeatureCount(use_depth);
  grid.values.resize(static_cast<std::size_t>(cols) * rows * grid.dims);
  float* out = grid.values.data();
  for (int r = 0; r < rows; ++r) {
    const float v_centre = std::min((r + 0.5F) * cell_px, static_cast<float>(h)) / static_cast<float>(h);
    for (int c = 0; c < cols; ++c, out += grid.dims) {
      const std::size_t cell = static_cast<std::size_t>(r) * cols + c;
      const std::int64_t* s = &sums[cell * kSums];
      const double n = static_cast<double>(s[kPixels]);
      const cv::Vec3f m = mean_rgb.at<cv::Vec3f>(r, c);
      const cv::Vec3f x = ctx_rgb.at<cv::Vec3f>(r, c);
      const float sum = m[0] + m[1] + m[2] + 1.0F;
      const float sx = x[0] + x[1] + x[2] + 1.0F;
      const double l = static_cast<double>(s[kL]) / n;
      int k = 0;
      out[k++] = m[0] / sum;
      out[k++] = m[1] / sum;
      out[k++] = (2.0F * m[1] - m[0] - m[2]) / sum;
      out[k++] = (m[0] + m[1] + m[2]) / (3.0F * 255.0F);
      out[k++] =
          static_cast<float>(std::sqrt(std::max(static_cast<double>(s[kL2]) / n - l * l, 0.0)) / 255.0);
      out[k++] = static_cast<float>(static_cast<double>(s[kGx]) / n / 255.0);
      out[k++] = static_cast<float>(static_cast<double>(s[kGy]) / n / 255.0);
      out[k++] = x[0] / sx;
      out[k++] = x[1] / sx;
      out[k++] = (2.0F * x[1] - x[0] - x[2]) / sx;
      out[k++] = (x[0] + x[1] + x[2]) / (3.0F * 255.0F);
      out[k++] = v_centre;
      if (use_depth) {
        // Mean over the valid pixels only; 0 when the cell has none (the valid share says so).
        const float z =
            s[kValid] > 0 ? static_cast<float>(depth_sums[cell] / static_cast<double>(s[kValid])) : 0.0F;
        out[k++] = z;
        out[k++] = static_cast<float>(static_cast<double>(s[kValid]) / n);
        out[k++] = z * (v_centre - 0.5F);
      }
    }
  }
  return grid;
}

}  // namespace ob::perception
