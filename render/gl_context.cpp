#include "gl_context.h"

#include <GL/osmesa.h>

#include "gl.h"

namespace droplab {

std::unique_ptr<GlContext> GlContext::Create(int width, int height, std::string* error) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) {
    if (error) *error = "OSMesa could not create an OpenGL 3.3 core context";
    return nullptr;
  }
  std::unique_ptr<GlContext> c(new GlContext());
  c->context_ = ctx;
  c->width_ = width;
  c->height_ = height;
  c->pixels_.assign(static_cast<size_t>(width) * height * 4, 0);
  if (!c->MakeCurrent()) {
    if (error) *error = "OSMesa could not make the context current";
    return nullptr;
  }
  return c;
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    return false;
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as images are stored
  return true;
}

void GlContext::Release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

const std::vector<std::uint8_t>& GlContext::Read() {
  glFinish();  // OSMesa fills the client buffer only here
  return pixels_;
}

}  // namespace droplab
