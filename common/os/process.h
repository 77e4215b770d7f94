// Child processes, for every part of cglab that starts one (the grader's renders, the benches, ffmpeg, the
// deck's tools): an argument vector, never a shell; the child's environment, output and lifetime as asked.
#pragma once

#include "common/os/environment.h"  // findExecutable, the children's environment

#include <chrono>
#include <string>
#include <vector>

#include <sys/types.h>

namespace cglab {

struct ProcessSpec {
  std::vector<std::string> argv{};  // argv[0]: a path, or a name looked up in PATH
  std::vector<std::string> env{};   // NAME=VALUE, set in the child over this process's environment; NAME: unset
  std::string stdoutFile{}, stderrFile{};  // "": this process's own; else the file, created or truncated
  bool stdoutToStderr = false;         // the child's standard output goes to this process's standard error
  bool captureStdout = false;          // the child's standard output is read into Finished::out
  // The child is killed when this process dies (PR_SET_PDEATHSIG): a render stuck in an endless shader loop
  // must not outlive a grader that was stopped or crashed.
  bool dieWithParent = false;
};

struct Finished {
  enum Ending { NotStarted, Exited, Signalled, TimedOut } ending = NotStarted;
  int code = -1;      // the exit status, or the signal
  double seconds = 0;  // from start to exit (or to the kill)
  std::string out{};  // with captureStdout
  bool succeeded() const { return ending == Exited && code == 0; }
};

// A started child. Not waited for, it is killed and reaped when this goes.
class Process {
 public:
  explicit Process(ProcessSpec spec);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  // Waits for the child to exit; with limitS > 0 kills it (SIGKILL) once it has run that many seconds.
  Finished wait(double limitS = 0);
  std::chrono::steady_clock::time_point started() const { return t0_; }

 private:
  ProcessSpec spec_;
  pid_t pid_ = -1;  // -1: it did not start, or was reaped
  std::string captured_;  // the temporary file standard output is captured into
  std::chrono::steady_clock::time_point t0_;
};

// Starts the child and waits for it (limitS as in Process::wait).
Finished runProcess(ProcessSpec spec, double limitS = 0);

}  // namespace cglab
