#include "common/yaml_params.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <sstream>
#include <type_traits>

#include "common/did_you_mean.hpp"
#include "common/text.hpp"
#include "common/yaml_document.hpp"

namespace ob {
namespace {

template <class T>
const char* typeName() {
  if constexpr (std::is_same_v<T, bool>) {
    return "a boolean (true/false)";
  } else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
    return "a non-negative integer";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a number";
  } else {
    return "a string";
  }
}

//! Plural form for list messages: "a list of numbers".
template <class T>
const char* typeNamePlural() {
  if constexpr (std::is_same_v<T, bool>) {
    return "booleans";
  } else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
    return "non-negative integers";
  } else if constexpr (std::is_integral_v<T>) {
    return "integers";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "numbers";
  } else {
    return "strings";
  }
}

std::string joinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

template <class T>
std::string show(const T& v) {
  std::ostringstream ss;
  if constexpr (std::is_same_v<T, bool>) {
    ss << (v ? "true" : "false");
  } else {
    ss << v;
  }
  return ss.str();
}

}  // namespace

namespace {

//! yaml-cpp keeps every pair of a mapping, also a repeated key, and `node[key]` finds the first:
//! a later value would be ignored without a word. Walks the whole document.
void checkDuplicates(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsMap()) {
    std::map<std::string, int> first_line;  // key -> 1-based line of its first occurrence
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) continue;
      const std::string& key = kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      const auto [it, inserted] = first_line.emplace(key, line);
      if (!inserted) {
        throw UserError(file + ":" + std::to_string(line) + ": " + joinKey(path, key) +
                        ": duplicate key (first given at line " + std::to_string(it->second) + ")");
      }
      checkDuplicates(kv.second, file, joinKey(path, key));
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      checkDuplicates(n[i], file, path + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

void YamlParams::rejectDuplicateKeys(const YAML::Node& root, const std::string& file) {
  checkDuplicates(root, file, "");
}

YamlParams YamlParams::loadFile(const std::string& path) {
  // Size, text, node count and depth are checked before yaml-cpp builds the document.
  const YAML::Node root = loadYamlDocument(path);
  if (root.IsNull()) throw UserError(path + ":1: expected a YAML mapping, got an empty file");
  if (!root.IsMap())
    throw UserError(path + ":" + std::to_string(root.Mark().line + 1) +
                    ": expected a YAML mapping at the top level");
  rejectDuplicateKeys(root, path);
  return YamlParams(root, path, "");
}

YamlParams YamlParams::fromString(const std::string& text, const std::string& file) {
  const YAML::Node root = parseYamlDocument(text, file);
  if (!root.IsNull() && !root.IsMap()) {
    throw UserError(file + ":" + std::to_string(root.Mark().line + 1) +
                    ": expected a YAML mapping at the top level");
  }
  rejectDuplicateKeys(root, file);
  return YamlParams(root, file, "");
}

YamlParams::YamlParams(YAML::Node node, std::string file, std::string path)
    : YamlParams(std::move(node), std::move(file), std::move(path), nullptr) {}

YamlParams::YamlParams(YAML::Node node, std::string file, std::string path,
                       std::shared_ptr<const SourceMap> sources)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()),
      sources_(std::move(sources)) {}

std::string YamlParams::fileOf(const std::string& key_path) const {
  if (!sources_) return file_;
  const std::string* best = nullptr;
  std::size_t best_len = 0;
  for (const auto& [prefix, file] : *sources_) {
    const bool matches = key_path.compare(0, prefix.size(), prefix) == 0 &&
                         (key_path.size() == prefix.size() || key_path[prefix.size()] == '.' ||
                          key_path[prefix.size()] == '[' || prefix.empty());
    if (matches && (best == nullptr || prefix.size() >= best_len)) {
      best = &file;
      best_len = prefix.size();
    }
  }
  return best ? *best : file_;
}

// A key is user text: escaped (common/text.hpp) so that every message naming it stays one line,
// whatever a YAML quoted scalar folded into it (an empty line in a multi-line key is a line break).
std::string YamlParams::keyPath(const std::string& key) const {
  return joinKey(path_, escapeForMessage(key));
}

namespace {

//! 1-based line of a node; for a node built in memory (a merged mapping, which has no mark), the
//! first line of its content. 0 when nothing is known.
int markLine(const YAML::Node& n) {
  if (!n) return 0;
  if (n.Mark().line >= 0) return n.Mark().line + 1;
  int best = 0;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      int l = kv.first.Mark().line >= 0 ? kv.first.Mark().line + 1 : markLine(kv.second);
      if (l > 0 && (best == 0 || l < best)) best = l;
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) {
      const int l = markLine(e);
      if (l > 0 && (best == 0 || l < best)) best = l;
    }
  }
  return best;
}

}  // namespace

int YamlParams::line() const {
  if (!node_ || node_.IsNull()) return 0;
  return markLine(node_);
}

int YamlParams::line(const std::string& key) const {
  if (node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.as<std::string>() != key) continue;
      // Keys of merged documents are new nodes without a mark; their value still has one.
      if (kv.first.Mark().line >= 0) return kv.first.Mark().line + 1;
      const int l = markLine(kv.second);
      return l > 0 ? l : line();
    }
  }
  return line();
}

bool YamlParams::has(const std::string& key) const { return node_.IsMap() && static_cast<bool>(node_[key]); }

std::vector<std::string> YamlParams::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

YAML::Node YamlParams::valueNode(const std::string& key) const {
  used_->insert(key);
  if (!node_.IsMap()) return YAML::Node();
  // operator[] on a const node does not insert.
  const YAML::Node& cn = node_;
  return cn[key];
}

std::string YamlParams::describe(const YAML::Node& n) const {
  if (!n || n.IsNull()) return "null";
  // Escaped: a value may hold a line break (a block scalar), a message is one line.
  if (n.IsScalar()) return "\"" + escapeForMessage(n.Scalar()) + "\"";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "?";
}

void YamlParams::fail(const std::string& key, const std::string& expected) const {
  std::string msg =
      fileOf(keyPath(key)) + ":" + std::to_string(line(key)) + ": " + keyPath(key) + ": expected " + expected;
  const YAML::Node n = node_.IsMap() ? static_cast<const YAML::Node&>(node_)[key] : YAML::Node();
  if (n) msg += ", got " + describe(n);
  throw UserError(msg);
}

void YamlParams::failHere(const std::string& what) const {
  throw UserError(fileOf(path_) + ":" + std::to_string(line()) + ": " +
                  (path_.empty() ? std::string("<root>") : path_) + ": " + what);
}

template <class T>
T YamlParams::convert(const std::string& key, const YAML::Node& n) const {
  if (!n.IsScalar()) fail(key, typeName<T>());
  if constexpr (std::is_same_v<T, std::string>) {
    return n.Scalar();
  } else {
    T v{};
    try {
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
        // yaml-cpp parses "1.5" as int 1 on some versions; insist on an integer literal.
        const std::string& s = n.Scalar();
        std::size_t pos = 0;
        long long ll = 0;
        try {
          ll = std::stoll(s, &pos, 0);
        } catch (...) {
          fail(key, typeName<T>());
        }
        if (pos != s.size()) fail(key, typeName<T>());
        if constexpr (std::is_unsigned_v<T>) {
          if (ll < 0) fail(key, typeName<T>());
        }
        if (ll < static_cast<long long>(std::numeric_limits<T>::lowest()) ||
            (ll > 0 && static_cast<unsigned long long>(ll) >
                           static_cast<unsigned long long>(std::numeric_limits<T>::max()))) {
          fail(key, std::string(typeName<T>()) + " that fits the type");
        }
        v = static_cast<T>(ll);
      } else {
        v = n.as<T>();
      }
    } catch (const YAML::Exception&) {
      fail(key, typeName<T>());
    }
    if constexpr (std::is_floating_point_v<T>) {
      // .nan/.inf are valid YAML numbers; parameters that accept them say so by reading a string.
      if (!std::isfinite(v)) fail(key, "a finite number");
    }
    return v;
  }
}

template <class T>
T YamlParams::get(const std::string& key, const T& fallback) const {
  const YAML::Node n = valueNode(key);
  if (!n || n.IsNull()) return fallback;
  return convert<T>(key, n);
}

template <class T>
T YamlParams::require(const std::string& key) const {
  const YAML::Node n = valueNode(key);
  if (!n || n.IsNull()) {
    throw UserError(fileOf(path_) + ":" + std::to_string(line()) + ": " + keyPath(key) +
                    ": missing key (expected " + typeName<T>() + ")");
  }
  return convert<T>(key, n);
}

template <class T>
T YamlParams::getInRange(const std::string& key, const T& fallback, const T& lo, const T& hi) const {
  T v = get<T>(key, fallback);
  if (v < lo || v > hi) {
    fail(key, std::string(typeName<T>()) + " in [" + show(lo) + ", " + show(hi) + "]");
  }
  return v;
}

std::string YamlParams::getChoice(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) const {
  std::string v = get<std::string>(key, fallback);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
  fail(key, "one of: " + list);
}

template <class T>
std::vector<T> YamlParams::getList(const std::string& key, const std::vector<T>& fallback) const {
  const YAML::Node n = valueNode(key);
  if (!n || n.IsNull()) return fallback;
  if (!n.IsSequence()) fail(key, std::string("a list of ") + typeNamePlural<T>());
  std::vector<T> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    if (!e.IsScalar()) fail(key, std::string("a list of ") + typeNamePlural<T>());
    if constexpr (std::is_floating_point_v<T>) {
      // .nan / .inf in a list: name the element, not "a list" (YAML reads them as numbers).
      double d = 0.0;
      if (YAML::convert<double>::decode(e, d) && !std::isfinite(d)) {
        const std::string p = keyPath(key) + "[" + std::to_string(i) + "]";
        throw UserError(fileOf(p) + ":" + std::to_string(e.Mark().line + 1) + ": " + p +
                        ": expected a finite number, got " + describe(e));
      }
    }
    out.push_back(convert<T>(key, e));
  }
  return out;
}

YamlParams YamlParams::child(const std::string& key) const {
  const YAML::Node n = valueNode(key);
  if (!n || n.IsNull()) return YamlParams(YAML::Node(), file_, keyPath(key), sources_);
  if (!n.IsMap()) fail(key, "a mapping");
  return YamlParams(n, file_, keyPath(key), sources_);
}

YamlParams YamlParams::requireChild(const std::string& key) const {
  const YAML::Node n = valueNode(key);
  if (!n || n.IsNull()) {
    throw UserError(fileOf(path_) + ":" + std::to_string(line()) + ": " + keyPath(key) +
                    ": missing key (expected a mapping)");
  }
  return child(key);
}

std::vector<YamlParams> YamlParams::childList(const std::string& key) const {
  const YAML::Node n = valueNode(key);
  std::vector<YamlParams> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "a list of mappings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string p = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!e.IsMap()) {
      throw UserError(fileOf(p) + ":" + std::to_string(e.Mark().line + 1) + ": " + p +
                      ": expected a mapping, got " + describe(e));
    }
    out.emplace_back(e, file_, p, sources_);
  }
  return out;
}

std::vector<std::string> YamlParams::unusedKeys() const {
  std::vector<std::string> out;
  for (const auto& k : keys()) {
    if (!used_->count(k)) out.push_back(k);
  }
  return out;
}

namespace {

//! "unknown key, did you mean `x`? (expected one of: a, b)" without the hint when none is close.
std::string unknownKeyMessage(const std::string& key, const std::set<std::string>& known) {
  const std::vector<std::string> candidates(known.begin(), known.end());
  const std::string hint = didYouMean(key, candidates);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return "unknown key" + (hint.empty() ? std::string() : ", " + hint) +
         (list.empty() ? std::string() : " (expected one of: " + list + ")");
}

//! Warnings already logged, "FILE:KEY", so a key repeated by every run of a suite warns once.
bool firstWarning(const std::string& id) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  const std::lock_guard<std::mutex> lock(mutex);
  return seen.insert(id).second;
}

}  // namespace

void YamlParams::rejectUnknownKeys() const {
  const auto unused = unusedKeys();
  if (unused.empty()) return;
  const std::string& key = unused.front();
  throw UserError(fileOf(keyPath(key)) + ":" + std::to_string(line(key)) + ": " + keyPath(key) + ": " +
                  unknownKeyMessage(key, *used_));
}

void YamlParams::checkNav2Keys(const std::vector<std::string>& nav2_unmodelled,
                               const std::vector<std::string>& no_effect) const {
  auto listed = [](const std::vector<std::string>& list, const std::string& key) {
    return std::find(list.begin(), list.end(), key) != list.end();
  };
  for (const auto& key : unusedKeys()) {
    if (listed(no_effect, key)) {
      markUsed(key);
      continue;
    }
    const bool nav2_key = listed(nav2_unmodelled, key);
    if (!nav2_key && closestMatch(key, std::vector<std::string>(used_->begin(), used_->end()))) {
      throw UserError(fileOf(keyPath(key)) + ":" + std::to_string(line(key)) + ": " + keyPath(key) + ": " +
                      unknownKeyMessage(key, *used_));
    }
    const std::string file = fileOf(keyPath(key));
    if (!firstWarning(file + ":" + keyPath(key))) continue;
    const YAML::Node value = static_cast<const YAML::Node&>(node_)[key];
    if (nav2_key) {
      spdlog::warn("{}:{}: {}: a Nav2 parameter this project does not model, ignored", file, line(key),
                   keyPath(key));
    } else if (value.IsMap() && value["plugin"]) {
      // e.g. a goal checker's section while goal_checker_plugins names another id: Nav2 does not
      // load it, so its values do nothing.
      spdlog::warn("{}:{}: {}: a plugin section that no plugin list names, not loaded (as by Nav2), ignored",
                   file, line(key), keyPath(key));
    } else {
      const std::string hint = didYouMean(key, nav2_unmodelled);
      spdlog::warn("{}:{}: {}: unknown parameter, ignored (Nav2 ignores parameters nobody declares){}", file,
                   line(key), keyPath(key), hint.empty() ? "" : "; " + hint);
    }
  }
}

void YamlParams::markUsed(const std::string& key) const { used_->insert(key); }

#define OB_YAML_INSTANTIATE(T)                                                                  \
  template T YamlParams::get<T>(const std::string&, const T&) const;                            \
  template T YamlParams::require<T>(const std::string&) const;                                  \
  template T YamlParams::getInRange<T>(const std::string&, const T&, const T&, const T&) const; \
  template std::vector<T> YamlParams::getList<T>(const std::string&, const std::vector<T>&) const;

OB_YAML_INSTANTIATE(bool)
OB_YAML_INSTANTIATE(int)
OB_YAML_INSTANTIATE(unsigned)
OB_YAML_INSTANTIATE(long)
OB_YAML_INSTANTIATE(unsigned long)
OB_YAML_INSTANTIATE(long long)
OB_YAML_INSTANTIATE(unsigned long long)
OB_YAML_INSTANTIATE(float)
OB_YAML_INSTANTIATE(double)
OB_YAML_INSTANTIATE(std::string)
#undef OB_YAML_INSTANTIATE

}  // namespace ob
