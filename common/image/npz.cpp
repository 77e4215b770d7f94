#include "common/image/npz.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/i18n/text.h"
#include "common/params/params.h"

namespace cglab {

namespace {

// Little-endian fields of the zip and npy headers.
uint32_t le(const std::string& b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | uint8_t(b[at + size_t(k)]);
  return v;
}

double element(const char* p, char kind, size_t size) {
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return double(v);
  };
  if (kind == 'f') return size == 4 ? load(float()) : load(double());
  if (kind == 'u') return size == 1 ? load(uint8_t()) : size == 2 ? load(uint16_t()) : size == 4 ? load(uint32_t()) : load(uint64_t());
  return size == 1 ? load(int8_t()) : size == 2 ? load(int16_t()) : size == 4 ? load(int32_t()) : load(int64_t());
}

// The text after `'key':` in the header dict, up to the next comma outside parentheses.
std::string field(const std::string& header, const std::string& key, const std::string& what) {
  const size_t k = header.find("'" + key + "'");
  if (k == std::string::npos) throw InputError(trf("%s: .npy header has no '%s'; re-save it with numpy.save", what.c_str(), key.c_str()));
  size_t a = header.find(':', k) + 1, b = a;
  for (int depth = 0; b < header.size() && !(depth == 0 && (header[b] == ',' || header[b] == '}')); ++b)
    depth += header[b] == '(' ? 1 : header[b] == ')' ? -1 : 0;
  std::string v = header.substr(a, b - a);
  v.erase(0, v.find_first_not_of(" '"));
  v.erase(v.find_last_not_of(" '") + 1);
  return v;
}

// The largest entry read: a DEM of 8192² float64 posts.
constexpr uint32_t kMaxEntryBytes = 512u << 20;

// One entry's bytes: stored as they are (method 0) or raw deflate (method 8), checked against its CRC-32.
std::string entryData(const std::string& zip, size_t local, uint32_t method, uint32_t packed, uint32_t size,
                      uint32_t crc, const std::string& what) {
  if (local + 30 > zip.size() || le(zip, local, 4) != 0x04034b50) throw InputError(trf("%s: bad local header; the zip is corrupt", what.c_str()));
  const size_t data = local + 30 + le(zip, local + 26, 2) + le(zip, local + 28, 2);
  if (data + packed > zip.size()) throw InputError(trf("%s: entry runs past the end of the file; the zip is truncated", what.c_str()));
  // deflate expands at most 1032:1, so a larger size is a lie; the bound also keeps a 100-byte file from
  // allocating 4 GiB before the data is looked at
  if (size > kMaxEntryBytes || (method == 8 && size > 1032ull * packed + 1024))
    throw InputError(trf("%s: claims %u bytes from %u; the zip is corrupt (or over %u MiB)", what.c_str(), size, packed,
                         kMaxEntryBytes >> 20));
  std::string out(size, '\0');
  if (method == 0) {
    if (packed != size) throw InputError(trf("%s: stored entry with two sizes; the zip is corrupt", what.c_str()));
    out = zip.substr(data, size);
  } else if (method == 8) {
    z_stream z{};
    inflateInit2(&z, -MAX_WBITS);  // raw deflate, no zlib header: what zip stores
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(zip.data() + data));
    z.avail_in = packed;
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = size;
    const int rc = inflate(&z, Z_FINISH);
    inflateEnd(&z);
    if (rc != Z_STREAM_END || z.total_out != size) throw InputError(trf("%s: deflate data is corrupt", what.c_str()));
  } else {
    throw InputError(
        trf("%s: compression method %u; only stored and deflated entries are read", what.c_str(), method));
  }
  if (crc32(0, reinterpret_cast<const Bytef*>(out.data()), uInt(out.size())) != crc)
    throw InputError(trf("%s: CRC-32 mismatch; the file is corrupt, fetch it again", what.c_str()));
  return out;
}

}  // namespace

NpyArray parseNpy(const std::string& b, const std::string& what) {
  if (b.size() < 10 || b.compare(0, 6, "\x93NUMPY") != 0)
    throw InputError(trf("%s: not an .npy array (no \\x93NUMPY magic)", what.c_str()));
  const bool v1 = b[6] == 1;
  const size_t start = v1 ? 10 : 12;
  if (b.size() < start) throw InputError(trf("%s: truncated .npy header", what.c_str()));
  const size_t headerLen = le(b, 8, v1 ? 2 : 4);
  if (start + headerLen > b.size()) throw InputError(trf("%s: truncated .npy header", what.c_str()));
  const std::string header = b.substr(start, headerLen);

  NpyArray a;
  a.dtype = field(header, "descr", what);
  const char order = a.dtype.empty() ? '?' : a.dtype[0], kind = a.dtype.size() > 1 ? a.dtype[1] : '?';
  const size_t size = a.dtype.size() > 2 ? size_t(std::atoi(a.dtype.c_str() + 2)) : 0;
  const bool known = (kind == 'f' && (size == 4 || size == 8)) ||
                     ((kind == 'i' || kind == 'u') && (size == 1 || size == 2 || size == 4 || size == 8));
  if (!known || order == '>' || (order != '<' && order != '|'))
    throw InputError(trf("%s: dtype '%s'; give little-endian integers or floats (e.g. <i2, <f4, <f8)", what.c_str(),
                         a.dtype.c_str()));
  std::istringstream dims(field(header, "shape", what));
  char c;
  dims >> c;  // '('
  for (size_t n; dims >> n; dims >> c) a.shape.push_back(n);
  size_t count = 1;
  for (size_t n : a.shape) {  // a product that would overflow cannot fit in the file either
    if (n != 0 && count > (b.size() + 1) / n) count = b.size() + 1;
    else count *= n;
  }
  if (count > b.size() || start + headerLen + count * size > b.size())
    throw InputError(trf("%s: %zu elements of %s do not fit in the file; it is truncated", what.c_str(), count,
                         a.dtype.c_str()));

  // Fortran order stores the first index fastest; the values come out in C order either way.
  const bool fortran = field(header, "fortran_order", what) == "True";
  const char* data = b.data() + start + headerLen;
  a.values.resize(count);
  for (size_t k = 0; k < count; ++k) {
    size_t offset = k;
    if (fortran) {  // C index k -> coordinates (i0 .. in-1) -> Fortran offset i0 + n0·(i1 + n1·(...))
      std::vector<size_t> idx(a.shape.size());
      size_t rest = k;
      for (size_t d = a.shape.size(); d-- > 0;) idx[d] = rest % a.shape[d], rest /= a.shape[d];
      offset = 0;
      for (size_t d = a.shape.size(); d-- > 0;) offset = offset * a.shape[d] + idx[d];
    }
    a.values[k] = element(data + offset * size, kind, size);
  }
  return a;
}

std::map<std::string, NpyArray> readNpz(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(trf("'%s' cannot be opened; check the path", path.c_str()));
  return parseNpz(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path);
}

std::map<std::string, NpyArray> parseNpz(const std::string& zip, const std::string& path) {
  // The end-of-central-directory record: the last 22 bytes, or further back past a comment of up to 64 KiB.
  size_t end = std::string::npos;
  if (zip.size() >= 22)
    for (size_t k = zip.size() - 22, stop = zip.size() > 22 + 65535 ? zip.size() - 22 - 65535 : 0;; --k) {
      if (le(zip, k, 4) == 0x06054b50) {
        end = k;
        break;
      }
      if (k == stop) break;
    }
  if (end == std::string::npos)
    throw InputError(trf("'%s' is not a zip archive (.npz); give a numpy.savez file", path.c_str()));
  const uint32_t entries = le(zip, end + 10, 2);
  size_t at = le(zip, end + 16, 4);
  std::map<std::string, NpyArray> arrays;
  for (uint32_t e = 0; e < entries; ++e) {
    if (at + 46 > zip.size() || le(zip, at, 4) != 0x02014b50)
      throw InputError(trf("'%s': bad central directory; the zip is corrupt", path.c_str()));
    const uint32_t flags = le(zip, at + 8, 2), method = le(zip, at + 10, 2), crc = le(zip, at + 16, 4);
    const uint32_t packed = le(zip, at + 20, 4), size = le(zip, at + 24, 4), nameLen = le(zip, at + 28, 2);
    std::string name = zip.substr(at + 46, nameLen);
    const std::string what = trf("'%s' entry %s", path.c_str(), name.c_str());
    if (flags & 1) throw InputError(trf("%s is encrypted; give an unencrypted archive", what.c_str()));
    if (packed == 0xffffffffu || size == 0xffffffffu)
      throw InputError(trf("%s is ZIP64; only archives under 4 GiB are read", what.c_str()));
    const std::string bytes = entryData(zip, le(zip, at + 42, 4), method, packed, size, crc, what);
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0) name.resize(name.size() - 4);
    arrays[name] = parseNpy(bytes, what);
    at += 46 + nameLen + le(zip, at + 30, 2) + le(zip, at + 32, 2);
  }
  return arrays;
}

}  // namespace cglab
