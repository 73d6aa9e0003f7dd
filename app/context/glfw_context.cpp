// GLFW window context. GLFW_INCLUDE_NONE keeps every GL header out of this file.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "context/context.h"

namespace icedem::context {

namespace {
std::string g_glfw_error;
void on_glfw_error(int code, const char* what) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + what;
}
GlProc glfw_proc(const char* name) {
  return glfwGetProcAddress(name);
}
}  // namespace

std::unique_ptr<Window> Window::create(const std::string& title, int w, int h, std::string* error) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    if (error) *error = "cannot start GLFW (no DISPLAY? try xvfb-run): " + g_glfw_error;
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  GLFWwindow* win = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
  if (!win) {
    if (error) *error = "cannot open a window with an OpenGL 3.3 core context: " + g_glfw_error;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  std::unique_ptr<Window> out(new Window());
  out->win_ = win;
  return out;
}

Window::~Window() {
  if (win_) glfwDestroyWindow(win_);
  glfwTerminate();
}

void Window::make_current() {
  glfwMakeContextCurrent(win_);
}
GetProcFn Window::get_proc() const {
  return &glfw_proc;
}
bool Window::should_close() const {
  return glfwWindowShouldClose(win_) != 0;
}
void Window::swap() {
  glfwSwapBuffers(win_);
}
void Window::poll() {
  glfwPollEvents();
}
void Window::wait_events(double timeout_s) {
  glfwWaitEventsTimeout(timeout_s);
}
void Window::framebuffer_size(int* w, int* h) const {
  glfwGetFramebufferSize(win_, w, h);
}

}  // namespace icedem::context
