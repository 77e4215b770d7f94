// Child processes (common/os/process.h): the argument vector reaches the child word for word (no shell),
// the environment is this process's with the overrides, output goes where it is sent, a time limit kills,
// and a command that cannot run or dies of a signal says so.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/os/process.h"
#include "tests/support.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Process, ArgumentsReachTheChildWordForWordWithoutAShell) {
  const Finished f = runProcess({.argv = {"printf", "[%s]", "a b", "$HOME", "'q'", ";", "*"}, .captureStdout = true});
  ASSERT_TRUE(f.succeeded()) << f.code;
  EXPECT_EQ(f.out, "[a b][$HOME]['q'][;][*]");
}

TEST(Process, EnvironmentIsOursWithTheOverrides) {
  setenv("CGLAB_PROCESS_TEST_KEPT", "kept", 1);
  setenv("CGLAB_PROCESS_TEST_SET", "ours", 1);
  setenv("CGLAB_PROCESS_TEST_UNSET", "ours", 1);
  setenv("CGLAB_PROCESS_TEST_UNSET_LONGER", "kept too", 1);  // a name the unset one begins: not taken out
  const Finished f = runProcess(
      {.argv = {"sh", "-c", "echo $CGLAB_PROCESS_TEST_KEPT $CGLAB_PROCESS_TEST_SET ${CGLAB_PROCESS_TEST_UNSET-unset} $CGLAB_PROCESS_TEST_UNSET_LONGER"},
       .env = {"CGLAB_PROCESS_TEST_SET=theirs", "CGLAB_PROCESS_TEST_UNSET"},
       .captureStdout = true});
  EXPECT_EQ(f.out, "kept theirs unset kept too\n");
}

TEST(Process, OutputGoesToTheFilesAskedFor) {
  const fs::path dir = test::scratchDir("process");
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  std::ofstream(out) << "an older and much longer content";
  const Finished f = runProcess({.argv = {"sh", "-c", "echo to-out; echo to-err >&2; exit 3"}, .stdoutFile = out, .stderrFile = err});
  EXPECT_EQ(f.ending, Finished::Exited);
  EXPECT_EQ(f.code, 3);
  EXPECT_FALSE(f.succeeded());
  EXPECT_EQ(slurp(out), "to-out\n");  // truncated first
  EXPECT_EQ(slurp(err), "to-err\n");
}

TEST(Process, TimeLimitKillsTheChild) {
  Process p({.argv = {"sleep", "30"}});
  const Finished f = p.wait(0.3);
  EXPECT_EQ(f.ending, Finished::TimedOut);
  EXPECT_GE(f.seconds, 0.3);
  EXPECT_LT(f.seconds, 10);
}

TEST(Process, ACommandThatCannotRunOrDiesSaysSo) {
  EXPECT_EQ(runProcess({.argv = {"cglab-no-such-command"}}).ending, Finished::NotStarted);
  EXPECT_EQ(runProcess({.argv = {"/nonexistent/cglab"}}).ending, Finished::NotStarted);
  const fs::path dir = test::scratchDir("process");
  EXPECT_EQ(runProcess({.argv = {"true"}, .stdoutFile = (dir / "no" / "such" / "folder").string()}).ending, Finished::NotStarted);
  const Finished killed = runProcess({.argv = {"sh", "-c", "kill -TERM $$"}});
  EXPECT_EQ(killed.ending, Finished::Signalled);
  EXPECT_EQ(killed.code, SIGTERM);
}

TEST(Process, FindExecutableLooksInPath) {
  EXPECT_EQ(findExecutable("sh").empty(), false);
  EXPECT_EQ(findExecutable("cglab-no-such-command"), "");
  EXPECT_EQ(findExecutable("/bin/sh"), "/bin/sh");
}
