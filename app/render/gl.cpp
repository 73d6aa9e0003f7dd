#include "render/gl.h"

#include "render/imgui_gl3.h"

namespace icedem::gl {

#define ICEDEM_GL_DEFINE(name, type) PFNGL##type##PROC name = nullptr;
ICEDEM_GL_FUNCTIONS(ICEDEM_GL_DEFINE)
#undef ICEDEM_GL_DEFINE

bool load(context::GetProcFn get_proc, std::string* error) {
#define ICEDEM_GL_LOAD(fn, type)                                      \
  fn = reinterpret_cast<PFNGL##type##PROC>(get_proc("gl" #fn));       \
  if (!fn) {                                                          \
    if (error) *error = "OpenGL function gl" #fn " is not available"; \
    return false;                                                     \
  }
  ICEDEM_GL_FUNCTIONS(ICEDEM_GL_LOAD)
#undef ICEDEM_GL_LOAD
  if (!imgui_gl3_load(get_proc)) {
    if (error) *error = "the ImGui OpenGL 3 backend could not load its functions";
    return false;
  }
  return true;
}

}  // namespace icedem::gl
