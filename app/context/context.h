// OpenGL 3.3 core contexts for the renderer. The window and the off-screen mode differ
// only here: OSMesa renders into memory with no display; GLFW opens a window. Both hand
// the renderer a function that looks up GL entry points, so no code calls gl* directly
// (see shared/notes/stack.md: direct calls can bind to the wrong libGL).
#pragma once
#include <memory>
#include <string>

struct GLFWwindow;

namespace icedem::context {

using GlProc = void (*)();
using GetProcFn = GlProc (*)(const char* name);

// ---------------------------------------------------------------------------------------
// Off-screen (OSMesa, llvmpipe). No DISPLAY needed.

// Largest width or height OSMesa accepts (queried from a throw-away context; 16384 on
// Mesa 22 if the query fails).
int osmesa_max_size();

class Offscreen {
 public:
  // A core-profile 3.3 context drawing into a w x h RGBA buffer with depth 24, stencil 8.
  // Returns null and sets *error when the size is out of range or Mesa refuses.
  static std::unique_ptr<Offscreen> create(int w, int h, std::string* error);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  bool make_current();
  GetProcFn get_proc() const;
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  Offscreen() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int w_ = 0, h_ = 0;
};

// ---------------------------------------------------------------------------------------
// Window (GLFW). Needs a display (a real one, or xvfb-run).

class Window {
 public:
  // Opens a window with a 3.3 core context, made current, vsync on. Returns null and sets
  // *error when GLFW cannot start (no DISPLAY) or the context cannot be made.
  static std::unique_ptr<Window> create(const std::string& title, int w, int h, std::string* error);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void make_current();
  GetProcFn get_proc() const;
  GLFWwindow* handle() const { return win_; }
  bool should_close() const;
  void swap();
  void poll();
  void wait_events(double timeout_s);  // sleeps until an event or the timeout
  void framebuffer_size(int* w, int* h) const;

 private:
  Window() = default;
  GLFWwindow* win_ = nullptr;
};

}  // namespace icedem::context
