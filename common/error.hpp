#pragma once

#include <stdexcept>
#include <string>

namespace ob {

//! An error in something the user handed us: a scenario, params or model file, a CLI flag.
//! The message is one line that names the file and line or key, and what was expected; the CLI
//! prints it as is and exits with code 2. Programming errors use other exception types.
class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

//! Exit code of the CLI for a UserError (bad input). 1 is kept for "ran, but a check failed".
inline constexpr int kExitBadInput = 2;
//! Exit code of the CLI when a run could not be finished for a reason outside this program:
//! the external segmenter process failed (exited, timed out, answered malformed data). 3 is an
//! internal error.
inline constexpr int kExitRunFailed = 4;

}  // namespace ob
