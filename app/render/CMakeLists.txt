# The front end: one renderer (icedem_render) used by the window (app/gui) and by the
# off-screen `icedem render`; they differ only in the GL context (app/context).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 3.3 REQUIRED)

get_filename_component(ICEDEM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(ICEDEM_SHADER_DIR ${ICEDEM_ROOT}/shaders)

# Debian ships ImGui backends as sources; the opengl3 one is built here with a custom
# loader (the prebuilt one fails under OSMesa). Third-party code: no warning flags.
find_file(IMGUI_OPENGL3_SOURCE imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
add_library(icedem_imgui_gl3 STATIC ${CMAKE_CURRENT_SOURCE_DIR}/third_party/imgui_impl_opengl3_custom.cpp)
target_compile_definitions(icedem_imgui_gl3 PRIVATE IMGUI_OPENGL3_SOURCE="${IMGUI_OPENGL3_SOURCE}")
target_include_directories(icedem_imgui_gl3 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(icedem_imgui_gl3 SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(icedem_imgui_gl3 PUBLIC PkgConfig::IMGUI)
if(ICEDEM_SANITIZE)
  # Debian's imgui 1.86 loader declares `GL3WglProc ptr[53]` but loads 54 names into it (the
  # union's struct holds all 54, so the write stays inside the object); UBSan's bounds check
  # flags it. Off for this third-party file only; every other check stays on.
  target_compile_options(icedem_imgui_gl3 PRIVATE -fno-sanitize=bounds)
endif()

# GL contexts: OSMesa (off-screen) and GLFW (window), one library each, so `icedem` links no
# GLFW or X11 even where the linker keeps every named library (GCC drops --as-needed under
# -fsanitize, for one).
add_library(icedem_context_osmesa STATIC ${ICEDEM_ROOT}/app/context/osmesa_context.cpp)
target_include_directories(icedem_context_osmesa PUBLIC ${ICEDEM_ROOT}/app)
target_compile_options(icedem_context_osmesa PRIVATE ${ICEDEM_WARNINGS})
target_link_libraries(icedem_context_osmesa PUBLIC PkgConfig::OSMESA)

add_library(icedem_context_glfw STATIC ${ICEDEM_ROOT}/app/context/glfw_context.cpp)
target_include_directories(icedem_context_glfw PUBLIC ${ICEDEM_ROOT}/app)
target_compile_options(icedem_context_glfw PRIVATE ${ICEDEM_WARNINGS})
target_link_libraries(icedem_context_glfw PUBLIC glfw)

# Shaders from shaders/ embedded as strings at build time.
file(GLOB ICEDEM_SHADERS CONFIGURE_DEPENDS ${ICEDEM_SHADER_DIR}/*.vert ${ICEDEM_SHADER_DIR}/*.frag)
set(ICEDEM_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${ICEDEM_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${ICEDEM_SHADER_DIR} -DOUT=${ICEDEM_SHADERS_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${ICEDEM_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/")

add_library(icedem_render STATIC
  camera.cpp colormap.cpp gl.cpp image.cpp offscreen.cpp overlay.cpp plot.cpp renderer.cpp
  synthetic.cpp ${ICEDEM_SHADERS_CPP})
target_include_directories(icedem_render PUBLIC ${ICEDEM_ROOT}/app)
target_compile_options(icedem_render PRIVATE ${ICEDEM_WARNINGS})
target_compile_definitions(icedem_render PUBLIC ICEDEM_SHADER_SOURCE_DIR="${ICEDEM_SHADER_DIR}")
# Order matters: our backend before libimgui.a, imgui before stb (stack.md).
target_link_libraries(icedem_render PUBLIC icedem_engine icedem_context_osmesa icedem_imgui_gl3
  PkgConfig::IMGUI PkgConfig::STB)

# Benchmark: one 1280x720 frame of 100,000 spheres off-screen, median of several.
add_executable(icedem_render_bench bench/render_bench.cpp)
target_compile_options(icedem_render_bench PRIVATE ${ICEDEM_WARNINGS})
target_link_libraries(icedem_render_bench PRIVATE icedem_render)
