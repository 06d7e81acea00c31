#include "overlays.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "field_sampler.h"

namespace droplab {
namespace {

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

bool InterfaceParticle(const Snapshot& s, int i) {
  return !s.wall[i] && s.reliable[i] && s.cbar[i] > 0.2 && s.cbar[i] < 0.8;
}

void AddInterface(Canvas& canvas, const FieldSampler& field, const Snapshot& s, const Camera& cam,
                  const WorldRect& r) {
  // Looked for inside the fluid box only: near a wall the fluid-only interpolation would carry
  // the interface on into the wall.
  const Vec2 lo = s.domain_min.cwiseMax(Vec2(r.x0, r.y0));
  const Vec2 hi = s.domain_max.cwiseMin(Vec2(r.x1, r.y1));
  for (const auto& [a, b] : InterfaceSegments(field, lo, hi, 0.5 * s.dx))
    canvas.Line(cam.ToPixel(a), cam.ToPixel(b), 2.0, {255, 255, 255});
}

void AddNormals(Canvas& canvas, const Snapshot& s, const Camera& cam) {
  for (int i = 0; i < s.n_fluid; ++i)
    if (InterfaceParticle(s, i)) {
      const Vec2 a = cam.ToPixel(s.pos[i]);
      const Vec2 n = s.normal[i].normalized();
      canvas.Arrow(a, a + 2.5 * s.dx * cam.ppm * Vec2(n.x(), -n.y()), 1.5, {240, 240, 240});
    }
}

// Scaled so that the largest force is four particle spacings long.
void AddForces(Canvas& canvas, const Snapshot& s, const Camera& cam) {
  double f_max = 0;
  for (int i = 0; i < s.n_fluid; ++i) f_max = std::max(f_max, s.accel_surface[i].norm());
  for (int i = 0; i < s.n_fluid && f_max > 0; ++i)
    if (InterfaceParticle(s, i) && s.accel_surface[i].norm() > 0) {
      const Vec2 a = cam.ToPixel(s.pos[i]);
      const Vec2 f = s.accel_surface[i] / f_max * 4 * s.dx * cam.ppm;
      canvas.Arrow(a, a + Vec2(f.x(), -f.y()), 1.5, {255, 80, 80});
    }
}

// On a grid of 32 columns, scaled so that the fastest particle's arrow nearly spans a cell.
void AddVelocity(Canvas& canvas, const FieldSampler& field, const Snapshot& s, const Camera& cam,
                 const WorldRect& r) {
  const double spacing = (r.x1 - r.x0) / 32;
  double v_max = 0;
  for (int i = 0; i < s.n_fluid; ++i) v_max = std::max(v_max, s.vel[i].norm());
  for (double y = r.y0 + 0.5 * spacing; y < r.y1 && v_max > 0; y += spacing)
    for (double x = r.x0 + 0.5 * spacing; x < r.x1; x += spacing) {
      // The fluid's arrows only: a point in a wall would show the wall's no-slip velocity.
      if (x < s.domain_min.x() || x > s.domain_max.x() || y < s.domain_min.y() ||
          y > s.domain_max.y())
        continue;
      Vec2 u;
      if (!field.Velocity({x, y}, u)) continue;
      const Vec2 a = cam.ToPixel({x, y});
      const Vec2 d = u / v_max * 0.9 * spacing * cam.ppm;
      canvas.Arrow(a, a + Vec2(d.x(), -d.y()), 1.2, {230, 230, 230});
    }
}

}  // namespace

void AddOverlays(Canvas& canvas, const Snapshot& s, const View& v, const Camera& cam,
                 const WorldRect& r) {
  std::unique_ptr<FieldSampler> field;
  if (v.overlays[kOverlayInterface] || v.overlays[kOverlayVelocity])
    field = std::make_unique<FieldSampler>(s);
  if (v.overlays[kOverlayInterface]) AddInterface(canvas, *field, s, cam, r);
  if (v.overlays[kOverlayNormals]) AddNormals(canvas, s, cam);
  if (v.overlays[kOverlayForces]) AddForces(canvas, s, cam);
  if (v.overlays[kOverlayVelocity]) AddVelocity(canvas, *field, s, cam, r);
}

void AddColourBar(Canvas& ui, const Font& font, const View& v, const ColourScale& scale) {
  const double right = v.width - v.bar_inset;
  const double x0 = right - kBarMargin + 16, x1 = x0 + 16;
  const double y0 = 0.2 * v.height, y1 = 0.8 * v.height;
  constexpr int kSteps = 128;
  for (int k = 0; k < kSteps; ++k) {
    const double t = (k + 0.5) / kSteps;  // 0 at the bottom
    const Rgb c = scale.diverging ? Diverging(2 * t - 1) : Sequential(t);
    ui.Rect(x0, y1 - (k + 1) * (y1 - y0) / kSteps, x1, y1 - k * (y1 - y0) / kSteps, c);
  }
  const Rgb text = {230, 230, 230};
  ui.Text(font, Format(scale.hi), x1 + 6, y0 + 5, text);
  ui.Text(font, Format(0.5 * (scale.lo + scale.hi)), x1 + 6, 0.5 * (y0 + y1) + 5, text);
  ui.Text(font, Format(scale.lo), x1 + 6, y1 + 5, text);
  ui.Text(font, scale.label,
          std::max(0.0f, static_cast<float>(right) - font.Width(scale.label) - 6.0f), y0 - 12,
          text);
}

std::string CaptionText(const Snapshot& s, const View& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s   t = %.4f ms", v.case_name.c_str(), s.time * 1e3);
  std::string caption = buf;
  if (v.walls_differ) {
    // Each wall its own: "left 45, right 45, bottom 90 (window 80-100), top 90".
    static const char* kNames[] = {"left", "right", "bottom", "top"};
    std::string walls;
    for (int side = 0; side < 4; ++side) {
      if (!(v.wall_angle_deg[side] > 0)) continue;
      std::snprintf(buf, sizeof buf, "%s%s %.0f", walls.empty() ? "" : ", ", kNames[side],
                    v.wall_angle_deg[side]);
      walls += buf;
      if (v.wall_advancing_deg[side] > v.wall_receding_deg[side]) {
        std::snprintf(buf, sizeof buf, " (window %.0f-%.0f)", v.wall_receding_deg[side],
                      v.wall_advancing_deg[side]);
        walls += buf;
      }
    }
    caption += "   walls " + walls + " deg";
  } else if (v.contact_angle_deg > 0) {
    std::snprintf(buf, sizeof buf, "   contact angle %.0f deg", v.contact_angle_deg);
    caption += buf;
    if (v.advancing_deg > v.receding_deg) {
      std::snprintf(buf, sizeof buf, " (window %.0f-%.0f)", v.receding_deg, v.advancing_deg);
      caption += buf;
    }
  }
  caption += std::string("   ") + kColourModeNames[static_cast<int>(v.mode)];
  return caption;
}

void AddCaption(Canvas& ui, const Font& font, const Snapshot& s, const View& v) {
  ui.Text(font, CaptionText(s, v), 8, 20, {240, 240, 240});
}

}  // namespace droplab
