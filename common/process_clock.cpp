#include "common/process_clock.hpp"

#include <time.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace ob {
namespace {

double clockSeconds(clockid_t id) {
  timespec ts{};
  if (::clock_gettime(id, &ts) != 0) return -1.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double secondsSinceProcessStart() {
  std::ifstream in("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Field 2 (the command name) is in parentheses and may hold spaces; field 22 is the start
  // time in clock ticks after boot.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i < 22) continue;
    const long ticks = ::sysconf(_SC_CLK_TCK);
    const double now = clockSeconds(CLOCK_BOOTTIME);
    if (ticks <= 0 || now < 0) return -1.0;
    return now - std::stod(field) / static_cast<double>(ticks);
  }
  return -1.0;
}

double processCpuSeconds() { return clockSeconds(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace ob
