#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "msgs/image_codecs_cv.hpp"
#include "report/plot_cv.hpp"
#include "report/stats.hpp"

namespace ob::report {
namespace {

using plot::Align;
using plot::Axis;
using plot::Canvas;
using plot::Font;
using plot::Frame;
using plot::LegendEntry;

constexpr int kWidth = 1080;  // [px] every chart; the HTML page is 1180 px wide at most
constexpr int kMargin = 16;
constexpr int kTitleHeight = 32;
const cv::Scalar kRvizBackground{48, 48, 48};  // RViz's default background, BGR

cv::Scalar lighter(Rgb c, double keep = 0.4) {
  const auto mix = [&](unsigned char v) { return v * keep + 255.0 * (1.0 - keep); };
  return {mix(c.b), mix(c.g), mix(c.r)};
}

Canvas blank(int w, int h) { return Canvas(w, h, plot::kWhite); }

void title(Canvas& img, const std::string& t) { plot::text(img, t, {kMargin, 24}, plot::kTitle); }

int widestLabel(const std::vector<std::string>& labels, Font f = {}) {
  int w = 0;
  for (const auto& l : labels) w = std::max(w, plot::textSize(l, f).width);
  return w;
}

//! Legend entries of the arms that appear in `groups` (their `items`), in first-seen order.
template <class Group, class Item>
std::vector<LegendEntry> armLegend(const std::vector<Group>& groups, std::vector<Item> Group::*items) {
  std::vector<LegendEntry> out;
  for (const auto& g : groups) {
    for (const auto& item : g.*items) {
      if (std::none_of(out.begin(), out.end(), [&](const LegendEntry& e) { return e.label == item.arm; }))
        out.push_back({item.arm, plot::bgr(item.colour), LegendEntry::Style::kBox});
    }
  }
  return out;
}

//! Rows of a horizontal chart: one band per group, one row per arm in it.
struct RowLayout {
  static constexpr int kRow = 20;       // [px] per arm
  static constexpr int kGroupPad = 14;  // [px] between groups
  std::vector<int> group_top;
  int height = 0;
  template <class F>
  RowLayout(std::size_t groups, F rows_of) {
    int y = kGroupPad / 2;
    for (std::size_t g = 0; g < groups; ++g) {
      group_top.push_back(y);
      y += std::max<int>(1, static_cast<int>(rows_of(g))) * kRow + kGroupPad;
    }
    height = y - kGroupPad / 2;
  }
};

void drawGroupLabels(Canvas& img, const Frame& f, const RowLayout& rows,
                     const std::vector<std::string>& labels, const std::vector<std::size_t>& counts) {
  for (std::size_t g = 0; g < labels.size(); ++g) {
    const int top = f.area.y + rows.group_top[g];
    const int h = static_cast<int>(std::max<std::size_t>(1, counts[g])) * RowLayout::kRow;
    plot::text(img, labels[g], {f.area.x - 10, top + h / 2 + 5}, Font{}, plot::kInk, Align::kRight);
    if (g > 0) {
      const int sep = top - RowLayout::kGroupPad / 2;
      img.line({f.area.x, sep}, {f.area.x + f.area.width, sep}, {200, 200, 200}, 1);
    }
  }
}

//! Canvas and frame of a horizontal chart with a numeric x axis and group labels on the left.
struct HorizontalChart {
  Canvas img{1, 1, plot::kWhite};
  Frame frame;
  RowLayout rows;
  HorizontalChart(const std::string& t, const std::vector<std::string>& labels,
                  const std::vector<std::size_t>& counts, const std::vector<LegendEntry>& legend, Axis x,
                  int right_margin)
      : rows(labels.size(), [&](std::size_t g) { return counts[g]; }) {
    const int left = std::max(110, widestLabel(labels) + 26);
    const int legend_h = plot::legendHeight(legend, kWidth - 2 * kMargin);
    const int top = kTitleHeight + legend_h + 10;
    frame.area = cv::Rect(left, top, kWidth - left - right_margin, rows.height);
    frame.x = x;
    frame.y_numeric = false;
    img = blank(kWidth, top + rows.height + 52);
    title(img, t);
    plot::drawLegend(img, {kMargin, kTitleHeight}, kWidth - 2 * kMargin, legend);
  }
  int rowCentre(std::size_t g, std::size_t i) const {
    return frame.area.y + rows.group_top[g] + static_cast<int>(i) * RowLayout::kRow + RowLayout::kRow / 2;
  }
};

cv::Mat loadGeoImage(const GeoImage& g, bool composite_on_rviz) {
  cv::Mat img = msgs::codecs::imread(g.png_path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw std::runtime_error(g.png_path + ": cannot read the image");
  if (img.depth() != CV_8U) img.convertTo(img, CV_8U, 1.0 / 256.0);
  if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
  if (img.channels() == 4) {
    // RViz draws free cells transparent: composite over its background (or white for maps).
    const cv::Scalar bg = composite_on_rviz ? kRvizBackground : plot::kWhite;
    cv::Mat out(img.rows, img.cols, CV_8UC3);
    for (int r = 0; r < img.rows; ++r) {
      for (int c = 0; c < img.cols; ++c) {
        const auto& p = img.at<cv::Vec4b>(r, c);
        const double a = p[3] / 255.0;
        out.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(p[0] * a + bg[0] * (1 - a)),
                                            cv::saturate_cast<uchar>(p[1] * a + bg[1] * (1 - a)),
                                            cv::saturate_cast<uchar>(p[2] * a + bg[2] * (1 - a)));
      }
    }
    img = out;
  }
  return img;
}

cv::Mat scaled(const cv::Mat& img, double s) {
  cv::Mat out;
  const cv::Size size(std::max(1, static_cast<int>(std::lround(img.cols * s))),
                      std::max(1, static_cast<int>(std::lround(img.rows * s))));
  const int interp = s < 1.0 ? cv::INTER_AREA : (s >= 2.0 ? cv::INTER_NEAREST : cv::INTER_LINEAR);
  cv::resize(img, out, size, 0, 0, interp);
  return out;
}

//! A frame whose axes are the world extent of a georeferenced image drawn into `area`.
Frame worldFrame(const GeoImage& g, const cv::Mat& original, cv::Rect area) {
  Frame f;
  f.area = area;
  f.grid = false;
  const double w = original.cols * g.resolution, h = original.rows * g.resolution;
  const int x_ticks = std::max(2, area.width / 90), y_ticks = std::max(2, area.height / 70);
  f.x = plot::niceAxis(g.origin_x, g.origin_x + w, x_ticks, true);
  f.y = plot::niceAxis(g.origin_y, g.origin_y + h, y_ticks, true);
  // Tight axes keep the image's extent exactly, so pixels and world coordinates agree.
  f.x.lo = g.origin_x;
  f.x.hi = g.origin_x + w;
  f.y.lo = g.origin_y;
  f.y.hi = g.origin_y + h;
  return f;
}

void drawWorldPaths(Canvas& img, const Frame& f, const std::vector<WorldPath>& paths, bool outline) {
  img.pushClip(f.area);  // paths never spill over the axes
  for (const auto& p : paths) {
    for (const auto& segment : p.segments) {
      std::vector<cv::Point2d> pts;
      for (const auto& [x, y] : segment) pts.push_back(cv::Point2d(f.px(x), f.py(y)));
      if (pts.size() < 2) continue;
      std::vector<cv::Point> ipts;
      for (const auto& q : pts) ipts.emplace_back(cvRound(q.x), cvRound(q.y));
      if (p.dashed) {
        if (outline) plot::dashedPolyline(img, pts, plot::kWhite, 5);
        plot::dashedPolyline(img, pts, plot::bgr(p.colour), 2);
      } else {
        if (outline) img.polyline(ipts, plot::kWhite, 6);
        img.polyline(ipts, plot::bgr(p.colour), 3);
      }
    }
  }
  img.popClip();
}

void drawMarkers(Canvas& img, const Frame& f, const std::vector<WorldMarker>& markers) {
  for (const auto& m : markers) {
    const cv::Point c = f.at(m.x, m.y);
    if (!f.area.contains(c)) continue;
    const int r = m.label.size() > 1 ? 10 : 8;
    img.circle(c, r, plot::kWhite, cv::FILLED);
    img.circle(c, r, plot::kInk, 1);
    plot::text(img, m.label, {c.x, c.y + 5}, plot::kSmall, plot::kInk, Align::kCentre);
  }
}

std::vector<LegendEntry> pathLegend(const std::vector<WorldPath>& paths) {
  std::vector<LegendEntry> out;
  for (const auto& p : paths) {
    out.push_back(
        {p.label, plot::bgr(p.colour), p.dashed ? LegendEntry::Style::kDashed : LegendEntry::Style::kLine});
  }
  return out;
}

}  // namespace

FigureImage rateChart(const std::string& t, const std::string& x_label,
                      const std::vector<RateGroup>& groups) {
  std::vector<std::string> labels;
  std::vector<std::size_t> counts;
  for (const auto& g : groups) {
    labels.push_back(g.label);
    counts.push_back(g.bars.size());
  }
  Axis x = plot::niceAxis(0, 100, 10);
  HorizontalChart c(t, labels, counts, armLegend(groups, &RateGroup::bars), x, 110);
  auto& img = c.img;
  const Frame& f = c.frame;
  f.draw(img, x_label, "");
  drawGroupLabels(img, f, c.rows, labels, counts);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i = 0; i < groups[g].bars.size(); ++i) {
      const auto& b = groups[g].bars[i];
      const int yc = c.rowCentre(g, i);
      if (b.n == 0) {
        plot::text(img, "no goals", {f.area.x + 6, yc + 5}, plot::kSmall, plot::kMuted);
        continue;
      }
      const double rate = 100.0 * b.k / b.n;
      const int x0 = f.area.x, x1 = static_cast<int>(std::lround(f.px(rate)));
      if (x1 > x0)
        img.rect(cv::Rect(cv::Point(x0, yc - 6), cv::Point(x1 + 1, yc + 7)), plot::bgr(b.colour), cv::FILLED);
      img.line({x0, yc - 7}, {x0, yc + 7}, plot::bgr(b.colour), 2);  // a 0% bar is still seen
      const int lo = static_cast<int>(std::lround(f.px(100.0 * b.ci.lo)));
      const int hi = static_cast<int>(std::lround(f.px(100.0 * b.ci.hi)));
      img.line({lo, yc}, {hi, yc}, plot::kInk, 1, true);
      img.line({lo, yc - 4}, {lo, yc + 4}, plot::kInk, 1);
      img.line({hi, yc - 4}, {hi, yc + 4}, plot::kInk, 1);
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.0f%% (%d/%d)", rate, b.k, b.n);
      plot::text(img, buf, {f.area.x + f.area.width + 8, yc + 5}, plot::kSmall);
    }
  }
  return plot::encode(img);
}

FigureImage boxChart(const std::string& t, const std::string& x_label, const std::vector<BoxGroup>& groups,
                     std::optional<double> reference) {
  std::vector<std::string> labels;
  std::vector<std::size_t> counts;
  double lo = reference.value_or(INFINITY), hi = reference.value_or(-INFINITY);
  for (const auto& g : groups) {
    labels.push_back(g.label);
    counts.push_back(g.series.size());
    for (const auto& s : g.series) {
      for (double v : s.values) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  const double pad = std::max(1e-3, (hi - lo) * 0.04);
  Axis x = plot::niceAxis(lo - pad, hi + pad, 10);
  HorizontalChart c(t, labels, counts, armLegend(groups, &BoxGroup::series), x, 70);
  auto& img = c.img;
  const Frame& f = c.frame;
  f.draw(img, x_label, "");
  drawGroupLabels(img, f, c.rows, labels, counts);
  if (reference) {
    const double xr = f.px(*reference);
    plot::dashedPolyline(
        img, {{xr, static_cast<double>(f.area.y)}, {xr, static_cast<double>(f.area.y + f.area.height)}},
        plot::kMuted, 1, 6, 4);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i = 0; i < groups[g].series.size(); ++i) {
      const auto& s = groups[g].series[i];
      const int yc = c.rowCentre(g, i);
      plot::text(img, "n=" + std::to_string(s.values.size()), {f.area.x + f.area.width + 8, yc + 5},
                 plot::kSmall);
      if (s.values.empty()) {
        plot::text(img, "no values", {f.area.x + 6, yc + 5}, plot::kSmall, plot::kMuted);
        continue;
      }
      std::vector<double> v = s.values;
      std::sort(v.begin(), v.end());
      const double q1 = quantile(v, 0.25), q3 = quantile(v, 0.75), med = quantile(v, 0.5);
      const double iqr = q3 - q1;
      double wlo = q1, whi = q3;
      for (double x : v) {
        if (x >= q1 - 1.5 * iqr) wlo = std::min(wlo, x);
        if (x <= q3 + 1.5 * iqr) whi = std::max(whi, x);
      }
      const auto X = [&](double x) { return static_cast<int>(std::lround(f.px(x))); };
      img.line({X(wlo), yc}, {X(q1), yc}, plot::kInk, 1);
      img.line({X(q3), yc}, {X(whi), yc}, plot::kInk, 1);
      img.line({X(wlo), yc - 4}, {X(wlo), yc + 4}, plot::kInk, 1);
      img.line({X(whi), yc - 4}, {X(whi), yc + 4}, plot::kInk, 1);
      const cv::Rect box(cv::Point(X(q1), yc - 7), cv::Point(std::max(X(q3), X(q1) + 1) + 1, yc + 8));
      img.rect(box, lighter(s.colour), cv::FILLED);
      img.rect(box, plot::bgr(s.colour), 1);
      img.line({X(med), yc - 8}, {X(med), yc + 8}, plot::kInk, 2);
      // Every value as a dot, spread over the row in a fixed pattern so that equal values stay visible.
      for (std::size_t k = 0; k < s.values.size(); ++k) {
        const int dy = static_cast<int>(k % 5) * 3 - 6;
        img.circle({X(s.values[k]), yc + dy}, 2, plot::bgr(s.colour), cv::FILLED);
      }
    }
  }
  return plot::encode(img);
}

FigureImage topDownFigure(const std::string& t, const GeoImage& map, const std::vector<WorldPath>& paths,
                          const std::vector<WorldMarker>& markers) {
  const cv::Mat original = loadGeoImage(map, false);
  const int left = 74, right = 20, bottom = 58;
  const int max_w = kWidth - left - right, max_h = 640;
  const double s =
      std::min(static_cast<double>(max_w) / original.cols, static_cast<double>(max_h) / original.rows);
  const cv::Mat shown = scaled(original, s);
  auto legend = pathLegend(paths);
  if (!markers.empty()) legend.push_back({"start S, goals 1..n", plot::kInk, LegendEntry::Style::kDot});
  const int legend_h = plot::legendHeight(legend, kWidth - 2 * kMargin);
  const int top = kTitleHeight + legend_h + 12;
  Canvas img = blank(kWidth, top + shown.rows + bottom);
  title(img, t);
  plot::drawLegend(img, {kMargin, kTitleHeight}, kWidth - 2 * kMargin, legend);
  const cv::Rect area(left + (max_w - shown.cols) / 2, top, shown.cols, shown.rows);
  img.image(area, shown);
  Frame f = worldFrame(map, original, area);
  drawWorldPaths(img, f, paths, true);
  drawMarkers(img, f, markers);
  f.draw(img, "x [m]", "y [m]");
  return plot::encode(img);
}

Rgb costmapColour(unsigned char cost) {
  if (cost == 0) return {255, 255, 255};
  if (cost == 253) return {0, 255, 255};       // inscribed: cyan
  if (cost == 254) return {255, 0, 255};       // lethal: purple
  if (cost == 255) return {0x70, 0x89, 0x86};  // unknown
  const int v = 1 + (97 * (cost - 1)) / 251;   // occupancy 1..98
  const auto r = static_cast<unsigned char>((255 * v) / 100);
  return {r, 0, static_cast<unsigned char>(255 - r)};
}

namespace {

constexpr int kColourBarHeight = 48;  // [px] bar, ticks and their labels

//! The costs 1..252 as a horizontal colour bar from `left`, `width` px wide, ticks under it.
void drawCostColourBar(Canvas& img, cv::Point left, int width) {
  const int h = 14;
  plot::text(img, "cost", {left.x, left.y + h - 2}, plot::kSmall);
  const int x0 = left.x + 40;
  for (int u = 0; u < width; ++u) {
    const int cost = 1 + static_cast<int>(std::lround(251.0 * u / std::max(1, width - 1)));
    const Rgb c = costmapColour(static_cast<unsigned char>(cost));
    img.line({x0 + u, left.y}, {x0 + u, left.y + h - 1}, plot::bgr(c), 1);
  }
  img.rect(cv::Rect(x0, left.y, width, h), plot::kInk, 1);
  for (const int tick : {1, 50, 100, 150, 200, 252}) {
    const int x = x0 + static_cast<int>(std::lround((tick - 1) / 251.0 * (width - 1)));
    img.line({x, left.y + h}, {x, left.y + h + 4}, plot::kInk, 1);
    plot::text(img, std::to_string(tick), {x, left.y + h + 18}, plot::kSmall, plot::kInk, Align::kCentre);
  }
  plot::text(img, "inflated costs 1-252 (Nav2's scale into RViz's costmap palette)",
             {x0 + width + 14, left.y + h - 2}, plot::kSmall);
}

}  // namespace

FigureImage costmapFigure(const std::string& t, const std::vector<CostmapPanel>& panels) {
  if (panels.empty()) throw std::invalid_argument("costmapFigure: no panel");
  std::vector<cv::Mat> maps;
  for (const auto& p : panels) maps.push_back(loadGeoImage(p.costmap, true));
  // At most two panels a row: four costmaps in one row would be too small to read.
  const int n = static_cast<int>(panels.size());
  const int cols = std::min(n, 2), rows = (n + cols - 1) / cols;
  const int left = 62, gap = 22, max_h = 460;
  const int panel_w = (kWidth - 2 * kMargin - cols * left - (cols - 1) * gap) / cols;
  // One scale for every panel [px per costmap pixel], so equal sizes look equal; costmaps of
  // different resolutions are scaled to the same metres per pixel.
  double px_per_m = INFINITY;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const double w_m = maps[i].cols * panels[i].costmap.resolution,
                 h_m = maps[i].rows * panels[i].costmap.resolution;
    px_per_m = std::min({px_per_m, panel_w / w_m, max_h / h_m});
  }
  std::vector<WorldPath> all_paths;
  for (const auto& p : panels) {
    for (const auto& path : p.paths) {
      if (std::none_of(all_paths.begin(), all_paths.end(),
                       [&](const WorldPath& q) { return q.label == path.label; }))
        all_paths.push_back(path);
    }
  }
  std::vector<LegendEntry> key = {
      {"free (0)", kRvizBackground, LegendEntry::Style::kBox},
      {"inscribed (253)", {255, 255, 0}, LegendEntry::Style::kBox},
      {"lethal (254)", {255, 0, 255}, LegendEntry::Style::kBox},
      {"unknown (255)", {0x86, 0x89, 0x70}, LegendEntry::Style::kBox},
  };
  for (const auto& e : pathLegend(all_paths)) key.push_back(e);
  const int key_h = plot::legendHeight(key, kWidth - 2 * kMargin);
  const int top = kTitleHeight + 26;
  int tallest = 0;
  std::vector<cv::Mat> shown;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    shown.push_back(scaled(maps[i], px_per_m * panels[i].costmap.resolution));
    tallest = std::max(tallest, shown.back().rows);
  }
  const int row_h = tallest + 56 + 30;  // panel, axis labels, the next row's panel title
  Canvas img = blank(kWidth, top + rows * row_h - 30 + key_h + 8 + kColourBarHeight);
  title(img, t);
  for (int i = 0; i < n; ++i) {
    const int x0 = kMargin + (i % cols) * (left + panel_w + gap) + left;
    const int y0 = top + (i / cols) * row_h;
    const cv::Rect area(x0 + (panel_w - shown[i].cols) / 2, y0, shown[i].cols, shown[i].rows);
    img.image(area, shown[i]);
    plot::text(img, panels[i].title, {area.x, y0 - 8}, Font{0.5, 1});
    Frame f = worldFrame(panels[i].costmap, maps[i], area);
    drawWorldPaths(img, f, panels[i].paths, false);
    drawMarkers(img, f, panels[i].markers);
    f.draw(img, "x [m]", "y [m]");
  }
  plot::drawLegend(img, {kMargin, top + rows * row_h - 30}, kWidth - 2 * kMargin, key);
  drawCostColourBar(img, {kMargin, top + rows * row_h - 30 + key_h + 8}, 420);
  return plot::encode(img);
}

FigureImage sweepFigure(const std::string& t, const std::vector<SweepPoint>& points,
                        const std::string& baseline_label, const std::optional<SweepOutcome>& baseline) {
  // Families in order of first appearance; the undegraded arm ("" family) belongs to each.
  std::vector<std::string> families;
  for (const auto& p : points) {
    if (!p.family.empty() && std::find(families.begin(), families.end(), p.family) == families.end()) {
      families.push_back(p.family);
    }
  }
  const SweepPoint* reference = nullptr;
  for (const auto& p : points) {
    if (p.family.empty()) reference = &p;
  }
  const auto familyColour = [&](const std::string& f) {
    return armColour(
        1 + static_cast<std::size_t>(std::find(families.begin(), families.end(), f) - families.begin()));
  };

  std::vector<LegendEntry> legend;
  for (const auto& f : families) legend.push_back({f, plot::bgr(familyColour(f)), LegendEntry::Style::kLine});
  if (reference)
    legend.push_back({reference->label + " (undegraded: open circle)", plot::kInk, LegendEntry::Style::kDot});
  if (baseline) legend.push_back({baseline_label + " (baseline)", plot::kInk, LegendEntry::Style::kDashed});
  const int legend_h = plot::legendHeight(legend, kWidth - 2 * kMargin);
  constexpr int kRows = 4;
  const int top = kTitleHeight + legend_h + 30;
  const int left = 86, gap_x = 96, plot_w = (kWidth - left - gap_x - kMargin - 10) / 2, plot_h = 200;
  const int gap_y = 88;
  Canvas img = blank(kWidth, top + kRows * plot_h + (kRows - 1) * gap_y + 56);
  title(img, t);
  plot::drawLegend(img, {kMargin, kTitleHeight}, kWidth - 2 * kMargin, legend);

  // y of row r for an outcome, with its interval where it is a rate.
  struct YValue {
    double v;
    std::optional<Interval> ci;
  };
  const auto yOf = [](int row, const SweepOutcome& o) -> std::optional<YValue> {
    if (o.goals == 0) return std::nullopt;
    switch (row) {
      case 0:
        return YValue{100.0 * o.aborted / o.goals,
                      Interval{100.0 * o.aborted_ci.lo, 100.0 * o.aborted_ci.hi}};
      case 1:
        if (!o.path_ratio) return std::nullopt;
        return YValue{*o.path_ratio, std::nullopt};
      case 2:
        return YValue{o.false_clears_per_goal, std::nullopt};
      default:
        return YValue{100.0 * o.goals_with_collision / o.goals,
                      Interval{100.0 * o.collision_ci.lo, 100.0 * o.collision_ci.hi}};
    }
  };
  const char* const kRowTitle[kRows] = {"Aborted goals", "Path ratio", "False clears",
                                        "Goals with a collision"};
  const char* const kRowLabel[kRows] = {"aborted goals [%]", "path / straight line (median)",
                                        "false clears per goal (mean)", "goals with a collision [%]"};

  const auto xRange = [&](bool recall) {
    double lo = 1, hi = 1;
    for (const auto& p : points) lo = std::min(lo, recall ? p.recall : p.precision);
    for (const auto& p : points) hi = std::max(hi, recall ? p.recall : p.precision);
    const double pad = std::max(0.02, (hi - lo) * 0.08);
    return plot::niceAxis(std::max(0.0, lo - pad), std::min(1.0, hi + pad), 6);
  };
  const Axis ax_recall = xRange(true), ax_precision = xRange(false);
  std::vector<Axis> ax_rows;
  for (int row = 0; row < kRows; ++row) {
    if (row == 0 || row == 3) {
      ax_rows.push_back(plot::niceAxis(0, 100, 5));
      continue;
    }
    double lo = INFINITY, hi = -INFINITY;
    const auto take = [&](const SweepOutcome& o) {
      if (const auto y = yOf(row, o)) lo = std::min(lo, y->v), hi = std::max(hi, y->v);
    };
    for (const auto& p : points) take(p.outcome);
    if (baseline) take(*baseline);
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (row == 2) lo = 0;  // a count: from zero
    const double pad = std::max(row == 2 ? 0.5 : 0.02, (hi - lo) * 0.08);
    ax_rows.push_back(plot::niceAxis(row == 2 ? 0.0 : lo - pad, hi + pad, 5));
  }

  for (int row = 0; row < kRows; ++row) {
    for (int col = 0; col < 2; ++col) {
      const bool recall = col == 0;
      Frame f;
      f.area = cv::Rect(left + col * (plot_w + gap_x), top + row * (plot_h + gap_y), plot_w, plot_h);
      f.x = recall ? ax_recall : ax_precision;
      f.y = ax_rows[row];
      plot::text(img, std::string(kRowTitle[row]) + " vs " + (recall ? "recall" : "precision"),
                 {f.area.x, f.area.y - 10}, Font{0.5, 1});
      f.draw(img, recall ? "recall, traversable class (pixels)" : "precision, traversable class (pixels)",
             kRowLabel[row]);
      if (baseline) {
        if (const auto y = yOf(row, *baseline)) {
          const double py = f.py(std::clamp(y->v, f.y.lo, f.y.hi));
          plot::dashedPolyline(img, {{double(f.area.x), py}, {double(f.area.x + f.area.width), py}},
                               plot::kInk, 1);
        }
      }
      const auto xOf = [&](const SweepPoint& p) { return recall ? p.recall : p.precision; };
      for (const auto& fam : families) {
        // The family's points (and the undegraded arm) in order of the measured x.
        std::vector<const SweepPoint*> line;
        for (const auto& p : points) {
          if (p.family == fam || (reference && &p == reference)) line.push_back(&p);
        }
        std::stable_sort(line.begin(), line.end(),
                         [&](const SweepPoint* a, const SweepPoint* b) { return xOf(*a) < xOf(*b); });
        double xlo = INFINITY, xhi = -INFINITY;
        for (const auto* p : line) xlo = std::min(xlo, xOf(*p)), xhi = std::max(xhi, xOf(*p));
        // Only a family that moves this axis is labelled on it; the others sit at one x.
        const bool varies = xhi - xlo > 0.02;
        const cv::Scalar colour = plot::bgr(familyColour(fam));
        std::vector<cv::Point> poly;
        for (const auto* p : line) {
          if (const auto y = yOf(row, p->outcome)) poly.push_back(f.at(xOf(*p), y->v));
        }
        if (poly.size() >= 2) img.polyline(poly, colour, 2);
        for (const auto* p : line) {
          if (p == reference) continue;
          const auto y = yOf(row, p->outcome);
          if (!y) continue;
          const cv::Point c = f.at(xOf(*p), y->v);
          if (y->ci) {
            const cv::Point a = f.at(xOf(*p), y->ci->lo), b = f.at(xOf(*p), y->ci->hi);
            img.line(a, b, colour, 1, true);
            img.line({a.x - 4, a.y}, {a.x + 4, a.y}, colour, 1);
            img.line({b.x - 4, b.y}, {b.x + 4, b.y}, colour, 1);
          }
          img.circle(c, 5, colour, cv::FILLED);
          img.circle(c, 5, plot::kInk, 1);
          if (varies && !p->level.empty()) {
            const int w = plot::textSize(p->level, plot::kSmall).width;
            const bool to_left = c.x + 8 + w > f.area.x + f.area.width;
            const int ly = c.y - 8 < f.area.y + 12 ? c.y + 18 : c.y - 8;
            plot::text(img, p->level, {to_left ? c.x - 8 : c.x + 8, ly}, plot::kSmall, plot::kInk,
                       to_left ? Align::kRight : Align::kLeft);
          }
        }
      }
      if (reference) {
        if (const auto y = yOf(row, reference->outcome)) {
          const cv::Point c = f.at(xOf(*reference), y->v);
          if (y->ci) {
            const cv::Point a = f.at(xOf(*reference), y->ci->lo), b = f.at(xOf(*reference), y->ci->hi);
            img.line(a, b, plot::kInk, 1, true);
          }
          img.circle(c, 6, plot::kWhite, cv::FILLED);
          img.circle(c, 6, plot::kInk, 2);
        }
      }
    }
  }
  return plot::encode(img);
}

FigureImage lineChart(const std::string& t, const std::string& x_label, const std::string& y_label,
                      const std::vector<LineSeries>& series, std::optional<double> reference,
                      const std::string& reference_label) {
  std::vector<LegendEntry> legend;
  for (const auto& s : series) legend.push_back({s.label, plot::bgr(s.colour), LegendEntry::Style::kLine});
  if (reference) legend.push_back({reference_label, plot::kInk, LegendEntry::Style::kDashed});
  const int legend_h = plot::legendHeight(legend, kWidth - 2 * kMargin);
  const int top = kTitleHeight + legend_h + 16, left = 86, plot_h = 300;
  Canvas img = blank(kWidth, top + plot_h + 60);
  title(img, t);
  plot::drawLegend(img, {kMargin, kTitleHeight}, kWidth - 2 * kMargin, legend);
  double x_lo = INFINITY, x_hi = -INFINITY, y_hi = reference.value_or(0.0);
  for (const auto& s : series) {
    for (const auto& [x, y] : s.points) {
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      if (std::isfinite(y)) y_hi = std::max(y_hi, y);
    }
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1;
  if (x_hi <= x_lo) x_hi = x_lo + 1;
  if (y_hi <= 0) y_hi = 1;
  Frame f;
  f.area = cv::Rect(left, top, kWidth - left - kMargin - 10, plot_h);
  f.x = plot::niceAxis(x_lo, x_hi, 8, true);
  f.y = plot::niceAxis(0.0, y_hi * 1.05, 6);
  f.draw(img, x_label, y_label);
  if (reference) {
    plot::dashedPolyline(img, {cv::Point2d(f.at(f.x.lo, *reference)), cv::Point2d(f.at(f.x.hi, *reference))},
                         plot::kInk, 1);
  }
  for (const auto& s : series) {
    std::vector<cv::Point> pts;
    for (const auto& [x, y] : s.points) {
      if (std::isfinite(x) && std::isfinite(y)) pts.push_back(f.at(x, y));
    }
    if (pts.size() >= 2) img.polyline(pts, plot::bgr(s.colour), 2);
  }
  return plot::encode(img);
}

}  // namespace ob::report
