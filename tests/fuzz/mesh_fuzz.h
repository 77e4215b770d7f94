// What the mesh fuzz targets share: any bytes, written to a file with the given extension, read as a mesh
// with every attribute, tangents generated and then stored. A clear InputError is the only acceptable
// failure; a crash, a sanitizer report, another exception or an inconsistent mesh is a bug (each one found
// became a unit test in tests/unit/tangents_test.cpp).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>

#include <unistd.h>

#include "common/params/params.h"
#include "common/scene/mesh_file.h"

inline int fuzzMeshFile(const uint8_t* data, size_t size, const char* ext) {
  const char* dir = std::getenv("TMPDIR");  // the readers take paths: a file of this process's own
  const std::string path = std::string(dir && *dir ? dir : "/tmp") + "/cglab_fuzz_" + std::to_string(getpid()) + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size)) std::abort();
  std::fclose(f);
  const unsigned all = cglab::Position | cglab::Normal | cglab::UV | cglab::Tangent;
  for (cglab::TangentSource source : {cglab::TangentSource::Generated, cglab::TangentSource::Stored}) {
    try {
      const cglab::FileMesh m = cglab::loadMeshFile(path, all, source);
      if (m.cornerVertex.size() != std::accumulate(m.faceSizes.begin(), m.faceSizes.end(), size_t(0))) std::abort();
      for (uint32_t v : m.mesh.indices)
        if (v >= m.mesh.vertexCount()) std::abort();
      if (m.mesh.tangents.size() != m.mesh.vertexCount()) std::abort();
    } catch (const cglab::InputError&) {
    }
  }
  std::remove(path.c_str());
  return 0;
}
