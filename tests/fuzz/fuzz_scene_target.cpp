// libFuzzer target for the scene reader (not part of the main build; see scripts/fuzz.sh).
// Any exception other than SceneError, or a SceneError with an empty message, is a bug.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Known slowness (tests/fuzz/scene/slow-long-unknown-key.toml): an unknown key of L bytes
  // costs O(L x total key length) in unknown_key_message. Skip lines over 4 KiB unless
  // ICEDEM_FUZZ_LONG_KEYS is set, so libFuzzer looks for other problems.
  // Known: a NUL byte (or "[@]": any non-key character) in a table header trips TOML_ASSERT_ASSUME
  // in toml++ 3.3.0's parse_key (abort without NDEBUG; __builtin_assume, i.e. undefined behaviour,
  // with clang and NDEBUG). tests/fuzz/scene/known-bad/. Skipped unless ICEDEM_FUZZ_NUL is set.
  if (!std::getenv("ICEDEM_FUZZ_NUL"))
    for (size_t k = 0; k < size; ++k)
      if (data[k] == 0) return 0;
  if (!std::getenv("ICEDEM_FUZZ_LONG_KEYS")) {
    size_t run = 0;
    for (size_t k = 0; k < size; ++k)
      if ((run = data[k] == '\n' ? 0 : run + 1) > 4096) return 0;
  }
  static const std::string path = "/tmp/icedem-fuzz-scene-" + std::to_string(getpid()) + ".toml";
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    icedem::load_scene(path);
  } catch (const icedem::SceneError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  // Also as a --set value.
  try {
    icedem::Params p;
    icedem::apply_override(
        p, "ice.thickness=" + std::string(reinterpret_cast<const char*>(data), size));
  } catch (const icedem::SceneError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
