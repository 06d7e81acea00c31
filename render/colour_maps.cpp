#include "colour_maps.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace droplab {
namespace {

// OKLab to gamma-encoded sRGB, clipped to the gamut.
Rgb FromOkLab(double L, double a, double b) {
  const double l_ = L + 0.3963377774 * a + 0.2158037573 * b;
  const double m_ = L - 0.1055613458 * a - 0.0638541728 * b;
  const double s_ = L - 0.0894841775 * a - 1.2914855480 * b;
  const double l = l_ * l_ * l_, m = m_ * m_ * m_, s = s_ * s_ * s_;
  const double lin[3] = {4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
                         -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
                         -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
  Rgb out;
  for (int k = 0; k < 3; ++k) {
    const double c = std::clamp(lin[k], 0.0, 1.0);
    const double g = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    out[k] = static_cast<std::uint8_t>(std::lround(255 * g));
  }
  return out;
}

Rgb FromOkLch(double L, double C, double hue_rad) {
  return FromOkLab(L, C * std::cos(hue_rad), C * std::sin(hue_rad));
}

constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

Rgb Sequential(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Hue from 285 (blue-violet) down through 200 (teal) and 145 (green) to 100 (yellow);
  // chroma peaks mid-way so the dark and light ends stay in gamut.
  const double hue = (285 - 185 * t) * kDeg;
  const double chroma = 0.10 + 0.06 * std::sin(std::numbers::pi * t);
  return FromOkLch(0.30 + 0.63 * t, chroma, hue);
}

Rgb Diverging(double t) {
  t = std::clamp(t, -1.0, 1.0);
  const double u = std::abs(t);
  const double L = 0.93 - 0.45 * u;
  const double chroma = 0.15 * u;
  return FromOkLch(L, chroma, (t < 0 ? 255 : 30) * kDeg);
}

Rgb Cyclic(double angle) { return FromOkLch(0.72, 0.13, angle); }

Rgb PhaseColour(int phase) {
  static constexpr Rgb kOkabeIto[] = {{86, 180, 233},  {230, 159, 0},   {0, 158, 115},
                                      {240, 228, 66},  {213, 94, 0},    {204, 121, 167}};
  return kOkabeIto[((phase % 6) + 6) % 6];
}

}  // namespace droplab
