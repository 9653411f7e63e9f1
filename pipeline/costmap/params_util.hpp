#pragma once

#include <string>
#include <vector>

#include "common/yaml_params.hpp"

namespace ob::costmap {

//! Logs a warning `FILE:LINE: KEY: unknown parameter, ignored` for every key of `params` that
//! nobody read — except those in `no_effect`: Nav2 parameters that mean nothing without ROS
//! (publishers, QoS, tf tolerances), which are accepted silently.
void warnUnusedKeys(const ob::YamlParams& params, const std::vector<std::string>& no_effect = {});

//! Nav2's rule (YamlParams::checkNav2Keys) for a costmap's ros__parameters, a layer or an
//! observation source: a misspelling of a key that was read is an error with a "did you mean"
//! hint; Nav2's costmap keys that are not modelled here, and unknown keys, are warnings (once per
//! key); `no_effect` keys are accepted silently. Call it after every read.
void checkCostmapKeys(const ob::YamlParams& params, const std::vector<std::string>& no_effect = {});

//! A number >= 0 (a range, a time, a radius); otherwise `FILE:LINE: KEY: expected a number >= 0`.
double getNonNegative(const ob::YamlParams& params, const std::string& key, double fallback);
//! A number > 0; otherwise `FILE:LINE: KEY: expected a number > 0`.
double getPositive(const ob::YamlParams& params, const std::string& key, double fallback);

}  // namespace ob::costmap
