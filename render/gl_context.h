#pragma once
// An offscreen OpenGL 3.3+ core context (OSMesa, llvmpipe: no display, no GPU) drawing into an
// RGBA buffer of its own, row 0 at the top. Only the thread that made it current may call GL.
// Kept behind this small class because Mesa dropped OSMesa in 25.1: EGL surfaceless with a
// framebuffer object is the replacement on newer systems.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace droplab {

class GlContext {
 public:
  // nullptr and a reason in `error` when no context can be made.
  static std::unique_ptr<GlContext> Create(int width, int height, std::string* error);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  bool MakeCurrent();
  // Leaves no OSMesa context current on this thread: a window's own GL context (GLX, the same
  // Mesa underneath, sharing its dispatch) can then be made current without tripping on ours.
  static void Release();
  // Finishes drawing and returns the pixels, RGBA, rows top to bottom.
  const std::vector<std::uint8_t>& Read();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GlContext() = default;
  void* context_ = nullptr;  // OSMesaContext
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace droplab
