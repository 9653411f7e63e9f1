#pragma once
// Nav2's plugin lists, read as Nav2 Humble's servers read them: a list parameter of plugin ids
// (controller_plugins, goal_checker_plugins, planner_plugins, ...) with a default, and for each id
// a mapping whose `plugin:` names the class. The files this project reads follow Humble; Jazzy's
// spellings are accepted where they differ (docs/runner.md, "Nav2 params").

#include <string>
#include <vector>

#include "common/yaml_params.hpp"

namespace ob {

//! Humble names planners and behaviours `pkg/Name` (nav2_smac_planner/SmacPlanner2D), Jazzy and
//! every costmap layer or controller `pkg::Name`: both name one class. The `::` spelling.
std::string canonicalPluginType(const std::string& type);
//! Whether two plugin type strings name the same class (canonicalPluginType of both equal).
bool samePluginType(const std::string& a, const std::string& b);

//! One entry of a server's plugin list.
struct Nav2Plugin {
  std::string id;     //!< the plugin's name, e.g. FollowPath
  std::string type;   //!< its `plugin:` as written, or the server's default type
  YamlParams params;  //!< the mapping `<id>:` of the server (empty when absent)
  std::string where;  //!< "FILE:LINE" of the mapping, or of the list when the mapping is absent
};

//! The plugins of a Nav2 server's list parameter `list_key` in `server` (its ros__parameters), as
//! Nav2 reads them: an absent list is `default_ids`; an id's `plugin:` may be omitted only while
//! the list equals its default (Nav2 declares `default_type` for the default ids alone), else it is
//! a UserError naming the id's key. An empty list is an error (this project needs one of each).
//! `list_key` may be a single string in the file (Humble's `progress_checker_plugin`).
std::vector<Nav2Plugin> readNav2Plugins(const YamlParams& server, const std::string& list_key,
                                        const std::vector<std::string>& default_ids,
                                        const std::string& default_type);

//! The one plugin of a list that the caller will use when its request names none, as Nav2's
//! servers pick one: the only entry; several are a UserError (Nav2 fails every request that does
//! not name one, and this project's navigator names none). `why` completes the message.
const Nav2Plugin& theOnlyPlugin(const YamlParams& server, const std::string& list_key,
                                const std::vector<Nav2Plugin>& plugins, const std::string& why);

//! Throws `FILE:LINE: KEY.plugin: expected one of: A, B (the types implemented here), got "T"`
//! unless `plugin.type` names one of `implemented` (either spelling); returns the canonical type.
std::string requirePluginType(const Nav2Plugin& plugin, const std::vector<std::string>& implemented);

}  // namespace ob
