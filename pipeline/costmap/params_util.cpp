#include "pipeline/costmap/params_util.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace ob::costmap {

void warnUnusedKeys(const ob::YamlParams& params, const std::vector<std::string>& no_effect) {
  for (const auto& key : params.unusedKeys()) {
    if (std::find(no_effect.begin(), no_effect.end(), key) != no_effect.end()) {
      params.markUsed(key);
      continue;
    }
    spdlog::warn("{}:{}: {}: unknown parameter, ignored", params.file(), params.line(key),
                 params.keyPath(key));
  }
}

double getNonNegative(const ob::YamlParams& params, const std::string& key, double fallback) {
  const double v = params.get(key, fallback);
  if (!(v >= 0.0)) params.fail(key, "a number >= 0");
  return v;
}

double getPositive(const ob::YamlParams& params, const std::string& key, double fallback) {
  const double v = params.get(key, fallback);
  if (!(v > 0.0)) params.fail(key, "a number > 0");
  return v;
}

}  // namespace ob::costmap
