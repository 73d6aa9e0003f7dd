// libFuzzer target for the hull-mesh reader (not part of the main build; scripts/fuzz.sh).
// The input's format is sniffed (ply / solid / binary STL size / else OBJ) so that the
// corpus of tests/fuzz/mesh can seed it. Any exception other than MeshError, or a MeshError
// whose message lacks the path, is a bug. Known assimp bugs: tests/fuzz/mesh/known-bad/.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "geometry/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string base = "/tmp/icedem-fuzz-mesh-" + std::to_string(getpid());
  std::string ext = ".obj";
  if (size >= 3 && std::memcmp(data, "ply", 3) == 0)
    ext = ".ply";
  else if (size >= 5 && std::memcmp(data, "solid", 5) == 0)
    ext = ".stl";
  else if (size >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, data + 80, 4);
    if (84 + 50ull * n == size) ext = ".stl";
  }
  // Known endless loop in assimp's PLY header parser (tests/fuzz/mesh/known-bad): skip.
  if (ext == ".ply" && !std::getenv("ICEDEM_FUZZ_PLY_HANGS") &&
      std::string(reinterpret_cast<const char*>(data), size).find("end_header") ==
          std::string::npos)
    return 0;
  const std::string path = base + ext;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    icedem::load_mesh(path);
  } catch (const icedem::MeshError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();
  }
  return 0;
}
