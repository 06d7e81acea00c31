#pragma once
// Text for captions and colour-bar labels: DejaVu Sans (assets/fonts/) baked once into an alpha
// atlas with stb_truetype; glyph quads are laid out in pixels. The font is a file of the
// repository, not the system's, so frames do not change with the machine's font package.
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace droplab {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;
};

class Font {
 public:
  static constexpr int kAtlasSize = 512;
  static constexpr const char* kDefaultPath = DROPLAB_ASSETS_DIR "/fonts/DejaVuSans.ttf";
  // nullptr and a reason in `error` when the font file cannot be read.
  static std::unique_ptr<Font> Load(const std::string& path, float pixel_height,
                                    std::string* error);

  // Quads of `text` with its baseline starting at (x, y) pixels; returns the end x.
  float Layout(const std::string& text, float x, float y, std::vector<GlyphQuad>& out) const;
  float Width(const std::string& text) const;
  float pixel_height() const { return pixel_height_; }
  const std::vector<unsigned char>& atlas() const { return atlas_; }

 private:
  Font() = default;
  float pixel_height_ = 0;
  std::vector<unsigned char> atlas_;
  std::vector<unsigned char> baked_;  // stbtt_bakedchar[96], opaque here
};

}  // namespace droplab
