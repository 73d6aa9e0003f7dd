# Fails, listing the files, when a C++ source of the project does not follow the checked-in
# .clang-format. Run by CTest as Format.EverySourceFileFollowsTheCheckedInClangFormat:
#   cmake -DCLANG_FORMAT=<path> -DROOT=<source dir> -P check_format.cmake
# app/render/third_party holds a modified copy of an ImGui backend, kept in its own style
# (its .clang-format disables formatting, so clang-format passes it unchanged).
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format was not found when CMake configured the build; "
                      "scripts/install-deps.sh installs it (Debian package clang-format)")
endif()
file(GLOB_RECURSE sources LIST_DIRECTORIES false
  ${ROOT}/app/*.cpp ${ROOT}/app/*.h ${ROOT}/engine/*.cpp ${ROOT}/engine/*.h
  ${ROOT}/tests/*.cpp ${ROOT}/tests/*.h)
list(LENGTH sources count)
if(count LESS 100)
  message(FATAL_ERROR "found only ${count} sources under ${ROOT}: wrong ROOT?")
endif()
set(bad "")
foreach(f IN LISTS sources)
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${f}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH rel ${ROOT} ${f})
    string(APPEND bad "  ${rel}\n")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "these files do not follow .clang-format (fix: clang-format -i FILE):\n${bad}")
endif()
message(STATUS "${count} sources follow .clang-format")
