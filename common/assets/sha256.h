// SHA-256 (FIPS 180-4) in this process: the assets' check against assets/manifest, with no child process, so
// that the lesson runtime checks its assets wherever it runs (docs/architecture.md, "Two libraries").
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace cglab {

class Sha256 {
 public:
  Sha256();
  void add(const void* data, size_t bytes);
  std::string hex();  // the digest of everything added, lower-case hex; ends the hash

 private:
  void block(const std::uint8_t* b);  // one 64-byte block into the state
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> pending_{};
  size_t pendingBytes_ = 0;
  std::uint64_t totalBytes_ = 0;
};

std::string sha256Hex(const std::string& bytes);
std::string sha256File(const std::string& path);  // "" if unreadable

}  // namespace cglab
