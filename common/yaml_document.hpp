#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

namespace ob {

//! What one YAML file may make the program build. A file is small, but aliases can make it expand
//! (a 600-byte "billion laughs" file is 10^9 nodes to anything that walks it), and deep nesting
//! makes every recursive walk deep. Checked before yaml-cpp builds the document.
struct YamlLimits {
  std::uintmax_t max_bytes = 16u << 20;  //!< size of the file [bytes]
  std::uint64_t max_nodes = 1'000'000;   //!< scalars, lists and mappings, each alias expanded
  int max_depth = 64;                    //!< lists and mappings nested in one another
};

//! Reads and parses the first document of `path` after checking it against `limits`; every
//! failure is a UserError of one line naming the file (and line):
//! not a readable regular file, larger than max_bytes, text that is not UTF-8 or holds a control
//! character (tab and line breaks aside; a key or value with a NUL would split messages), more
//! nodes or deeper nesting than allowed, invalid YAML. An empty file gives a null node.
YAML::Node loadYamlDocument(const std::string& path, const YamlLimits& limits = {});

//! The same for YAML text; `file` names it in messages.
YAML::Node parseYamlDocument(const std::string& text, const std::string& file, const YamlLimits& limits = {});

}  // namespace ob
