cmake_minimum_required(VERSION 3.25)
project(IceDEM VERSION 0.1.0 LANGUAGES CXX)

# The front end (render library, off-screen `icedem render`, the window) needs
# OpenGL, OSMesa, GLFW and Dear ImGui. Turn it off to build the engine and
# `icedem run` with the engine's dependencies alone.
option(ICEDEM_FRONTEND "Build the OpenGL front end (render, window)" ON)
option(ICEDEM_TESTS "Build the GoogleTest suite" ON)
option(ICEDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors for our own code; third-party headers come in as SYSTEM.
set(ICEDEM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
if(ICEDEM_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires inside std::function/std::regex under the sanitizers.
  list(APPEND ICEDEM_WARNINGS -Wno-maybe-uninitialized)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Line tables only (-g1): the sanitizers' reports keep file and line, and the build, which CI
  # makes beside the normal one on 2 cores, takes a quarter less time than with full -g.
  string(REPLACE "-g" "-g1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(nlohmann_json REQUIRED)

add_subdirectory(engine)
add_subdirectory(app)

if(ICEDEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
