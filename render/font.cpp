#include "font.h"

#include <fstream>
#include <iterator>

#include <stb_truetype.h>  // compiled into Debian's libstb: no implementation here

namespace droplab {
namespace {
constexpr int kFirst = 32, kCount = 96;
}

std::unique_ptr<Font> Font::Load(const std::string& path, float pixel_height, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  if (ttf.empty()) {
    if (error) *error = path + ": cannot read the font (assets/fonts/ of the source tree DropLab was built from)";
    return nullptr;
  }
  std::unique_ptr<Font> f(new Font());
  f->pixel_height_ = pixel_height;
  f->atlas_.assign(kAtlasSize * kAtlasSize, 0);
  f->baked_.resize(sizeof(stbtt_bakedchar) * kCount);
  auto* chars = reinterpret_cast<stbtt_bakedchar*>(f->baked_.data());
  if (stbtt_BakeFontBitmap(ttf.data(), 0, pixel_height, f->atlas_.data(), kAtlasSize, kAtlasSize,
                           kFirst, kCount, chars) <= 0) {
    if (error) *error = path + ": the glyphs do not fit the font atlas";
    return nullptr;
  }
  return f;
}

float Font::Layout(const std::string& text, float x, float y, std::vector<GlyphQuad>& out) const {
  const auto* chars = reinterpret_cast<const stbtt_bakedchar*>(baked_.data());
  for (unsigned char c : text) {
    if (c < kFirst || c >= kFirst + kCount) c = '?';
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(chars, kAtlasSize, kAtlasSize, c - kFirst, &x, &y, &q, 1);
    out.push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1});
  }
  return x;
}

float Font::Width(const std::string& text) const {
  std::vector<GlyphQuad> q;
  return Layout(text, 0, 0, q);
}

}  // namespace droplab
