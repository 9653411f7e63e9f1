#pragma once
// The suite's process pool: every run is its own child process (`orchard-bench run ...`), at most
// `jobs` at a time, so no number can depend on --jobs. SIGINT/SIGTERM stop it cleanly: running
// children get SIGTERM and are not reported, nothing new starts.

#include <signal.h>

#include <functional>
#include <string>
#include <vector>

#include "runner/suite.hpp"

namespace ob::runner {

//! While one lives, SIGINT and SIGTERM only ask the suite to stop; the previous handlers come
//! back after. A suite holds one from before it creates its output folder to after its summary
//! is written, so a signal at any moment in between ends in a clean stop (exit 130, the runs
//! not recorded marked `not_run`), never in a folder left half-written by the default action.
//! One at a time.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  //! A signal came since construction.
  [[nodiscard]] bool requested() const;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

//! A child that ended by itself (not stopped by the pool).
struct FinishedRun {
  const RunSpec* spec = nullptr;
  int wait_status = 0;  //!< waitpid()'s status
  double seconds = 0;   //!< [s] wall time of the child
};

//! Runs `pending` in order as `o.self_exe run SCENARIO --seed S --variant V --out DIR --run-id ID`
//! (DIR = OUT/runs/<id>, emptied first; the child's stdout and stderr go to DIR/log.txt) and
//! calls `on_finished` for each child that ended. Starts nothing once `stop` is requested (also
//! when it was before the call). Returns true when a signal stopped the pool.
bool runPool(const std::vector<RunSpec>& pending, const SuiteOptions& o, const StopOnSignals& stop,
             const std::function<void(const FinishedRun&)>& on_finished);

}  // namespace ob::runner
