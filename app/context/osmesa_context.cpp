// OSMesa context. Kept apart from any GL core header: osmesa.h pulls in GL/gl.h, which
// clashes with GL/glcorearb.h used by the renderer.
#include <GL/osmesa.h>

#include <vector>

#include "context/context.h"

namespace icedem::context {

namespace {
constexpr int kFallbackMax = 16384;

GlProc osmesa_proc(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

OSMesaContext new_context() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}
}  // namespace

int osmesa_max_size() {
  static int cached = 0;
  if (cached > 0) return cached;
  cached = kFallbackMax;
  OSMesaContext prev = OSMesaGetCurrentContext();
  OSMesaContext ctx = new_context();
  if (ctx) {
    std::vector<unsigned char> px(4 * 4 * 4);
    if (OSMesaMakeCurrent(ctx, px.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      GLint mw = 0, mh = 0;
      OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
      OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
      if (mw > 0 && mh > 0) cached = mw < mh ? mw : mh;
    }
    OSMesaDestroyContext(ctx);
  }
  // Restoring a previous context needs its buffer, which we do not know here; callers
  // make their own context current again before drawing (Offscreen::make_current).
  (void)prev;
  return cached;
}

struct Offscreen::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // w * h * 4, rows bottom-up as GL writes them
};

std::unique_ptr<Offscreen> Offscreen::create(int w, int h, std::string* error) {
  const int max = osmesa_max_size();
  if (w <= 0 || h <= 0 || w > max || h > max) {
    if (error)
      *error = "size " + std::to_string(w) + "x" + std::to_string(h) +
               " is out of range: width and height must be 1.." + std::to_string(max);
    return nullptr;
  }
  std::unique_ptr<Offscreen> out(new Offscreen());
  out->impl_ = std::make_unique<Impl>();
  out->w_ = w;
  out->h_ = h;
  out->impl_->ctx = new_context();
  if (!out->impl_->ctx) {
    if (error) *error = "OSMesa could not create a 3.3 core context";
    return nullptr;
  }
  out->impl_->buffer.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
  if (!out->make_current()) {
    if (error) *error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return out;
}

Offscreen::~Offscreen() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

bool Offscreen::make_current() {
  return OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w_, h_) != 0;
}

GetProcFn Offscreen::get_proc() const {
  return &osmesa_proc;
}

}  // namespace icedem::context
