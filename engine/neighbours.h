#pragma once
// Neighbour search in two levels, both linear in the particle count.
// 1. A uniform cell list with cells of at least 2h + skin gives each particle its candidates:
//    every particle within 2h + skin, in ascending index.
//    It is rebuilt only when some particle has moved more than skin / 2 since the last build,
//    so no pair within 2h can be missing from the candidates in between.
// 2. Every step, the pair list keeps the candidates within 2h, with the kernel value and
//    dW/dr / r of each pair: the later passes read these instead of evaluating the kernel.
//    Wall particles never move, so the pairs between two of them are made when the candidates
//    are and copied in every step.
// Each particle sums its own list in that order, so results depend neither on the number of
// threads nor on when the candidates were last rebuilt.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernel.h"
#include "params.h"
#include "state.h"

namespace droplab {

// Separations across the periodic axes of the domain.
class PeriodicBox {
 public:
  PeriodicBox() = default;
  explicit PeriodicBox(const Params& params);
  bool any() const { return periodic_[0] || periodic_[1]; }
  bool periodic(int axis) const { return periodic_[axis]; }

  // a - b, nearest periodic image. Nearly all pairs are nearer than a quarter period, where the
  // image is the pair itself (the round below gives 0 there, and no rounding of the quotient
  // can make it 1/2): the division and the round, a libm call on this instruction set, are
  // skipped. Inline: the pair loops call it for every candidate.
  Vec2 Separation(const Vec2& a, const Vec2& b) const {
    Vec2 d = a - b;
    for (int axis = 0; axis < 2; ++axis) {
      if (!periodic_[axis] || std::abs(d[axis]) < quarter_period_[axis]) continue;
      d[axis] -= period_[axis] * std::round(d[axis] / period_[axis]);
    }
    return d;
  }

 private:
  std::array<bool, 2> periodic_{false, false};
  Vec2 period_ = Vec2::Zero(), quarter_period_ = Vec2::Zero();
};

// The pairs within 2h. Per pair only the neighbour, W and dW/dr / r are kept: x_ij is
// box.Separation(x_i, x_j) (the same bits as when the list was made) and grad_i W_ij = f x_ij.
// Twenty bytes a pair instead of forty-four, which every pass reads: at the paper's resolution
// the pairs fill several megabytes, more than a core's cache.
struct PairList {
  // Pairs of particle i are [offset[i], offset[i] + count[i]); offset[i + 1] - offset[i] is its
  // candidate count (n + 1 entries).
  std::vector<int> offset;
  std::vector<int> count;
  std::vector<int> j;
  std::vector<double> w;  // W_ij
  std::vector<double> f;  // dW/dr / r at r_ij
  PeriodicBox box;
  int begin(int i) const { return offset[i]; }
  int end(int i) const { return offset[i] + count[i]; }
  Vec2 xij(const Kinematics& s, int i, int k) const {
    return box.Separation(s.pos[i], s.pos[j[k]]);
  }
};

// Thread t's share [lo, hi) of the items [first, last) when `threads` threads share them by
// weight, prefix[i + 1] - prefix[i] the weight of item i: contiguous and in order, each
// thread about the same total weight.
struct ThreadShare {
  int lo, hi;
};
inline ThreadShare ShareByWeight(const int* prefix, int first, int last, int t, int threads) {
  const long long base = prefix[first], total = prefix[last] - base;
  const auto start = [&](int k) {
    if (k <= 0) return first;
    if (k >= threads) return last;
    const long long target = base + total * k / threads;
    return static_cast<int>(std::lower_bound(prefix + first, prefix + last, target) - prefix);
  };
  return {start(t), start(t + 1)};
}

// Calls f(i) for every particle i in [first, last), shared among the threads by candidate
// count: a particle's work in a pair loop is its pair count, and the static schedule's equal
// counts of particles left one thread waiting for the other (the wall particles, whose pairs
// with each other are copied, and the fluid's edges have fewer). Each particle is still summed
// by one thread in its own order, so the bytes do not depend on the share.
template <class F>
void ForEachParticle(const PairList& pairs, int first, int last, F&& f) {
#pragma omp parallel
  {
    const ThreadShare r = ShareByWeight(pairs.offset.data(), first, last, omp_get_thread_num(),
                                        omp_get_num_threads());
    for (int i = r.lo; i < r.hi; ++i) f(i);
  }
}

class CellGrid {
 public:
  // The grid covers the fluid box and its walls; open sides get a margin and particles beyond it
  // are counted in the edge cells, which keeps the search exact. Queries find every particle
  // within `support` of a point as long as none has moved more than (cell size - support) / 2
  // since Bin().
  CellGrid(const Params& params, double support, double skin);

  void Bin(const std::vector<Vec2>& pos);
  // The fluid particle nearest to p within the support, or -1.
  int NearestFluid(const State& state, const Vec2& p) const;
  // Calls f(j, x_p - x_j, r^2) for every particle j within `radius` (at most the cell size) of p.
  template <class F>
  void ForEachWithin(const std::vector<Vec2>& pos, const Vec2& p, double radius, F&& f) const;
  // Calls f(j, x_p - x_j, r^2) for every particle j within the support of point p.
  template <class F>
  void ForEachNear(const std::vector<Vec2>& pos, const Vec2& p, F&& f) const;
  // Whether pred(j) holds for some particle j within the support of p; stops at the first.
  template <class P>
  bool AnyNear(const std::vector<Vec2>& pos, const Vec2& p, P&& pred) const;

  // Per cell, whether a particle binned in it satisfies pred(j); with AnyMarkedNear a query can
  // learn that no particle near a point does without visiting the particles.
  template <class P>
  std::vector<std::uint8_t> MarkCells(P&& pred) const;
  // Whether a cell that a query within the support of p visits is marked.
  bool AnyMarkedNear(const std::vector<std::uint8_t>& marks, const Vec2& p) const;

  double support() const { return support_; }
  // a - b, nearest periodic image (PeriodicBox).
  Vec2 Separation(const Vec2& a, const Vec2& b) const { return box_.Separation(a, b); }
  const PeriodicBox& box() const { return box_; }

 private:
  int CellX(double x) const {
    double t = (x - origin_.x()) / cell_w_;
    if (box_.periodic(0)) t -= nx_ * std::floor(t / nx_);
    return std::clamp(static_cast<int>(std::floor(t)), 0, nx_ - 1);
  }
  int CellY(double y) const {
    double t = (y - origin_.y()) / cell_h_;
    if (box_.periodic(1)) t -= ny_ * std::floor(t / ny_);
    return std::clamp(static_cast<int>(std::floor(t)), 0, ny_ - 1);
  }
  // Calls f(c) for the cell of p and each cell next to it until f returns true; returns
  // whether it did.
  template <class F>
  bool VisitCellsNear(const Vec2& p, F&& f) const;
  // Calls f(k0, k1) for ranges [k0, k1) of cell_items_ that together hold the particles of the
  // cell of p and of each cell next to it, in the order VisitCellsNear visits the cells, until f
  // returns true; returns whether it did. A row's three cells are one range away from a
  // periodic seam and the grid's edges.
  template <class F>
  bool VisitItemRangesNear(const Vec2& p, F&& f) const;
  // Calls f(j, x_p - x_j, r^2) for the particles within `radius` of p until f returns true;
  // returns whether it did.
  template <class F>
  bool VisitWithin(const std::vector<Vec2>& pos, const Vec2& p, double radius, F&& f) const;
  static int Wrap(int c, int n, bool periodic) {
    if (periodic) return (c % n + n) % n;
    return (c < 0 || c >= n) ? -1 : c;
  }

  PeriodicBox box_;
  Vec2 origin_;
  double support_, support2_;
  int nx_, ny_;
  friend class NeighbourList;
  double cell_w_, cell_h_;
  std::vector<int> cell_start_;  // ncells + 1
  std::vector<int> cell_items_;  // particle indices grouped by cell, ascending inside a cell
  std::vector<int> particle_cell_;
};

template <class F>
void CellGrid::ForEachNear(const std::vector<Vec2>& pos, const Vec2& p, F&& f) const {
  ForEachWithin(pos, p, support_, f);
}

template <class F>
void CellGrid::ForEachWithin(const std::vector<Vec2>& pos, const Vec2& p, double radius,
                             F&& f) const {
  VisitWithin(pos, p, radius, [&](int j, const Vec2& d, double r2) {
    f(j, d, r2);
    return false;
  });
}

template <class P>
bool CellGrid::AnyNear(const std::vector<Vec2>& pos, const Vec2& p, P&& pred) const {
  return VisitWithin(pos, p, support_, [&](int j, const Vec2&, double) { return pred(j); });
}

template <class F>
bool CellGrid::VisitCellsNear(const Vec2& p, F&& f) const {
  const int cx = CellX(p.x()), cy = CellY(p.y());
  for (int dy = -1; dy <= 1; ++dy) {
    const int y = Wrap(cy + dy, ny_, box_.periodic(1));
    if (y < 0) continue;
    for (int dxc = -1; dxc <= 1; ++dxc) {
      const int x = Wrap(cx + dxc, nx_, box_.periodic(0));
      if (x >= 0 && f(y * nx_ + x)) return true;
    }
  }
  return false;
}

template <class F>
bool CellGrid::VisitItemRangesNear(const Vec2& p, F&& f) const {
  const int cx = CellX(p.x()), cy = CellY(p.y());
  for (int dy = -1; dy <= 1; ++dy) {
    const int y = Wrap(cy + dy, ny_, box_.periodic(1));
    if (y < 0) continue;
    const int row = y * nx_;
    if (cx > 0 && cx + 1 < nx_) {
      if (f(cell_start_[row + cx - 1], cell_start_[row + cx + 2])) return true;
      continue;
    }
    for (int dxc = -1; dxc <= 1; ++dxc) {
      const int x = Wrap(cx + dxc, nx_, box_.periodic(0));
      if (x >= 0 && f(cell_start_[row + x], cell_start_[row + x + 1])) return true;
    }
  }
  return false;
}

template <class F>
bool CellGrid::VisitWithin(const std::vector<Vec2>& pos, const Vec2& p, double radius,
                           F&& f) const {
  const double radius2 = radius * radius;
  return VisitItemRangesNear(p, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const int j = cell_items_[k];
      const Vec2 d = Separation(p, pos[j]);
      const double r2 = d.squaredNorm();
      if (r2 < radius2 && f(j, d, r2)) return true;
    }
    return false;
  });
}

template <class P>
std::vector<std::uint8_t> CellGrid::MarkCells(P&& pred) const {
  std::vector<std::uint8_t> marks(nx_ * ny_, 0);
  for (int c = 0; c < nx_ * ny_; ++c)
    for (int k = cell_start_[c]; k < cell_start_[c + 1] && !marks[c]; ++k)
      marks[c] = pred(cell_items_[k]);
  return marks;
}

// The candidate lists and the per-step pair list (level 2 above).
class NeighbourList {
 public:
  NeighbourList(const Params& params, double support);

  // Rebuilds the candidates if needed, then the pairs; returns whether it rebuilt.
  bool Update(const State& state, const Kernel2D& kernel, PairList& pairs);
  const CellGrid& grid() const { return grid_; }
  double skin() const { return skin_; }
  long long rebuilds() const { return rebuilds_; }

 private:
  void Rebuild(const State& state);
  void BuildWallTails(const State& state, const Kernel2D& kernel);
  template <bool kPeriodic>
  void BuildPairs(const State& state, const Kernel2D& kernel, PairList& pairs) const;

  CellGrid grid_;
  double support_, skin_;
  std::vector<int> cand_offset_, cand_;
  // Per wall particle (i - n_fluid): where its wall candidates start (indices above every fluid
  // particle's, so they end an ascending list), and its pairs with other walls, j, W, dW/dr / r.
  std::vector<int> wall_cand_begin_, tail_offset_, tail_j_;
  std::vector<double> tail_w_, tail_f_;
  std::vector<int> last_counts_;  // cand_offset_ of the last build: Rebuild's thread shares
  std::vector<int> pair_work_;    // prefix of BuildPairs's work per particle
  std::vector<Vec2> built_at_;
  std::vector<std::vector<int>> thread_cand_;  // Rebuild's buffers, one a thread, kept warm
  long long rebuilds_ = 0;
};

}  // namespace droplab
