#include "canvas.h"

#include <algorithm>

#include "gl_program.h"

namespace droplab {
namespace {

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

}  // namespace

void Canvas::Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgb col, float alpha) {
  for (const Vec2& p : {a, b, c, a, c, d}) Push(p, col, alpha, -1, -1);
}

void Canvas::Rect(double x0, double y0, double x1, double y1, Rgb col) {
  Quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col);
}

void Canvas::Line(const Vec2& a, const Vec2& b, double width, Rgb col) {
  const Vec2 d = b - a;
  if (d.norm() == 0) return;
  const Vec2 n = Vec2(-d.y(), d.x()).normalized() * (0.5 * width);
  Quad(a - n, b - n, b + n, a + n, col);
}

void Canvas::Arrow(const Vec2& a, const Vec2& b, double width, Rgb col) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len < 1) return;
  const Vec2 u = d / len, n(-u.y(), u.x());
  const double head = std::min(0.35 * len, 6.0);
  Line(a, b - head * u, width, col);
  for (const Vec2& p :
       {Vec2(b), Vec2(b - head * u + 0.5 * head * n), Vec2(b - head * u - 0.5 * head * n)})
    Push(p, col, 1, -1, -1);
}

void Canvas::Text(const Font& font, const std::string& s, float x, float y, Rgb col) {
  std::vector<GlyphQuad> q;
  font.Layout(s, x, y, q);
  for (const GlyphQuad& g : q) {
    const float px[6][4] = {{g.x0, g.y0, g.u0, g.v0}, {g.x1, g.y0, g.u1, g.v0},
                            {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y0, g.u0, g.v0},
                            {g.x1, g.y1, g.u1, g.v1}, {g.x0, g.y1, g.u0, g.v1}};
    for (const auto& v : px) Push({v[0], v[1]}, col, 1, v[2], v[3]);
  }
}

void Canvas::Push(const Vec2& p, Rgb col, float alpha, float u, float v) {
  v_.push_back({static_cast<float>(2 * p.x() / w_ - 1), static_cast<float>(1 - 2 * p.y() / h_),
                col[0] / 255.f, col[1] / 255.f, col[2] / 255.f, alpha, u, v});
}

GLuint CompileCanvasProgram() { return CompileProgram(kTriVs, kTriFs); }

void DrawCanvas(GLuint program, GLuint atlas, const Canvas& canvas) {
  const std::vector<TriVertex>& tv = canvas.vertices();
  if (tv.empty()) return;
  glUseProgram(program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas);
  glUniform1i(glGetUniformLocation(program, "font"), 0);
  glEnable(GL_BLEND);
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

}  // namespace droplab
