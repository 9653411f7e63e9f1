#include "common/nav2_plugins.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace ob {

std::string canonicalPluginType(const std::string& type) {
  const auto slash = type.find('/');
  if (slash == std::string::npos || type.find("::") != std::string::npos) return type;
  return type.substr(0, slash) + "::" + type.substr(slash + 1);
}

bool samePluginType(const std::string& a, const std::string& b) {
  return canonicalPluginType(a) == canonicalPluginType(b);
}

std::vector<Nav2Plugin> readNav2Plugins(const YamlParams& server, const std::string& list_key,
                                        const std::vector<std::string>& default_ids,
                                        const std::string& default_type) {
  std::vector<std::string> ids = default_ids;
  if (server.has(list_key)) {
    const YAML::Node n = server.node()[list_key];
    ids = n.IsScalar() ? std::vector<std::string>{server.get<std::string>(list_key, "")}
                       : server.getList<std::string>(list_key, default_ids);
    if (ids.empty() || std::find(ids.begin(), ids.end(), "") != ids.end())
      server.fail(list_key, "a list of plugin ids, e.g. [\"" + default_ids.front() + "\"]");
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (std::find(ids.begin(), ids.begin() + static_cast<long>(i), ids[i]) !=
          ids.begin() + static_cast<long>(i))
        server.fail(list_key, "plugin ids without repeats (\"" + ids[i] + "\" is listed twice)");
    }
  }
  const bool defaults = ids == default_ids;
  std::vector<Nav2Plugin> out;
  for (const auto& id : ids) {
    const YamlParams section = server.child(id);
    if (!section.has("plugin") && !defaults) {
      throw UserError(server.fileOf(server.keyPath(list_key)) + ":" + std::to_string(server.line(list_key)) +
                      ": " + section.keyPath("plugin") + ": missing key (expected the plugin type of \"" +
                      id + "\", listed in " + server.keyPath(list_key) + "; Nav2 has a default for \"" +
                      default_ids.front() + "\" alone)");
    }
    const bool present = server.has(id);
    const std::string key = present ? id : list_key;
    const int line = server.has(key) ? server.line(key) : server.line();
    out.push_back({id, section.get<std::string>("plugin", default_type), section,
                   server.fileOf(server.keyPath(key)) + ":" + std::to_string(line)});
  }
  return out;
}

const Nav2Plugin& theOnlyPlugin(const YamlParams& server, const std::string& list_key,
                                const std::vector<Nav2Plugin>& plugins, const std::string& why) {
  if (plugins.size() != 1) server.fail(list_key, "one plugin id (" + why + ")");
  return plugins.front();
}

std::string requirePluginType(const Nav2Plugin& plugin, const std::vector<std::string>& implemented) {
  for (const auto& t : implemented) {
    if (samePluginType(plugin.type, t)) return canonicalPluginType(t);
  }
  std::string list;
  for (const auto& t : implemented) list += (list.empty() ? "" : ", ") + t;
  const std::string what = "one of: " + list + " (the types implemented here)";
  if (plugin.params.has("plugin")) plugin.params.fail("plugin", what);
  throw UserError(plugin.where + ": " + plugin.params.keyPath("plugin") + ": expected " + what + ", got \"" +
                  plugin.type + "\" (Nav2's default type for \"" + plugin.id +
                  "\" when `plugin:` is not set)");
}

}  // namespace ob
