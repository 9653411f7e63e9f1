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

}  // namespace ob::costmap
