// The window's state file (common/lesson/window_state.h): values kept across runs, and a file gone bad never
// stops the window.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/lesson/window_state.h"
#include "tests/support.h"

using namespace cglab;
using namespace cglab::test;

namespace {

struct Chapter {
  std::vector<StepInfo> infos;
  std::vector<ParamSet> params;
  Chapter() {
    for (const auto& f : steps()) {
      const auto s = f();
      infos.push_back(s->info());
      params.emplace_back(s->params());
    }
  }
  size_t index(const std::string& id) const {
    for (size_t k = 0; k < infos.size(); ++k)
      if (infos[k].id == id) return k;
    ADD_FAILURE() << "no step " << id;
    return 0;
  }
};

}  // namespace

// What is saved comes back, every type of value; a step at its defaults leaves no table; the file is written
// atomically into a folder made for it.
TEST(WindowState, ValuesSavedAreLoadedBack) {
  const std::string path = (scratchDir("window_state") / "config" / "cglab" / "window.toml").string();
  std::filesystem::remove_all(scratchDir("window_state") / "config");
  Chapter saved;
  saved.params[saved.index("10.1")].set("a=0.75");
  saved.params[saved.index("10.1")].set("variant=surface_gradient");
  saved.params[saved.index("10.2")].set("light_pos=1,2,3");
  saved.params[saved.index("10.2")].set("mesh=" + writeScratchFile("window_state", "quad.obj", "v 0 0 0\n"));
  saveWindowState(path, saved.infos, saved.params);
  Chapter loaded;
  EXPECT_TRUE(loadWindowState(path, loaded.infos, loaded.params).empty());
  for (size_t k = 0; k < saved.infos.size(); ++k) EXPECT_EQ(loaded.params[k].texts(), saved.params[k].texts()) << saved.infos[k].id;
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("10.3"), std::string::npos) << "a step at its defaults was written:\n" << text;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().filename(), "window.toml") << "a temporary left behind";
}

// A file that is no TOML, a parameter no step has, a value out of range or of the wrong type, a file that is
// gone: each named in one line, the rest loaded, the defaults kept for what failed. No file at all: nothing.
TEST(WindowState, ABadStateFileIsNamedAndTheWindowStartsAnyway) {
  Chapter c;
  EXPECT_TRUE(loadWindowState((scratchDir("window_state") / "none.toml").string(), c.infos, c.params).empty());
  EXPECT_TRUE(loadWindowState("", c.infos, c.params).empty());
  const std::string broken = writeScratchFile("window_state", "broken.toml", "[steps\na = ");
  const auto problems = loadWindowState(broken, c.infos, c.params);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find(broken), std::string::npos) << problems[0];
  const std::string stale = writeScratchFile("window_state", "stale.toml",
                                             "[steps.\"10.1\"]\na = \"0.5\"\nno_such = \"1\"\nb = \"1e99\"\nprec = 3\n"
                                             "[steps.\"10.2\"]\nnormal_map = \"/no/such/file.png\"\n");
  Chapter d;
  const auto lines = loadWindowState(stale, d.infos, d.params);
  EXPECT_EQ(lines.size(), 4u) << ::testing::PrintToString(lines);
  EXPECT_EQ(d.params[d.index("10.1")].f("a"), 0.5) << "a good value beside bad ones was not loaded";
  const ParamSet defaults(d.params[d.index("10.1")].decls());
  EXPECT_EQ(d.params[d.index("10.1")].f("b"), defaults.f("b"));
  EXPECT_EQ(d.params[d.index("10.2")].str("normal_map"), ParamSet(d.params[d.index("10.2")].decls()).str("normal_map"));
}
