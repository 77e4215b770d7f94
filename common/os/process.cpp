#include "common/os/process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace cglab {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<char*> pointers(const std::vector<std::string>& v) {
  std::vector<char*> p;
  for (const auto& s : v) p.push_back(const_cast<char*>(s.c_str()));
  p.push_back(nullptr);
  return p;
}

// This process's environment with the NAME=VALUE entries of `over` replacing (or adding to) its own, and the
// names `over` gives bare (NAME, no '=') taken out.
std::vector<std::string> environment(const std::vector<std::string>& over) {
  std::vector<std::string> env;
  for (const auto& o : over)
    if (o.find('=') != std::string::npos) env.push_back(o);
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e, name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& o : over) replaced = replaced || o == name || o.rfind(name + "=", 0) == 0;
    if (!replaced) env.push_back(entry);
  }
  return env;
}

int openOutput(const std::string& path) { return open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644); }

}  // namespace

Process::Process(ProcessSpec spec) : spec_(std::move(spec)), t0_(Clock::now()) {
  if (spec_.argv.empty()) return;
  const std::string exe = findExecutable(spec_.argv[0]);
  if (exe.empty()) return;
  if (spec_.captureStdout) {
    std::string t = (fs::temp_directory_path() / "cglab-out-XXXXXX").string();
    const int fd = mkstemp(t.data());
    if (fd < 0) return;
    close(fd);
    captured_ = t;
  }
  const std::string out = spec_.captureStdout ? captured_ : spec_.stdoutFile;
  // Everything the child needs exists before fork(): after it, only async-signal-safe calls until exec.
  const int outFd = out.empty() ? -1 : openOutput(out), errFd = spec_.stderrFile.empty() ? -1 : openOutput(spec_.stderrFile);
  int failed[2];  // the child writes errno here when it cannot exec; exec closes it (O_CLOEXEC) when it can
  const bool opened = (out.empty() || outFd >= 0) && (spec_.stderrFile.empty() || errFd >= 0);
  if (opened && pipe2(failed, O_CLOEXEC) == 0) {
    const std::vector<std::string> env = environment(spec_.env);
    auto args = pointers(spec_.argv), envp = pointers(env);
    const pid_t parent = getpid();
    t0_ = Clock::now();
    pid_ = fork();
    if (pid_ == 0) {
      if (spec_.dieWithParent) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(127);  // this process died before prctl took effect
      }
      int error = 0;
      if ((outFd >= 0 && dup2(outFd, STDOUT_FILENO) < 0) || (spec_.stdoutToStderr && dup2(STDERR_FILENO, STDOUT_FILENO) < 0) ||
          (errFd >= 0 && dup2(errFd, STDERR_FILENO) < 0))
        error = errno;
      else
        execve(exe.c_str(), args.data(), envp.data()), error = errno;
      [[maybe_unused]] const ssize_t n = write(failed[1], &error, sizeof error);
      _exit(127);
    }
    close(failed[1]);
    int error = 0;
    ssize_t n;
    while ((n = read(failed[0], &error, sizeof error)) < 0 && errno == EINTR) {}
    close(failed[0]);
    if (pid_ > 0 && n > 0) {  // it never ran the command
      while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {}
      pid_ = -1;
    }
  }
  if (outFd >= 0) close(outFd);
  if (errFd >= 0) close(errFd);
}

Process::~Process() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {}
  }
  if (!captured_.empty()) {
    std::error_code ec;
    fs::remove(captured_, ec);
  }
}

Finished Process::wait(double limitS) {
  Finished f;
  if (pid_ <= 0) return f;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid_, &status, limitS > 0 ? WNOHANG : 0);
    if (done == pid_) break;
    if (done < 0 && errno != EINTR) return pid_ = -1, f;  // not our child any more: reported as not run
    if (limitS > 0 && secondsSince(t0_) > limitS) {
      kill(pid_, SIGKILL);
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
      pid_ = -1;
      f.ending = Finished::TimedOut;
      f.seconds = secondsSince(t0_);
      return f;
    }
    if (limitS > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a render takes about a second
  }
  pid_ = -1;
  f.seconds = secondsSince(t0_);
  if (WIFSIGNALED(status)) f.ending = Finished::Signalled, f.code = WTERMSIG(status);
  else f.ending = Finished::Exited, f.code = WEXITSTATUS(status);
  if (!captured_.empty()) {
    std::ifstream in(captured_, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    f.out = ss.str();
  }
  return f;
}

Finished runProcess(ProcessSpec spec, double limitS) { return Process(std::move(spec)).wait(limitS); }

}  // namespace cglab
