#pragma once
// Neighbour search by a uniform cell list of cell size >= 2h, rebuilt every step (linear in the
// particle count). Each particle's list holds every other particle within the kernel support, in
// a fixed order (cells row by row, particles by index), together with the kernel value and
// gradient of the pair: the later passes read these instead of recomputing distances, and
// because each particle sums its own list in that order, results do not depend on the number of
// threads.
#include <vector>

#include "kernel.h"
#include "params.h"
#include "state.h"

namespace droplab {

struct PairList {
  std::vector<int> offset;  // pairs of particle i are [offset[i], offset[i+1])
  std::vector<int> j;
  std::vector<double> w;    // W_ij
  std::vector<Vec2> grad;   // grad_i W_ij
  std::vector<Vec2> xij;    // x_i - x_j, nearest periodic image
  int begin(int i) const { return offset[i]; }
  int end(int i) const { return offset[i + 1]; }
};

class CellGrid {
 public:
  // The grid covers the fluid box and its walls; open sides get a margin and particles beyond it
  // are counted in the edge cells, which keeps the search exact.
  CellGrid(const Params& params, double support);

  void Bin(const std::vector<Vec2>& pos);
  void BuildPairs(const State& state, const CubicSpline2D& kernel, PairList& pairs) const;
  // The fluid particle nearest to p within the support, or -1.
  int NearestFluid(const State& state, const Vec2& p) const;
  // Calls f(j, x_p - x_j, r^2) for every particle j within the support of point p.
  template <class F>
  void ForEachNear(const std::vector<Vec2>& pos, const Vec2& p, F&& f) const;

  Vec2 Separation(const Vec2& a, const Vec2& b) const;  // a - b, nearest periodic image

 private:
  int CellX(double x) const;
  int CellY(double y) const;
  int Wrap(int c, int n, bool periodic) const;

  Vec2 origin_, period_;
  std::array<bool, 2> periodic_;
  double support_, support2_;
  int nx_, ny_;
  double cell_w_, cell_h_;
  std::vector<int> cell_start_;   // ncells + 1
  std::vector<int> cell_items_;   // particle indices grouped by cell, ascending inside a cell
  std::vector<int> particle_cell_;
};

template <class F>
void CellGrid::ForEachNear(const std::vector<Vec2>& pos, const Vec2& p, F&& f) const {
  const int cx = CellX(p.x()), cy = CellY(p.y());
  for (int dy = -1; dy <= 1; ++dy) {
    const int y = Wrap(cy + dy, ny_, periodic_[1]);
    if (y < 0) continue;
    for (int dxc = -1; dxc <= 1; ++dxc) {
      const int x = Wrap(cx + dxc, nx_, periodic_[0]);
      if (x < 0) continue;
      const int c = y * nx_ + x;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const int j = cell_items_[k];
        const Vec2 d = Separation(p, pos[j]);
        const double r2 = d.squaredNorm();
        if (r2 < support2_) f(j, d, r2);
      }
    }
  }
}

}  // namespace droplab
