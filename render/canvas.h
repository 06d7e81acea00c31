#pragma once
// Flat and textured triangles in pixel coordinates (y down), collected for one draw call: the
// overlays' lines and arrows, the colour bar and the text of captions and labels.
#include <string>
#include <vector>

#include "colour_maps.h"
#include "engine/vec.h"
#include "font.h"
#include "gl.h"

namespace droplab {

struct TriVertex {
  float x, y, r, g, b, a, u, v;  // clip space, colour, font atlas (u < 0: no texture)
};

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h) {}
  void Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgb col, float alpha = 1);
  void Rect(double x0, double y0, double x1, double y1, Rgb col);
  void Line(const Vec2& a, const Vec2& b, double width, Rgb col);
  void Arrow(const Vec2& a, const Vec2& b, double width, Rgb col);
  void Text(const Font& font, const std::string& s, float x, float y, Rgb col);
  const std::vector<TriVertex>& vertices() const { return v_; }

 private:
  void Push(const Vec2& p, Rgb col, float alpha, float u, float v);
  int w_, h_;
  std::vector<TriVertex> v_;
};

// The program that draws a canvas (0 if it did not compile), and the draw: blended over the
// frame, with the font atlas bound, the frame's alpha kept at 1.
GLuint CompileCanvasProgram();
void DrawCanvas(GLuint program, GLuint atlas, const Canvas& canvas);

}  // namespace droplab
