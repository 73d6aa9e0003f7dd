// The headless build carries no GUI libraries (issue 5). `ldd` on the icedem binary must never
// list GLFW or X11 (even the default build, whose front end renders offscreen through OSMesa,
// needs neither). When the binary was built without the front end (`icedem render` then says
// "built without the front end" and exits 1) it must list no OpenGL or OSMesa either.
// ICEDEM_HEADLESS_BINARY, if set, names another (headless) build to check the same way.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "run_helpers.h"

namespace icedem::test {

namespace {

std::string capture(const std::string& cmd, int* code) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) {
    *code = -1;
    return out;
  }
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = ::pclose(p);
  *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

bool lists(const std::string& ldd, const std::string& lib) {
  return ldd.find(lib) != std::string::npos;
}

void check_binary(const std::string& bin, bool must_be_headless) {
  int code = 0;
  const std::string ldd = capture("ldd " + bin, &code);
  ASSERT_EQ(code, 0) << "ldd " << bin << ": " << ldd;
  ASSERT_NE(ldd.find("libc.so"), std::string::npos) << ldd;  // ldd really listed the libraries
  EXPECT_FALSE(lists(ldd, "libglfw")) << ldd;
  EXPECT_FALSE(lists(ldd, "libX11")) << ldd;
  const std::string render = capture(bin + " render", &code);
  const bool headless = render.find("built without the front end") != std::string::npos;
  if (headless) {
    EXPECT_EQ(code, 1) << render;
  }
  if (must_be_headless) {
    EXPECT_TRUE(headless) << bin << " render: " << render;
  }
  if (headless) {
    EXPECT_FALSE(lists(ldd, "libGL")) << ldd;
    EXPECT_FALSE(lists(ldd, "libOSMesa")) << ldd;
    EXPECT_FALSE(lists(ldd, "libEGL")) << ldd;
  }
}

}  // namespace

TEST(HeadlessLibraries, TheBinaryLinksNoWindowSystemAndHeadlessNoGl) {
  check_binary(ICEDEM_BINARY, false);
}

TEST(HeadlessLibraries, AHeadlessBuildNamedByEnvironmentLinksNoGl) {
  const char* bin = std::getenv("ICEDEM_HEADLESS_BINARY");
  if (!bin || !*bin) {
    GTEST_SKIP() << "ICEDEM_HEADLESS_BINARY not set: no separate headless build to check";
  }
  check_binary(bin, true);
}

}  // namespace icedem::test
