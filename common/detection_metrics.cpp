#include "common/detection_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace ob {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kCurvePoints = 1000;  // Ultralytics' confidence grid: np.linspace(0, 1, 1000)

//! np.interp(x, xp, fp, left, right) for a non-decreasing xp: the largest j with xp[j] <= x,
//! and fp[-1] at x == xp[-1] (numpy's special case), so duplicated xp take the later value.
double npInterp(double x, const std::vector<double>& xp, const std::vector<double>& fp, double left,
                double right) {
  const std::size_t n = xp.size();
  if (x < xp.front()) return left;
  if (x > xp.back()) return right;
  if (x == xp.back()) return fp.back();
  const auto j = static_cast<std::size_t>(std::upper_bound(xp.begin(), xp.end(), x) - xp.begin()) - 1;
  if (j + 1 >= n) return fp.back();
  const double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
  return slope * (x - xp[j]) + fp[j];
}

//! np.linspace(0, 1, n)[k].
double linspace01(int k, int n) { return k == n - 1 ? 1.0 : static_cast<double>(k) / (n - 1); }

//! Ultralytics' smooth(y, f): a box filter over round(2 f n) / 2 * 2 + 1 points, edges padded.
std::vector<double> smooth(const std::vector<double>& y, double f) {
  const int n = static_cast<int>(y.size());
  const int nf = static_cast<int>(std::lround(n * f * 2)) / 2 + 1;
  const int half = nf / 2;
  std::vector<double> out(y.size());
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = i - half; k <= i + half; ++k) sum += y[static_cast<std::size_t>(std::clamp(k, 0, n - 1))];
    out[static_cast<std::size_t>(i)] = sum / nf;
  }
  return out;
}

//! One class's curves: precision and recall after each bin, in descending confidence.
struct ClassCurve {
  std::vector<double> confidence, recall, precision;
};

ClassCurve curveOf(const ClassDetections& c) {
  ClassCurve curve;
  std::uint64_t tp = 0, fp = 0;
  const double n = static_cast<double>(c.ground_truth);
  for (auto it = c.bins.rbegin(); it != c.bins.rend(); ++it) {
    tp += it->second.tp;
    fp += it->second.fp;
    curve.confidence.push_back(static_cast<double>(it->first) / kScoreBins);
    curve.recall.push_back(static_cast<double>(tp) / n);
    curve.precision.push_back(static_cast<double>(tp) / static_cast<double>(tp + fp));
  }
  return curve;
}

}  // namespace

void ClassDetections::add(float score, bool true_positive) {
  const float s = std::isnan(score) ? 0.0F : std::clamp(score, 0.0F, 1.0F);
  ScoreBin& b = bins[static_cast<int>(std::lround(static_cast<double>(s) * kScoreBins))];
  ++(true_positive ? b.tp : b.fp);
}

std::uint64_t ClassDetections::predictions() const {
  std::uint64_t n = 0;
  for (const auto& [bin, counts] : bins) n += counts.tp + counts.fp;
  return n;
}

ClassDetections& ClassDetections::operator+=(const ClassDetections& other) {
  ground_truth += other.ground_truth;
  for (const auto& [bin, counts] : other.bins) {
    ScoreBin& b = bins[bin];
    b.tp += counts.tp;
    b.fp += counts.fp;
  }
  return *this;
}

ClassDetections& DetectionCounts::at(std::size_t class_id) {
  if (classes.size() <= class_id) classes.resize(class_id + 1);
  return classes[class_id];
}

DetectionCounts& DetectionCounts::operator+=(const DetectionCounts& other) {
  for (std::size_t k = 0; k < other.classes.size(); ++k) at(k) += other.classes[k];
  return *this;
}

bool DetectionCounts::empty() const {
  return std::all_of(classes.begin(), classes.end(),
                     [](const ClassDetections& c) { return c.ground_truth == 0 && c.bins.empty(); });
}

double averagePrecision(const std::vector<double>& recall, const std::vector<double>& precision,
                        ApMethod method) {
  if (recall.empty()) return 0.0;
  if (method == ApMethod::kCoco101) {
    // cocoeval.accumulate: the envelope over the detections only, then at each of the 101 recall
    // thresholds the precision of the first detection whose recall reaches it (0 past the last).
    std::vector<double> pr = precision;
    for (std::size_t i = pr.size() - 1; i > 0; --i) pr[i - 1] = std::max(pr[i - 1], pr[i]);
    double sum = 0.0;
    for (int k = 0; k <= 100; ++k) {
      const double r = linspace01(k, 101);
      const auto it = std::lower_bound(recall.begin(), recall.end(), r);
      if (it != recall.end()) sum += pr[static_cast<std::size_t>(it - recall.begin())];
    }
    return sum / 101.0;
  }
  // compute_ap: sentinels, then the envelope (precision made non-increasing in recall).
  std::vector<double> mrec{0.0}, mpre{1.0};
  mrec.insert(mrec.end(), recall.begin(), recall.end());
  mpre.insert(mpre.end(), precision.begin(), precision.end());
  mrec.push_back(1.0);
  mpre.push_back(0.0);
  for (std::size_t i = mpre.size() - 1; i > 0; --i) mpre[i - 1] = std::max(mpre[i - 1], mpre[i]);
  double ap = 0.0;
  if (method == ApMethod::kAllPoints) {
    for (std::size_t i = 0; i + 1 < mrec.size(); ++i)
      if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
    return ap;
  }
  // np.trapz(np.interp(x, mrec, mpre), x) with x = np.linspace(0, 1, 101).
  double prev_x = 0.0, prev_y = npInterp(0.0, mrec, mpre, mpre.front(), mpre.back());
  for (int k = 1; k <= 100; ++k) {
    const double x = linspace01(k, 101);
    const double y = npInterp(x, mrec, mpre, mpre.front(), mpre.back());
    ap += 0.5 * (prev_y + y) * (x - prev_x);
    prev_x = x;
    prev_y = y;
  }
  return ap;
}

DetectionSummary summarise(const DetectionCounts& counts) {
  DetectionSummary s;
  const std::size_t nc = counts.classes.size();
  s.classes.resize(nc);
  std::set<int> used_bins;
  std::vector<std::size_t> scored;  // classes with ground truth (Ultralytics' unique target classes)
  std::vector<std::vector<double>> p(nc), r(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const ClassDetections& cd = counts.classes[c];
    DetectionScores& out = s.classes[c];
    out.ground_truth = cd.ground_truth;
    out.predictions = cd.predictions();
    s.all.predictions += out.predictions;
    s.all.ground_truth += out.ground_truth;
    for (const auto& [bin, b] : cd.bins) used_bins.insert(bin);
    if (cd.ground_truth == 0) {
      out.precision = out.recall = out.f1 = out.ap50 = kNaN;
      continue;
    }
    scored.push_back(c);
    p[c].assign(kCurvePoints, 0.0);
    r[c].assign(kCurvePoints, 0.0);
    if (cd.bins.empty()) {
      out.ap50 = 0.0;  // no prediction: precision and recall 0 all along, as Ultralytics leaves them
      continue;
    }
    const ClassCurve curve = curveOf(cd);
    out.ap50 = averagePrecision(curve.recall, curve.precision);
    // Precision and recall as functions of the confidence threshold, on the 1000-point grid:
    // np.interp(-px, -conf, ...), above the highest confidence recall 0 and precision 1.
    std::vector<double> neg_conf(curve.confidence.size());
    std::transform(curve.confidence.begin(), curve.confidence.end(), neg_conf.begin(),
                   [](double v) { return -v; });
    for (int k = 0; k < kCurvePoints; ++k) {
      const double x = -linspace01(k, kCurvePoints);
      r[c][static_cast<std::size_t>(k)] = npInterp(x, neg_conf, curve.recall, 0.0, curve.recall.back());
      p[c][static_cast<std::size_t>(k)] = npInterp(x, neg_conf, curve.precision, 1.0, curve.precision.back());
    }
  }
  s.scores_constant = used_bins.size() == 1;
  if (scored.empty()) {
    s.all.precision = s.all.recall = s.all.f1 = s.all.ap50 = s.confidence = kNaN;
    return s;
  }
  // The confidence that maximises the mean F1 over the classes (smoothed; the first maximum).
  std::vector<double> mean_f1(kCurvePoints, 0.0);
  const auto f1 = [](double pp, double rr) { return 2 * pp * rr / (pp + rr + 1e-16); };
  for (const std::size_t c : scored)
    for (std::size_t k = 0; k < static_cast<std::size_t>(kCurvePoints); ++k)
      mean_f1[k] += f1(p[c][k], r[c][k]) / static_cast<double>(scored.size());
  const std::vector<double> smoothed = smooth(mean_f1, 0.1);
  const auto best =
      static_cast<std::size_t>(std::max_element(smoothed.begin(), smoothed.end()) - smoothed.begin());
  s.confidence = linspace01(static_cast<int>(best), kCurvePoints);
  s.all.precision = s.all.recall = s.all.f1 = s.all.ap50 = 0.0;
  const auto n = static_cast<double>(scored.size());
  for (const std::size_t c : scored) {
    DetectionScores& out = s.classes[c];
    out.precision = p[c][best];
    out.recall = r[c][best];
    out.f1 = f1(out.precision, out.recall);
    s.all.precision += out.precision / n;
    s.all.recall += out.recall / n;
    s.all.f1 += out.f1 / n;
    s.all.ap50 += out.ap50 / n;
  }
  return s;
}

}  // namespace ob
