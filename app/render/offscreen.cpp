#include "render/offscreen.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>

#include "context/context.h"
#include "render/gl.h"
#include "render/image.h"
#include "render/overlay.h"

namespace icedem::render {

struct OffscreenCanvas::Impl {
  std::unique_ptr<context::Offscreen> ctx;
  ImGuiContext* imgui = nullptr;
  ImGuiContext* prev_imgui = nullptr;
  Renderer renderer;
  bool renderer_ready = false;
  bool in_frame = false;
};

int OffscreenCanvas::max_size() {
  return context::osmesa_max_size();
}

std::unique_ptr<OffscreenCanvas> OffscreenCanvas::create(int w, int h, std::string* error,
                                                         float font_px) {
  std::unique_ptr<OffscreenCanvas> c(new OffscreenCanvas());
  c->impl_ = std::make_unique<Impl>();
  c->w_ = w, c->h_ = h;
  std::string err;
  c->impl_->ctx = context::Offscreen::create(w, h, &err);
  if (!c->impl_->ctx) {
    if (error) *error = err;
    return nullptr;
  }
  if (!gl::load(c->impl_->ctx->get_proc(), &err)) {
    if (error) *error = err;
    return nullptr;
  }
  // Our own ImGui context, so a canvas can live beside the window's or another canvas.
  ImGuiContext* prev = ImGui::GetCurrentContext();
  c->impl_->imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(c->impl_->imgui);
  if (font_px <= 0) font_px = std::clamp(float(std::min(w, h)) / 40.0f, 13.0f, 22.0f);
  setup_imgui(font_px);
  const bool ok = ImGui_ImplOpenGL3_Init("#version 330 core");
  ImGui::SetCurrentContext(prev);
  if (!ok) {
    if (error) *error = "the ImGui OpenGL 3 backend failed to start";
    return nullptr;
  }
  return c;
}

OffscreenCanvas::~OffscreenCanvas() {
  if (!impl_ || !impl_->imgui) return;
  impl_->ctx->make_current();
  ImGuiContext* prev = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(impl_->imgui);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(impl_->imgui);
  ImGui::SetCurrentContext(prev == impl_->imgui ? nullptr : prev);
}

void OffscreenCanvas::begin() {
  impl_->ctx->make_current();
  // Another context may have loaded different entry points in between (a window).
  gl::load(impl_->ctx->get_proc(), nullptr);
  impl_->prev_imgui = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(impl_->imgui);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(w_), float(h_));
  io.DeltaTime = 1.0f / 30.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  impl_->in_frame = true;
}

FrameInfo OffscreenCanvas::draw_scene(const StateView& view, const Camera& cam,
                                      const RenderOptions& opt) {
  if (!impl_->renderer_ready) {
    std::string err;
    impl_->renderer_ready = impl_->renderer.init(&err);
    if (!impl_->renderer_ready) return {};
  }
  return impl_->renderer.draw(view, cam, opt, w_, h_);
}

void OffscreenCanvas::clear(float r, float g, float b) {
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::Viewport(0, 0, w_, h_);
  gl::ClearColor(r, g, b, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

ImDrawList* OffscreenCanvas::overlay() {
  return ImGui::GetForegroundDrawList();
}

void OffscreenCanvas::end(std::vector<uint8_t>* rgba) {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  gl::Finish();
  Renderer::read_pixels(w_, h_, rgba);
  ImGui::SetCurrentContext(impl_->prev_imgui);
  impl_->in_frame = false;
}

bool OffscreenCanvas::end_png(const std::string& path, std::string* error) {
  std::vector<uint8_t> rgba;
  end(&rgba);
  return write_png(path, w_, h_, rgba, error);
}

}  // namespace icedem::render
