#pragma once
// The smooth style (View::style, README "Smooth rendering"): each colour mode drawn as a
// continuous field instead of discs. Every particle is splatted with the SPH kernel (the cubic
// spline at the snapshot's h, 2h in radius) into a float buffer, adding W s_j, W and the walls'
// W; a full-screen pass divides (a Shepard interpolation, so the field is exact where it is
// constant) and colours each pixel: the smoothed colour's 0.5 level parts the phases with an
// edge a pixel wide, scalar fields go through their colour map, walls are solid. On the GPU
// (llvmpipe here), in the renderer's own GL context.
#include <memory>

#include "frame_renderer.h"
#include "gl.h"

namespace droplab {

class SmoothStyle {
 public:
  // nullptr when the shaders or the float buffer cannot be had (GL 3.3 has both).
  static std::unique_ptr<SmoothStyle> Create();
  ~SmoothStyle();
  // Draws into the bound framebuffer, inside the scissor rectangle the caller set.
  void Draw(const Snapshot& s, const View& v, const Camera& cam, const ColourScale& scale,
            GLuint vao, GLuint vbo);

 private:
  SmoothStyle() = default;
  bool Resize(int width, int height);  // the coarse buffer of the sums
  int grid_width_ = 0, grid_height_ = 0;
  int lut_map_ = -1;  // which map lut_ holds: 0 sequential, 1 diverging, 2 cyclic
  GLuint splat_ = 0, normalize_ = 0, resolve_[3] = {0, 0, 0}, lut_ = 0;
  GLuint accum_ = 0, accum_fbo_ = 0;  // the sums, float, on the coarse grid
  GLuint field_ = 0, field_fbo_ = 0;  // the sums divided, 8-bit, filtered up by the resolve
};

// Where particle i's value lies on its mode's colour map, 0 to 1 (phase and normal modes: its
// smoothed colour, the normal being splatted apart).
float MapPosition(const Snapshot& s, int i, const View& v, const ColourScale& scale);

}  // namespace droplab
