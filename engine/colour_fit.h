#pragma once
// cbar near a point from a kernel-weighted linear least-squares fit to the fluid particles
// around it, c(x) = value + gradient . (x - p). The fit is exact for a linear field, so next to a
// wall, where only one side has fluid, it does not drift inward the way a weighted mean does
// (that returns the colour at the neighbours' centroid, about a spacing inside the fluid). The
// diagnostics measure the interface with it and the wall colour rule reads the interface with
// it.
#include <cstdint>
#include <optional>
#include <vector>

#include "kernel.h"
#include "neighbours.h"
#include "state.h"

namespace droplab {

struct ColourFit {
  double value = 0;
  Vec2 gradient = Vec2::Zero();  // 1/m
  // False where the neighbours span no area (a lone particle, a single row): `value` is then
  // their weighted mean and `gradient` zero.
  bool linear = false;
};

// Empty where no fluid particle is within the kernel support of p. Where every fluid particle
// there has cbar exactly 0 (away from the interface, where the sum has only zero terms) the fit
// would return exactly value 0 and gradient 0, and that is returned without it. Optional:
// `nonzero_cells`, grid.MarkCells of the fluid particles with cbar != 0, with which that case
// is known from the cells alone (the wall colour rule asks it of most walls every step).
std::optional<ColourFit> FitColour(const State& state, const CellGrid& grid, const Kernel2D& kernel,
                                   double h, const Vec2& p,
                                   const std::vector<std::uint8_t>* nonzero_cells = nullptr);
// The same fit, with the fluid particles to consider given: `candidates`, ascending, must hold
// every fluid particle within the support of p (those farther are passed over), as a list kept
// between steps does (wall_adhesion.h). The result is FitColour's to the bit.
std::optional<ColourFit> FitColourAmong(const State& state, const CellGrid& grid,
                                        const Kernel2D& kernel, double h, const Vec2& p,
                                        const int* candidates, int count,
                                        const std::vector<std::uint8_t>* nonzero_cells = nullptr);

}  // namespace droplab
