#pragma once

// Drawing primitives of the report's figures on OpenCV images (an adapter header: only plot.cpp
// and figures.cpp include it). Colours are BGR cv::Scalars, as OpenCV draws.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "report/figures.hpp"

namespace ob::report::plot {

cv::Scalar bgr(Rgb c);
inline const cv::Scalar kInk{35, 35, 35};
inline const cv::Scalar kMuted{110, 110, 110};
inline const cv::Scalar kGrid{228, 228, 228};
inline const cv::Scalar kWhite{255, 255, 255};

//! Hershey simplex, anti-aliased; `scale` as cv::putText's fontScale.
struct Font {
  double scale = 0.48;
  int thickness = 1;
};
inline constexpr Font kSmall{0.42, 1};
inline constexpr Font kTitle{0.62, 2};

enum class Align { kLeft, kCentre, kRight };

cv::Size textSize(const std::string& s, Font f = {});
//! Text whose baseline starts (kLeft), is centred (kCentre) or ends (kRight) at `at`.
void text(cv::Mat& img, const std::string& s, cv::Point at, Font f = {}, const cv::Scalar& colour = kInk,
          Align align = Align::kLeft);
//! Text turned 90 degrees counter-clockwise (read bottom to top), centred on `centre`.
void verticalText(cv::Mat& img, const std::string& s, cv::Point centre, Font f = {},
                  const cv::Scalar& colour = kInk);

//! A linear axis over [lo, hi] with "nice" ticks (1, 2, 2.5 or 5 times a power of ten).
struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  int decimals = 0;
  double frac(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }
  std::string label(double v) const;
};
//! Ticks covering [lo, hi] with at most about `max_ticks` of them; the axis is widened to whole
//! ticks unless `tight`.
Axis niceAxis(double lo, double hi, int max_ticks = 8, bool tight = false);

//! A plot area with a numeric x axis and an optional numeric y axis.
struct Frame {
  cv::Rect area;
  Axis x, y;
  bool y_numeric = true;
  bool grid = true;  //!< grid lines at the ticks (off over images)
  double px(double xv) const { return area.x + x.frac(xv) * area.width; }
  double py(double yv) const { return area.y + area.height - y.frac(yv) * area.height; }
  cv::Point at(double xv, double yv) const;
  //! Grid, frame, tick labels and axis labels (y label vertical, left of the tick labels).
  void draw(cv::Mat& img, const std::string& x_label, const std::string& y_label) const;
};

//! A polyline drawn in dashes that continue across vertices.
void dashedPolyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour,
                    int thickness, double dash = 9.0, double gap = 6.0);

struct LegendEntry {
  enum class Style { kBox, kLine, kDashed, kDot };
  std::string label;
  cv::Scalar colour;
  Style style = Style::kBox;
};
//! Height a legend row needs at `width` (entries wrap onto further lines).
int legendHeight(const std::vector<LegendEntry>& entries, int width);
//! Draws the legend from `top_left`, wrapping at `width`; returns the height used.
int drawLegend(cv::Mat& img, cv::Point top_left, int width, const std::vector<LegendEntry>& entries);

//! PNG bytes of a BGR image; throws std::runtime_error when encoding fails.
std::vector<unsigned char> encodePng(const cv::Mat& img);

}  // namespace ob::report::plot
