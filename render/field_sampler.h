#pragma once
// Smooth fields of a snapshot at any point (Shepard-normalised SPH interpolation over the fluid
// particles), for the overlays: the interface (0.5 level of the smoothed colour) and velocity
// arrows on a grid. Reads the snapshot only.
#include <vector>

#include "engine/kernel.h"
#include "engine/snapshot.h"

namespace droplab {

class FieldSampler {
 public:
  explicit FieldSampler(const Snapshot& snap);
  // false where no fluid particle is within 2h.
  bool Colour(const Vec2& p, double& cbar) const;
  bool Velocity(const Vec2& p, Vec2& v) const;
  // Where Colour at p lies against a level, told from the range of the colour over the cells
  // Colour reads, without sampling: kUnknown where only sampling can tell, kEmpty where no
  // particle is near (Colour returns false). The margin is far above what rounding can move
  // a weighted mean by.
  enum class Side : signed char { kBelow, kAbove, kUnknown, kEmpty };
  Side SideOf(const Vec2& p, double level) const;

 private:
  struct Block {
    int x0, x1, y0, y1;
  };
  Block CellsNear(const Vec2& p) const;
  template <class F>
  void ForNear(const Vec2& p, F&& f) const;
  const Snapshot& snap_;
  Kernel2D kernel_;
  Vec2 origin_;
  double cell_;
  int nx_, ny_;
  std::vector<int> start_, items_;
  std::vector<double> cell_min_, cell_max_;  // of the colour over each cell's particles
};

// Segments of the 0.5 level of the smoothed colour inside the rectangle, by marching squares
// on a grid of spacing `step`; pairs of points.
std::vector<std::pair<Vec2, Vec2>> InterfaceSegments(const FieldSampler& f, const Vec2& lo,
                                                     const Vec2& hi, double step);

}  // namespace droplab
