#pragma once
// Colour maps built in OKLab (Ottosson 2020), so that equal steps of the mapped value are equal
// steps of perceived colour:
//   Sequential  lightness rising linearly from 0.30 to 0.93 while the hue turns from
//               blue-violet to yellow (viridis-like); for pressure, speed, colour, density.
//   Diverging   blue - light grey - red with lightness symmetric about the middle; for signed
//               fields (curvature), zero at the middle.
//   Cyclic      constant lightness and chroma, hue = direction; for interface normals.
// Phase colours are the Okabe-Ito palette, told apart with every common colour-vision deficiency.
#include <array>
#include <cstdint>

namespace droplab {

using Rgb = std::array<std::uint8_t, 3>;

Rgb Sequential(double t);         // t in [0, 1], clamped
Rgb Diverging(double t);          // t in [-1, 1], clamped; 0 is the middle
Rgb Cyclic(double angle_rad);     // any angle
Rgb PhaseColour(int phase);       // phase index 0, 1, ...; cycles after 6
inline constexpr Rgb kWallGrey = {128, 128, 128};
inline constexpr Rgb kBackground = {24, 24, 28};
inline constexpr Rgb kDimmed = {70, 70, 76};  // particles without a reliable normal

}  // namespace droplab
