#pragma once
// What a frame draws over the particles: inside the viewed rectangle the interface line and the
// normal, surface-force and velocity arrows the view asks for; outside it the colour bar of a
// scalar mode and the caption, in the margins FitCamera leaves for them.
#include "canvas.h"
#include "frame_renderer.h"

namespace droplab {

inline constexpr int kCaptionMargin = 30;  // pixels above the domain when the caption is on
inline constexpr int kBarMargin = 120;     // pixels right of the domain in scalar modes

inline bool IsScalar(ColourMode m) { return m != ColourMode::kPhase && m != ColourMode::kNormal; }

// `r` is the viewed rectangle in metres (the zoom, or the domain with its walls).
void AddOverlays(Canvas& canvas, const Snapshot& s, const View& v, const Camera& cam,
                 const WorldRect& r);
void AddColourBar(Canvas& ui, const Font& font, const View& v, const ColourScale& scale);
void AddCaption(Canvas& ui, const Font& font, const Snapshot& s, const View& v);

}  // namespace droplab
