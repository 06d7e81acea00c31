#pragma once
// The golden frames' tolerance (tests/golden/README.md says why): a pixel differs when a
// channel differs by more than kGoldenMaxChannel; a frame matches while at most
// kGoldenMaxFraction of its pixels differ.
namespace droplab::test {

inline constexpr int kGoldenMaxChannel = 0;
inline constexpr double kGoldenMaxFraction = 0.0;

}  // namespace droplab::test
