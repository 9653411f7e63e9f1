#pragma once

// Small helpers for tests of any folder: run a command and capture its output, read a file, the
// message of a UserError.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace ob::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

//! `command` through /bin/sh; stdout and stderr go to files next to the temp dir, read back.
inline CommandResult runCommand(const std::string& command) {
  static int counter = 0;
  const auto base = std::filesystem::temp_directory_path() /
                    ("ob_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

//! What errorOf() returns when `f` throws nothing: compare with it to assert that input is
//! accepted (`EXPECT_EQ(errorOf(...), kNoError)`); no UserError message looks like it.
inline constexpr const char* kNoError = "<no error>";

//! The message of the UserError `f` throws, or kNoError. Any other exception propagates, so the
//! test fails on it: bad input must be a UserError (STYLE.md rule 5).
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return kNoError;
}

}  // namespace ob::test
