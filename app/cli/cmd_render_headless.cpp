// `icedem render` in a build without the front end (ICEDEM_FRONTEND=OFF).
#include <cstdio>

#include "cli/commands.h"

namespace icedem::cli {

int cmd_render(int, char**) {
  std::fprintf(
      stderr,
      "icedem was built without the front end (ICEDEM_FRONTEND=OFF); render is not available\n");
  return app::kExitFailed;
}

}  // namespace icedem::cli
