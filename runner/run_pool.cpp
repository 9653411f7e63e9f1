#include "runner/run_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "records/run_folder.hpp"

namespace ob::runner {
namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

//! The environment of every run: the suite's own, plus what makes a run process cheaper where
//! the suite's environment does not say otherwise (none of it can change a number):
//! - glibc's malloc keeps what a run frees instead of giving it back and faulting it in again
//!   at the next camera frame (each frame allocates a few MB of images: with glibc's defaults
//!   the heap shrinks and grows every frame, a quarter of a run's CPU went to page faults), and
//!   backs its heap with transparent huge pages where the kernel offers them on request
//!   (THP `madvise`);
//! - one OpenCV thread: the suite's parallelism is --jobs, and a worker thread per run only
//!   wakes up to share the same cores.
std::vector<std::string> runEnvironment() {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) env.emplace_back(*e);
  const auto setDefault = [&env](const std::string& name, const std::string& value) {
    if (::getenv(name.c_str()) == nullptr) env.push_back(name + "=" + value);
  };
  setDefault(
      "GLIBC_TUNABLES",
      "glibc.malloc.hugetlb=1:glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold=33554432");
  setDefault("OPENCV_FOR_THREADS_NUM", "1");
  return env;
}

struct Child {
  pid_t pid = -1;
  const RunSpec* spec = nullptr;
  std::chrono::steady_clock::time_point started;
};

pid_t launchRun(const SuiteOptions& o, const RunSpec& spec, const std::string& run_dir,
                std::vector<std::string>& env) {
  fs::remove_all(run_dir);  // a folder left by a killed run is never trusted
  fs::create_directories(run_dir);
  const std::string log = (fs::path(run_dir) / records::run_file::kLog).string();
  const std::string seed = std::to_string(spec.seed);
  std::vector<std::string> args = {o.self_exe, "run",       spec.scenario_path, "--seed",
                                   seed,       "--variant", spec.variant,       "--out",
                                   run_dir,    "--run-id",  spec.id()};
  const pid_t suite = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);      // never outlive the suite,
    if (::getppid() != suite) ::_exit(127);  // which may have died before the line above
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv, envp;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    ::execve(o.self_exe.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

StopOnSignals::StopOnSignals() {
  g_stop = 0;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &old_int_);
  ::sigaction(SIGTERM, &sa, &old_term_);
}

StopOnSignals::~StopOnSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

bool StopOnSignals::requested() const { return g_stop != 0; }

bool runPool(const std::vector<RunSpec>& pending, const SuiteOptions& o, const StopOnSignals& stop,
             const std::function<void(const FinishedRun&)>& on_finished) {
  const fs::path runs = fs::path(o.out_dir) / records::result_file::kRunsDir;
  std::vector<Child> running;
  std::size_t next = 0;
  const int jobs = std::max(1, o.jobs);
  std::vector<std::string> env = runEnvironment();
  while ((next < pending.size() && !stop.requested()) || !running.empty()) {
    while (!stop.requested() && next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const RunSpec& spec = pending[next++];
      Child c;
      c.spec = &spec;
      c.started = std::chrono::steady_clock::now();
      c.pid = launchRun(o, spec, (runs / spec.id()).string(), env);
      running.push_back(c);
    }
    if (stop.requested()) {
      for (const auto& c : running) ::kill(c.pid, SIGTERM);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    const Child c = *it;
    running.erase(it);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
    if (stop.requested()) continue;  // stopped by us: not reported, --resume reruns it
    on_finished({c.spec, status, secs});
  }
  return stop.requested();
}

}  // namespace ob::runner
