#include "apps/cli/progress.hpp"

#include <unistd.h>

#include <algorithm>

#include "runner/suite.hpp"

namespace ob::cli {

Progress::Progress(std::string what, std::string unit, long total, bool quiet, int tty, std::FILE* out)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(std::max(1L, total)),
      quiet_(quiet),
      tty_(tty < 0 ? ::isatty(::fileno(out)) != 0 : tty != 0),
      out_(out) {
  if (!quiet_ && tty_) advance(0);
}

Progress::~Progress() { finish(); }

void Progress::advance(long n) {
  done_ = std::min(total_, done_ + n);
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double eta =
      done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : -1.0;
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(width * done_ / total_);
    std::fprintf(out_, "\r%s [%s%s] %ld/%ld %s  elapsed %s  ETA %s   ", what_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done_, total_,
                 unit_.c_str(), runner::formatDuration(elapsed).c_str(), runner::formatDuration(eta).c_str());
    std::fflush(out_);
    return;
  }
  const int tenth = static_cast<int>(10 * done_ / total_);
  if (tenth > last_tenth_ || (done_ == total_ && last_tenth_ < 10)) {
    last_tenth_ = tenth;
    std::fprintf(out_, "%s: %ld/%ld %s (%d%%), elapsed %s, ETA %s\n", what_.c_str(), done_, total_,
                 unit_.c_str(), static_cast<int>(100 * done_ / total_),
                 runner::formatDuration(elapsed).c_str(), runner::formatDuration(eta).c_str());
    std::fflush(out_);
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!quiet_ && tty_) std::fprintf(out_, "\n");
}

}  // namespace ob::cli
