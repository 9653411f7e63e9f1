#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "msgs/image_codecs_cv.hpp"
#include "report/document.hpp"
#include "report/plot_cv.hpp"

namespace ob::report {

Rgb armColour(std::size_t i) {
  // Okabe & Ito (2008), ordered so the first two arms (baseline, layer on) contrast most.
  static const Rgb kPalette[] = {{213, 94, 0},  {0, 114, 178},  {0, 158, 115},   {204, 121, 167},
                                 {230, 159, 0}, {86, 180, 233}, {120, 120, 120}, {240, 228, 66}};
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

namespace plot {

constexpr int kFontFace = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(Rgb c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

namespace {

std::string svgColour(const cv::Scalar& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(c[2]) & 255, static_cast<int>(c[1]) & 255,
                static_cast<int>(c[0]) & 255);
  return buf;
}

std::string stroke(const cv::Scalar& c, int thickness) {
  return "fill=\"none\" stroke=\"" + svgColour(c) + "\" stroke-width=\"" +
         std::to_string(std::max(1, thickness)) + "\"";
}

}  // namespace

Canvas::Canvas(int width, int height, const cv::Scalar& background)
    : img_(height, width, CV_8UC3, background), clip_(0, 0, width, height) {
  char rect[160];
  std::snprintf(rect, sizeof rect, "<rect width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", width, height,
                svgColour(background).c_str());
  body_ += rect;
}

cv::Mat Canvas::target() { return clipped_ ? img_(clip_) : img_; }

void Canvas::line(cv::Point a, cv::Point b, const cv::Scalar& colour, int thickness, bool smooth) {
  cv::Mat t = target();
  cv::line(t, local(a), local(b), colour, thickness, smooth ? cv::LINE_AA : cv::LINE_8);
  body_ += "<line x1=\"" + std::to_string(a.x) + "\" y1=\"" + std::to_string(a.y) + "\" x2=\"" +
           std::to_string(b.x) + "\" y2=\"" + std::to_string(b.y) + "\" " + stroke(colour, thickness) +
           "/>\n";
}

void Canvas::polyline(const std::vector<cv::Point>& pts, const cv::Scalar& colour, int thickness,
                      bool smooth) {
  if (pts.size() < 2) return;
  std::vector<cv::Point> shifted;
  for (const auto& p : pts) shifted.push_back(local(p));
  cv::Mat t = target();
  cv::polylines(t, shifted, false, colour, thickness, smooth ? cv::LINE_AA : cv::LINE_8);
  body_ += "<polyline points=\"";
  for (const auto& p : pts) body_ += std::to_string(p.x) + "," + std::to_string(p.y) + " ";
  body_ += "\" " + stroke(colour, thickness) + " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void Canvas::rect(const cv::Rect& r, const cv::Scalar& colour, int thickness) {
  cv::Mat t = target();
  cv::rectangle(t, cv::Rect(local(r.tl()), r.size()), colour, thickness);
  char buf[96];
  std::snprintf(buf, sizeof buf, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" ", r.x, r.y, r.width,
                r.height);
  body_ += buf;
  body_ += (thickness < 0 ? "fill=\"" + svgColour(colour) + "\"" : stroke(colour, thickness)) + "/>\n";
}

void Canvas::circle(cv::Point centre, int radius, const cv::Scalar& colour, int thickness) {
  cv::Mat t = target();
  cv::circle(t, local(centre), radius, colour, thickness, cv::LINE_AA);
  body_ += "<circle cx=\"" + std::to_string(centre.x) + "\" cy=\"" + std::to_string(centre.y) + "\" r=\"" +
           std::to_string(radius) + "\" " +
           (thickness < 0 ? "fill=\"" + svgColour(colour) + "\"" : stroke(colour, thickness)) + "/>\n";
}

void Canvas::text(const std::string& s, cv::Point at, Font f, const cv::Scalar& colour) {
  cv::Mat t = target();
  cv::putText(t, s, local(at), kFontFace, f.scale, colour, f.thickness, cv::LINE_AA);
  const cv::Size sz = textSize(s, f);
  char buf[160];
  std::snprintf(
      buf, sizeof buf,
      "<text x=\"%d\" y=\"%d\" font-size=\"%.1f\" textLength=\"%d\" lengthAdjust=\"spacingAndGlyphs\" "
      "fill=\"%s\"%s>",
      at.x, at.y, sz.height / 0.72, std::max(1, sz.width), svgColour(colour).c_str(),
      f.thickness > 1 ? " font-weight=\"bold\"" : "");
  body_ += buf + htmlEscape(s) + "</text>\n";
}

void Canvas::verticalText(const std::string& s, cv::Point centre, Font f, const cv::Scalar& colour) {
  const cv::Size sz = textSize(s, f);
  const int pad = 4;
  cv::Mat strip(sz.height + 2 * pad, sz.width + 2 * pad, img_.type(), kWhite);
  cv::putText(strip, s, {pad, pad + sz.height}, kFontFace, f.scale, colour, f.thickness, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  dst &= cv::Rect(0, 0, img_.cols, img_.rows);
  if (dst.area() > 0) {
    const cv::Rect src(dst.x - (centre.x - turned.cols / 2), dst.y - (centre.y - turned.rows / 2), dst.width,
                       dst.height);
    // Darken-blend so the strip's white background does not hide what lies beneath.
    cv::Mat roi = img_(dst);
    cv::min(roi, turned(src), roi);
  }
  char buf[240];
  std::snprintf(
      buf, sizeof buf,
      "<text x=\"%d\" y=\"%d\" font-size=\"%.1f\" textLength=\"%d\" lengthAdjust=\"spacingAndGlyphs\" "
      "text-anchor=\"middle\" fill=\"%s\" transform=\"rotate(-90 %d %d)\">",
      centre.x, centre.y + sz.height / 2, sz.height / 0.72, std::max(1, sz.width), svgColour(colour).c_str(),
      centre.x, centre.y);
  body_ += buf + htmlEscape(s) + "</text>\n";
}

void Canvas::image(const cv::Rect& at, const cv::Mat& bgr) {
  bgr.copyTo(img_(at));
  std::vector<unsigned char> png;
  msgs::codecs::imencode(".png", bgr, png);
  char buf[128];
  std::snprintf(buf, sizeof buf,
                "<image x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" href=\"data:image/png;base64,", at.x,
                at.y, at.width, at.height);
  body_ += buf + base64Encode(png) + "\"/>\n";
}

void Canvas::pushClip(const cv::Rect& area) {
  clip_ = area & cv::Rect(0, 0, img_.cols, img_.rows);
  clipped_ = true;
  const std::string id = "clip" + std::to_string(clips_++);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "<clipPath id=\"%s\"><rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\"/></clipPath>\n<g "
                "clip-path=\"url(#%s)\">\n",
                id.c_str(), clip_.x, clip_.y, clip_.width, clip_.height, id.c_str());
  body_ += buf;
}

void Canvas::popClip() {
  if (!clipped_) return;
  clipped_ = false;
  clip_ = cv::Rect(0, 0, img_.cols, img_.rows);
  body_ += "</g>\n";
}

std::vector<unsigned char> Canvas::png() const {
  std::vector<unsigned char> png;
  if (!msgs::codecs::imencode(".png", img_, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("cannot encode a figure as PNG");
  return png;
}

std::string Canvas::svg() const {
  const std::string w = std::to_string(img_.cols), h = std::to_string(img_.rows);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n" + body_ + "</svg>\n";
}

cv::Size textSize(const std::string& s, Font f) {
  int baseline = 0;
  return cv::getTextSize(s, kFontFace, f.scale, f.thickness, &baseline);
}

void text(Canvas& img, const std::string& s, cv::Point at, Font f, const cv::Scalar& colour, Align align) {
  const int w = textSize(s, f).width;
  if (align == Align::kCentre) at.x -= w / 2;
  if (align == Align::kRight) at.x -= w;
  img.text(s, at, f, colour);
}

void verticalText(Canvas& img, const std::string& s, cv::Point centre, Font f, const cv::Scalar& colour) {
  img.verticalText(s, centre, f, colour);
}

std::string Axis::label(double v) const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

Axis niceAxis(double lo, double hi, int max_ticks, bool tight) {
  Axis a;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    const double pad = std::max(std::fabs(lo) * 0.05, 0.5);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, max_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  const double last = std::floor(hi / step + 1e-9) * step;
  a.lo = tight ? lo : std::min(lo, std::floor(lo / step + 1e-9) * step);
  a.hi = tight ? hi : std::max(hi, std::ceil(hi / step - 1e-9) * step);
  for (double t = tight ? first : a.lo; t <= (tight ? last : a.hi) + step * 1e-6; t += step)
    a.ticks.push_back(t);
  a.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(step / std::pow(10.0, -a.decimals) - std::round(step / std::pow(10.0, -a.decimals))) > 1e-6)
    ++a.decimals;  // 2.5 x 10^k needs one more digit
  return a;
}

cv::Point Frame::at(double xv, double yv) const {
  return {static_cast<int>(std::lround(px(xv))), static_cast<int>(std::lround(py(yv)))};
}

void Frame::draw(Canvas& img, const std::string& x_label, const std::string& y_label) const {
  const int bottom = area.y + area.height;
  for (double t : x.ticks) {
    const int xp = static_cast<int>(std::lround(px(t)));
    if (grid) img.line({xp, area.y}, {xp, bottom}, kGrid, 1);
    img.line({xp, bottom}, {xp, bottom + 4}, kInk, 1);
    text(img, x.label(t), {xp, bottom + 18}, kSmall, kInk, Align::kCentre);
  }
  int widest = 0;
  if (y_numeric) {
    for (double t : y.ticks) {
      const int yp = static_cast<int>(std::lround(py(t)));
      if (grid) img.line({area.x, yp}, {area.x + area.width, yp}, kGrid, 1);
      img.line({area.x - 4, yp}, {area.x, yp}, kInk, 1);
      const std::string l = y.label(t);
      widest = std::max(widest, textSize(l, kSmall).width);
      text(img, l, {area.x - 7, yp + 5}, kSmall, kInk, Align::kRight);
    }
  }
  img.rect(area, kInk, 1);
  if (!x_label.empty())
    text(img, x_label, {area.x + area.width / 2, bottom + 38}, Font{}, kInk, Align::kCentre);
  if (!y_label.empty()) verticalText(img, y_label, {area.x - widest - 22, area.y + area.height / 2});
}

void dashedPolyline(Canvas& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, int thickness,
                    double dash, double gap) {
  double phase = 0.0;  // distance into the current dash+gap period
  const double period = dash + gap;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double s = 0.0;
    while (s < len) {
      const double in_period = std::fmod(phase + s, period);
      const double step = std::min(len - s, in_period < dash ? dash - in_period : period - in_period);
      if (in_period < dash) {
        const cv::Point2d p = a + (b - a) * (s / len), q = a + (b - a) * ((s + step) / len);
        img.line(cv::Point(cvRound(p.x), cvRound(p.y)), cv::Point(cvRound(q.x), cvRound(q.y)), colour,
                 thickness, true);
      }
      s += std::max(step, 1e-6);
    }
    phase = std::fmod(phase + len, period);
  }
}

namespace {

constexpr int kSwatch = 22;  // [px] width of a legend swatch
constexpr int kEntryGap = 18;
constexpr int kLegendLine = 20;

int entryWidth(const LegendEntry& e) { return kSwatch + 6 + textSize(e.label, kSmall).width + kEntryGap; }

}  // namespace

int legendHeight(const std::vector<LegendEntry>& entries, int width) {
  if (entries.empty()) return 0;
  int lines = 1, x = 0;
  for (const auto& e : entries) {
    const int w = entryWidth(e);
    if (x > 0 && x + w > width) {
      ++lines;
      x = 0;
    }
    x += w;
  }
  return lines * kLegendLine;
}

int drawLegend(Canvas& img, cv::Point top_left, int width, const std::vector<LegendEntry>& entries) {
  int x = 0, y = 0;
  for (const auto& e : entries) {
    const int w = entryWidth(e);
    if (x > 0 && x + w > width) {
      x = 0;
      y += kLegendLine;
    }
    const cv::Point o(top_left.x + x, top_left.y + y);
    const int mid = o.y + kLegendLine / 2;
    if (e.colour[0] + e.colour[1] + e.colour[2] > 600 && e.style != LegendEntry::Style::kBox) {
      // A light line (a white path drawn on a dark costmap) needs the dark ground it is drawn on.
      img.rect({o.x - 2, mid - 7, kSwatch + 4, 14}, cv::Scalar(48, 48, 48), cv::FILLED);
    }
    switch (e.style) {
      case LegendEntry::Style::kBox:
        img.rect({o.x, mid - 6, kSwatch, 12}, e.colour, cv::FILLED);
        break;
      case LegendEntry::Style::kLine:
        img.line({o.x, mid}, {o.x + kSwatch, mid}, e.colour, 3, true);
        break;
      case LegendEntry::Style::kDashed:
        dashedPolyline(img,
                       {{static_cast<double>(o.x), static_cast<double>(mid)},
                        {static_cast<double>(o.x + kSwatch), static_cast<double>(mid)}},
                       e.colour, 2, 6, 4);
        break;
      case LegendEntry::Style::kDot:
        img.circle({o.x + kSwatch / 2, mid}, 5, e.colour, cv::FILLED);
        break;
    }
    text(img, e.label, {o.x + kSwatch + 6, mid + 5}, kSmall);
    x += w;
  }
  return entries.empty() ? 0 : y + kLegendLine;
}

FigureImage encode(const Canvas& img) { return {img.png(), img.svg()}; }

}  // namespace plot
}  // namespace ob::report
