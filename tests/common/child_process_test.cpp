// ChildProcess on its own, with /bin/sh children: exec errors reported by the constructor, EOF and
// EPIPE as kClosed (never a SIGPIPE that kills us), deadlines, stderr lines (split, cut, kept),
// and the exit described.
#include "common/child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

namespace ob {
namespace {

using Clock = ChildProcess::Clock;

Clock::time_point in(double s) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string errorOf(ChildProcessOptions o) {
  try {
    ChildProcess c(std::move(o));
  } catch (const ChildProcessError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(ChildProcess, StartFailuresComeFromTheConstructor) {
  EXPECT_EQ(errorOf({}), "no command given");
  ChildProcessOptions o;
  o.argv = {"ob-no-such-program"};
  EXPECT_EQ(errorOf(o), "'ob-no-such-program' not found on PATH");
  o.argv = {"/nonexistent/prog"};
  EXPECT_EQ(errorOf(o), "exec /nonexistent/prog: No such file or directory");
  o.argv = {"sh", "-c", "true"};
  o.working_dir = "/nonexistent-dir";
  EXPECT_EQ(errorOf(o), "chdir /nonexistent-dir: No such file or directory");
  EXPECT_EQ(findExecutable("sh").empty(), false);
  EXPECT_EQ(findExecutable("./relative/x"), "./relative/x");
}

TEST(ChildProcess, EchoesThroughStdinAndStdoutInItsWorkingDirectory) {
  ChildProcessOptions o;
  o.argv = {"sh", "-c", "pwd; cat"};
  o.working_dir = "/tmp";
  ChildProcess c(o);
  char pwd[5] = {};
  ASSERT_EQ(c.readExact(pwd, 4, in(5)), ChildProcess::IoStatus::kOk);
  EXPECT_STREQ(pwd, "/tmp");
  char nl;
  ASSERT_EQ(c.readExact(&nl, 1, in(5)), ChildProcess::IoStatus::kOk);
  const std::string big(3 << 20, 'x');  // more than the pipes hold: cat must keep reading
  std::string back(big.size(), '\0');
  // In 32 KiB steps, each written then read back, so that neither side waits on a full pipe
  // whatever the pipes' size.
  for (std::size_t at = 0; at < big.size(); at += 32768) {
    ASSERT_EQ(c.writeAll(big.data() + at, 32768, in(5)), ChildProcess::IoStatus::kOk);
    ASSERT_EQ(c.readExact(back.data() + at, 32768, in(5)), ChildProcess::IoStatus::kOk);
  }
  EXPECT_EQ(back, big);
  c.closeStdin();
  EXPECT_EQ(c.readExact(&nl, 1, in(5)), ChildProcess::IoStatus::kClosed);
  ASSERT_TRUE(c.waitExit(in(5)));
  EXPECT_EQ(c.describeExit(), "exited with status 0");
}

TEST(ChildProcess, WritingToAChildThatExitedIsClosedNotSigpipe) {
  ChildProcessOptions o;
  o.argv = {"sh", "-c", "exec 0<&-; exit 4"};
  ChildProcess c(o);
  ASSERT_TRUE(c.waitExit(in(5)));
  const std::string data(1 << 16, 'y');
  EXPECT_EQ(c.writeAll(data.data(), data.size(), in(1)), ChildProcess::IoStatus::kClosed);
  EXPECT_EQ(c.describeExit(), "exited with status 4");
  // No SIGPIPE left pending for this thread either.
  sigset_t pending;
  sigpending(&pending);
  EXPECT_EQ(sigismember(&pending, SIGPIPE), 0);
}

TEST(ChildProcess, DeadlinesOnReadsAndWrites) {
  ChildProcessOptions o;
  o.argv = {"sh", "-c", "exec sleep 30"};  // reads nothing, writes nothing
  o.kill_grace = 0.2;
  const auto t0 = Clock::now();
  {
    ChildProcess c(o);
    char b;
    EXPECT_EQ(c.readExact(&b, 1, in(0.1)), ChildProcess::IoStatus::kTimeout);
    const std::string big(4 << 20, 'z');
    EXPECT_EQ(c.writeAll(big.data(), big.size(), in(0.1)), ChildProcess::IoStatus::kTimeout);
  }
  // Two 0.1 s deadlines, 0.5 s exit grace, SIGTERM kills sh at once.
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 3.0);
}

TEST(ChildProcess, StderrLinesAreSplitCutAndTheLastKept) {
  std::vector<std::string> lines;
  ChildProcessOptions o;
  o.argv = {"sh", "-c", "printf 'one\\r\\n\\ntwo-is-long\\nthree' >&2"};
  o.max_line_bytes = 5;
  o.on_stderr_line = [&](const std::string& l) { lines.push_back(l); };
  int pid = -1;
  {
    ChildProcess c(o);
    pid = c.pid();
    ASSERT_TRUE(c.waitExit(in(5)));
    c.pumpStderr();
    EXPECT_EQ(c.lastStderrLine(), "two-i");
  }
  // The unterminated last line is delivered when the child is gone; the child is reaped.
  EXPECT_EQ(lines, (std::vector<std::string>{"one", "", "two-i", "three"}));
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(ChildProcess, DescribesASignalledChild) {
  ChildProcessOptions o;
  o.argv = {"sh", "-c", "kill -9 $$"};
  ChildProcess c(o);
  ASSERT_TRUE(c.waitExit(in(5)));
  EXPECT_EQ(c.describeExit(), "killed by signal 9");
}

TEST(ChildProcess, AnExecFailureInARelativeWorkingDirIsNamedAsExec) {
  // A script whose interpreter does not exist: exec fails (ENOENT) after the chdir succeeded.
  const std::string dir = "ob_child_rel_" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir + " && printf '#!/nonexistent/interp\\n' > " + dir +
                         "/seg.sh && chmod +x " + dir + "/seg.sh")
                            .c_str()),
            0);
  ChildProcessOptions o;
  o.argv = {"./seg.sh"};  // relative to the working directory, as execv sees it after the chdir
  o.working_dir = dir;    // relative, as a suite named by a relative path gives it
  EXPECT_EQ(errorOf(o), "exec ./seg.sh: No such file or directory");
  std::system(("rm -rf " + dir).c_str());
}

TEST(ChildProcess, TheChildDoesNotOutliveAHarnessThatDiesWithoutItsDestructor) {
  // A harness process starts a child, reports its pid and _exits (as under SIGKILL): the child
  // gets SIGTERM (PR_SET_PDEATHSIG). This test process adopts the orphan (a subreaper), so it can
  // wait for it rather than depend on what PID 1 of the machine does with orphans.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t harness = ::fork();
  ASSERT_GE(harness, 0);
  if (harness == 0) {
    ::close(fds[0]);
    ChildProcessOptions o;
    o.argv = {"sh", "-c", "exec sleep 30"};
    auto* child = new ChildProcess(std::move(o));  // never destroyed
    const pid_t pid = child->pid();
    [[maybe_unused]] const ssize_t w = ::write(fds[1], &pid, sizeof pid);
    ::_exit(0);
  }
  ::close(fds[1]);
  pid_t child = -1;
  ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(harness, &status, 0), harness);
  bool gone = false;
  for (int i = 0; i < 150 && !gone; ++i) {
    gone = ::waitpid(child, &status, WNOHANG) == child;
    if (!gone) ::usleep(20000);
  }
  EXPECT_TRUE(gone) << "child " << child << " outlived its harness by 3 s";
  if (gone) {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  } else {
    ::kill(child, SIGKILL);
    ::waitpid(child, &status, 0);
  }
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
}

}  // namespace
}  // namespace ob
