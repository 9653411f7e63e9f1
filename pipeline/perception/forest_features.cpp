#include "pipeline/perception/forest_features.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "pipeline/perception/image_cv.hpp"

namespace ob::perception {
namespace {

const std::vector<std::string> kColourFeatures = {
    "chroma_r",     "chroma_g",     "excess_green",     "brightness",      // cell colour
    "luma_std",     "grad_x",       "grad_y",                              // texture
    "ctx_chroma_r", "ctx_chroma_g", "ctx_excess_green", "ctx_brightness",  // 5x5-cell context
    "row"};                                                                // v / H
const std::vector<std::string> kDepthFeatures = {"depth_m", "depth_valid", "depth_height"};

//! Mean of `full` over each cell (the last row/column of cells may be partial).
cv::Mat cellMean(const cv::Mat& full, int cell, int cols, int rows) {
  // Pad to whole cells by replicating the border, then area-average.
  cv::Mat padded;
  cv::copyMakeBorder(full, padded, 0, rows * cell - full.rows, 0, cols * cell - full.cols,
                     cv::BORDER_REPLICATE);
  cv::Mat out;
  cv::resize(padded, out, cv::Size(cols, rows), 0, 0, cv::INTER_AREA);
  return out;
}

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

  // Colour as float RGB [0, 255] and luminance.
  cv::Mat colour;
  toCvMat(rgb).convertTo(colour, CV_32FC3);
  if (rgb.encoding == msgs::encodings::kBgr8) cv::cvtColor(colour, colour, cv::COLOR_BGR2RGB);
  cv::Mat luma;
  cv::cvtColor(colour, luma, cv::COLOR_RGB2GRAY);
  cv::Mat gx, gy;
  cv::Sobel(luma, gx, CV_32F, 1, 0, 3);
  cv::Sobel(luma, gy, CV_32F, 0, 1, 3);
  gx = cv::abs(gx);
  gy = cv::abs(gy);

  const cv::Mat mean_rgb = cellMean(colour, cell_px, cols, rows);
  const cv::Mat mean_l = cellMean(luma, cell_px, cols, rows);
  const cv::Mat mean_l2 = cellMean(luma.mul(luma), cell_px, cols, rows);
  const cv::Mat mean_gx = cellMean(gx, cell_px, cols, rows);
  const cv::Mat mean_gy = cellMean(gy, cell_px, cols, rows);
  cv::Mat ctx_rgb;
  cv::boxFilter(mean_rgb, ctx_rgb, -1, cv::Size(5, 5), cv::Point(-1, -1), true, cv::BORDER_REPLICATE);

  cv::Mat mean_depth, valid_share;
  if (use_depth) {
    cv::Mat metres, valid;
    const cv::Mat d = toCvMat(*depth);
    if (depth->encoding == msgs::encodings::k32FC1) {
      metres = d.clone();
      valid = (d > 0) & (d < 1e6F);  // false for NaN, inf and 0
      metres.setTo(0, ~valid);
    } else {
      d.convertTo(metres, CV_32F, 0.001);
      valid = d > 0;
    }
    cv::Mat valid_f;
    valid.convertTo(valid_f, CV_32F, 1.0 / 255.0);
    const cv::Mat sum_depth = cellMean(metres, cell_px, cols, rows);
    valid_share = cellMean(valid_f, cell_px, cols, rows);
    // Mean over the valid pixels only.
    mean_depth = sum_depth / cv::max(valid_share, 1e-6);
  }

  ForestFeatureGrid grid;
  grid.cols = cols;
  grid.rows = rows;
  grid.dims = forestFeatureCount(use_depth);
  grid.values.resize(static_cast<std::size_t>(cols) * rows * grid.dims);
  float* out = grid.values.data();
  for (int r = 0; r < rows; ++r) {
    const float v_centre = std::min((r + 0.5F) * cell_px, static_cast<float>(h)) / static_cast<float>(h);
    for (int c = 0; c < cols; ++c, out += grid.dims) {
      const cv::Vec3f m = mean_rgb.at<cv::Vec3f>(r, c);
      const cv::Vec3f x = ctx_rgb.at<cv::Vec3f>(r, c);
      const float s = m[0] + m[1] + m[2] + 1.0F;
      const float sx = x[0] + x[1] + x[2] + 1.0F;
      const float l = mean_l.at<float>(r, c);
      int k = 0;
      out[k++] = m[0] / s;
      out[k++] = m[1] / s;
      out[k++] = (2.0F * m[1] - m[0] - m[2]) / s;
      out[k++] = (m[0] + m[1] + m[2]) / (3.0F * 255.0F);
      out[k++] = std::sqrt(std::max(mean_l2.at<float>(r, c) - l * l, 0.0F)) / 255.0F;
      out[k++] = mean_gx.at<float>(r, c) / 255.0F;
      out[k++] = mean_gy.at<float>(r, c) / 255.0F;
      out[k++] = x[0] / sx;
      out[k++] = x[1] / sx;
      out[k++] = (2.0F * x[1] - x[0] - x[2]) / sx;
      out[k++] = (x[0] + x[1] + x[2]) / (3.0F * 255.0F);
      out[k++] = v_centre;
      if (use_depth) {
        const float z = mean_depth.at<float>(r, c);
        out[k++] = z;
        out[k++] = valid_share.at<float>(r, c);
        out[k++] = z * (v_centre - 0.5F);
      }
    }
  }
  return grid;
}

}  // namespace ob::perception
