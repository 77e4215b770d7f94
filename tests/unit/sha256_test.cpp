// SHA-256 in this process (common/assets/sha256.h) against FIPS 180-4's examples and against coreutils'
// sha256sum on files of every length around a block's padding boundary.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/assets/sha256.h"
#include "common/os/process.h"
#include "tests/support.h"

using namespace cglab;

// The examples of FIPS 180-4's appendix (NIST's "SHA256.pdf"): one block, two blocks, a million 'a'.
TEST(Sha256, GivesTheStandardsExamples) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Every length from 0 to 130 bytes (the padding takes one more block from 56 bytes a block on) and one of
// 3 MiB + 7 (read in 1 MiB chunks): the digest sha256sum gives for the same file.
TEST(Sha256, AgreesWithSha256sumOnEveryPaddingCase) {
  const std::filesystem::path dir = test::scratchDir("sha256");
  std::vector<size_t> lengths;
  for (size_t n = 0; n <= 130; ++n) lengths.push_back(n);
  lengths.push_back((3u << 20) + 7);
  for (size_t n : lengths) {
    std::string bytes(n, '\0');
    for (size_t k = 0; k < n; ++k) bytes[k] = char((k * 131 + n) & 0xff);
    const std::string file = (dir / ("bytes" + std::to_string(n))).string();
    std::ofstream(file, std::ios::binary) << bytes;
    const Finished sum = runProcess({.argv = {"sha256sum", file}, .captureStdout = true});
    ASSERT_TRUE(sum.succeeded()) << "sha256sum (coreutils) failed";
    EXPECT_EQ(sha256File(file), sum.out.substr(0, 64)) << n << " bytes";
  }
  EXPECT_EQ(sha256File((dir / "missing").string()), "");
}
