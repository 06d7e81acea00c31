#include "frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "field_sampler.h"
#include "font.h"
#include "gl.h"
#include "gl_context.h"
#include "gl_program.h"
#include "imgui_draw.h"

namespace droplab {
namespace {

constexpr int kCaptionMargin = 30;  // pixels above the domain when the caption is on
constexpr int kBarMargin = 120;     // pixels right of the domain in scalar modes

bool IsScalar(ColourMode m) { return m != ColourMode::kPhase && m != ColourMode::kNormal; }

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
const char* kTriVs = R"(#version 330 core
layout(location = 0) in vec2 pos;
layout(location = 1) in vec4 colour;
layout(location = 2) in vec2 uv;
out vec4 c;
out vec2 t;
void main() { gl_Position = vec4(pos, 0.0, 1.0); c = colour; t = uv; })";
const char* kTriFs = R"(#version 330 core
in vec4 c;
in vec2 t;
uniform sampler2D font;
out vec4 frag;
void main() { frag = t.x < 0.0 ? c : vec4(c.rgb, c.a * texture(font, t).r); })";

struct TriVertex {
  float x, y, r, g, b, a, u, v;
};

// Collects the flat and textured triangles of a frame in pixel coordinates.
class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h) {}
  void Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgb col, float alpha = 1) {
    for (const Vec2& p : {a, b, c, a, c, d}) Push(p, col, alpha, -1, -1);
  }
  void Rect(double x0, double y0, double x1, double y1, Rgb col) {
    Quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col);
  }
  void Line(const Vec2& a, const Vec2& b, double width, Rgb col) {
    const Vec2 d = b - a;
    if (d.norm() == 0) return;
    const Vec2 n = Vec2(-d.y(), d.x()).normalized() * (0.5 * width);
    Quad(a - n, b - n, b + n, a + n, col);
  }
  void Arrow(const Vec2& a, const Vec2& b, double width, Rgb col) {
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len < 1) return;
    const Vec2 u = d / len, n(-u.y(), u.x());
    const double head = std::min(0.35 * len, 6.0);
    Line(a, b - head * u, width, col);
    for (const Vec2& p : {Vec2(b), Vec2(b - head * u + 0.5 * head * n), Vec2(b - head * u - 0.5 * head * n)})
      Push(p, col, 1, -1, -1);
  }
  void Text(const Font& font, const std::string& s, float x, float y, Rgb col) {
    std::vector<GlyphQuad> q;
    font.Layout(s, x, y, q);
    for (const GlyphQuad& g : q) {
      const float px[6][4] = {{g.x0, g.y0, g.u0, g.v0}, {g.x1, g.y0, g.u1, g.v0}, {g.x1, g.y1, g.u1, g.v1},
                              {g.x0, g.y0, g.u0, g.v0}, {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y1, g.u0, g.v1}};
      for (const auto& v : px) Push({v[0], v[1]}, col, 1, v[2], v[3]);
    }
  }
  const std::vector<TriVertex>& vertices() const { return v_; }

 private:
  void Push(const Vec2& p, Rgb col, float alpha, float u, float v) {
    v_.push_back({static_cast<float>(2 * p.x() / w_ - 1), static_cast<float>(1 - 2 * p.y() / h_),
                  col[0] / 255.f, col[1] / 255.f, col[2] / 255.f, alpha, u, v});
  }
  int w_, h_;
  std::vector<TriVertex> v_;
};

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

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

Camera FitCamera(const Snapshot& snap, const View& view) {
  const WorldRect r = view.zoom ? *view.zoom : DomainWithWalls(snap);
  const double top = view.overlays[kOverlayCaption] ? kCaptionMargin : 0;
  const double right = IsScalar(view.mode) ? kBarMargin : 0;
  const double aw = std::max(1.0, view.width - right), ah = std::max(1.0, view.height - top);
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

Rgb ParticleColour(const Snapshot& s, int i, const View& v, const ColourScale& sc) {
  if (s.wall[i] && v.mode != ColourMode::kColour) return kWallGrey;
  const auto scalar = [&](double x) {
    if (sc.diverging) return Diverging(x / sc.hi);
    return Sequential((x - sc.lo) / (sc.hi - sc.lo));
  };
  switch (v.mode) {
    case ColourMode::kPhase:
      return PhaseColour(s.phase[i]);
    case ColourMode::kNormal:
      return s.reliable[i] ? Cyclic(std::atan2(s.normal[i].y(), s.normal[i].x())) : kDimmed;
    case ColourMode::kCurvature:
      return scalar(s.curvature[i]);
    case ColourMode::kPressure:
      return scalar(s.pressure[i]);
    case ColourMode::kSpeed:
      return scalar(s.vel[i].norm());
    case ColourMode::kColour:
      return scalar(s.cbar[i]);
    case ColourMode::kDensity:
      return scalar(s.rho[i] / s.rest_density[s.phase[i]] - 1);
  }
  return kDimmed;
}

struct FrameRenderer::Impl {
  std::unique_ptr<GlContext> gl;
  std::unique_ptr<Font> font;
  GLuint points = 0, tris = 0, vao = 0, vbo = 0, atlas = 0;
  std::unique_ptr<ImGuiDraw> imgui;  // made on the first frame with panels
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
  m.tris = CompileProgram(kTriVs, kTriFs);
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
  return r;
}

FrameRenderer::~FrameRenderer() = default;

static void DrawTrianglesImpl(GLuint tris, GLuint atlas, const std::vector<TriVertex>& tv) {
  if (tv.empty()) return;
  glUseProgram(tris);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas);
  glUniform1i(glGetUniformLocation(tris, "font"), 0);
  glEnable(GL_BLEND);
  // Blend colour; keep the frame's alpha at 1.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glBufferData(GL_ARRAY_BUFFER, tv.size() * sizeof(TriVertex), tv.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(TriVertex), nullptr);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(TriVertex),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(TriVertex),
                        reinterpret_cast<void*>(6 * sizeof(float)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tv.size()));
  glDisable(GL_BLEND);
}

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

  // Particles: walls first, then fluid, each in index order, so overlaps are the same always.
  std::vector<float> pts;
  pts.reserve(s.size() * 5);
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < s.size(); ++i) {
      if ((s.wall[i] != 0) != (pass == 0)) continue;
      const Vec2 p = cam.ToPixel(s.pos[i]);
      const Rgb c = ParticleColour(s, i, v, scale);
      pts.insert(pts.end(), {static_cast<float>(2 * p.x() / v.width - 1),
                             static_cast<float>(1 - 2 * p.y() / v.height), c[0] / 255.f,
                             c[1] / 255.f, c[2] / 255.f});
    }
  }
  glUseProgram(m.points);
  glUniform1f(glGetUniformLocation(m.points, "size"),
              static_cast<float>(std::max(1.0, s.dx * cam.ppm)));
  glBufferData(GL_ARRAY_BUFFER, pts.size() * sizeof(float), pts.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glDisableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  // Particles and overlays stay inside the viewed rectangle; caption and bar draw outside it.
  const WorldRect r = v.zoom ? *v.zoom : DomainWithWalls(s);
  const Vec2 top_left = cam.ToPixel({r.x0, r.y1}), bottom_right = cam.ToPixel({r.x1, r.y0});
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(std::floor(top_left.x())),
            static_cast<GLint>(std::floor(v.height - bottom_right.y())),
            static_cast<GLsizei>(std::ceil(bottom_right.x() - top_left.x())),
            static_cast<GLsizei>(std::ceil(bottom_right.y() - top_left.y())));
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(pts.size() / 5));

  // Overlays (clipped to the view), then colour bar and caption (not clipped).
  Canvas canvas(v.width, v.height), ui(v.width, v.height);
  // The interface is looked for inside the fluid box only: near a wall the fluid-only
  // interpolation would carry it on into the wall.
  const Vec2 lo = s.domain_min.cwiseMax(Vec2(r.x0, r.y0)), hi = s.domain_max.cwiseMin(Vec2(r.x1, r.y1));
  const bool need_field = v.overlays[kOverlayInterface] || v.overlays[kOverlayVelocity];
  std::unique_ptr<FieldSampler> field;
  if (need_field) field = std::make_unique<FieldSampler>(s);
  if (v.overlays[kOverlayInterface])
    for (const auto& [a, b] : InterfaceSegments(*field, lo, hi, 0.5 * s.dx))
      canvas.Line(cam.ToPixel(a), cam.ToPixel(b), 2.0, {255, 255, 255});
  const auto interface_particle = [&](int i) {
    return !s.wall[i] && s.reliable[i] && s.cbar[i] > 0.2 && s.cbar[i] < 0.8;
  };
  if (v.overlays[kOverlayNormals])
    for (int i = 0; i < s.n_fluid; ++i)
      if (interface_particle(i)) {
        const Vec2 a = cam.ToPixel(s.pos[i]);
        const Vec2 n = s.normal[i].normalized();
        canvas.Arrow(a, a + 2.5 * s.dx * cam.ppm * Vec2(n.x(), -n.y()), 1.5, {240, 240, 240});
      }
  if (v.overlays[kOverlayForces]) {
    double f_max = 0;
    for (int i = 0; i < s.n_fluid; ++i) f_max = std::max(f_max, s.accel_surface[i].norm());
    for (int i = 0; i < s.n_fluid && f_max > 0; ++i)
      if (interface_particle(i) && s.accel_surface[i].norm() > 0) {
        const Vec2 a = cam.ToPixel(s.pos[i]);
        const Vec2 f = s.accel_surface[i] / f_max * 4 * s.dx * cam.ppm;
        canvas.Arrow(a, a + Vec2(f.x(), -f.y()), 1.5, {255, 80, 80});
      }
  }
  if (v.overlays[kOverlayVelocity]) {
    const double spacing = (r.x1 - r.x0) / 32;
    double v_max = 0;
    for (int i = 0; i < s.n_fluid; ++i) v_max = std::max(v_max, s.vel[i].norm());
    for (double y = r.y0 + 0.5 * spacing; y < r.y1 && v_max > 0; y += spacing)
      for (double x = r.x0 + 0.5 * spacing; x < r.x1; x += spacing) {
        Vec2 u;
        if (!field->Velocity({x, y}, u)) continue;
        const Vec2 a = cam.ToPixel({x, y});
        const Vec2 d = u / v_max * 0.9 * spacing * cam.ppm;
        canvas.Arrow(a, a + Vec2(d.x(), -d.y()), 1.2, {230, 230, 230});
      }
  }
  DrawTrianglesImpl(m.tris, m.atlas, canvas.vertices());
  glDisable(GL_SCISSOR_TEST);
  if (IsScalar(v.mode)) {
    const double x0 = v.width - kBarMargin + 16, x1 = x0 + 16;
    const double y0 = 0.2 * v.height, y1 = 0.8 * v.height;
    constexpr int kSteps = 128;
    for (int k = 0; k < kSteps; ++k) {
      const double t = (k + 0.5) / kSteps;  // 0 at the bottom
      const Rgb c = scale.diverging ? Diverging(2 * t - 1) : Sequential(t);
      ui.Rect(x0, y1 - (k + 1) * (y1 - y0) / kSteps, x1, y1 - k * (y1 - y0) / kSteps, c);
    }
    const Rgb text = {230, 230, 230};
    ui.Text(*m.font, Format(scale.hi), x1 + 6, y0 + 5, text);
    ui.Text(*m.font, Format(0.5 * (scale.lo + scale.hi)), x1 + 6, 0.5 * (y0 + y1) + 5, text);
    ui.Text(*m.font, Format(scale.lo), x1 + 6, y1 + 5, text);
    ui.Text(*m.font, scale.label, std::max(0.0f, v.width - m.font->Width(scale.label) - 6.0f), y0 - 12, text);
  }
  if (v.overlays[kOverlayCaption]) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s   t = %.4f ms", v.case_name.c_str(), s.time * 1e3);
    std::string caption = buf;
    if (v.contact_angle_deg > 0) {
      std::snprintf(buf, sizeof buf, "   contact angle %.0f deg", v.contact_angle_deg);
      caption += buf;
    }
    caption += std::string("   ") + kColourModeNames[static_cast<int>(v.mode)];
    ui.Text(*m.font, caption, 8, 20, {240, 240, 240});
  }

  DrawTrianglesImpl(m.tris, m.atlas, ui.vertices());
  if (panels != nullptr) {
    if (!m.imgui) m.imgui = std::make_unique<ImGuiDraw>();
    m.imgui->Draw(panels, v.width, v.height);
  }
  Frame f;
  f.width = v.width;
  f.height = v.height;
  f.time = s.time;
  f.rgba = m.gl->Read();
  return f;
}

}  // namespace droplab
