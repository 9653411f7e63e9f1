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

//! What the figures draw on: a BGR OpenCV image and the same drawing as SVG elements (a small SVG
//! emitter for our own plots: lines, polylines, rectangles, circles, text, embedded images), so
//! a figure's PNG and SVG come from one set of drawing calls. Coordinates are image pixels.
class Canvas {
 public:
  Canvas(int width, int height, const cv::Scalar& background);
  int width() const { return img_.cols; }
  int height() const { return img_.rows; }

  //! `thickness` < 0 fills (cv::FILLED); `smooth`: anti-aliased in the PNG.
  void line(cv::Point a, cv::Point b, const cv::Scalar& colour, int thickness = 1, bool smooth = false);
  void polyline(const std::vector<cv::Point>& pts, const cv::Scalar& colour, int thickness,
                bool smooth = true);
  void rect(const cv::Rect& r, const cv::Scalar& colour, int thickness = 1);
  void circle(cv::Point centre, int radius, const cv::Scalar& colour, int thickness = 1);
  //! Hershey text at baseline `at` (left); in the SVG a sans-serif text stretched to the width
  //! OpenCV measured, so the layout is the same.
  void text(const std::string& s, cv::Point at, Font f, const cv::Scalar& colour);
  //! Text turned 90° counter-clockwise, centred on `centre`.
  void verticalText(const std::string& s, cv::Point centre, Font f, const cv::Scalar& colour);
  //! A BGR image copied into `at` (same size).
  void image(const cv::Rect& at, const cv::Mat& bgr);
  //! Drawing after pushClip stays inside `area` until popClip.
  void pushClip(const cv::Rect& area);
  void popClip();

  std::vector<unsigned char> png() const;
  std::string svg() const;

 private:
  cv::Mat target();  //!< the image, or its clip region
  cv::Point local(cv::Point p) const { return p - clip_.tl(); }
  cv::Mat img_;
  cv::Rect clip_;
  bool clipped_ = false;
  std::string body_;
  int clips_ = 0;
};

cv::Size textSize(const std::string& s, Font f = {});
//! Text whose baseline starts (kLeft), is centred (kCentre) or ends (kRight) at `at`.
void text(Canvas& img, const std::string& s, cv::Point at, Font f = {}, const cv::Scalar& colour = kInk,
          Align align = Align::kLeft);
//! Text turned 90 degrees counter-clockwise (read bottom to top), centred on `centre`.
void verticalText(Canvas& img, const std::string& s, cv::Point centre, Font f = {},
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
  void draw(Canvas& img, const std::string& x_label, const std::string& y_label) const;
};

//! A polyline drawn in dashes that continue across vertices.
void dashedPolyline(Canvas& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, int thickness,
                    double dash = 9.0, double gap = 6.0);

struct LegendEntry {
  enum class Style { kBox, kLine, kDashed, kDot };
  std::string label;
  cv::Scalar colour;
  Style style = Style::kBox;
};
//! Height a legend row needs at `width` (entries wrap onto further lines).
int legendHeight(const std::vector<LegendEntry>& entries, int width);
//! Draws the legend from `top_left`, wrapping at `width`; returns the height used.
int drawLegend(Canvas& img, cv::Point top_left, int width, const std::vector<LegendEntry>& entries);

//! The canvas as a figure: PNG bytes (throws std::runtime_error when encoding fails) and SVG.
FigureImage encode(const Canvas& img);

}  // namespace ob::report::plot
