#pragma once
// Synthetic snapshots for the render tests: fluid particles on a grid, no solver needed.
#include <functional>

#include "engine/snapshot.h"

namespace droplab::test {

// nx x ny fluid particles of diameter dx = 1, `spacing` apart starting at spacing / 2, phase
// `phase_of(position)` (0 water, 1 oil), colour 1 on oil; optionally one wall row below.
Snapshot GridSnapshot(int nx, int ny, double spacing,
                      const std::function<int(const Vec2&)>& phase_of, bool wall_row);

}  // namespace droplab::test
