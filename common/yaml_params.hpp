#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace ob {

//! A YAML mapping read as parameters, with errors a user can act on.
//!
//! Every failure throws UserError with one line: `FILE:LINE: KEY: expected WHAT, got VALUE`,
//! where KEY is the dotted path from the document root (`world.rows.count`, or a Nav2 path such as
//! `local_costmap.local_costmap.ros__parameters.inflation_layer.cost_scaling_factor`) and LINE is
//! yaml-cpp's mark, 1-based. Keys that were read are remembered, so a caller can warn about
//! (`unusedKeys()`) or reject (`rejectUnknownKeys()`) keys nobody asked for.
//!
//! Copies share the "keys read" record of the same mapping; children keep their own.
class YamlParams {
 public:
  //! Loads and parses `path`; a syntax error, a repeated key in any mapping, or a path that is not
  //! a readable file becomes a UserError with the file (and line).
  static YamlParams loadFile(const std::string& path);
  //! Parses YAML text; `file` is only used in messages. Repeated keys are rejected as in loadFile.
  static YamlParams fromString(const std::string& text, const std::string& file = "<string>");
  //! Throws `FILE:LINE: KEY: duplicate key (first given at line N)` for the first mapping anywhere
  //! in `root` that repeats a key. yaml-cpp keeps both pairs and every lookup finds the first, so
  //! the second value would be ignored silently. For callers that load YAML with yaml-cpp directly.
  static void rejectDuplicateKeys(const YAML::Node& root, const std::string& file);
  //! Wraps an existing node (a mapping, or null for "absent": every get() returns its default).
  YamlParams(YAML::Node node, std::string file, std::string path);

  //! Which file each part of a document came from, for documents merged from several files
  //! (a scenario's `include:`): dotted key path -> file. A key is attributed to the entry with the
  //! longest path that is the key's path or a prefix of it ending at '.' or '['; keys with no entry
  //! belong to file().
  using SourceMap = std::map<std::string, std::string>;
  YamlParams(YAML::Node node, std::string file, std::string path, std::shared_ptr<const SourceMap> sources);
  //! The file that `key_path` (a full dotted path) came from.
  std::string fileOf(const std::string& key_path) const;

  const std::string& file() const { return file_; }
  //! Dotted path of this mapping from the document root; "" for the root.
  const std::string& path() const { return path_; }
  //! Dotted path of `key` under this mapping.
  std::string keyPath(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  //! 1-based line of this mapping (or of `key` in it), 0 when unknown.
  int line() const;
  int line(const std::string& key) const;

  bool has(const std::string& key) const;
  //! Keys present in this mapping, in file order.
  std::vector<std::string> keys() const;

  //! Value of `key`, or `fallback` when absent. A present value of the wrong type is an error.
  template <class T>
  T get(const std::string& key, const T& fallback) const;
  //! Value of `key`; absent is an error ("missing key").
  template <class T>
  T require(const std::string& key) const;
  //! Value of `key` that must lie in [lo, hi]; outside is an error naming the range.
  template <class T>
  T getInRange(const std::string& key, const T& fallback, const T& lo, const T& hi) const;
  //! Value of `key` that must be one of `allowed`.
  std::string getChoice(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed) const;
  //! A list of scalars; a scalar given where a list is expected is an error.
  template <class T>
  std::vector<T> getList(const std::string& key, const std::vector<T>& fallback) const;

  //! A child mapping; absent gives an empty YamlParams (has() false everywhere) so optional
  //! sections read their defaults. A present non-mapping value is an error.
  YamlParams child(const std::string& key) const;
  //! A required child mapping.
  YamlParams requireChild(const std::string& key) const;
  //! A list of mappings (e.g. `patches:`); each element is its own YamlParams with path key[i].
  std::vector<YamlParams> childList(const std::string& key) const;

  //! Throws `FILE:LINE: KEY: expected WHAT` (the value is appended when the key is present).
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  //! Same, for this mapping as a whole.
  [[noreturn]] void failHere(const std::string& what) const;

  //! Keys of this mapping that no get/require/child call has read (not recursive).
  std::vector<std::string> unusedKeys() const;
  //! The project's rule for its own sections: throws on the first unread key,
  //! `FILE:LINE: KEY: unknown key, did you mean `b`? (expected one of: a, b, ...)` (the hint only
  //! when a read key is close, see closestMatch in common/did_you_mean.hpp).
  void rejectUnknownKeys() const;
  //! Nav2's rule for the mapping of a Nav2 node or plugin (Nav2 ignores parameters nobody
  //! declared). For each unread key: a misspelling of a key that was read is an error,
  //! `FILE:LINE: KEY: unknown key, did you mean `X`? (...)`; a key in `no_effect` (a Nav2
  //! parameter that means nothing without ROS: topics, QoS, use_sim_time) is accepted silently;
  //! any other key (one of `nav2_unmodelled`, Nav2's parameters of this node that this project
  //! does not model, which are never taken for misspellings, or a key Nav2 does not know either)
  //! is a warning, logged once per file and key. Call it after every read, as rejectUnknownKeys().
  void checkNav2Keys(const std::vector<std::string>& nav2_unmodelled = {},
                     const std::vector<std::string>& no_effect = {}) const;
  //! Marks keys as read without reading them (e.g. keys handled by another component).
  void markUsed(const std::string& key) const;

 private:
  YAML::Node valueNode(const std::string& key) const;
  std::string describe(const YAML::Node& n) const;
  template <class T>
  T convert(const std::string& key, const YAML::Node& n) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<const SourceMap> sources_;
};

//! The templates above are instantiated in yaml_params.cpp for T in: bool, int, unsigned, long,
//! unsigned long, long long, unsigned long long, float, double, std::string.

}  // namespace ob
