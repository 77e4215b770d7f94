// The .npz reader on archives the test builds byte by byte: a stored and a deflated entry, C and Fortran
// order, and the clear errors for what it does not read.
#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/image/npz.h"
#include "common/params/params.h"

using namespace cglab;

namespace {

std::string npy(const std::string& descr, const std::string& shape, bool fortran, const std::string& data) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  header.resize((header.size() + 10 + 63) / 64 * 64 - 10 - 1, ' ');  // numpy pads to 64 bytes
  header += '\n';
  std::string out = "\x93NUMPY\x01";
  out += '\0';
  out += char(header.size() & 0xff), out += char(header.size() >> 8);
  return out + header + data;
}

template <class T>
std::string raw(std::initializer_list<T> values) {
  std::string s;
  for (T v : values) s.append(reinterpret_cast<const char*>(&v), sizeof v);
  return s;
}

void put(std::string& s, uint32_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) s += char((v >> (8 * k)) & 0xff);
}

struct Entry {
  std::string name, data;
  bool deflate;
};

// A zip archive as numpy.savez writes one: local headers, data, central directory, end record.
std::string zip(const std::vector<Entry>& entries, bool breakCrc = false) {
  std::string out, central;
  for (const Entry& e : entries) {
    std::string packed = e.data;
    if (e.deflate) {
      z_stream z{};
      deflateInit2(&z, 6, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
      packed.assign(deflateBound(&z, uLong(e.data.size())), '\0');
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(e.data.data()));
      z.avail_in = uInt(e.data.size());
      z.next_out = reinterpret_cast<Bytef*>(packed.data());
      z.avail_out = uInt(packed.size());
      deflate(&z, Z_FINISH);
      packed.resize(z.total_out);
      deflateEnd(&z);
    }
    const uint32_t crc = uint32_t(crc32(0, reinterpret_cast<const Bytef*>(e.data.data()), uInt(e.data.size()))) ^ (breakCrc ? 1u : 0u);
    const uint32_t offset = uint32_t(out.size()), method = e.deflate ? 8 : 0;
    put(out, 0x04034b50, 4), put(out, 20, 2), put(out, 0, 2), put(out, method, 2), put(out, 0, 4), put(out, crc, 4);
    put(out, uint32_t(packed.size()), 4), put(out, uint32_t(e.data.size()), 4), put(out, uint32_t(e.name.size()), 2), put(out, 0, 2);
    out += e.name + packed;
    put(central, 0x02014b50, 4), put(central, 20, 2), put(central, 20, 2), put(central, 0, 2), put(central, method, 2);
    put(central, 0, 4), put(central, crc, 4), put(central, uint32_t(packed.size()), 4), put(central, uint32_t(e.data.size()), 4);
    put(central, uint32_t(e.name.size()), 2), put(central, 0, 2), put(central, 0, 2), put(central, 0, 2), put(central, 0, 2);
    put(central, 0, 4), put(central, offset, 4);
    central += e.name;
  }
  const uint32_t at = uint32_t(out.size());
  out += central;
  put(out, 0x06054b50, 4), put(out, 0, 4), put(out, uint32_t(entries.size()), 2), put(out, uint32_t(entries.size()), 2);
  put(out, uint32_t(central.size()), 4), put(out, at, 4), put(out, 0, 2);
  return out;
}

std::string file(const std::string& name, const std::string& bytes) {
  const std::string path = std::string(CGLAB_TEST_TMP) + "/npz_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace

TEST(Npz, ReadsStoredAndDeflatedEntriesInCAndFortranOrder) {
  const std::string path = file("ok.npz", zip({
      {"elevation.npy", npy("<i2", "(2, 3)", false, raw<int16_t>({1, 2, 3, -4, 5, 600})), true},
      {"dx.npy", npy("<f8", "()", false, raw<double>({0.25})), false},
      {"f.npy", npy("<f4", "(2, 2)", true, raw<float>({1, 3, 2, 4})), true},  // Fortran: columns first
  }));
  const auto a = readNpz(path);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.at("elevation").shape, (std::vector<size_t>{2, 3}));
  EXPECT_EQ(a.at("elevation").values, (std::vector<double>{1, 2, 3, -4, 5, 600}));
  EXPECT_EQ(a.at("dx").values, std::vector<double>{0.25});
  EXPECT_TRUE(a.at("dx").shape.empty());
  EXPECT_EQ(a.at("f").values, (std::vector<double>{1, 2, 3, 4}));
}

TEST(Npz, BadArchivesNameTheFileAndTheProblem) {
  auto message = [](const std::string& path) {
    try {
      readNpz(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  const std::string entry = npy("<i2", "(1,)", false, raw<int16_t>({7}));
  EXPECT_NE(message(file("crc.npz", zip({{"a.npy", entry, true}}, true))).find("CRC-32"), std::string::npos);
  EXPECT_NE(message(file("text.npz", "just text, no archive")).find("not a zip archive"), std::string::npos);
  EXPECT_NE(message(file("be.npz", zip({{"b.npy", npy(">i2", "(1,)", false, "\0\7"), false}}))).find("little-endian"),
            std::string::npos);
  EXPECT_NE(message(file("short.npz", zip({{"c.npy", npy("<f8", "(4,)", false, raw<double>({1})), false}}))).find("truncated"),
            std::string::npos);
  EXPECT_NE(message("/nonexistent/x.npz").find("cannot be opened"), std::string::npos);
}

// Sizes an archive only claims: an entry that says 4 GiB (allocated before its data was looked at), a
// deflated entry larger than deflate can expand to, and a shape whose element count overflows size_t
// (it wrapped to a small count that passed the size check, then Fortran offsets read past the data).
TEST(Npz, ClaimedSizesAreCheckedBeforeTheyAreUsed) {
  auto message = [](const std::string& bytes) {
    try {
      parseNpz(bytes, "claims.npz");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  const std::string entry = npy("<i2", "(1,)", false, raw<int16_t>({7}));
  std::string big = zip({{"a.npy", entry, true}});
  // the uncompressed size in the central directory (offset 24 of its record) claims 0xfffffff0 bytes
  const size_t central = big.find("PK\x01\x02");
  ASSERT_NE(central, std::string::npos);
  for (int k = 0; k < 4; ++k) big[central + 24 + k] = char(k == 0 ? 0xf0 : 0xff);
  EXPECT_NE(message(big).find("claims 4294967280 bytes"), std::string::npos) << message(big);
  // 2^63 × 2 elements of <i2 wrap to 0 in size_t, (2^63 + 1) × 2 to 2 (which the two elements of data
  // "fit", and then the Fortran offset of element 1 is 2^63 + 1); 2^62 × 4 and (2^64 - 1) × 3 wrap too
  for (const char* shape : {"(9223372036854775808, 2)", "(9223372036854775809, 2)", "(4611686018427387904, 4)",
                            "(18446744073709551615, 3)"}) {
    const std::string bad = zip({{"b.npy", npy("<i2", shape, true, raw<int16_t>({7, 8})), false}});
    EXPECT_NE(message(bad).find("do not fit in the file"), std::string::npos) << shape << ": " << message(bad);
  }
}
