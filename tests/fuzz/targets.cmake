# The libFuzzer targets, one line each:
#   cglab_fuzz_target(NAME SOURCE [SOURCES repo files...] [CORPUS folders...])
# SOURCE (in tests/fuzz) defines LLVMFuzzerTestOneInput; SOURCES are the repository files it exercises.
# The function has two meanings: in tests/fuzz/CMakeLists.txt (the clang build) it builds the fuzzer, in
# tests/CMakeLists.txt it registers the CTest test `fuzz.NAME` (label fuzz) that runs it for a bounded time
# on tests/fuzz/corpus/NAME (committed seeds) plus the CORPUS folders (files no one here wrote).
set(CGLAB_MESH_SOURCES common/scene/obj.cpp common/scene/gltf.cpp common/scene/gltf_schema.cpp common/scene/mesh_file.cpp
    common/scene/tangents.cpp common/scene/geometry.cpp tests/fuzz/mesh_parsers_impl.cpp)
cglab_fuzz_target(obj_fuzz obj_fuzz.cpp SOURCES ${CGLAB_MESH_SOURCES}
                  CORPUS /usr/share/assimp/models/OBJ /usr/share/assimp/models/invalid)
cglab_fuzz_target(gltf_fuzz gltf_fuzz.cpp SOURCES ${CGLAB_MESH_SOURCES}
                  CORPUS /usr/share/assimp/models/glTF2)
