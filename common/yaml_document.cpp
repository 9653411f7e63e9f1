#include "common/yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "common/error.hpp"
#include "common/text.hpp"

namespace ob {
namespace {

std::string at(const std::string& file, const YAML::Mark& mark) {
  return file + ":" + std::to_string(mark.line + 1);
}

//! 1-based line and column of byte `offset` of `text`.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

void checkText(const std::string& text, const std::string& file) {
  // A UTF-8 byte order mark is allowed (yaml-cpp skips it); UTF-16/32 files fail as not UTF-8.
  const std::size_t bad = firstInvalidUtf8(text);
  if (bad != std::string::npos) {
    const auto [line, column] = lineColumn(text, bad);
    std::ostringstream ss;
    ss << file << ":" << line << ": expected UTF-8 text, got the byte "
       << escapeForMessage(text.substr(bad, 1)) << " at column " << column;
    throw UserError(ss.str());
  }
  const std::size_t ctl = firstControlChar(text, /*allow_line_breaks=*/true);
  if (ctl != std::string::npos) {
    const auto [line, column] = lineColumn(text, ctl);
    const std::size_t len = static_cast<unsigned char>(text[ctl]) < 0x80 ? 1 : 2;
    std::ostringstream ss;
    ss << file << ":" << line << ": expected text without control characters, got "
       << escapeForMessage(text.substr(ctl, len)) << " at column " << column;
    throw UserError(ss.str());
  }
}

//! Counts the nodes the document expands to (each alias counted as the whole node it names) and
//! its nesting depth from the parser's events, and stops the parse as soon as a limit is passed,
//! before yaml-cpp builds anything.
class BoundsCheck : public YAML::EventHandler {
 public:
  BoundsCheck(const std::string& file, const YamlLimits& limits) : file_(file), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    notAKey(mark, "null");
    countChild();
    leaf(mark, anchor);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    // Escapes ("\0", "\e", "\n" in double quotes) put control characters into a scalar that
    // the file's bytes do not show: keys take none, values no more than line breaks and tabs.
    const bool key = isKey();
    const std::size_t ctl = firstControlChar(value, /*allow_line_breaks=*/!key);
    if (ctl != std::string::npos) {
      throw UserError(at(file_, mark) + ": expected " + (key ? "a key" : "text") +
                      " without control characters, got \"" + escapeForMessage(value) + "\"");
    }
    countChild();
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    notAKey(mark, "an alias");
    countChild();
    const auto it = size_of_.find(anchor);
    add(mark, it == size_of_.end() ? 1 : it->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    notAKey(mark, "a list");
    countChild();
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    notAKey(mark, "a mapping");
    countChild();
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::uint64_t count_before;  // nodes counted before this one
    bool map = false;
    std::uint64_t children = 0;  // events directly inside it so far (a map's alternate key, value)
  };

  //! Whether the next node is a mapping's key; counts it as a child of the open node.
  bool isKey() {
    if (stack_.empty()) return false;
    Open& top = stack_.back();
    return top.map && top.children % 2 == 0;
  }
  //! Keys are text: every reader of a mapping takes its keys as strings (yaml-cpp's as<string>
  //! throws on a list or mapping as a key). Found by fuzz_scenario_loader.
  void notAKey(const YAML::Mark& mark, const char* what) {
    if (isKey()) throw UserError(at(file_, mark) + ": expected a key that is text, got " + what);
  }
  void countChild() {
    if (!stack_.empty()) ++stack_.back().children;
  }

  void add(const YAML::Mark& mark, std::uint64_t n) {
    count_ = n > limits_.max_nodes ? limits_.max_nodes + 1 : count_ + n;  // no overflow: n is capped
    if (count_ > limits_.max_nodes) {
      throw UserError(at(file_, mark) + ": expected at most " + std::to_string(limits_.max_nodes) +
                      " YAML nodes (aliases expanded), got more (an alias repeating a large node?)");
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) size_of_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    stack_.push_back({anchor, count_, map, 0});
    add(mark, 1);
    if (static_cast<int>(stack_.size()) > limits_.max_depth) {
      throw UserError(at(file_, mark) + ": expected lists and mappings nested at most " +
                      std::to_string(limits_.max_depth) + " deep, got deeper");
    }
  }
  void close() {
    const Open o = stack_.back();
    stack_.pop_back();
    if (o.anchor != YAML::NullAnchor) size_of_[o.anchor] = count_ - o.count_before;
  }

  const std::string& file_;
  const YamlLimits& limits_;
  std::uint64_t count_ = 0;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, std::uint64_t> size_of_;  // expanded size of each anchored node
};

}  // namespace

YAML::Node parseYamlDocument(const std::string& text, const std::string& file, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw UserError(file + ": expected a YAML file of at most " + std::to_string(limits.max_bytes) +
                    " bytes, got " + std::to_string(text.size()));
  }
  checkText(text, file);
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      BoundsCheck bounds(file, limits);
      parser.HandleNextDocument(bounds);
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    // DeepRecursion is one too; max_depth is far below its 2000, so it is not expected here.
    throw UserError(at(file, e.mark) + ": invalid YAML: " + escapeForMessage(e.msg));
  } catch (const YAML::Exception& e) {
    throw UserError(at(file, e.mark) + ": invalid YAML: " + escapeForMessage(e.msg));
  }
}

YAML::Node loadYamlDocument(const std::string& path, const YamlLimits& limits) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw UserError(path + ": cannot open file");
  if (fs::is_directory(st)) throw UserError(path + ": cannot read file (it is a directory)");
  if (!fs::is_regular_file(st))
    throw UserError(path + ": cannot read file (expected a YAML file, not a device or pipe)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > limits.max_bytes) {
    throw UserError(path + ": expected a YAML file of at most " + std::to_string(limits.max_bytes) +
                    " bytes, got " + std::to_string(size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot open file");
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {  // opens, then fails on the first read (EIO: /proc/self/mem)
    throw UserError(path + ": cannot read file (" + e.what() + ")");
  }
  if (in.bad()) throw UserError(path + ": cannot read file");
  return parseYamlDocument(text, path, limits);
}

}  // namespace ob
