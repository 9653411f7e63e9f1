#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "records/results.hpp"

namespace ob::runner {

//! How a scenario is run: the robot drives its goals, or stands at its start for
//! `static.duration` seconds and the global planner runs once on the costmap that results (the
//! paper's Fig. 8).
using Mode = records::RunMode;

//! One arm of a paired comparison. Variants of one seed run on the identical world and sensor
//! noise; they differ only in what is listed here.
struct Variant {
  std::string name;
  //! Every TraversabilityLayer on or off (its `enabled` parameter, in both costmaps).
  bool layer = true;
  //! Overrides the layer's `clearing_policy`.
  std::optional<records::ClearingPolicy> clearing_policy;
  //! Any other override, deep-merged onto the scenario document (maps merge, lists replace).
  //! Its top-level keys are scenario sections, other than name, mode, include, seeds, variants:
  //! variants of one seed are a pair, so they share the mode and the seed list.
  YAML::Node set;
  std::string set_file;  // the file that defines this variant (for error messages)
};

//! A scenario file with its `include:` chain resolved.
//!
//! `include: base.yaml` (or a list) names files relative to the including file; they are merged
//! in order, then the including file on top: mappings merge key by key, everything else
//! (scalars, lists) is replaced. Error messages name the file each key came from.
class Scenario {
 public:
  //! Loads and validates the top level of a scenario file. Throws UserError (file:line: key: ...).
  static Scenario load(const std::string& path);

  const std::string& path() const { return path_; }
  //! `name:`, or the file's stem.
  const std::string& name() const { return name_; }
  Mode mode() const { return mode_; }
  const std::vector<std::uint64_t>& seeds() const { return seeds_; }
  const std::vector<Variant>& variants() const { return variants_; }
  const Variant& variant(const std::string& name) const;

  //! The merged document (without `include:`) as parameters, with per-key source files.
  YamlParams params() const;
  //! The merged document with a variant's `set:` applied, reduced to that one run: `seeds: [seed]`
  //! and `variants:` holding only this variant (its `set:` already merged in). Its nodes keep
  //! their line marks for error messages.
  YAML::Node resolve(std::uint64_t seed, const Variant& variant) const;
  //! resolve() as YAML text, with `costmap:` and `pipeline.model` made absolute: the fully
  //! resolved scenario written next to the run's results, which `run` accepts as it is.
  std::string resolvedYaml(std::uint64_t seed, const Variant& variant) const;
  //! Parameters of resolve(seed, variant): keys from the variant's `set:` are attributed to the
  //! file that defines the variant, all others as in params().
  YamlParams paramsOf(const YAML::Node& resolved, const Variant& variant) const;
  //! Fails (UserError naming file, line and key) on a top-level key that is not a scenario section.
  static void checkSections(const YamlParams& root);
  //! 16 hex digits identifying the merged document's content and the files it names (the Nav2
  //! params file, a pipeline model): FNV-1a of their text.
  std::string hash() const;
  //! A path given in the scenario under `key_path` (e.g. "costmap"), made relative to the
  //! directory of the file that set it; absolute paths are returned as they are.
  std::string resolvePath(const std::string& key_path, const std::string& value) const;

  //! Replaces the seed list (`suite --seeds K` → 0..K-1).
  void setSeedCount(int count);
  //! Replaces the seed list (`run --seed S`).
  void setSeeds(std::vector<std::uint64_t> seeds) { seeds_ = std::move(seeds); }

 private:
  YAML::Node withAbsolutePaths(const YAML::Node& resolved, const Variant& variant) const;

  std::string path_;
  std::string name_;
  Mode mode_ = Mode::kClosedLoop;
  YAML::Node doc_;
  std::shared_ptr<YamlParams::SourceMap> sources_;
  std::vector<std::uint64_t> seeds_;
  std::vector<Variant> variants_;
};

//! Deep merge used by `include:` and variants: `over` on top of `base`. Mappings merge key by key,
//! anything else is replaced. Neither input is modified; the result shares their nodes, so
//! yaml-cpp's line marks survive for error messages. Records in `sources` (when given) that keys
//! under `path` came from `over_file`.
YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over, const std::string& path = "",
                     YamlParams::SourceMap* sources = nullptr, const std::string& over_file = "");

//! `value` as an absolute, normalised path: as it is when absolute, else relative to the folder of
//! `file` (the file that named it).
std::string absolutePathNextTo(const std::string& file, const std::string& value);

//! FNV-1a 64 of a string, as 16 hex digits.
std::string hashHex(const std::string& text);

}  // namespace ob::runner
