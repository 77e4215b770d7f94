// The filmstrip and MP4 of a rendered sequence (common/commands/sequence.h): the strip's layout, crop and zoom
// pixel for pixel, its bad inputs, and the MP4's atomic write through a stand-in ffmpeg (a shell script on
// PATH that records its arguments), so that the test needs no ffmpeg installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/commands/sequence.h"
#include "common/image/image_io.h"
#include "common/params/params.h"

using namespace cglab;
namespace fs = std::filesystem;

namespace {

fs::path testDir() {
  const fs::path d = fs::path(CGLAB_TEST_TMP) / "sequence" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Frame k: 4×3 pixels, red = 10·k + x, green = y, blue = 200.
std::string writeFrames(const fs::path& dir, int frames) {
  const std::string base = (dir / "seq").string();
  for (int k = 0; k < frames; ++k) {
    std::vector<unsigned char> rgb;
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) rgb.insert(rgb.end(), {(unsigned char)(10 * k + x), (unsigned char)y, 200});
    writePng(sequenceFrame(base, k), 4, 3, 3, rgb, {{"cglab.step", "10.4"}});
  }
  return base;
}

// Puts a stand-in `ffmpeg` first on PATH for the test's lifetime: it writes its arguments into the output
// file (its last argument), or fails with a message when `fail` is set.
struct FakeFfmpeg {
  std::string oldPath = std::getenv("PATH") ? std::getenv("PATH") : "";
  FakeFfmpeg(const fs::path& dir, bool fail) {
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\n"
                                  << (fail ? "echo 'Unknown encoder libx264' >&2; exit 1\n"
                                           : "for a; do last=$a; done; echo \"$@\" > \"$last\"\n");
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    setenv("PATH", (bin.string() + ":" + oldPath).c_str(), 1);
  }
  ~FakeFfmpeg() { setenv("PATH", oldPath.c_str(), 1); }
};

}  // namespace

TEST(Filmstrip, FramesSideBySideCroppedAndZoomed) {
  const fs::path dir = testDir();
  const std::string base = writeFrames(dir, 5);
  FilmstripSpec spec;
  spec.count = 3, spec.every = 2, spec.x = 1, spec.y = 1, spec.w = 2, spec.h = 2, spec.zoom = 3, spec.gap = 1;
  const std::string out = (dir / "strip.png").string();
  writeFilmstrip(base, 5, spec, out);
  const Image img = readImage(out);
  ASSERT_EQ(img.width, 3 * 6 + 2);  // three 2-px crops at zoom 3, two 1-px gaps
  ASSERT_EQ(img.height, 6);
  auto red = [&](int x, int y) { return int(std::lround(img.pixels[(size_t(y) * img.width + x) * 3] * 255)); };
  auto green = [&](int x, int y) { return int(std::lround(img.pixels[(size_t(y) * img.width + x) * 3 + 1] * 255)); };
  EXPECT_EQ(red(0, 0), 1);                // frame 0, pixel (1,1)
  EXPECT_EQ(red(5, 5), 2);                // frame 0, pixel (2,2): zoom replicates
  EXPECT_EQ(green(5, 5), 2);
  EXPECT_EQ(red(6, 0), 255);              // the gap is white
  EXPECT_EQ(red(7, 0), 21);               // frame 2 (every 2)
  EXPECT_EQ(red(14, 0), 41);              // frame 4
  EXPECT_EQ(readMetadata(out).at("cglab.step"), "10.4");  // the first frame's metadata travels along
  EXPECT_NE(readMetadata(out).at("cglab.filmstrip").find("3 frames"), std::string::npos);
}

TEST(Filmstrip, BadInputsAreInputErrorsAndWriteNothing) {
  const fs::path dir = testDir();
  const std::string base = writeFrames(dir, 2), out = (dir / "strip.png").string();
  FilmstripSpec crop;
  crop.x = 3, crop.w = 2;
  EXPECT_THROW(writeFilmstrip(base, 2, crop, out), InputError);
  EXPECT_THROW(writeFilmstrip(base, 3, FilmstripSpec{}, out), InputError);  // frame 2 is missing
  EXPECT_THROW(writeFilmstrip(base, 0, FilmstripSpec{}, out), InputError);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Mp4, WrittenAtomicallyThroughFfmpeg) {
  const fs::path dir = testDir();
  const std::string base = writeFrames(dir, 3), out = (dir / "seq.mp4").string();
  {
    FakeFfmpeg ffmpeg(dir, false);
    ASSERT_TRUE(haveFfmpeg());
    writeMp4(base, 3, 30, out);
  }
  std::string args;
  std::getline(std::ifstream(out), args);
  EXPECT_NE(args.find("-framerate 30 -start_number 0 -i " + base + ".%04d.png -frames:v 3"), std::string::npos) << args;
  EXPECT_NE(args.find("-c:v libx264 -pix_fmt yuv420p"), std::string::npos) << args;
  for (const auto& e : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Mp4, FailureOrNoFfmpegIsAnInputErrorAndWritesNothing) {
  const fs::path dir = testDir();
  const std::string base = writeFrames(dir, 2), out = (dir / "seq.mp4").string();
  {
    FakeFfmpeg ffmpeg(dir, true);
    try {
      writeMp4(base, 2, 30, out);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("Unknown encoder libx264"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(out));
  const std::string oldPath = std::getenv("PATH");
  setenv("PATH", (dir / "nowhere").c_str(), 1);
  EXPECT_FALSE(haveFfmpeg());
  EXPECT_THROW(writeMp4(base, 2, 30, out), InputError);
  setenv("PATH", oldPath.c_str(), 1);
}
