#include "common/commands/tangents_cmd.h"

#include <charconv>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/commands/command_line.h"
#include "common/i18n/text.h"
#include "common/params/params.h"
#include "common/scene/mesh_file.h"

namespace cglab {

namespace {

// The shortest decimal that reads back as the float, so the JSON shows 0.1 rather than 0.10000000149011612.
double shortest(float x) {
  char text[32];
  const char* end = std::to_chars(text, text + sizeof text, x).ptr;
  double d = 0;
  std::from_chars(text, end, d);
  return d;
}

template <int N>
nlohmann::ordered_json numbers(const glm::vec<N, float>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int k = 0; k < N; ++k) a.push_back(shortest(v[k]));
  return a;
}

// Calls row(face, corner, vertex) for every file corner, in file order.
template <class Row>
void forEachCorner(const FileMesh& obj, Row row) {
  size_t corner = 0;
  for (size_t face = 0; face < obj.faceSizes.size(); ++face)
    for (unsigned k = 0; k < obj.faceSizes[face]; ++k) row(face, k, obj.cornerVertex[corner++]);
}

// One corner an output line, so the array reads (and greps) like the table.
void printJson(const FileMesh& obj) {
  const MeshData& m = obj.mesh;
  const char* separator = "[\n";
  forEachCorner(obj, [&](size_t face, unsigned corner, uint32_t v) {
    const nlohmann::ordered_json row = {{"face", face},
                                        {"corner", corner},
                                        {"position", numbers(m.positions[v])},
                                        {"normal", numbers(m.normals[v])},
                                        {"uv", numbers(m.uvs[v])},
                                        {"tangent", numbers(m.tangents[v])}};
    std::cout << separator << "  " << row.dump();
    separator = ",\n";
  });
  std::cout << "\n]\n";
}

void printTable(const FileMesh& obj) {
  const MeshData& m = obj.mesh;
  std::printf("%4s %6s  %-29s  %-29s  %-19s  %s\n", "face", "corner", "position", "normal", "uv", "tangent (xyz, w)");
  forEachCorner(obj, [&](size_t face, unsigned corner, uint32_t v) {
    const glm::vec3 p = m.positions[v], n = m.normals[v];
    const glm::vec2 uv = m.uvs[v];
    const glm::vec4 t = m.tangents[v];
    std::printf("%4zu %6u  %9.5f %9.5f %9.5f  %9.5f %9.5f %9.5f  %9.5f %9.5f  %9.5f %9.5f %9.5f %+3.0f\n", face, corner,
                p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y, t.x, t.y, t.z, t.w);
  });
}

}  // namespace

int runTangentsCmd(const std::vector<std::string>& args) {
  CLI::App app("The tangent frame generated for every face corner of a mesh, in file order.", "cglab tangents");
  describeCommand(app);
  std::vector<std::string> files;
  bool json = false;
  app.add_option("file", files, "the mesh: .obj, .gltf or .glb")->type_name("FILE");
  addJsonFlag(app, json);
  if (!parseCommand(app, args)) return 0;
  if (files.empty()) throw InputError(tr("tangents needs a mesh file; see cglab tangents --help"));
  if (files.size() > 1)
    throw InputError(trf("tangents takes one mesh file, got '%s' and '%s'; see cglab tangents --help", files[0].c_str(),
                         files[1].c_str()));
  const FileMesh obj = loadMeshFile(files[0], Position | Normal | UV | Tangent);
  if (json) printJson(obj);
  else printTable(obj);
  return 0;
}

}  // namespace cglab
