#include "common/assets/sha256.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

namespace cglab {

namespace {

// The first 32 bits of the fractional parts of the cube roots of the first 64 primes (FIPS 180-4, 4.2.2).
constexpr std::uint32_t kRound[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

}  // namespace

// The initial hash: the first 32 bits of the fractional parts of the square roots of the first 8 primes.
Sha256::Sha256() : h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19} {}

void Sha256::block(const std::uint8_t* b) {
  std::uint32_t w[64];  // the message schedule: 16 big-endian words, then σ0/σ1 mixes of earlier ones
  for (int t = 0; t < 16; ++t)
    w[t] = std::uint32_t(b[4 * t]) << 24 | std::uint32_t(b[4 * t + 1]) << 16 | std::uint32_t(b[4 * t + 2]) << 8 | b[4 * t + 3];
  for (int t = 16; t < 64; ++t) {
    const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  std::uint32_t a = h_[0], b1 = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
  for (int t = 0; t < 64; ++t) {
    const std::uint32_t S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25), ch = (e & f) ^ (~e & g);
    const std::uint32_t t1 = h + S1 + ch + kRound[t] + w[t];
    const std::uint32_t S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22), maj = (a & b1) ^ (a & c) ^ (b1 & c);
    h = g, g = f, f = e, e = d + t1, d = c, c = b1, b1 = a, a = t1 + S0 + maj;
  }
  const std::uint32_t out[8] = {a, b1, c, d, e, f, g, h};
  for (int k = 0; k < 8; ++k) h_[size_t(k)] += out[k];
}

void Sha256::add(const void* data, size_t bytes) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  totalBytes_ += bytes;
  while (bytes > 0) {
    const size_t take = std::min(bytes, 64 - pendingBytes_);
    std::memcpy(pending_.data() + pendingBytes_, p, take);
    pendingBytes_ += take, p += take, bytes -= take;
    if (pendingBytes_ == 64) block(pending_.data()), pendingBytes_ = 0;
  }
}

std::string Sha256::hex() {
  // padding: a 1 bit, zeros to 56 bytes mod 64, then the message's length in bits, big-endian
  const std::uint64_t bits = totalBytes_ * 8;
  const std::uint8_t one = 0x80, zero = 0;
  add(&one, 1);
  while (pendingBytes_ != 56) add(&zero, 1);
  std::uint8_t length[8];
  for (int k = 0; k < 8; ++k) length[k] = std::uint8_t(bits >> (56 - 8 * k));
  add(length, 8);
  char text[65];
  for (int k = 0; k < 8; ++k) std::snprintf(text + 8 * k, 9, "%08x", h_[size_t(k)]);
  return std::string(text, 64);
}

std::string sha256Hex(const std::string& bytes) {
  Sha256 s;
  s.add(bytes.data(), bytes.size());
  return s.hex();
}

std::string sha256File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  Sha256 s;
  std::vector<char> chunk(1 << 20);
  while (in) {
    in.read(chunk.data(), std::streamsize(chunk.size()));
    s.add(chunk.data(), size_t(in.gcount()));
  }
  return in.bad() ? "" : s.hex();
}

}  // namespace cglab
