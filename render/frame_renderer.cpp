#include "frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "font.h"
#include "gl.h"
#include "gl_context.h"
#include "gl_program.h"
#include "imgui_draw.h"
#include "overlays.h"
#include "smooth_style.h"

namespace droplab {
namespace {

const char* kPointVs = R"(#version 330 core
layout(location = 0) in vec2 pos;
layout(location = 1) in vec3 colour;
uniform float size;
out vec3 c;
void main() { gl_Position = vec4(pos, 0.0, 1.0); gl_PointSize = size; c = colour; })";
const char* kPointFs = R"(#version 330 core
in vec3 c;
out vec4 frag;
void main() {
  if (length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  frag = vec4(c, 1.0);
})";
}  // namespace

WorldRect DomainWithWalls(const Snapshot& s) {
  WorldRect r{s.domain_min.x(), s.domain_min.y(), s.domain_max.x(), s.domain_max.y()};
  for (const Vec2& p : s.pos) {
    r.x0 = std::min(r.x0, p.x() - 0.5 * s.dx);
    r.y0 = std::min(r.y0, p.y() - 0.5 * s.dx);
    r.x1 = std::max(r.x1, p.x() + 0.5 * s.dx);
    r.y1 = std::max(r.y1, p.y() + 0.5 * s.dx);
  }
  return r;
}

PixelRect DrawingArea(const View& view) {
  const double top = view.overlays[kOverlayCaption] ? kCaptionMargin : 0;
  const double right = IsScalar(view.mode) ? kBarMargin + view.bar_inset : 0;
  return {0, top, view.width - right, static_cast<double>(view.height)};
}

Camera FitCamera(const Snapshot& snap, const View& view) {
  const WorldRect r = view.zoom ? *view.zoom : DomainWithWalls(snap);
  const PixelRect area = DrawingArea(view);
  const double top = area.y0;
  const double aw = std::max(1.0, area.x1), ah = std::max(1.0, area.y1 - top);
  Camera c;
  c.ppm = std::min(aw / (r.x1 - r.x0), ah / (r.y1 - r.y0));
  c.x0 = r.x0;
  c.y1 = r.y1;
  c.ox = 0.5 * (aw - c.ppm * (r.x1 - r.x0));
  c.oy = top + 0.5 * (ah - c.ppm * (r.y1 - r.y0));
  return c;
}

ColourScale ScaleFor(const Snapshot& s, const View& v) {
  ColourScale sc;
  double m = 0;
  switch (v.mode) {
    case ColourMode::kCurvature: {
      const double range = v.curvature_range > 0 ? v.curvature_range : 1.0 / (10 * s.dx);
      return {-range, range, "curvature (1/m)", true};
    }
    case ColourMode::kPressure:
      for (int i = 0; i < s.n_fluid; ++i) m = std::max(m, std::abs(s.pressure[i]));
      return {-std::max(m, 1e-12), std::max(m, 1e-12), "pressure (Pa)", true};
    case ColourMode::kSpeed:
      for (int i = 0; i < s.n_fluid; ++i) m = std::max(m, s.vel[i].norm());
      return {0, std::max(m, 1e-12), "speed (m/s)", false};
    case ColourMode::kColour:
      return {0, 1, "smoothed colour", false};
    case ColourMode::kDensity:
      return {-v.density_range, v.density_range, "density error", true};
    default:
      return sc;
  }
}

double ScalarField(const Snapshot& s, int i, ColourMode mode) {
  switch (mode) {
    case ColourMode::kCurvature:
      return s.curvature[i];
    case ColourMode::kPressure:
      return s.pressure[i];
    case ColourMode::kSpeed:
      return s.vel[i].norm();
    case ColourMode::kColour:
      return s.cbar[i];
    case ColourMode::kDensity:
      return s.rho[i] / s.rest_density[s.phase[i]] - 1;
    default:
      return 0;
  }
}

Rgb ParticleColour(const Snapshot& s, int i, const View& v, const ColourScale& sc) {
  if (s.wall[i] && v.mode != ColourMode::kColour) return kWallGrey;
  switch (v.mode) {
    case ColourMode::kPhase:
      return PhaseColour(s.phase[i]);
    case ColourMode::kNormal:
      return s.reliable[i] ? Cyclic(std::atan2(s.normal[i].y(), s.normal[i].x())) : kDimmed;
    default: {
      const double x = ScalarField(s, i, v.mode);
      return sc.diverging ? Diverging(x / sc.hi) : Sequential((x - sc.lo) / (sc.hi - sc.lo));
    }
  }
}

struct FrameRenderer::Impl {
  std::unique_ptr<GlContext> gl;
  std::unique_ptr<Font> font;
  GLuint points = 0, tris = 0, vao = 0, vbo = 0, atlas = 0;
  std::unique_ptr<ImGuiDraw> imgui;  // made on the first frame with panels
  std::unique_ptr<SmoothStyle> smooth;  // made on the first frame in the smooth style
  bool smooth_failed = false;
};

std::unique_ptr<FrameRenderer> FrameRenderer::Create(int width, int height, std::string* error) {
  std::unique_ptr<FrameRenderer> r(new FrameRenderer());
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  m.gl = GlContext::Create(width, height, error);
  if (!m.gl) return nullptr;
  m.font = Font::Load(Font::kDefaultPath, 16.0f, error);
  if (!m.font) return nullptr;
  m.points = CompileProgram(kPointVs, kPointFs);
  m.tris = CompileCanvasProgram();
  if (!m.points || !m.tris) {
    if (error) *error = "the GL shaders did not compile";
    return nullptr;
  }
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glGenTextures(1, &m.atlas);
  glBindTexture(GL_TEXTURE_2D, m.atlas);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, Font::kAtlasSize, Font::kAtlasSize, 0, GL_RED,
               GL_UNSIGNED_BYTE, m.font->atlas().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_PROGRAM_POINT_SIZE);
  GlContext::Release();
  return r;
}

FrameRenderer::~FrameRenderer() = default;

namespace {

// Clips what follows to the viewed rectangle `r`; the scissor stays on for the overlays.
void ScissorTo(const View& v, const Camera& cam, const WorldRect& r) {
  const Vec2 top_left = cam.ToPixel({r.x0, r.y1}), bottom_right = cam.ToPixel({r.x1, r.y0});
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(std::floor(top_left.x())),
            static_cast<GLint>(std::floor(v.height - bottom_right.y())),
            static_cast<GLsizei>(std::ceil(bottom_right.x() - top_left.x())),
            static_cast<GLsizei>(std::ceil(bottom_right.y() - top_left.y())));
}

// Walls first, then fluid, each in index order, so overlaps are the same always. As dots
// (`dots`), a quarter of dx across and darkened, over the smooth style.
void DrawParticles(GLuint program, const Snapshot& s, const View& v, const Camera& cam,
                   const ColourScale& scale, bool dots = false) {
  std::vector<float> pts;
  pts.reserve(s.size() * 5);
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < s.size(); ++i) {
      if ((s.wall[i] != 0) != (pass == 0)) continue;
      const Vec2 p = cam.ToPixel(s.pos[i]);
      const Rgb c = ParticleColour(s, i, v, scale);
      const float shade = dots ? 0.55f / 255.f : 1 / 255.f;
      pts.insert(pts.end(), {static_cast<float>(2 * p.x() / v.width - 1),
                             static_cast<float>(1 - 2 * p.y() / v.height), c[0] * shade,
                             c[1] * shade, c[2] * shade});
    }
  }
  glUseProgram(program);
  glUniform1f(glGetUniformLocation(program, "size"),
              static_cast<float>(std::max(1.0, (dots ? 0.25 : 1.0) * s.dx * cam.ppm)));
  glBufferData(GL_ARRAY_BUFFER, pts.size() * sizeof(float), pts.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glDisableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(pts.size() / 5));
}

}  // namespace

Frame FrameRenderer::Render(const Snapshot& s, const View& v, const ImDrawData* panels) {
  Impl& m = *impl_;
  m.gl->MakeCurrent();
  const Camera cam = FitCamera(s, v);
  const ColourScale scale = ScaleFor(s, v);
  glViewport(0, 0, v.width, v.height);
  glClearColor(kBackground[0] / 255.f, kBackground[1] / 255.f, kBackground[2] / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);

  // Particles and overlays stay inside the viewed rectangle; colour bar and caption are drawn
  // outside it, then the panels over everything.
  const WorldRect r = v.zoom ? *v.zoom : DomainWithWalls(s);
  ScissorTo(v, cam, r);
  if (v.style == RenderStyle::kSmooth && !m.smooth && !m.smooth_failed) {
    m.smooth = SmoothStyle::Create();
    m.smooth_failed = !m.smooth;
    if (m.smooth_failed)
      std::fprintf(stderr,
                   "droplab: the smooth style's shaders did not compile; drawing particles\n");
  }
  if (v.style == RenderStyle::kSmooth && m.smooth)
    m.smooth->Draw(s, v, cam, scale, m.vao, m.vbo);
  else
    DrawParticles(m.points, s, v, cam, scale);
  if (v.overlays[kOverlayParticles]) DrawParticles(m.points, s, v, cam, scale, /*dots=*/true);
  Canvas overlays(v.width, v.height);
  AddOverlays(overlays, s, v, cam, r);
  DrawCanvas(m.tris, m.atlas, overlays);
  glDisable(GL_SCISSOR_TEST);
  Canvas ui(v.width, v.height);
  if (IsScalar(v.mode)) AddColourBar(ui, *m.font, v, scale);
  if (v.overlays[kOverlayCaption]) AddCaption(ui, *m.font, s, v);
  DrawCanvas(m.tris, m.atlas, ui);
  if (panels != nullptr) {
    if (!m.imgui) m.imgui = std::make_unique<ImGuiDraw>();
    m.imgui->Draw(panels, v.width, v.height);
  }
  Frame f;
  f.width = v.width;
  f.height = v.height;
  f.time = s.time;
  f.rgba = m.gl->Read();
  GlContext::Release();
  return f;
}

}  // namespace droplab
