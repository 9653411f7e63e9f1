#include "common/child_process.hpp"

#include <fcntl.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace ob {
namespace {

std::string errnoText(const char* what, int err) { return std::string(what) + ": " + std::strerror(err); }

bool isExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

//! Milliseconds from now until `deadline`, rounded up, clamped to [0, INT_MAX].
int msUntil(ChildProcess::Clock::time_point deadline) {
  const auto left = deadline - ChildProcess::Clock::now();
  if (left <= ChildProcess::Clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return ms > 0x7fffffff ? 0x7fffffff : static_cast<int>(ms);
}

//! write() with SIGPIPE blocked in this thread; a SIGPIPE it raises is consumed, so EPIPE is the
//! only trace of a closed pipe. A SIGPIPE that was already pending before is left pending.
ssize_t writeNoSigpipe(int fd, const void* data, std::size_t n) {
  sigset_t pipe_set, old_mask, pending;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_mask);
  const ssize_t r = ::write(fd, data, n);
  const int err = errno;
  if (r < 0 && err == EPIPE && !was_pending) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  errno = err;
  return r;
}

}  // namespace

std::string findExecutable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (isExecutableFile(candidate)) return candidate;
    start = end + 1;
  }
  return "";
}

ChildProcess::ChildProcess(ChildProcessOptions options) : options_(std::move(options)) {
  if (options_.argv.empty()) throw ChildProcessError("no command given");
  const std::string exe = findExecutable(options_.argv[0]);
  if (exe.empty()) throw ChildProcessError("'" + options_.argv[0] + "' not found on PATH");

  // Everything the child needs is built before fork: after it only async-signal-safe calls.
  std::vector<char*> argv;
  for (auto& a : options_.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  const char* cwd = options_.working_dir.empty() ? nullptr : options_.working_dir.c_str();

  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1}, status[2] = {-1, -1};
  auto closeAll = [&] {
    for (int* p : {in, out, err, status})
      for (int i = 0; i < 2; ++i)
        if (p[i] >= 0) ::close(p[i]);
  };
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0 ||
      ::pipe2(status, O_CLOEXEC) != 0) {
    const int e = errno;
    closeAll();
    throw ChildProcessError(errnoText("pipe", e));
  }
  // A harness started with 0, 1 or 2 closed gets pipe ends with those numbers; the child's dup2
  // onto them would then clobber one end or keep CLOEXEC on it. Move every end above 2 first.
  for (int* p : {in, out, err, status}) {
    for (int i = 0; i < 2; ++i) {
      if (p[i] > 2) continue;
      const int moved = ::fcntl(p[i], F_DUPFD_CLOEXEC, 3);
      if (moved < 0) {
        const int e = errno;
        closeAll();
        throw ChildProcessError(errnoText("fcntl", e));
      }
      ::close(p[i]);
      p[i] = moved;
    }
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    closeAll();
    throw ChildProcessError(errnoText("fork", e));
  }
  if (pid == 0) {
    // The child: its own group, default signals, the three pipes as 0/1/2, then exec. Any
    // failure writes errno to the status pipe (closed by a successful exec: CLOEXEC).
    ::setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
#ifdef __linux__
    // Its own group keeps a terminal's Ctrl-C away from it, so it must not outlive us either:
    // SIGTERM when the harness dies without its destructor running (SIGKILL, a suite stopping
    // its runs). The parent may already be gone by now.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
#endif
    int e = 0;
    char stage = 'x';
    if (::dup2(in[0], 0) < 0 || ::dup2(out[1], 1) < 0 || ::dup2(err[1], 2) < 0) e = errno;
    if (e == 0 && cwd != nullptr && ::chdir(cwd) != 0) {
      e = errno;
      stage = 'c';
    }
    if (e == 0) {
      ::execv(exe.c_str(), argv.data());
      e = errno;
    }
    char msg[1 + sizeof(int)];
    msg[0] = stage;
    std::memcpy(msg + 1, &e, sizeof(int));
    [[maybe_unused]] const ssize_t w = ::write(status[1], msg, sizeof msg);
    ::_exit(127);
  }
  pid_ = pid;
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  ::close(status[1]);
  stdin_fd_ = in[1];
  stdout_fd_ = out[0];
  stderr_fd_ = err[0];
  for (int fd : {stdin_fd_, stdout_fd_, stderr_fd_}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
#ifdef F_SETPIPE_SZ
  // Linux: 1 MiB pipes (the default pipe-max-size) instead of 64 KiB, so a 640x400 frame goes
  // in two writes rather than thirty wake-ups of each side. Best effort: a smaller limit stays.
  for (int fd : {stdin_fd_, stdout_fd_}) ::fcntl(fd, F_SETPIPE_SZ, options_.pipe_bytes);
#endif

  char msg[1 + sizeof(int)];
  ssize_t r;
  while ((r = ::read(status[0], msg, sizeof msg)) < 0 && errno == EINTR) {
  }
  ::close(status[0]);
  if (r == static_cast<ssize_t>(sizeof msg)) {
    int e = 0;
    std::memcpy(&e, msg + 1, sizeof(int));
    terminate();
    closeFd(stdin_fd_);
    closeFd(stdout_fd_);
    closeFd(stderr_fd_);
    if (msg[0] == 'c') throw ChildProcessError(errnoText(("chdir " + options_.working_dir).c_str(), e));
    throw ChildProcessError(errnoText(("exec " + exe).c_str(), e));
  }
}

ChildProcess::~ChildProcess() {
  closeStdin();
  if (!wait_status_ && pid_ > 0) {
    waitExit(Clock::now() +
             std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.exit_grace)));
  }
  terminate();
  drainStderr();
  if (!partial_line_.empty()) onStderrBytes("\n", 1);
  closeFd(stdout_fd_);
  closeFd(stderr_fd_);
}

void ChildProcess::closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

void ChildProcess::closeStdin() { closeFd(stdin_fd_); }

ChildProcess::IoStatus ChildProcess::writeAll(const void* data, std::size_t n, Clock::time_point deadline) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  while (n > 0) {
    if (stdin_fd_ < 0) return IoStatus::kClosed;
    const ssize_t w = writeNoSigpipe(stdin_fd_, p, n);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EPIPE) return IoStatus::kClosed;
    if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::kClosed;
    // The pipe is full: wait for room, draining stderr meanwhile.
    const short revents = awaitFd(stdin_fd_, POLLOUT, deadline);
    if (revents & (POLLERR | POLLHUP | POLLNVAL)) return IoStatus::kClosed;
    if (!(revents & POLLOUT)) return IoStatus::kTimeout;
  }
  return IoStatus::kOk;
}

ChildProcess::IoStatus ChildProcess::readExact(void* data, std::size_t n, Clock::time_point deadline) {
  auto* p = static_cast<std::uint8_t*>(data);
  while (n > 0) {
    if (stdout_fd_ < 0) return IoStatus::kClosed;
    const ssize_t r = ::read(stdout_fd_, p, n);
    if (r > 0) {
      p += r;
      n -= static_cast<std::size_t>(r);
      continue;
    }
    if (r == 0) return IoStatus::kClosed;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::kClosed;
    // Data, EOF or an error: the next read() tells which.
    if (awaitFd(stdout_fd_, POLLIN, deadline) == 0) return IoStatus::kTimeout;
  }
  return IoStatus::kOk;
}

short ChildProcess::awaitFd(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd fds[2] = {{fd, events, 0}, {stderr_fd_, POLLIN, 0}};
    const int nfds = stderr_fd_ >= 0 ? 2 : 1;
    const int timeout = msUntil(deadline);
    const int pr = ::poll(fds, static_cast<nfds_t>(nfds), timeout);
    if (pr < 0 && errno == EINTR) continue;
    if (nfds == 2 && fds[1].revents != 0) drainStderr();
    if (fds[0].revents != 0) return fds[0].revents;
    if (timeout == 0) return 0;
  }
}

void ChildProcess::pumpStderr() { drainStderr(); }

void ChildProcess::drainStderr() {
  char buf[8192];
  while (stderr_fd_ >= 0) {
    const ssize_t r = ::read(stderr_fd_, buf, sizeof buf);
    if (r > 0) {
      onStderrBytes(buf, static_cast<std::size_t>(r));
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) closeFd(stderr_fd_);  // EOF: the child (and its children) closed stderr
    return;
  }
}

void ChildProcess::onStderrBytes(const char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const char c = p[i];
    if (c == '\n') {
      while (!partial_line_.empty() && partial_line_.back() == '\r') partial_line_.pop_back();
      if (!partial_line_.empty()) last_line_ = partial_line_;
      if (options_.on_stderr_line) options_.on_stderr_line(partial_line_);
      partial_line_.clear();
      truncating_line_ = false;
    } else if (!truncating_line_) {
      partial_line_ += c;
      if (partial_line_.size() >= options_.max_line_bytes) truncating_line_ = true;
    }
  }
}

std::optional<int> ChildProcess::pollExit() {
  if (wait_status_ || pid_ <= 0) return wait_status_;
  int status = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (r == pid_) wait_status_ = status;
  return wait_status_;
}

std::optional<int> ChildProcess::waitExit(Clock::time_point deadline) {
  auto step = std::chrono::microseconds(200);
  for (;;) {
    if (pollExit()) return wait_status_;
    if (Clock::now() >= deadline) return std::nullopt;
    drainStderr();
    std::this_thread::sleep_for(step);
    step = std::min(step * 2, std::chrono::microseconds(10'000));
  }
}

std::string ChildProcess::describeExit() {
  const auto s = pollExit();
  if (!s) return "running";
  if (WIFEXITED(*s)) return "exited with status " + std::to_string(WEXITSTATUS(*s));
  if (WIFSIGNALED(*s)) return "killed by signal " + std::to_string(WTERMSIG(*s));
  return "stopped";
}

void ChildProcess::terminate() {
  if (pid_ <= 0 || pollExit()) return;
  // The group first (the child's own children), then the child itself in case it left the group.
  ::kill(-pid_, SIGTERM);
  ::kill(pid_, SIGTERM);
  const auto grace =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.kill_grace));
  if (waitExit(Clock::now() + grace)) {
    ::kill(-pid_, SIGKILL);  // whatever the child left behind in its group
    return;
  }
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  wait_status_ = status;
}

}  // namespace ob
