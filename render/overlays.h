#pragma once
// What a frame draws over the particles: inside the viewed rectangle the interface line and the
// normal, surface-force and velocity arrows the view asks for; outside it the colour bar of a
// scalar mode and the caption, in the margins FitCamera leaves for them.
#include <string>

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
// "wetting   t = 0.1000 ms   contact angle 60 deg   phase", or with each wall's angle where
// they differ ("walls left 45, right 45, bottom 90, top 90 deg").
std::string CaptionText(const Snapshot& s, const View& v);

}  // namespace droplab
