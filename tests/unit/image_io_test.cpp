// Image input limits: a file's header is checked before any pixel memory is allocated.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "common/commands/image_files.h"
#include "common/os/atomic_file.h"
#include "common/params/params.h"
#include "tests/huge_png.h"

using namespace cglab;

TEST(ImageInput, TooLargeIsAnInputErrorBeforeAnyPixelIsAllocated) {
  // 20000 px a side: over 16384; 16000×16000: each side allowed, 256 Mpixel over the 64 Mpixel limit
  for (auto [w, h] : {std::pair{20000u, 8u}, std::pair{16000u, 16000u}, std::pair{100000u, 100000u}}) {
    const std::string path = test::hugePng(w, h);
    try {
      readImage(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("scale it down"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(w) + "x" + std::to_string(h)), std::string::npos) << e.what();
    }
  }
}

TEST(ImageInput, FloatFilesAreMarkedFloating) {
  const std::string path = std::string(CGLAB_TEST_TMP) + "/floating.exr";
  writeExr(path, 2, 2, std::vector<float>(16, -0.5f));
  const Image img = readImage(path);
  EXPECT_TRUE(img.floating);
  EXPECT_EQ(img.pixels[0], -0.5f);  // signed values come back as stored
  const std::string png = std::string(CGLAB_TEST_TMP) + "/not_floating.png";
  writePng(png, 2, 2, 1, {0, 64, 128, 255});
  EXPECT_FALSE(readImage(png).floating);
}

// A write that fails (a file-size limit below the text, as a full disk) throws and leaves neither the file
// nor its temporary; before, the rename went ahead and left an empty or truncated file.
TEST(TextOutput, AFailedWriteThrowsAndLeavesNothing) {
  const std::filesystem::path dir = std::filesystem::path(CGLAB_TEST_TMP) / "full-disk";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the limit only in a child: the rest of the test process keeps writing
    std::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of killing the process
    const rlimit limit{100, 100};
    setrlimit(RLIMIT_FSIZE, &limit);
    int code = 3;
    try {
      writeTextAtomically((dir / "results.json").string(), std::string(100000, 'x'));
    } catch (const std::exception&) {
      code = 0;
    }
    _exit(code);
  }
  int status = -1;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the failed write must throw";
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "neither the file nor a temporary may be left";
  writeTextAtomically((dir / "results.json").string(), "{}\n");  // and without a limit it writes
  EXPECT_EQ(std::filesystem::file_size(dir / "results.json"), 3u);
}
