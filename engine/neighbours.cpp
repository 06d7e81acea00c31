#include "neighbours.h"

#include <omp.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace droplab {

PeriodicBox::PeriodicBox(const Params& p)
    : periodic_(p.periodic),
      period_(p.domain_max - p.domain_min),
      quarter_period_(0.25 * (p.domain_max - p.domain_min)) {}

CellGrid::CellGrid(const Params& p, double support, double skin)
    : box_(p), support_(support), support2_(support * support) {
  const double reach = support + skin;
  Vec2 lo = p.domain_min, hi = p.domain_max;
  const double margin = 4.0 * support;
  const auto grow = [&](int side, double& bound, double sign) {
    const WallSpec& w = p.walls[side];
    bound += sign * (w.present ? w.layers * p.dx : margin);
  };
  if (!box_.periodic(0)) {
    grow(kLeft, lo.x(), -1);
    grow(kRight, hi.x(), +1);
  }
  if (!box_.periodic(1)) {
    grow(kBottom, lo.y(), -1);
    grow(kTop, hi.y(), +1);
  }
  origin_ = lo;
  const Vec2 size = hi - lo;
  nx_ = std::max(1, static_cast<int>(std::floor(size.x() / reach)));
  ny_ = std::max(1, static_cast<int>(std::floor(size.y() / reach)));
  // Three distinct cells per periodic axis, or one neighbour cell would be visited twice.
  assert(!box_.periodic(0) || nx_ >= 3);
  assert(!box_.periodic(1) || ny_ >= 3);
  cell_w_ = size.x() / nx_;
  cell_h_ = size.y() / ny_;
}

void CellGrid::Bin(const std::vector<Vec2>& pos) {
  const int n = static_cast<int>(pos.size());
  const int ncells = nx_ * ny_;
  particle_cell_.resize(n);
  cell_start_.assign(ncells + 1, 0);
  for (int i = 0; i < n; ++i) {
    particle_cell_[i] = CellY(pos[i].y()) * nx_ + CellX(pos[i].x());
    ++cell_start_[particle_cell_[i] + 1];
  }
  for (int c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Counting sort, stable in particle index.
  cell_items_.resize(n);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) cell_items_[fill[particle_cell_[i]]++] = i;
}

bool CellGrid::AnyMarkedNear(const std::vector<std::uint8_t>& marks, const Vec2& p) const {
  return VisitCellsNear(p, [&](int c) { return marks[c] != 0; });
}

int CellGrid::NearestFluid(const State& s, const Vec2& p) const {
  int best = -1;
  double best_r2 = 0;
  ForEachNear(s.pos, p, [&](int j, const Vec2&, double r2) {
    if (s.is_wall(j)) return;
    if (best < 0 || r2 < best_r2) {
      best = j;
      best_r2 = r2;
    }
  });
  return best;
}

// Half a smoothing length of skin: rebuilt every few tens of steps in the paper's cases, for
// about 1.5 times as many candidates as pairs.
NeighbourList::NeighbourList(const Params& p, double support)
    : grid_(p, support, 0.5 * p.h()), support_(support), skin_(0.5 * p.h()) {}

// Each thread gathers the candidates of its share of the particles (the static schedule's
// share, in order) into its own buffer in one pass over the cells, then copies them to their
// place once the offsets are known: one pass instead of one to count and one to fill.
void NeighbourList::Rebuild(const State& s) {
  const int n = s.size();
  grid_.Bin(s.pos);
  const double reach = support_ + skin_;
  cand_offset_.resize(n + 1);
  cand_offset_[0] = 0;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    thread_cand_.resize(threads);
    // Moved out of the shared vector while it fills: the vectors' ends sit side by side there,
    // and two threads pushing onto them would share that cache line at every candidate.
    std::vector<int> buf = std::move(thread_cand_[t]);
    buf.clear();
    // Shared by the last build's candidate counts, which change little from one build to the
    // next; evenly at the first.
    int lo, hi;
    if (last_counts_.size() == static_cast<size_t>(n) + 1) {
      const ThreadShare r = ShareByWeight(last_counts_.data(), 0, n, t, threads);
      lo = r.lo, hi = r.hi;
    } else {
      const int base = n / threads, extra = n % threads;
      lo = t * base + std::min(t, extra), hi = lo + base + (t < extra ? 1 : 0);
    }
    for (int i = lo; i < hi; ++i) {
      const size_t first = buf.size();
      grid_.ForEachWithin(s.pos, s.pos[i], reach, [&](int j, const Vec2&, double) {
        if (j != i) buf.push_back(j);
      });
      // Ascending index: the pair order then does not depend on when the lists were rebuilt,
      // so a restarted run sums in the same order as the run it continues.
      std::sort(buf.begin() + first, buf.end());
      cand_offset_[i + 1] = static_cast<int>(buf.size() - first);
    }
#pragma omp barrier
#pragma omp single
    {
      for (int i = 0; i < n; ++i) cand_offset_[i + 1] += cand_offset_[i];
      cand_.resize(cand_offset_[n]);
    }
    std::copy(buf.begin(), buf.end(), cand_.begin() + cand_offset_[lo]);
    thread_cand_[t] = std::move(buf);
  }
  last_counts_ = cand_offset_;
  built_at_ = s.pos;
  ++rebuilds_;
}

void NeighbourList::BuildWallTails(const State& s, const Kernel2D& kernel) {
  const int nf = s.n_fluid, nw = s.n_wall();
  const double support2 = support_ * support_;
  wall_cand_begin_.resize(nw);
  tail_offset_.assign(1, 0);
  tail_j_.clear();
  tail_w_.clear();  // r^2 until the kernel below
  for (int w = 0; w < nw; ++w) {
    const int* first = cand_.data() + cand_offset_[nf + w];
    const int* last = cand_.data() + cand_offset_[nf + w + 1];
    wall_cand_begin_[w] = static_cast<int>(std::lower_bound(first, last, nf) - cand_.data());
    for (const int* c = cand_.data() + wall_cand_begin_[w]; c < last; ++c) {
      const double r2 = grid_.Separation(s.pos[nf + w], s.pos[*c]).squaredNorm();
      if (r2 < support2) {
        tail_j_.push_back(*c);
        tail_w_.push_back(r2);
      }
    }
    tail_offset_.push_back(static_cast<int>(tail_j_.size()));
  }
  // BuildPairs's work per particle, its threads' shares: the kernel on its candidates among the
  // fluid (every candidate of a fluid particle) and the copy of a wall particle's pairs with
  // other walls, a pair of either the same (counting a copied pair a quarter left the thread
  // with the walls 1.6 times as long as the other on the wetting case).
  pair_work_.resize(s.size() + 1);
  pair_work_[0] = 0;
  for (int i = 0; i < s.size(); ++i) {
    const int kernel = (i < nf ? cand_offset_[i + 1] : wall_cand_begin_[i - nf]) - cand_offset_[i];
    const int copied = i < nf ? 0 : tail_offset_[i - nf + 1] - tail_offset_[i - nf];
    pair_work_[i + 1] = pair_work_[i] + kernel + copied;
  }
  tail_f_.resize(tail_w_.size());
  kernel.WAndGradFactors(static_cast<int>(tail_w_.size()), tail_w_.data(), tail_w_.data(),
                         tail_f_.data());
}

// Raw pointers, so that the compiler need not reload the vectors' data after every store, and no
// periodic test where no axis is periodic.
template <bool kPeriodic>
void NeighbourList::BuildPairs(const State& s, const Kernel2D& kernel, PairList& pairs) const {
  const int n = s.size();
  const double support2 = support_ * support_;
  const Vec2* pos = s.pos.data();
  const int* cand = cand_.data();
  const int* cand_offset = cand_offset_.data();
  int* pj = pairs.j.data();
  double* pw = pairs.w.data();
  double* pf = pairs.f.data();
  int* pcount = pairs.count.data();
  const PeriodicBox& box = grid_.box();
  const int nf = s.n_fluid;
#pragma omp parallel
  {
    const ThreadShare r =
        ShareByWeight(pair_work_.data(), 0, n, omp_get_thread_num(), omp_get_num_threads());
    for (int i = r.lo; i < r.hi; ++i) {
      int k = cand_offset[i];
      const Vec2 xi = pos[i];
      const int last = i < nf ? cand_offset[i + 1] : wall_cand_begin_[i - nf];
      for (int c = cand_offset[i]; c < last; ++c) {
        const int j = cand[c];
        const Vec2 d = kPeriodic ? box.Separation(xi, pos[j]) : Vec2(xi - pos[j]);
        const double r2 = d.squaredNorm();
        // Written whatever r is, and kept by moving on: a third of the candidates lie beyond the
        // support, in no order a branch predictor could follow.
        pj[k] = j;
        pw[k] = r2;
        k += r2 < support2;
      }
      const int first = cand_offset[i], count = k - first;
      // The kernel in a second, branch-free loop over the kept pairs, four at a time: sqrt and
      // division are most of the neighbour stage.
      kernel.WAndGradFactors(count, pw + first, pw + first, pf + first);
      if (i >= nf) {
        const int t0 = tail_offset_[i - nf], t1 = tail_offset_[i - nf + 1];
        std::copy(tail_j_.data() + t0, tail_j_.data() + t1, pj + k);
        std::copy(tail_w_.data() + t0, tail_w_.data() + t1, pw + k);
        std::copy(tail_f_.data() + t0, tail_f_.data() + t1, pf + k);
        k += t1 - t0;
      }
      pcount[i] = k - first;
    }
  }
}

bool NeighbourList::Update(const State& s, const Kernel2D& kernel, PairList& pairs) {
  bool stale = built_at_.size() != s.pos.size();
  if (!stale) {
    const double limit2 = 0.25 * skin_ * skin_;
    double moved2 = 0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
    for (int i = 0; i < s.n_fluid; ++i)
      moved2 = std::max(moved2, grid_.Separation(s.pos[i], built_at_[i]).squaredNorm());
    stale = moved2 > limit2;
  }
  if (stale) {
    Rebuild(s);
    BuildWallTails(s, kernel);
  }

  const int n = s.size();
  if (stale || pairs.offset.size() != static_cast<size_t>(n) + 1) {
    // Pairs live in the candidates' slots: the layout changes only with the candidates.
    const size_t total = cand_.size();
    pairs.offset = cand_offset_;
    pairs.count.resize(n);
    pairs.j.resize(total);
    pairs.w.resize(total);
    pairs.f.resize(total);
    pairs.box = grid_.box();
  }
  if (grid_.box().any())
    BuildPairs<true>(s, kernel, pairs);
  else
    BuildPairs<false>(s, kernel, pairs);
  return stale;
}

}  // namespace droplab
