#include "report/format.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace ob::report {

std::string fmt(std::optional<double> v, int decimals) {
  if (!v || !std::isfinite(*v)) return kMissing;
  char buf[64];
  // -0.00 reads like a sign that is not there.
  const double shown = std::fabs(*v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : *v;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, shown);
  return buf;
}

std::string fmtSigned(std::optional<double> v, int decimals) {
  const std::string s = fmt(v, decimals);
  if (s == kMissing || s.front() == '-') return s;
  return std::stod(s) == 0.0 ? s : "+" + s;
}

std::string fmtPct(std::optional<double> fraction, int decimals) {
  if (!fraction || !std::isfinite(*fraction)) return kMissing;
  return fmt(100.0 * *fraction, decimals) + "%";
}

std::string fmtRate(int k, int n) {
  if (n <= 0) return "no goals";
  return std::to_string(k) + "/" + std::to_string(n) + " (" + fmtPct(static_cast<double>(k) / n) + ")";
}

std::string fmtInterval(const Interval& ci, int decimals, bool percent) {
  const double scale = percent ? 100.0 : 1.0;
  if (!std::isfinite(ci.lo) || !std::isfinite(ci.hi)) return kMissing;
  return "[" + fmt(ci.lo * scale, decimals) + ", " + fmt(ci.hi * scale, decimals) + "]" +
         (percent ? "%" : "");
}

std::string fmtP(double p, double alpha) {
  if (!std::isfinite(p)) return kMissing;
  const std::string s = p < 0.001 ? "< 0.001" : fmt(p, 3);
  return p < alpha ? "**" + s + "**" : s;
}

std::string pClause(double p) {
  if (!std::isfinite(p)) return "p = —";
  return p < 0.001 ? "p < 0.001" : "p = " + fmt(p, 3);
}

std::string fmtMedianIqr(int n, double median, double q1, double q3, int decimals) {
  if (n <= 0) return kMissing;
  return fmt(median, decimals) + " [" + fmt(q1, decimals) + ", " + fmt(q3, decimals) + "]";
}

std::string fileSafe(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out;
}

}  // namespace ob::report
