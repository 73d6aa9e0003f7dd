# The engine: DEM state, models and stepping. No OpenGL, GLFW or ImGui in here.
file(GLOB ICEDEM_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(icedem_engine STATIC ${ICEDEM_ENGINE_SOURCES})
target_include_directories(icedem_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(icedem_engine PRIVATE ${ICEDEM_WARNINGS})
# The engine never reads errno: without this, every std::sqrt carries a test and a call
# path for a negative argument (the result is the same NaN either way).
target_compile_options(icedem_engine PRIVATE -fno-math-errno)
# No fused multiply-adds anywhere in the engine: the hot loops' AVX2 and AVX-512 versions
# (core/hot_loop.h) must round exactly as the baseline x86-64 code does.
target_compile_options(icedem_engine PRIVATE -ffp-contract=off)
target_link_libraries(icedem_engine
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE assimp::assimp PkgConfig::TOMLPP nlohmann_json::nlohmann_json Eigen3::Eigen)
