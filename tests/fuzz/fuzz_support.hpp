// What both libFuzzer targets share: the input as a file of their own (the loaders take paths,
// as the CLI hands them), and the rule of the bad-input promise: a UserError is the expected
// answer to a bad file; any other exception escaping is a finding (libFuzzer reports it as a
// crash with the input).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"

namespace ob::test {

//! The fuzz input written to `name` in a folder of this process laid out as scenarios/ is (its
//! siblings linked to the source tree's scenarios/ folders, the files of scenarios/default linked
//! beside it), so that the seeds' `include: _base.yaml` and `costmap: ../params/...` resolve.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* name) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path root = fs::temp_directory_path() / ("ob_fuzz_" + std::to_string(::getpid()));
    const fs::path in = root / "in", scenarios = fs::path(OB_SOURCE_DIR) / "scenarios";
    fs::create_directories(in);
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(scenarios))
      fs::create_symlink(e.path(), root / e.path().filename(), ec);
    for (const auto& e : fs::directory_iterator(scenarios / "default"))
      fs::create_symlink(e.path(), in / e.path().filename(), ec);
    return in;
  }();
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

//! Runs `f`; a UserError must be one line (no control characters), anything else aborts.
template <class F>
void expectOnlyUserErrors(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    for (const char* p = e.what(); *p; ++p) {
      if (*p == '\n') {
        std::fprintf(stderr, "UserError of more than one line: %s\n", e.what());
        std::abort();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a UserError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace ob::test
