# `icedem-gui [SCENE]`: the interactive window. Same renderer as `icedem render`; only the
# GL context differs (GLFW here, OSMesa there).
add_executable(icedem-gui main.cpp script.cpp sim_runner.cpp)
target_compile_options(icedem-gui PRIVATE ${ICEDEM_WARNINGS})
target_compile_definitions(icedem-gui PRIVATE ICEDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(icedem-gui PRIVATE icedem_app_common icedem_render icedem_context_glfw)
