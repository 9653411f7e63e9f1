#pragma once
// The suite's process pool: every run is its own child process (`orchard-bench run ...`), at most
// `jobs` at a time, so no number can depend on --jobs. SIGINT/SIGTERM stop it cleanly: running
// children get SIGTERM and are not reported, nothing new starts.

#include <functional>
#include <string>
#include <vector>

#include "runner/suite.hpp"

namespace ob::runner {

//! A child that ended by itself (not stopped by the pool).
struct FinishedRun {
  const RunSpec* spec = nullptr;
  int wait_status = 0;  //!< waitpid()'s status
  double seconds = 0;   //!< [s] wall time of the child
};

//! Runs `pending` in order as `o.self_exe run SCENARIO --seed S --variant V --out DIR --run-id ID`
//! (DIR = OUT/runs/<id>, emptied first; the child's stdout and stderr go to DIR/log.txt) and
//! calls `on_finished` for each child that ended. Returns true when a signal stopped the pool.
bool runPool(const std::vector<RunSpec>& pending, const SuiteOptions& o,
             const std::function<void(const FinishedRun&)>& on_finished);

}  // namespace ob::runner
