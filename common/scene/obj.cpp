#include "common/scene/obj.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

// Debian's libtinyobjloader-dev: the header, linked against its shared library (CMakeLists.txt).
#include <tiny_obj_loader.h>

#include "common/params/params.h"
#include "common/scene/tangents.h"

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
  return line.empty() ? "unknown error" : line;
}

template <class Vec>
std::vector<Vec> unflatten(const std::vector<tinyobj::real_t>& flat) {
  std::vector<Vec> out(flat.size() / Vec::length());
  for (size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < Vec::length(); ++k) out[i][k] = flat[i * Vec::length() + k];
  return out;
}

tinyobj::ObjReader parseObj(const std::string& path) {
  if (!std::ifstream(path) || std::filesystem::is_directory(path))
    throw InputError("cannot open mesh file '" + path + "'; check the path (a Wavefront .obj file is expected)");
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // we cut polygons ourselves, so every file corner stays known
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    throw InputError("mesh file '" + path + "' is not a valid OBJ (" + firstLine(reader.Error()) +
                     "); fix the file or re-export it");
  return reader;
}

// tinyobjloader resolves relative indices but does not bound them. −1 means "none", allowed for vt and vn.
// Faces are numbered from 0, as `cglab tangents` numbers them.
void checkIndex(int index, size_t count, bool optional, const char* list, size_t face, const std::string& path) {
  if (index >= (optional ? -1 : 0) && index < int(count)) return;
  throw InputError("mesh '" + path + "': face " + std::to_string(face) + " refers to " + list + " " +
                   std::to_string(index + 1) + " but the file has " + std::to_string(count) +
                   "; fix the face's indices or re-export the mesh");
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
        const size_t face = f.faceSizes.size();
        checkIndex(i.vertex_index, f.positions.size(), false, "vertex (v)", face, path);
        checkIndex(i.texcoord_index, f.uvs.size(), true, "texture coordinate (vt)", face, path);
        checkIndex(i.normal_index, f.normals.size(), true, "normal (vn)", face, path);
        f.corners.push_back({i.vertex_index, i.texcoord_index, i.normal_index});
      }
      f.faceSizes.push_back(size);
    }
  }
  if (f.faceSizes.empty())
    throw InputError("mesh '" + path + "' has no faces (f lines); give an OBJ that holds a polygon mesh");
  return f;
}

void requireUvs(const ObjFile& f, const std::string& path) {
  if (f.uvs.empty())
    throw InputError("mesh '" + path + "' has no texture coordinates (vt); export it with uvs, or use a mesh "
                     "that has them (tangents and textures need uvs)");
  size_t corner = 0;
  for (size_t face = 0; face < f.faceSizes.size(); ++face)
    for (unsigned k = 0; k < f.faceSizes[face]; ++k, ++corner)
      if (f.corners[corner].vt < 0)
        throw InputError("mesh '" + path + "': face " + std::to_string(face) +
                         " has a corner without texture coordinates (vt); give every face corner a vt");
}

// Each face as a fan of triangles (0, k, k+1) around its first corner, as indices into the file corners.
std::vector<uint32_t> fanTriangles(const std::vector<uint32_t>& faceSizes) {
  std::vector<uint32_t> triangles;
  uint32_t first = 0;
  for (uint32_t size : faceSizes) {
    for (uint32_t k = 1; k + 1 < size; ++k) triangles.insert(triangles.end(), {first, first + k, first + k + 1});
    first += size;
  }
  return triangles;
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

struct Welded {
  MeshData mesh;
  std::vector<uint32_t> cornerVertex;
};

// One vertex per distinct (v, vt, vn) among the attributes built, in order of first appearance.
Welded weld(const ObjFile& f, bool normals, bool uvs, const std::vector<uint32_t>& triangles) {
  const std::vector<glm::vec3> smooth =
      normals && anyCornerWithoutNormal(f) ? smoothNormals(f, triangles) : std::vector<glm::vec3>();
  Welded w;
  w.mesh.attrs = Position | (normals ? Normal : 0u) | (uvs ? UV : 0u);
  std::map<std::array<int, 3>, uint32_t> vertexOf;
  for (const FileCorner& c : f.corners) {
    const std::array<int, 3> key = {c.v, uvs ? c.vt : -1, normals ? c.vn : -1};
    const auto [it, added] = vertexOf.try_emplace(key, uint32_t(w.mesh.positions.size()));
    if (added) {
      w.mesh.positions.push_back(f.positions[c.v]);
      if (normals) w.mesh.normals.push_back(c.vn >= 0 ? f.normals[c.vn] : smooth[c.v]);
      if (uvs) w.mesh.uvs.push_back(f.uvs[c.vt]);
    }
    w.cornerVertex.push_back(it->second);
  }
  for (uint32_t corner : triangles) w.mesh.indices.push_back(w.cornerVertex[corner]);
  return w;
}

// Where in the index list each file corner is first used. generateTangents keeps the triangles in order, so
// that slot of its index list names the corner's vertex there too.
std::vector<uint32_t> firstUse(const std::vector<uint32_t>& triangles, size_t corners) {
  std::vector<uint32_t> slot(corners, ~0u);
  for (size_t i = triangles.size(); i-- > 0;) slot[triangles[i]] = uint32_t(i);
  return slot;
}

void keepOnly(MeshData& m, unsigned attrs) {
  m.attrs = attrs | Position;
  if (!(attrs & Normal)) m.normals.clear();
  if (!(attrs & UV)) m.uvs.clear();
}

}  // namespace

ObjMesh loadObjMesh(const std::string& path, unsigned attrs) {
  const ObjFile file = readObj(path);
  const bool tangents = attrs & Tangent;
  if (attrs & (UV | Tangent)) requireUvs(file, path);
  const std::vector<uint32_t> triangles = fanTriangles(file.faceSizes);
  Welded welded = weld(file, tangents || (attrs & Normal), tangents || (attrs & UV), triangles);
  ObjMesh out{tangents ? generateTangents(welded.mesh) : std::move(welded.mesh), file.faceSizes, {}};
  keepOnly(out.mesh, attrs);
  for (uint32_t slot : firstUse(triangles, file.corners.size())) out.cornerVertex.push_back(out.mesh.indices[slot]);
  return out;
}

MeshData loadObj(const std::string& path, unsigned attrs) { return loadObjMesh(path, attrs).mesh; }

}  // namespace cglab
