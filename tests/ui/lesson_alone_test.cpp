// The lesson runtime as a library of its own (docs/architecture.md, "Two libraries"): its objects use nothing of
// OpenImageIO, EGL or child processes, the window linked from it alone (tests/lesson/lesson_window.cpp) draws
// a step as `cglab run` does, and, with no image codec, says so where a step reads a map.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "common/os/process.h"
#include "tests/window_run.h"

using namespace cglab;
using namespace cglab::test;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

// The object files of a library, as CMake lists them (tests/CMakeLists.txt: objects/NAME.txt).
std::vector<std::string> objectsOf(const std::string& library) {
  std::ifstream in(std::string(CGLAB_OBJECT_LISTS) + "/" + library + ".txt");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> objects = lines(text.str());
  EXPECT_GT(objects.size(), 10u) << "no object list for " << library << " in " << CGLAB_OBJECT_LISTS;
  return objects;
}

// The symbols `nm -P` lists for the files, undefined or defined ones ("name type ..." lines; "file:" heads).
std::set<std::string> symbols(const std::vector<std::string>& files, bool undefined) {
  std::vector<std::string> argv = {"nm", "-P", undefined ? "--undefined-only" : "--defined-only"};
  argv.insert(argv.end(), files.begin(), files.end());
  const Finished nm = runProcess({.argv = argv, .captureStdout = true});
  EXPECT_TRUE(nm.succeeded()) << "nm (binutils) failed on the object files; install binutils";
  std::set<std::string> names;
  for (const std::string& l : lines(nm.out))
    if (l.back() != ':') names.insert(l.substr(0, l.find(' ')));
  return names;
}

// What the objects take from outside themselves: what one uses and none defines.
std::set<std::string> external(const std::vector<std::string>& objects) {
  const std::set<std::string> used = symbols(objects, true), defined = symbols(objects, false);
  std::set<std::string> out;
  for (const auto& s : used)
    if (!defined.count(s)) out.insert(s);
  return out;
}

// Which of `names` belong to OpenImageIO (its mangled namespace), EGL, or make or wait for a child process.
std::vector<std::string> forbidden(const std::set<std::string>& names) {
  static const std::set<std::string> processCalls = {"fork", "vfork", "execv", "execve", "execvp", "execvpe",
                                                     "execl", "execlp", "execle", "posix_spawn", "posix_spawnp",
                                                     "popen", "system", "waitpid", "wait", "wait4"};
  std::vector<std::string> out;
  for (const auto& s : names)
    if (s.find("OpenImageIO") != std::string::npos || s.rfind("egl", 0) == 0 || s.rfind("glad_egl", 0) == 0 ||
        processCalls.count(s))
      out.push_back(s);
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

TEST(LessonRuntime, LinksNeitherOpenImageIONorEglNorAChildProcess) {
  const std::vector<std::string> lesson = objectsOf("lesson");
  const std::vector<std::string> bad = forbidden(external(lesson));
  EXPECT_TRUE(bad.empty()) << "the lesson runtime's objects use " << joined(bad);
  // the same look at the commands finds what it looks for: OpenImageIO, and the children they start
  const std::vector<std::string> commands = forbidden(external(objectsOf("commands")));
  EXPECT_NE(joined(commands).find("OpenImageIO"), std::string::npos) << joined(commands);
  EXPECT_NE(std::find(commands.begin(), commands.end(), "fork"), commands.end()) << joined(commands);
  // and the window linked from the lesson runtime alone loads neither library
  const Finished elf = runProcess({.argv = {"readelf", "-d", "--wide", CGLAB_LESSON_BINARY}, .captureStdout = true});
  ASSERT_TRUE(elf.succeeded()) << "readelf (binutils) failed on " << CGLAB_LESSON_BINARY;
  EXPECT_NE(elf.out.find("libglfw"), std::string::npos) << elf.out;  // the look sees the libraries it links
  EXPECT_EQ(elf.out.find("libOpenImageIO"), std::string::npos) << elf.out;
  EXPECT_EQ(elf.out.find("libEGL"), std::string::npos) << elf.out;
}

// 10.1 reads no map: the lesson runtime alone draws every pixel of its scene as cglab does.
TEST(LessonRuntime, DrawsAStepAsCglabRunDoes) {
  const std::string ours = xwd("lesson_alone"), cglab = xwd("cglab_run");
  const WindowRun alone = runWindow("lesson_alone", "10.1 --seconds 60", stillScreen(ours) + "; xdotool key ctrl+q",
                                    "CGLAB_LANG=en", "1280x720x24", CGLAB_LESSON_BINARY);
  const WindowRun run = runWindow("cglab_run", "10.1 --seconds 60 --fresh", stillScreen(cglab) + "; xdotool key ctrl+q",
                                  "CGLAB_LANG=en");
  ASSERT_EQ(alone.rc, 0);
  ASSERT_EQ(run.rc, 0);
  EXPECT_GT(alone.frames.size(), 0u);
  EXPECT_EQ(sceneDifferences(ours, cglab), 0u) << "the lesson runtime alone drew another picture";
  EXPECT_EQ(alone.panel["input_error"], "") << alone.panel.dump(2);
}

// 10.2 reads a normal map: with no codec the panel says why nothing is drawn, and the window stays.
TEST(LessonRuntime, SaysAMapCannotBeReadWithoutACodec) {
  const WindowRun alone = runWindow("no_codec", "10.2 --frames 5", "", "CGLAB_LANG=en", "1280x720x24", CGLAB_LESSON_BINARY);
  ASSERT_EQ(alone.rc, 0);
  const std::string why = alone.panel["input_error"];
  EXPECT_NE(why.find("built without an image codec"), std::string::npos) << alone.panel.dump(2);
}
