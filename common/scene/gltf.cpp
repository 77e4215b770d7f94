#include "common/scene/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

// Debian's libtinygltf-dev: the header, linked against its shared library (CMakeLists.txt).
#include <tiny_gltf.h>

#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/scene/gltf_schema.h"
#include "common/scene/tangents.h"

namespace cglab {

namespace {

namespace fs = std::filesystem;

// Says what is wrong with which element of the file, and how to fix it: `what` in the language shown (trf),
// `fix` in English (translated here).
class GltfErrors {
 public:
  explicit GltfErrors(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what, const std::string& fix = "fix the file or re-export it") const {
    throw InputError(trf("mesh '%s': %s; %s", path_.c_str(), what.c_str(), tr(fix).c_str()));
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Images are not decoded here: a normal texture is read from its file by the texture loader (OpenImageIO).
bool keepImageUnread(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                     void*) {
  return true;
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  return line.empty() ? tr("unknown error") : line;
}

// The JSON of a .gltf, or of a .glb's first chunk; "" where the file is too broken to find it (tinygltf
// then says what is wrong).
std::string jsonText(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!binary) return bytes;
  // .glb: a 12-byte header (magic, version, length), then chunks of (length, type, data); JSON comes first
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || bytes.compare(16, 4, "JSON") != 0) return "";
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return length <= bytes.size() - 20 ? bytes.substr(20, length) : "";
}

tinygltf::Model parse(const GltfErrors& e, bool binary) {
  const std::string& path = e.path();
  if (!fs::is_regular_file(path)) e.fail(tr("cannot open the file"), "check the path");
  const nlohmann::json doc = nlohmann::json::parse(jsonText(path, binary), nullptr, false);
  if (!doc.is_discarded())
    if (const std::string type = gltfTypeError(doc); !type.empty()) e.fail(trf("not valid glTF 2.0: %s", type.c_str()));
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageUnread, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok)
    e.fail(trf(binary ? "not a valid glTF 2.0 binary (.glb) file (%s)" : "not a valid glTF 2.0 (.gltf) file (%s)",
               firstLine(err).c_str()));
  return model;
}

std::string accessorName(int index, const char* what) {
  return trf("accessor %d (%s)", index, what);
}

// Where an accessor's elements lie: checked to be inside its buffer, whatever the file claims.
struct Span {
  const unsigned char* first;
  size_t stride, count;
};

Span locate(const tinygltf::Model& m, int index, const char* what, int components, const GltfErrors& e) {
  if (index < 0 || size_t(index) >= m.accessors.size())
    e.fail(trf("%s refers to accessor %d, but the file has %zu", what, index, m.accessors.size()));
  const tinygltf::Accessor& a = m.accessors[index];
  const std::string name = accessorName(index, what);
  if (a.sparse.isSparse) e.fail(trf("%s is sparse, which is not supported", name.c_str()), "re-export without sparse accessors");
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  if (size <= 0) e.fail(trf("%s has the unknown component type %d", name.c_str(), a.componentType));
  if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components)
    e.fail(trf("%s has %d components an element, %s needs %d", name.c_str(),
               int(tinygltf::GetNumComponentsInType(uint32_t(a.type))), what, components));
  if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size())
    e.fail(trf("%s refers to buffer view %d, but the file has %zu", name.c_str(), a.bufferView, m.bufferViews.size()));
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
    e.fail(trf("buffer view %d refers to buffer %d, but the file has %zu", a.bufferView, v.buffer, m.buffers.size()));
  const size_t bufferBytes = m.buffers[v.buffer].data.size();
  if (v.byteOffset > bufferBytes || v.byteLength > bufferBytes - v.byteOffset)
    e.fail(trf("buffer view %d (bytes %zu + %zu) lies outside buffer %d of %zu bytes", a.bufferView, v.byteOffset,
               v.byteLength, v.buffer, bufferBytes),
           "check that the .bin file is the one exported with it");
  const size_t element = size_t(size) * size_t(components);
  const size_t stride = v.byteStride ? v.byteStride : element;
  if (stride < element || stride % size_t(size) != 0)
    e.fail(trf("buffer view %d has the byte stride %zu, which does not fit %s", a.bufferView, v.byteStride,
               name.c_str()));
  // The last element must end inside the view: offset + stride·(count − 1) + element ≤ byteLength.
  const size_t room = v.byteLength >= a.byteOffset ? v.byteLength - a.byteOffset : 0;
  if (a.count > 0 && (room < element || (a.count - 1) > (room - element) / stride))
    e.fail(trf("%s (%zu elements from byte %zu) runs past the end of buffer view %d (%zu bytes)", name.c_str(), a.count,
               a.byteOffset, a.bufferView, v.byteLength));
  return {m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset, stride, a.count};
}

template <class T>
T load(const unsigned char* p) {
  T x;
  std::memcpy(&x, p, sizeof x);
  return x;
}

// Reads accessor `index` as `N` floats an element, checked against its buffer view and buffer: the types a
// glTF 2.0 attribute may have (floats, or normalized integers where `normalizedOk`), every value finite.
template <int N>
std::vector<glm::vec<N, float>> readFloats(const tinygltf::Model& m, int index, const char* what, bool normalizedOk,
                                           const GltfErrors& e) {
  const Span s = locate(m, index, what, N, e);
  const tinygltf::Accessor& a = m.accessors[index];
  const bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool isUnorm = a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                        a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (!isFloat && !(normalizedOk && isUnorm))
    e.fail(trf("%s has component type %d%s, %s must be float%s", accessorName(index, what).c_str(), a.componentType,
               a.normalized ? tr(" (normalized)").c_str() : "", what,
               normalizedOk ? tr(" or normalized unsigned byte/short").c_str() : ""));
  std::vector<glm::vec<N, float>> out(s.count);
  for (size_t i = 0; i < s.count; ++i)
    for (int k = 0; k < N; ++k) {
      const unsigned char* p = s.first + i * s.stride;
      float x = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: x = load<float>(p + 4 * k); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = float(p[k]) / 255.0f; break;
        default: x = float(load<uint16_t>(p + 2 * k)) / 65535.0f; break;
      }
      if (!std::isfinite(x))
        e.fail(trf("%s element %zu is not a finite number", accessorName(index, what).c_str(), i),
               "fix the exporter's output (infinite or NaN values)");
      out[i][k] = x;
    }
  return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& m, int index, size_t vertices, const GltfErrors& e) {
  const Span s = locate(m, index, "indices", 1, e);
  const int type = m.accessors[index].componentType;
  std::vector<uint32_t> out(s.count);
  for (size_t i = 0; i < s.count; ++i) {
    const unsigned char* p = s.first + i * s.stride;
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = *p; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out[i] = load<uint16_t>(p); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: out[i] = load<uint32_t>(p); break;
      default:
        e.fail(trf("%s has component type %d, indices must be unsigned byte, short or int",
                   accessorName(index, "indices").c_str(), type));
    }
    if (out[i] >= vertices)
      e.fail(trf("%s element %zu is vertex %u, but the primitive has %zu vertices", accessorName(index, "indices").c_str(),
                 i, unsigned(out[i]), vertices),
             "fix the indices or re-export the mesh");
  }
  return out;
}

// The triangles of a primitive, as vertex numbers, whatever its triangle mode; points and lines are errors.
std::vector<uint32_t> triangles(int mode, std::vector<uint32_t> v, const std::string& primitive, const GltfErrors& e) {
  static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
  if (mode >= 0 && mode <= 3)
    e.fail(trf("%s draws %s, not triangles", primitive.c_str(), names[mode]), "give a mesh of triangles");
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (v.size() % 3 != 0) e.fail(trf("%s has %zu indices, not a multiple of 3", primitive.c_str(), v.size()));
    return v;
  }
  if (mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
    e.fail(trf("%s has the unknown mode %d", primitive.c_str(), mode));
  std::vector<uint32_t> out;
  for (size_t k = 2; k < v.size(); ++k) {
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) out.insert(out.end(), {v[0], v[k - 1], v[k]});
    else if (k % 2 == 0) out.insert(out.end(), {v[k - 2], v[k - 1], v[k]});  // strips alternate the winding
    else out.insert(out.end(), {v[k - 1], v[k - 2], v[k]});
  }
  return out;
}

glm::dmat4 localTransform(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = n.matrix[k];  // column-major, as glTF stores it
    return m;
  }
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3) m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1);
  if (n.rotation.size() == 4)
    m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));  // glTF: x, y, z, w
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

// Everything read from the file, a triangle corner at a time.
struct Corners {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;
  std::string normalTexture;
  bool anyTangents = false, allTangents = true, allUvs = true;
};

class Reader {
 public:
  Reader(const tinygltf::Model& m, const GltfErrors& e) : m_(m), e_(e) {}

  Corners read() {
    const int scene = m_.defaultScene >= 0 ? m_.defaultScene : m_.scenes.empty() ? -1 : 0;
    if (scene >= int(m_.scenes.size())) e_.fail(trf("the default scene %d does not exist", scene));
    if (scene < 0)  // no scene: every mesh as it is
      for (size_t mesh = 0; mesh < m_.meshes.size(); ++mesh) addMesh(int(mesh), glm::dmat4(1.0));
    else
      for (int node : m_.scenes[scene].nodes) addNode(node, glm::dmat4(1.0));
    if (c_.positions.empty()) e_.fail(tr("has no triangles to draw"), "give a file with a triangle mesh in its scene");
    return std::move(c_);
  }

 private:
  void addNode(int index, const glm::dmat4& parent) {
    if (index < 0 || size_t(index) >= m_.nodes.size())
      e_.fail(trf("refers to node %d, but the file has %zu", index, m_.nodes.size()));
    if (std::find(path_.begin(), path_.end(), index) != path_.end())
      e_.fail(trf("node %d is its own ancestor", index), "make the node hierarchy a tree");
    path_.push_back(index);
    const tinygltf::Node& n = m_.nodes[index];
    const glm::dmat4 world = parent * localTransform(n);
    if (n.mesh >= 0) addMesh(n.mesh, world);
    for (int child : n.children) addNode(child, world);
    path_.pop_back();
  }

  void addMesh(int index, const glm::dmat4& world) {
    if (size_t(index) >= m_.meshes.size())
      e_.fail(trf("refers to mesh %d, but the file has %zu", index, m_.meshes.size()));
    for (size_t p = 0; p < m_.meshes[index].primitives.size(); ++p)
      addPrimitive(m_.meshes[index].primitives[p], trf("mesh %d primitive %zu", index, p), world);
  }

  int attribute(const tinygltf::Primitive& p, const char* name) const {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }

  void addPrimitive(const tinygltf::Primitive& p, const std::string& what, const glm::dmat4& world) {
    const int pos = attribute(p, "POSITION");
    if (pos < 0) e_.fail(trf("%s has no POSITION", what.c_str()));
    const std::vector<glm::vec3> positions = readFloats<3>(m_, pos, "POSITION", false, e_);
    const auto sameCount = [&](const auto& v, const char* name) {
      if (v.size() != positions.size())
        e_.fail(trf("%s: %s has %zu elements, POSITION %zu", what.c_str(), name, v.size(), positions.size()));
      return v;
    };
    const int nor = attribute(p, "NORMAL"), uv = attribute(p, "TEXCOORD_0"), tan = attribute(p, "TANGENT");
    const std::vector<glm::vec3> normals = nor >= 0 ? sameCount(readFloats<3>(m_, nor, "NORMAL", false, e_), "NORMAL")
                                                    : std::vector<glm::vec3>();
    const std::vector<glm::vec2> uvs = uv >= 0 ? sameCount(readFloats<2>(m_, uv, "TEXCOORD_0", true, e_), "TEXCOORD_0")
                                               : std::vector<glm::vec2>();
    const std::vector<glm::vec4> tangents = tan >= 0 ? sameCount(readFloats<4>(m_, tan, "TANGENT", false, e_), "TANGENT")
                                                     : std::vector<glm::vec4>();
    for (size_t i = 0; i < normals.size(); ++i)
      if (!(glm::length(normals[i]) > 0))
        e_.fail(trf("%s: NORMAL %zu has zero length", what.c_str(), i), "give every vertex a normal direction");
    std::vector<uint32_t> order(positions.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    if (p.indices >= 0) order = readIndices(m_, p.indices, positions.size(), e_);
    const std::vector<uint32_t> tri = triangles(p.mode, std::move(order), what, e_);

    // Normals turn with the inverse transpose; a mirroring transform (det < 0) flips B = w·cross(N, T).
    const glm::dmat3 m3(world), normalMatrix = glm::transpose(glm::inverse(m3));
    const double handedness = glm::determinant(m3) < 0 ? -1.0 : 1.0;
    for (size_t c = 0; c < tri.size(); ++c) {
      const uint32_t v = tri[c];
      c_.positions.push_back(glm::vec3(world * glm::dvec4(positions[v], 1.0)));
      if (!normals.empty()) c_.normals.push_back(glm::vec3(glm::normalize(normalMatrix * glm::dvec3(normals[v]))));
      else c_.normals.push_back(flatNormal(positions, tri, c, normalMatrix));
      c_.uvs.push_back(uvs.empty() ? glm::vec2(0) : glm::vec2(uvs[v].x, 1.0f - uvs[v].y));
      const glm::dvec4 t = tangents.empty() ? glm::dvec4(0) : glm::dvec4(tangents[v]);
      const glm::dvec3 turned = m3 * glm::dvec3(t);  // a tangent turns with the surface, and stays unit
      c_.tangents.push_back(glm::vec4(glm::length(turned) > 0 ? glm::normalize(turned) : turned, float(handedness * t.w)));
    }
    c_.allUvs &= !uvs.empty() || tri.empty();
    c_.anyTangents |= !tangents.empty();
    c_.allTangents &= !tangents.empty() || tri.empty();
    if (c_.normalTexture.empty()) c_.normalTexture = normalTextureFile(p.material);
  }

  // The glTF spec's flat normal where a primitive has none: the triangle's, +z for a triangle without area.
  static glm::vec3 flatNormal(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& tri, size_t corner,
                              const glm::dmat3& normalMatrix) {
    const size_t t = corner - corner % 3;
    const glm::dvec3 n = normalMatrix * glm::cross(glm::dvec3(p[tri[t + 1]] - p[tri[t]]), glm::dvec3(p[tri[t + 2]] - p[tri[t]]));
    return glm::length(n) > 0 ? glm::vec3(glm::normalize(n)) : glm::vec3(0, 0, 1);
  }

  std::string normalTextureFile(int material) const {
    if (material < 0 || size_t(material) >= m_.materials.size()) return "";
    const int texture = m_.materials[material].normalTexture.index;
    if (texture < 0 || size_t(texture) >= m_.textures.size()) return "";
    const int image = m_.textures[texture].source;
    if (image < 0 || size_t(image) >= m_.images.size()) return "";
    const std::string& uri = m_.images[image].uri;
    if (uri.empty() || uri.rfind("data:", 0) == 0) return "";  // embedded: not a file the texture loader can read
    return (fs::path(e_.path()).parent_path() / uri).string();
  }

  const tinygltf::Model& m_;
  const GltfErrors& e_;
  Corners c_;
  std::vector<int> path_;  // the nodes from the scene root to the one being read
};

}  // namespace

FileMesh loadGltfMesh(const std::string& path, unsigned attrs, TangentSource source) {
  const GltfErrors e(path);
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const tinygltf::Model model = parse(e, ext == ".glb");
  Corners c = Reader(model, e).read();
  const bool tangents = attrs & Tangent;
  if ((attrs & (UV | Tangent)) && !c.allUvs)
    e.fail(tr("a primitive has no texture coordinates (TEXCOORD_0)"),
           "export the mesh with uvs (tangents and textures need them)");
  if (tangents && source == TangentSource::Stored && !c.allTangents)
    e.fail(tr("a primitive has no stored tangents (TANGENT)"), "use tangents=generated, or export the mesh with tangents");

  FileMesh out;
  out.faceSizes.assign(c.positions.size() / 3, 3);
  out.normalTexture = c.normalTexture;
  if (c.anyTangents && c.allTangents) out.storedTangents = c.tangents;
  MeshData corners;
  corners.attrs = Position | Normal | UV | (c.allTangents ? Tangent : 0u);
  corners.positions = std::move(c.positions);
  corners.normals = std::move(c.normals);
  corners.uvs = std::move(c.uvs);
  if (c.allTangents) corners.tangents = std::move(c.tangents);
  for (uint32_t i = 0; i < corners.positions.size(); ++i) corners.indices.push_back(i);
  if (tangents && source == TangentSource::Generated) {
    TangentMesh t = generateTangents(corners, out.faceSizes);
    out.mesh = std::move(t.mesh);
    out.cornerVertex = std::move(t.cornerVertex);
  } else {
    out.mesh = std::move(corners);
    out.cornerVertex = out.mesh.indices;
  }
  out.mesh.attrs = attrs | Position;
  if (!(attrs & Normal)) out.mesh.normals.clear();
  if (!(attrs & UV)) out.mesh.uvs.clear();
  if (!(attrs & Tangent)) out.mesh.tangents.clear();
  return out;
}

}  // namespace cglab
