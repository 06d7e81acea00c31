#pragma once
// Draws a snapshot into an RGBA frame: particles as discs of diameter dx in world units, in
// the view's colour mode, a colour bar for scalar modes, and the overlays. Reads the snapshot
// only. Owns its GL context: create it, and call Render, on one thread.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/snapshot.h"
#include "colour_maps.h"
#include "view.h"

struct ImDrawData;

namespace droplab {

struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top to bottom
  double time = 0;                 // simulated time of the snapshot, s
};

// The scale of a scalar colour mode for one snapshot: the field maps [lo, hi] onto the bar.
struct ColourScale {
  double lo = 0, hi = 1;
  std::string label;  // field and unit, e.g. "pressure (Pa)"
  bool diverging = false;
};
ColourScale ScaleFor(const Snapshot& snap, const View& view);
// The colour of particle i in the view's mode.
Rgb ParticleColour(const Snapshot& snap, int i, const View& view, const ColourScale& scale);
// Particle i's value of a scalar mode's field (curvature, pressure, speed, smoothed colour,
// density error); 0 in the phase and normal modes.
double ScalarField(const Snapshot& snap, int i, ColourMode mode);

// Where the world lands in the frame (pixels, y down), after margins for caption and bar.
struct Camera {
  double x0 = 0, y1 = 0;          // world point at pixel (ox, oy)
  double ox = 0, oy = 0, ppm = 1;  // pixel offset and pixels per metre
  Vec2 ToPixel(const Vec2& w) const { return {ox + (w.x() - x0) * ppm, oy + (y1 - w.y()) * ppm}; }
  Vec2 ToWorld(const Vec2& p) const { return {x0 + (p.x() - ox) / ppm, y1 - (p.y() - oy) / ppm}; }
};
// The frame's pixels the domain is fitted into: below the caption, left of the colour bar
// (and of the panels it keeps clear of, View::bar_inset). Pixels, y down, x0 = 0, y1 = height.
struct PixelRect {
  double x0, y0, x1, y1;
};
PixelRect DrawingArea(const View& view);
Camera FitCamera(const Snapshot& snap, const View& view);
WorldRect DomainWithWalls(const Snapshot& snap);

class FrameRenderer {
 public:
  // nullptr and a reason in `error` when no GL context or font can be had.
  static std::unique_ptr<FrameRenderer> Create(int width, int height, std::string* error);
  ~FrameRenderer();
  // `panels`, when given, is Dear ImGui's draw data for this frame, drawn over everything.
  Frame Render(const Snapshot& snap, const View& view, const ImDrawData* panels = nullptr);

 private:
  FrameRenderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace droplab
