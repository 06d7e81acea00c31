#pragma once
// What a frame shows: size, colour mode, overlays, the part of the domain, the caption.
#include <array>
#include <optional>
#include <string>

namespace droplab {

enum class ColourMode { kPhase, kNormal, kCurvature, kPressure, kSpeed, kColour, kDensity };
inline constexpr std::array<const char*, 7> kColourModeNames = {
    "phase", "normal", "curvature", "pressure", "speed", "colour", "density"};

enum Overlay {
  kOverlayInterface,
  kOverlayNormals,
  kOverlayForces,
  kOverlayVelocity,
  kOverlayCaption,
  kOverlayParticles,
  kOverlayCount
};
// "particles": each particle's centre as a small dark dot, over the smooth style's field.
inline constexpr std::array<const char*, kOverlayCount> kOverlayNames = {
    "interface", "normals", "forces", "velocity", "caption", "particles"};

// How particles are drawn: as discs of diameter dx, or as a continuous field (smooth_style.h).
enum class RenderStyle { kParticles, kSmooth };
inline constexpr std::array<const char*, 2> kRenderStyleNames = {"particles", "smooth"};

struct WorldRect {
  double x0, y0, x1, y1;  // m
};

struct View {
  int width = 1280, height = 720;  // pixels
  ColourMode mode = ColourMode::kPhase;
  RenderStyle style = RenderStyle::kParticles;
  std::array<bool, kOverlayCount> overlays{};
  std::optional<WorldRect> zoom;  // default: the whole domain with its walls
  std::string case_name;          // for the caption
  double contact_angle_deg = 0;   // for the caption; 0 leaves it out
  // The hysteresis window [receding, advancing] for the caption; equal ends leave it out.
  double receding_deg = 0, advancing_deg = 0;
  // Curvature colour range, +-1/m; 0 means +-1 / (10 dx), a radius of ten particles.
  double curvature_range = 0;
  double density_range = 0.01;  // +- this relative density error
  // Pixels at the right edge that panels cover: the colour bar goes left of them.
  int bar_inset = 0;
  // Each wall's static angle and window for the caption, by Side, where the walls differ
  // (empty: the one angle above is every wall's); NaN for a side without a wall.
  std::array<double, 4> wall_angle_deg{}, wall_receding_deg{}, wall_advancing_deg{};
  bool walls_differ = false;
};

bool ParseColourMode(const std::string& name, ColourMode& mode);
bool ParseRenderStyle(const std::string& name, RenderStyle& style);
// A comma-separated list of overlay names; false (and the bad name) on an unknown one.
bool ParseOverlays(const std::string& list, std::array<bool, kOverlayCount>& on, std::string& bad);

}  // namespace droplab
