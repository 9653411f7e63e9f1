#pragma once
// Progress of a long subcommand on stderr, as `suite` shows it: a bar with elapsed time and ETA
// on a terminal, a line at every tenth of the work otherwise (a CI log), nothing with -q. stdout
// keeps only the command's own output.

#include <chrono>
#include <cstdio>
#include <string>

namespace ob::cli {

class Progress {
 public:
  //! `what` names the command ("plan-bench"), `unit` what is counted ("runs"), `total` > 0.
  //! `tty` defaults to isatty(stderr); tests pass it.
  Progress(std::string what, std::string unit, long total, bool quiet, int tty = -1, std::FILE* out = stderr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  //! `n` more units done (a bar redraw on a terminal; a line when a tenth is crossed).
  void advance(long n = 1);
  //! Ends the bar's line on a terminal; called by the destructor too.
  void finish();

 private:
  std::string what_, unit_;
  long total_ = 1, done_ = 0;
  int last_tenth_ = 0;
  bool quiet_ = false, tty_ = false, finished_ = false;
  std::FILE* out_ = stderr;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace ob::cli
