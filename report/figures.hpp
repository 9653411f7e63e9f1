#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/stats.hpp"

// The report's figures, drawn with OpenCV (figures.cpp, plot.cpp) and returned as PNG bytes and
// as SVG.
// Nothing here includes OpenCV: inputs are plain values, so only two translation units pay for
// its headers.
namespace ob::report {

//! 8-bit sRGB.
struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
};

//! A drawn figure: the PNG and the same drawing as an SVG document.
struct FigureImage {
  std::vector<unsigned char> png;
  std::string svg;
};

//! Colour of the i-th arm (variant) of the report; the same arm has the same colour in every
//! figure. Okabe & Ito's colour-blind-safe palette, starting with vermillion and blue.
Rgb armColour(std::size_t i);

//! A proportion with its confidence interval, e.g. the aborted-goal rate of one variant.
struct RateBar {
  std::string arm;  //!< legend entry
  Rgb colour;
  int k = 0, n = 0;  //!< events, trials; n == 0 draws "no goals"
  Interval ci;       //!< in [0, 1]
};
struct RateGroup {
  std::string label;  //!< row label (scenario)
  std::vector<RateBar> bars;
};
//! Horizontal bar chart, one row group per scenario, bars k/n [%] with CI whiskers.
FigureImage rateChart(const std::string& title, const std::string& x_label,
                      const std::vector<RateGroup>& groups);

//! The values of one arm for a box plot.
struct BoxSeries {
  std::string arm;
  Rgb colour;
  std::vector<double> values;
};
struct BoxGroup {
  std::string label;
  std::vector<BoxSeries> series;
};
//! Horizontal Tukey box plots (box = IQR, line = median, whiskers to the furthest value within
//! 1.5 IQR) with every value drawn as a dot, one row group per scenario. `reference` draws a
//! dashed vertical line (1.0 for ratios).
FigureImage boxChart(const std::string& title, const std::string& x_label,
                     const std::vector<BoxGroup>& groups, std::optional<double> reference);

//! A georeferenced image: pixel (0, 0) is the top-left corner, `origin` the world position of the
//! lower-left corner of the image, world y up (map_server's convention).
struct GeoImage {
  std::string png_path;
  double origin_x = 0, origin_y = 0;  //!< [m] world frame
  double resolution = 0.05;           //!< [m/px]
};
using WorldPoints = std::vector<std::pair<double, double>>;  //!< [m] world frame
//! A path drawn as one legend entry: one polyline per segment (e.g. one per goal).
struct WorldPath {
  std::string label;
  Rgb colour;
  std::vector<WorldPoints> segments;
  bool dashed = false;
};
struct WorldMarker {
  double x = 0, y = 0;  //!< [m] world frame
  std::string label;    //!< "S", "1", "2", ...
};

//! The world seen from above with driven paths (solid) and first plans (dashed) of the arms,
//! start and goal markers, world axes [m] and a legend. Throws std::runtime_error when the image
//! cannot be read.
FigureImage topDownFigure(const std::string& title, const GeoImage& map, const std::vector<WorldPath>& paths,
                          const std::vector<WorldMarker>& markers);

//! Colour of a costmap cost in the run folders' costmap PNGs: Nav2's cost translation (1..252 ->
//! 1 + 97 (c - 1) / 251, 253 -> 99, 254 -> 100, 255 -> -1) into RViz's costmap palette, as
//! costmap::encodeCostmapPng writes it (report/ cannot link the costmap library; a test holds the
//! two equal). 0 is white (transparent in the PNG).
Rgb costmapColour(unsigned char cost);

//! One costmap of a side-by-side comparison (the paper's Fig. 8).
struct CostmapPanel {
  std::string title;  //!< "(a) layer_off"
  GeoImage costmap;   //!< a PNG in the RViz costmap palette (RGBA: free cells transparent)
  std::vector<WorldPath> paths;
  std::vector<WorldMarker> markers;
};
//! Costmaps side by side at the same scale, each on RViz's dark background with its paths, world
//! axes [m] and a key of the RViz costmap palette. Throws std::runtime_error on an unreadable PNG.
FigureImage costmapFigure(const std::string& title, const std::vector<CostmapPanel>& panels);

//! Navigation outcome of one arm: what a sweep figure draws on its y axes.
struct SweepOutcome {
  int goals = 0;  //!< goals with an outcome
  int aborted = 0;
  Interval aborted_ci;               //!< Wilson 95%
  std::optional<double> path_ratio;  //!< median over succeeded goals
  double false_clears_per_goal = 0;  //!< mean over goals
  int goals_with_collision = 0;
  Interval collision_ci;  //!< Wilson 95% of goals_with_collision / goals
};
//! One setting of a segmenter sweep: its measured segmentation and navigation.
struct SweepPoint {
  std::string label;                 //!< variant
  std::string family;                //!< the setting(s) it changes from the undegraded arm ("" for that arm)
  std::string level;                 //!< their value(s), drawn beside the point
  double recall = 0, precision = 0;  //!< traversable class, pixel level
  SweepOutcome outcome;
};
//! 4 x 2 scatter: aborted-goal rate, median path ratio, false clears per goal and goals with a
//! collision (rows) against measured recall and precision (columns). The points of one family
//! are joined in the order of the measured value, each family in its own colour, the undegraded
//! arm ("" family) ends every family's line, and `baseline` (the layer off, no segmentation) is a
//! dashed line across each panel.
FigureImage sweepFigure(const std::string& title, const std::vector<SweepPoint>& points,
                        const std::string& baseline_label, const std::optional<SweepOutcome>& baseline);

//! One line of a line chart: (x, y) in drawing order; non-finite points are left out.
struct LineSeries {
  std::string label;
  Rgb colour;
  std::vector<std::pair<double, double>> points;
};
//! Lines over a shared x axis (e.g. localisation error over sim time), with an optional dashed
//! horizontal reference (e.g. the inflation radius) labelled `reference_label`.
FigureImage lineChart(const std::string& title, const std::string& x_label, const std::string& y_label,
                      const std::vector<LineSeries>& series, std::optional<double> reference = std::nullopt,
                      const std::string& reference_label = "");

}  // namespace ob::report
