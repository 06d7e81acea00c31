#include "smooth_style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "colour_maps.h"
#include "engine/kernel.h"
#include "gl_program.h"
#include "overlays.h"

namespace droplab {
namespace {

// Each particle a point sprite 4h wide on the coarse grid (about 8 texels: point sprites cost
// llvmpipe less to set up than quads); `value` is (s1, s2, 1 for a wall particle).
const char* kSplatVs = R"(#version 330 core
layout(location = 0) in vec2 centre;
layout(location = 1) in vec3 value;
uniform float size;
out vec3 vvalue;
void main() {
  gl_Position = vec4(centre, 0.0, 1.0);
  gl_PointSize = size;
  vvalue = value;
})";
// A GLSL float literal of `v` (one of the kernel's coefficients: short and exact in decimal).
std::string Glsl(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
}

// The 2D cubic spline of engine/kernel.h, written from its coefficients, normalised so that it
// sums to about 1 over a lattice of spacing dx (the caller's `norm`, dx^2 sigma / h^2).
std::string SplatFs() {
  return R"(#version 330 core
in vec3 vvalue;
uniform float norm;
out vec4 frag;
void main() {
  float r = 4.0 * length(gl_PointCoord - vec2(0.5));  // in units of h
  if (r >= 2.0) discard;
  float t = 2.0 - r;
  float w = norm * (r < 1.0 ? 1.0 - )" +
         Glsl(kSplineInnerQ2) + " * r * r + " + Glsl(kSplineInnerQ3) +
         " * r * r * r : " + Glsl(kSplineOuter) + R"( * t * t * t);
  frag = vvalue.z > 0.5 ? vec4(0.0, 0.0, 0.0, w) : vec4(w * vvalue.x, w * vvalue.y, w, 0.0);
})";
}
const char* kScreenVs = R"(#version 330 core
layout(location = 0) in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); })";
// On the coarse grid: the sums divided, into 8-bit channels that the full-size pass can have
// filtered by the texture unit (llvmpipe filters float textures slowly, bytes fast).
// r, g: the field (phase and scalar modes: s in r; normal: the normal's x and y, halved and
// shifted into 0-1); b: how much fluid or wall there is (the sum of the weights, to 1); a: the
// walls' share of it.
const char* kNormalizeFs = R"(#version 330 core
uniform sampler2D accum;
out vec4 frag;
void main() {
  vec4 a = texelFetch(accum, ivec2(gl_FragCoord.xy), 0);
  float fluid = a.b, wall = a.a, total = fluid + wall;
  vec2 field = fluid > 1e-9 ? a.rg / fluid : vec2(0.0);
  frag = vec4(field.x, field.y, min(total, 1.0), total > 1e-9 ? wall / total : 0.0);
})";
// One program a kind of mode (MODE 0 phase, 1 normal, 2 a scalar map through `lut`), since
// llvmpipe runs every side of a branch. `scale` is pixels a texel of `field`. The background
// is mixed in here rather than blended.
const char* kResolveFs = R"(
uniform sampler2D field;
uniform sampler2D lut;
uniform vec2 field_size;
uniform float scale;
uniform vec3 main_colour, other_colour, wall_colour, dim_colour, background;
out vec4 frag;
const float kPi = 3.14159265358979;
void main() {
  vec4 a = texture(field, gl_FragCoord.xy / (scale * field_size));
  vec4 d = max(0.7 * fwidth(a), vec4(1e-3));
#if MODE == 0
  float e = d.r;
  vec3 c = mix(other_colour, main_colour, smoothstep(0.5 - e, 0.5 + e, a.r));
#elif MODE == 1
  vec2 n = 2.0 * a.rg - 1.0;
  float hue = atan(n.y, n.x) / (2.0 * kPi) + 0.5;
  vec3 c = mix(dim_colour, texelFetch(lut, ivec2(int(hue * 255.0 + 0.5), 0), 0).rgb,
               clamp(2.0 * length(n), 0.0, 1.0));
#else
  vec3 c = texelFetch(lut, ivec2(int(a.r * 255.0 + 0.5), 0), 0).rgb;
#endif
  // The walls solid, their edge against the fluid a pixel wide; where there is neither (the
  // walls' outer edge), the background, over the kernel's edge.
  float w = d.a;
  c = mix(c, wall_colour, smoothstep(0.5 - w, 0.5 + w, a.a));
  frag = vec4(mix(background, c, smoothstep(0.15, 0.45, a.b)), 1.0);
})";

void Uniform(GLuint program, const char* name, const Rgb& c) {
  glUniform3f(glGetUniformLocation(program, name), c[0] / 255.f, c[1] / 255.f, c[2] / 255.f);
}

}  // namespace

float MapPosition(const Snapshot& s, int i, const View& v, const ColourScale& sc) {
  if (v.mode == ColourMode::kPhase || v.mode == ColourMode::kNormal ||
      v.mode == ColourMode::kColour)
    return static_cast<float>(s.cbar[i]);  // the colour map's own range, 0 to 1
  const double x = ScalarField(s, i, v.mode);
  const double t = sc.diverging ? 0.5 * (x / sc.hi + 1) : (x - sc.lo) / (sc.hi - sc.lo);
  return static_cast<float>(std::clamp(t, 0.0, 1.0));
}

std::unique_ptr<SmoothStyle> SmoothStyle::Create() {
  std::unique_ptr<SmoothStyle> r(new SmoothStyle());
  r->splat_ = CompileProgram(kSplatVs, SplatFs().c_str());
  r->normalize_ = CompileProgram(kScreenVs, kNormalizeFs);
  bool ok = r->splat_ && r->normalize_;
  for (int mode = 0; mode < 3; ++mode) {
    const std::string source =
        "#version 330 core\n#define MODE " + std::to_string(mode) + "\n" + kResolveFs;
    r->resolve_[mode] = CompileProgram(kScreenVs, source.c_str());
    ok = ok && r->resolve_[mode];
  }
  if (!ok) return nullptr;
  glGenTextures(1, &r->accum_);
  glGenTextures(1, &r->field_);
  glGenFramebuffers(1, &r->accum_fbo_);
  glGenFramebuffers(1, &r->field_fbo_);
  if (!r->Resize(1, 1)) return nullptr;  // the buffers can be had; Draw sizes them
  glGenTextures(1, &r->lut_);
  return r;
}

SmoothStyle::~SmoothStyle() = default;  // the context goes with the renderer

namespace {
bool Attach(GLuint fbo, GLuint texture, GLint format, GLenum type, int width, int height,
            GLint filter) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, GL_RGBA, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ok;
}
}  // namespace

bool SmoothStyle::Resize(int width, int height) {
  if (width == grid_width_ && height == grid_height_) return true;
  grid_width_ = width;
  grid_height_ = height;
  return Attach(accum_fbo_, accum_, GL_RGBA32F, GL_FLOAT, width, height, GL_NEAREST) &&
         Attach(field_fbo_, field_, GL_RGBA8, GL_UNSIGNED_BYTE, width, height, GL_LINEAR);
}

void SmoothStyle::Draw(const Snapshot& s, const View& v, const Camera& cam,
                       const ColourScale& scale, GLuint vao, GLuint vbo) {
  // The map of this mode as a 256-entry texture (the same colours the particle style uses),
  // made again only when the map changes.
  const int map = v.mode == ColourMode::kNormal ? 2 : scale.diverging ? 1 : 0;
  if (map != lut_map_) {
    std::vector<std::uint8_t> lut(256 * 3);
    for (int k = 0; k < 256; ++k) {
      const double t = k / 255.0;
      const Rgb c = map == 2   ? Cyclic((t - 0.5) * 2 * std::numbers::pi)
                    : map == 1 ? Diverging(2 * t - 1)
                               : Sequential(t);
      std::copy(c.begin(), c.end(), lut.begin() + 3 * k);
    }
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, lut_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, lut.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE0);
    lut_map_ = map;
  }
  // The phases either side of the 0.5 level: the main one, and the other (of two).
  const int main = s.main_phase;
  const int other = main == 0 && s.phase_names.size() > 1 ? 1 : 0;

  // The sums are smooth on the kernel's scale, so they are added up on a coarser grid, a
  // texel about 0.75 dx across, and filtered back up: the splats' cost falls with the square
  // of that, and the edges are found again at the frame's own pixels.
  const int k = std::clamp(static_cast<int>(0.75 * s.dx * cam.ppm), 1, 64);
  const int aw = (v.width + k - 1) / k, ah = (v.height + k - 1) / k;
  if (!Resize(aw, ah)) return;

  // Splats: a point sprite a particle, walls and fluid alike, in index order, each its centre on
  // the coarse grid (texel (i, j) covers the frame's pixels [i k, (i + 1) k) from the left and [j
  // k, (j + 1) k) from the bottom, as gl_FragCoord counts them) and its value.
  std::vector<float> splats;
  splats.reserve(static_cast<size_t>(s.size()) * 5);
  for (int i = 0; i < s.size(); ++i) {
    const bool wall = s.wall[i] != 0;
    float a = 0, b = 0;
    if (!wall) {
      if (v.mode == ColourMode::kNormal) {
        // Halved and shifted into 0-1, as the 8-bit field keeps it; an unreliable normal
        // counts as none (0.5, 0.5), which dims the colour.
        a = b = 0.5f;
        if (s.reliable[i]) {
          const Vec2 n = s.normal[i].normalized();
          a = static_cast<float>(0.5 * n.x() + 0.5), b = static_cast<float>(0.5 * n.y() + 0.5);
        }
      } else {
        a = MapPosition(s, i, v, scale);
      }
    }
    const Vec2 p = cam.ToPixel(s.pos[i]);
    splats.insert(splats.end(), {static_cast<float>(2 * p.x() / (aw * k) - 1),
                                 static_cast<float>(2 * (v.height - p.y()) / (ah * k) - 1), a, b,
                                 wall ? 1.0f : 0.0f});
  }
  const double reach = 2 * s.h * cam.ppm;  // the kernel's radius, pixels
  GLint scissor[4];
  glGetIntegerv(GL_SCISSOR_BOX, scissor);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, accum_fbo_);
  // The coarse grid spans (aw k, ah k) pixels, a little more than the frame: the same NDC
  // square drawn onto it.
  glViewport(0, 0, aw, ah);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glUseProgram(splat_);
  const double sigma = 10.0 / (7.0 * std::numbers::pi);
  glUniform1f(glGetUniformLocation(splat_, "norm"),
              static_cast<float>(sigma * s.dx * s.dx / (s.h * s.h)));
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glUniform1f(glGetUniformLocation(splat_, "size"), static_cast<float>(2 * reach / k));
  glBufferData(GL_ARRAY_BUFFER, splats.size() * sizeof(float), splats.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glDisableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glDrawArrays(GL_POINTS, 0, s.size());
  glDisable(GL_BLEND);

  // The sums divided, on the coarse grid.
  const float screen[] = {-1, -1, 3, -1, -1, 3};
  glBufferData(GL_ARRAY_BUFFER, sizeof screen, screen, GL_STREAM_DRAW);
  glDisableVertexAttribArray(1);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindFramebuffer(GL_FRAMEBUFFER, field_fbo_);
  glUseProgram(normalize_);
  glUniform1i(glGetUniformLocation(normalize_, "accum"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, accum_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // The colours, over the frame, inside the caller's scissor.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, v.width, v.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
  const GLuint resolve = resolve_[v.mode == ColourMode::kPhase    ? 0
                                  : v.mode == ColourMode::kNormal ? 1
                                                                  : 2];
  glUseProgram(resolve);
  glUniform1i(glGetUniformLocation(resolve, "field"), 0);
  glUniform1i(glGetUniformLocation(resolve, "lut"), 1);
  glUniform2f(glGetUniformLocation(resolve, "field_size"), static_cast<float>(aw),
              static_cast<float>(ah));
  glUniform1f(glGetUniformLocation(resolve, "scale"), static_cast<float>(k));
  Uniform(resolve, "main_colour", PhaseColour(main));
  Uniform(resolve, "other_colour", PhaseColour(other));
  Uniform(resolve, "wall_colour", kWallGrey);
  Uniform(resolve, "dim_colour", kDimmed);
  Uniform(resolve, "background", kBackground);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, field_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, lut_);
  glActiveTexture(GL_TEXTURE0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace droplab
