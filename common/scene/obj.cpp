#include "common/scene/obj.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

// Debian's libtinyobjloader-dev: the header, linked against its shared library (CMakeLists.txt).
#include <tiny_obj_loader.h>

#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/scene/tangents.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {

// One corner of a file face: indices into the file's v, vt and vn lists, −1 where the face gives none.
struct FileCorner {
  int v, vt, vn;
};

// The file's attribute lists and its faces, corner by corner in file order.
struct ObjFile {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<FileCorner> corners;
  std::vector<uint32_t> faceSizes;
};

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? tr("unknown error") : line;
}

template <class Vec>
std::vector<Vec> unflatten(const std::vector<tinyobj::real_t>& flat) {
  std::vector<Vec> out(flat.size() / Vec::length());
  for (size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < Vec::length(); ++k) out[i][k] = flat[i * Vec::length() + k];
  return out;
}

// tinyobjloader reads what it cannot parse as 0 and does not bound indices, so every line it would use is
// checked first, with its line number: numbers finite in float, faces of three or more corners whose indices
// (1-based, or negative: counted back from the last one read) exist. The check cuts the file as
// tinyobjloader does, or a line it reads differently slips past: lines end at \n, \r\n or a lone \r, a
// line ends at its first NUL byte (tinyobjloader reads it as a C string), and only spaces and tabs part
// the words (a vertical tab is part of a word: "v\v1 2 3" is no vertex to either).
class ObjChecker {
 public:
  explicit ObjChecker(std::string path) : path_(std::move(path)) {}

  void check(std::istream& in) {
    for (std::string text; nextLine(in, text);) {
      ++line_;
      text = text.substr(0, std::min(text.find('\0'), commentStart(text)));
      const std::vector<std::string> words = splitWords(text);
      if (words.empty()) continue;
      const std::string& keyword = words[0];
      const std::vector<std::string> args(words.begin() + 1, words.end());
      if (keyword == "v") vertexLine(args, 3, "a vertex (v)", counts_[0]);
      else if (keyword == "vt") vertexLine(args, 1, "a texture coordinate (vt)", counts_[1]);
      else if (keyword == "vn") vertexLine(args, 3, "a normal (vn)", counts_[2]);
      else if (keyword == "f") faceLine(args);
    }
  }

 private:
  static bool nextLine(std::istream& in, std::string& text) {
    text.clear();
    for (int c; (c = in.get()) != EOF;) {
      if (c == '\n') return true;
      if (c == '\r') {
        if (in.peek() == '\n') in.get();
        return true;
      }
      text.push_back(char(c));
    }
    return !text.empty();
  }

  static bool isBlank(char c) { return c == ' ' || c == '\t'; }

  static std::vector<std::string> splitWords(const std::string& text) {
    std::vector<std::string> words;
    for (size_t i = 0; i < text.size();) {
      if (isBlank(text[i])) {
        ++i;
        continue;
      }
      const size_t end = std::find_if(text.begin() + i, text.end(), isBlank) - text.begin();
      words.push_back(text.substr(i, end - i));
      i = end;
    }
    return words;
  }

  // A comment starts with a # at the start of a word; one inside a word ("67#/34") is part of it.
  static size_t commentStart(const std::string& text) {
    for (size_t i = 0; i < text.size(); ++i)
      if (text[i] == '#' && (i == 0 || isBlank(text[i - 1]))) return i;
    return text.size();
  }

  [[noreturn]] void fail(const std::string& what, const std::string& fix) const {
    throw InputError(trf("mesh '%s' line %d: %s; %s", path_.c_str(), line_, what.c_str(), tr(fix).c_str()));
  }

  float number(const std::string& word) const {
    const std::optional<double> parsed = parseNumber(word);
    const double d = parsed.value_or(NAN);
    if (!std::isfinite(d))
      fail(trf("'%s' is not a finite number", word.c_str()), "write a decimal number such as 0.25");
    if (!std::isfinite(float(d)))
      fail(trf("'%s' is beyond the float range (about ±3.4e38)", word.c_str()), "scale the mesh down or fix the value");
    return float(d);
  }

  void vertexLine(const std::vector<std::string>& args, size_t needed, const std::string& what, int& count) {
    if (args.size() < needed)
      fail(trf("%s needs %zu numbers, this one has %zu", tr(what).c_str(), needed, args.size()), "complete the line");
    for (const std::string& a : args) number(a);
    ++count;
  }

  void faceLine(const std::vector<std::string>& args) {
    if (args.size() < 3)
      fail(trf("a face (f) needs at least 3 corners, this one has %zu", args.size()), "complete the face or delete the line");
    for (const std::string& corner : args) {
      // v, v/vt, v//vn or v/vt/vn: only vt may be empty, and only between two slashes
      std::vector<std::string> parts(1);
      for (char ch : corner) {
        if (ch == '/') parts.emplace_back();
        else parts.back().push_back(ch);
      }
      if (parts.size() > 3 || (parts.size() == 2 && parts[1].empty()) || (parts.size() == 3 && parts[2].empty()))
        fail(trf("face corner '%s' is not v, v/vt, v//vn or v/vt/vn", corner.c_str()), "fix the face's indices");
      for (size_t list = 0; list < parts.size(); ++list)
        if (!(list == 1 && parts[1].empty())) checkIndex(parts[list], int(list), corner);
    }
  }

  void checkIndex(const std::string& text, int list, const std::string& corner) const {
    static const char* names[] = {"vertex (v)", "texture coordinate (vt)", "normal (vn)"};
    long i = 0;
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (err != std::errc() || end != text.data() + text.size() || i == 0)
      fail(trf("face corner '%s' has the index '%s'", corner.c_str(), text.c_str()),
           "indices count from 1 (or back from -1, the last one read)");
    const long count = counts_[list];
    if (i > count || -i > count)
      fail(trf("face corner '%s' refers to %s %s, but %ld come before it", corner.c_str(), tr(names[list]).c_str(),
               text.c_str(), count),
           "fix the face's indices or re-export the mesh");
  }

  std::string path_;
  int line_ = 0;
  std::array<int, 3> counts_{};  // v, vt, vn read so far
};

tinyobj::ObjReader parseObj(const std::string& path) {
  if (!std::ifstream(path) || std::filesystem::is_directory(path))
    throw InputError(trf("cannot open mesh file '%s'; check the path (a Wavefront .obj file is expected)", path.c_str()));
  std::ifstream in(path);
  ObjChecker(path).check(in);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // we cut polygons ourselves, so every file corner stays known
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    throw InputError(trf("mesh file '%s' is not a valid OBJ (%s); fix the file or re-export it", path.c_str(),
                         firstLine(reader.Error()).c_str()));
  return reader;
}

// After ObjChecker every index exists; tinyobjloader resolving one differently is our bug, not the file's.
void expectIndex(int index, size_t count, bool optional) {
  if (!(index >= (optional ? -1 : 0) && index < int(count)))
    throw std::logic_error("tinyobjloader returned an index ObjChecker did not see");
}

ObjFile readObj(const std::string& path) {
  const tinyobj::ObjReader reader = parseObj(path);
  const tinyobj::attrib_t& a = reader.GetAttrib();
  ObjFile f{unflatten<glm::vec3>(a.vertices), unflatten<glm::vec3>(a.normals), unflatten<glm::vec2>(a.texcoords),
            {}, {}};
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {  // shapes, and faces in them, in file order
    size_t next = 0;
    for (unsigned size : shape.mesh.num_face_vertices) {
      for (unsigned k = 0; k < size; ++k, ++next) {
        const tinyobj::index_t& i = shape.mesh.indices[next];
        expectIndex(i.vertex_index, f.positions.size(), false);
        expectIndex(i.texcoord_index, f.uvs.size(), true);
        expectIndex(i.normal_index, f.normals.size(), true);
        // A zero normal gives no direction: the corner is read as one without a normal (computed below).
        const bool zero = i.normal_index >= 0 && !(glm::length(f.normals[i.normal_index]) > 0);
        f.corners.push_back({i.vertex_index, i.texcoord_index, zero ? -1 : i.normal_index});
      }
      f.faceSizes.push_back(size);
    }
  }
  if (f.faceSizes.empty())
    throw InputError(trf("mesh '%s' has no faces (f lines); give an OBJ that holds a polygon mesh", path.c_str()));
  return f;
}

void requireUvs(const ObjFile& f, const std::string& path) {
  if (f.uvs.empty())
    throw InputError(trf("mesh '%s' has no texture coordinates (vt); export it with uvs, or use a mesh that has them "
                         "(tangents and textures need uvs)", path.c_str()));
  size_t corner = 0;
  for (size_t face = 0; face < f.faceSizes.size(); ++face)
    for (unsigned k = 0; k < f.faceSizes[face]; ++k, ++corner)
      if (f.corners[corner].vt < 0)
        throw InputError(trf("mesh '%s': face %zu has a corner without texture coordinates (vt); give every face "
                             "corner a vt", path.c_str(), face));
}

// Angle-weighted smooth normals, one per file position (Thürmer and Wüthrich 1998): each triangle adds its
// unit face normal times its angle at the corner, so how a polygon is cut into triangles does not matter.
// A position that only degenerate triangles touch gets +z, so the mesh stays finite.
std::vector<glm::vec3> smoothNormals(const ObjFile& f, const std::vector<uint32_t>& triangles) {
  std::vector<glm::dvec3> sum(f.positions.size(), glm::dvec3(0.0));
  for (size_t t = 0; t < triangles.size(); t += 3) {
    const std::array<int, 3> v = {f.corners[triangles[t]].v, f.corners[triangles[t + 1]].v,
                                  f.corners[triangles[t + 2]].v};
    const std::array<glm::dvec3, 3> p = {f.positions[v[0]], f.positions[v[1]], f.positions[v[2]]};
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (!(glm::length(n) > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      sum[v[k]] += std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * glm::normalize(n);
    }
  }
  std::vector<glm::vec3> normals(sum.size());
  for (size_t i = 0; i < sum.size(); ++i)
    normals[i] = glm::length(sum[i]) > 0 ? glm::vec3(glm::normalize(sum[i])) : glm::vec3(0, 0, 1);
  return normals;
}

bool anyCornerWithoutNormal(const ObjFile& f) {
  for (const FileCorner& c : f.corners)
    if (c.vn < 0) return true;
  return false;
}

// One vertex per distinct (v, vt, vn) among the attributes built, in order of first appearance; the faces'
// corners in file order as `indices` (polygons: triangulateFaces or generateTangents cut them).
MeshData weld(const ObjFile& f, bool normals, bool uvs) {
  MeshData m;
  m.attrs = Position | (normals ? Normal : 0u) | (uvs ? UV : 0u);
  std::map<std::array<int, 3>, uint32_t> vertexOf;
  for (const FileCorner& c : f.corners) {
    const std::array<int, 3> key = {c.v, uvs ? c.vt : -1, normals ? c.vn : -1};
    const auto [it, added] = vertexOf.try_emplace(key, uint32_t(m.positions.size()));
    if (added) {
      m.positions.push_back(f.positions[c.v]);
      if (normals) m.normals.push_back(c.vn >= 0 ? f.normals[c.vn] : glm::vec3(0));
      if (uvs) m.uvs.push_back(f.uvs[c.vt]);
    }
    m.indices.push_back(it->second);
  }
  return m;
}

// Corners without a normal get the smooth normal of their position.
void fillMissingNormals(MeshData& m, const ObjFile& f, const std::vector<uint32_t>& triangles) {
  if (!anyCornerWithoutNormal(f)) return;
  const std::vector<glm::vec3> smooth = smoothNormals(f, triangles);
  for (size_t c = 0; c < f.corners.size(); ++c)
    if (f.corners[c].vn < 0) m.normals[m.indices[c]] = smooth[f.corners[c].v];
}

void keepOnly(MeshData& m, unsigned attrs) {
  m.attrs = attrs | Position;
  if (!(attrs & Normal)) m.normals.clear();
  if (!(attrs & UV)) m.uvs.clear();
}

}  // namespace

FileMesh loadObjMesh(const std::string& path, unsigned attrs) {
  const ObjFile file = readObj(path);
  const bool tangents = attrs & Tangent;
  if (attrs & (UV | Tangent)) requireUvs(file, path);
  MeshData polygons = weld(file, tangents || (attrs & Normal), tangents || (attrs & UV));
  const std::vector<uint32_t> triangles = triangulateFaces(polygons, file.faceSizes);
  if (polygons.attrs & Normal) fillMissingNormals(polygons, file, triangles);
  FileMesh out{{}, file.faceSizes, {}, {}, {}};
  if (tangents) {
    TangentMesh t = generateTangents(polygons, file.faceSizes);
    out.mesh = std::move(t.mesh);
    out.cornerVertex = std::move(t.cornerVertex);
  } else {
    out.cornerVertex = polygons.indices;
    out.mesh = std::move(polygons);
    out.mesh.indices.clear();
    for (uint32_t corner : triangles) out.mesh.indices.push_back(out.cornerVertex[corner]);
  }
  keepOnly(out.mesh, attrs);
  return out;
}

MeshData loadObj(const std::string& path, unsigned attrs) { return loadObjMesh(path, attrs).mesh; }

}  // namespace cglab
