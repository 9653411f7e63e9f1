#pragma once
// A child process the caller talks to over its stdin and stdout, with deadlines on every read and
// write, and its stderr read on the side into lines. POSIX only (fork + execv, pipes, poll).
//
// - Every pipe end is O_CLOEXEC, so a child started from another thread never inherits this one's
//   pipes; the child gets exactly stdin, stdout and stderr.
// - The child runs in its own process group (so a `sh -c` wrapper and its children are killed
//   together), in `working_dir`, with an empty signal mask and default SIGPIPE.
// - Writes block SIGPIPE in the calling thread for the duration of the write() and consume a
//   SIGPIPE the write raised (sigtimedwait with a zero timeout) before restoring the mask; the
//   process's SIGPIPE disposition is never touched. A child that closed its stdin reads as kClosed.
// - stderr is drained whenever the caller waits on stdin/stdout (and by pumpStderr()), so a child
//   that writes a lot to stderr never blocks on a full pipe while we wait for it. Lines go to the
//   callback on the caller's thread; the last non-empty one is kept.
// - The destructor closes stdin, gives the child `exit_grace` to exit on its own, then sends
//   SIGTERM to its group, waits `kill_grace`, sends SIGKILL, and reaps it: no zombie, no fd left.

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ob {

//! The child could not be started (fork, pipe or exec failed); the message says which and why.
class ChildProcessError : public std::runtime_error {
 public:
  explicit ChildProcessError(const std::string& message) : std::runtime_error(message) {}
};

struct ChildProcessOptions {
  //! argv; argv[0] is a path (with a '/') or a bare name looked up on PATH, before fork.
  std::vector<std::string> argv;
  //! The child's working directory; "" = ours.
  std::string working_dir;
  //! Called with each stderr line (without the newline), on the thread that drains stderr.
  std::function<void(const std::string&)> on_stderr_line;
  //! After closing stdin in the destructor, how long the child may take to exit by itself [s].
  double exit_grace = 0.5;
  //! After SIGTERM, how long before SIGKILL [s].
  double kill_grace = 0.5;
  //! Capacity asked for the stdin and stdout pipes [bytes] (Linux F_SETPIPE_SZ; best effort).
  int pipe_bytes = 1 << 20;
  //! Longer stderr lines are cut to this many bytes (the rest of the line is dropped).
  std::size_t max_line_bytes = 4096;
};

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;
  enum class IoStatus {
    kOk,
    kTimeout,  // the deadline passed first
    kClosed,   // the child closed its end (EOF on stdout, EPIPE on stdin)
  };

  //! Starts the child. ChildProcessError if argv is empty, argv[0] is not found on PATH, or
  //! fork/exec fails (the exec error comes back through a CLOEXEC pipe, so "No such file" or
  //! "Permission denied" is reported here, not as a child that exits 127).
  explicit ChildProcess(ChildProcessOptions options);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  //! Writes all `n` bytes to the child's stdin before `deadline`.
  IoStatus writeAll(const void* data, std::size_t n, Clock::time_point deadline);
  //! Reads exactly `n` bytes from the child's stdout before `deadline` (kClosed on EOF first).
  IoStatus readExact(void* data, std::size_t n, Clock::time_point deadline);
  //! Reads whatever stderr holds now, without waiting.
  void pumpStderr();
  //! Closes the child's stdin (it sees EOF). Idempotent.
  void closeStdin();

  //! The child's exit, if it has exited (reaps it; never blocks).
  std::optional<int> pollExit();
  //! Waits until the child exits or `deadline` passes; the wait status if it exited.
  std::optional<int> waitExit(Clock::time_point deadline);
  //! "exited with status 3", "killed by signal 9", or "running".
  std::string describeExit();
  //! SIGTERM to the child's group, `kill_grace`, SIGKILL, reap. Idempotent.
  void terminate();

  //! The last non-empty stderr line seen so far ("" if none).
  const std::string& lastStderrLine() const { return last_line_; }

 private:
  void drainStderr();
  //! Waits until `fd` has one of `events` (or an error or hang-up), draining stderr meanwhile;
  //! the fd's revents, 0 when `deadline` passed first.
  short awaitFd(int fd, short events, Clock::time_point deadline);
  void onStderrBytes(const char* p, std::size_t n);
  void closeFd(int& fd);

  ChildProcessOptions options_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::optional<int> wait_status_;
  std::string partial_line_;
  bool truncating_line_ = false;
  std::string last_line_;
};

//! argv[0] as execv wants it: unchanged when it contains a '/', else the first executable regular
//! file named so in PATH's folders; "" when there is none.
std::string findExecutable(const std::string& name);

}  // namespace ob
